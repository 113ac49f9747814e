/* The adapter from core results to plot input, on a real run of the bundled car: node
 * statuses, units and C_N factor, markers at the KPI points, and those markers drawn at their
 * pixels through the view transform of a full N–Ay render. */
#include <cairo.h>
#include <fontconfig/fontconfig.h>
#include <math.h>
#include <pango/pangocairo.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mmm-adapt-plot.h"
#include "mmm-car-model.h"
#include "mmm-kpi-list.h"
#include "mmm-run.h"
#include "mmm-test.h"

#define W 1280
#define H 800

typedef struct
{
  double r, g, b, a;
} Px;

static Px
pixel_at (cairo_surface_t *s, double x, double y)
{
  cairo_surface_flush (s);
  int ix = (int)floor (x), iy = (int)floor (y);
  if (ix < 0 || iy < 0 || ix >= cairo_image_surface_get_width (s)
      || iy >= cairo_image_surface_get_height (s))
    return (Px){ 0, 0, 0, 0 };
  const unsigned char *data = cairo_image_surface_get_data (s);
  uint32_t p = *(const uint32_t *)(data + (size_t)iy * cairo_image_surface_get_stride (s)
                                   + 4 * (size_t)ix);
  double a = ((p >> 24) & 0xff) / 255.0;
  if (a == 0)
    return (Px){ 0, 0, 0, 0 };
  return (Px){ ((p >> 16) & 0xff) / 255.0 / a, ((p >> 8) & 0xff) / 255.0 / a,
               (p & 0xff) / 255.0 / a, a };
}

static bool
is_colour (Px p, MmmPlotRgb c, double tol)
{
  return p.a > 0.95 && fabs (p.r - c.r) < tol && fabs (p.g - c.g) < tol && fabs (p.b - c.b) < tol;
}

static bool
progress_cb (MmmRunStage stage, double stage_fraction, double total_fraction, void *user_data)
{
  double *last = user_data;
  /* The pipeline reports a total that never goes back. */
  MMM_CHECK (total_fraction >= *last - 1e-12 && total_fraction <= 1.0 + 1e-12);
  MMM_CHECK (stage_fraction >= 0 && stage_fraction <= 1.0 + 1e-12);
  MMM_CHECK (stage >= 0 && stage < MMM_RUN_STAGE_COUNT);
  *last = total_fraction;
  return true;
}

static bool
cancel_cb (MmmRunStage stage, double stage_fraction, double total_fraction, void *user_data)
{
  return total_fraction < 0.3;
}

static void
test_nodes_and_markers (const MmmRunResult *res, const MmmPlotRun *run)
{
  const MmmGrid *g = res->grid;
  MMM_CHECK (run->n_delta == g->n_delta && run->n_beta == g->n_beta);
  long n = (long)g->n_delta * g->n_beta, lifted = 0, invalid = 0;
  for (long i = 0; i < n; i++)
    {
      const MmmPoint *p = &g->points[i];
      const MmmPlotNode *node = &run->nodes[i];
      MmmPlotNodeStatus want = (p->flags & MMM_POINT_ROLLOVER)       ? MMM_PLOT_NODE_ROLLOVER
                               : !p->converged                       ? MMM_PLOT_NODE_NOT_CONVERGED
                               : (p->flags & MMM_POINT_WHEEL_LIFTED) ? MMM_PLOT_NODE_WHEEL_LIFTED
                                                                     : MMM_PLOT_NODE_VALID;
      MMM_CHECK (node->status == want);
      MMM_CHECK (node->delta_deg == p->delta_deg && node->beta_deg == p->beta_deg);
      /* Ay in g, as the plots show it. */
      if (p->converged)
        MMM_CHECK_CLOSE (node->ay_g, p->ay_mps2 / MMM_GRAVITY_MPS2, 1e-12, 1e-12);
      lifted += node->status == MMM_PLOT_NODE_WHEEL_LIFTED;
      invalid
          += node->status == MMM_PLOT_NODE_NOT_CONVERGED || node->status == MMM_PLOT_NODE_ROLLOVER;
    }
  MMM_CHECK (n - invalid == mmm_run_result_valid_points (res));
  printf ("grid %d x %d: %ld valid (%ld with a lifted wheel), %ld not\n", g->n_delta, g->n_beta,
          n - invalid, lifted, invalid);
  MMM_CHECK_CLOSE (run->cn_per_nm, 1.0 / (g->mass_kg * MMM_GRAVITY_MPS2 * g->wheelbase_m), 1e-12,
                   0);
  MMM_CHECK_CLOSE (run->nodes[0].n_nm * run->cn_per_nm, run->nodes[0].cn, 1e-9, 1e-12);
  MMM_CHECK (run->n_steady == res->line->n_points && run->steady != NULL);
  MMM_CHECK (run->speed_mps == g->speed_mps);

  const MmmKpis *k = &res->kpis;
  const MmmPlotMarker *m = run->markers;
  MMM_CHECK (m[MMM_PLOT_KPI_ORIGIN].available);
  MMM_CHECK (fabs (m[MMM_PLOT_KPI_ORIGIN].ay_g) < 1e-6
             && fabs (m[MMM_PLOT_KPI_ORIGIN].n_nm) < 1e-3);
  MMM_CHECK (m[MMM_PLOT_KPI_LIMIT].available && m[MMM_PLOT_KPI_LIMIT].ay_g == k->limit.ay_g.value
             && m[MMM_PLOT_KPI_LIMIT].n_nm == k->limit.n_nm.value);
  MMM_CHECK (m[MMM_PLOT_KPI_MAX_STEADY].available
             && m[MMM_PLOT_KPI_MAX_STEADY].ay_g == k->steady.ay_g.value);
  MMM_CHECK (m[MMM_PLOT_KPI_MAX_N].available
             && m[MMM_PLOT_KPI_MAX_N].n_nm == k->yaw_max.n_nm.value);
  MMM_CHECK (m[MMM_PLOT_KPI_MIN_N].available
             && m[MMM_PLOT_KPI_MIN_N].n_nm == k->yaw_min.n_nm.value);
  /* The limit marker sits on a node of the diagram: the valid node of largest Ay. */
  double best = -INFINITY, best_n = 0;
  for (long i = 0; i < n; i++)
    if (mmm_point_is_valid (&g->points[i]) && g->points[i].ay_g > best)
      best = g->points[i].ay_g, best_n = g->points[i].n_nm;
  MMM_CHECK_CLOSE (m[MMM_PLOT_KPI_LIMIT].ay_g, best, 1e-12, 0);
  MMM_CHECK_CLOSE (m[MMM_PLOT_KPI_LIMIT].n_nm, best_n, 1e-12, 1e-9);
}

/* The markers at their KPI's pixel in a full render; the same pixel without markers is not the
 * marker's colour (so the check sees the marker, not a line that happens to be there). */
static void
test_marker_pixels (const MmmPlotRun *run)
{
  MmmPlotDiagram d = { run, 1, NULL, NULL };
  MmmPlotStyle style;
  mmm_plot_style_init (&style);
  style.show_legend = false;
  MmmPlotView home;
  mmm_plot_view_init (&home);
  mmm_plot_mmd_autoscale (&d, &home);
  MmmPlotView v = mmm_plot_layout_view (MMM_PLOT_KIND_MMD, &d, &style, &home, W, H);

  cairo_surface_t *with = cairo_image_surface_create (CAIRO_FORMAT_ARGB32, W, H);
  cairo_surface_t *without = cairo_image_surface_create (CAIRO_FORMAT_ARGB32, W, H);
  cairo_t *cr = cairo_create (with);
  mmm_plot_draw_mmd (&d, &home, &style, cr, W, H);
  cairo_destroy (cr);
  style.show_markers = false;
  cr = cairo_create (without);
  mmm_plot_draw_mmd (&d, &home, &style, cr, W, H);
  cairo_destroy (cr);
  style.show_markers = true;

  const char *dir = getenv ("MMM_EXPORT_OUT_DIR");
  char path[4096];
  snprintf (path, sizeof path, "%s/test-export-markers.png", dir && *dir ? dir : ".");
  cairo_surface_write_to_png (with, path);

  for (int m = MMM_PLOT_KPI_LIMIT; m < MMM_PLOT_KPI_COUNT; m++)
    {
      const MmmPlotMarker *mk = &run->markers[m];
      double px, py;
      mmm_plot_view_to_pixel (&v, mk->ay_g, mk->n_nm, &px, &py);
      MMM_CHECK_MSG (mmm_plot_view_contains (&v, px, py), "%s outside the plot area",
                     mmm_plot_kpi_name (m));
      Px on = pixel_at (with, px, py), off = pixel_at (without, px, py);
      MMM_CHECK_MSG (is_colour (on, style.foreground, 0.06),
                     "%s at (%.1f, %.1f): %.2f %.2f %.2f, not the marker's colour",
                     mmm_plot_kpi_name (m), px, py, on.r, on.g, on.b);
      MMM_CHECK_MSG (!is_colour (off, style.foreground, 0.06),
                     "%s: the pixel is marker-coloured even without markers",
                     mmm_plot_kpi_name (m));
    }
  /* The origin is a hollow ring: background inside, its rim dark. */
  double ox, oy;
  const MmmPlotMarker *o = &run->markers[MMM_PLOT_KPI_ORIGIN];
  mmm_plot_view_to_pixel (&v, o->ay_g, o->n_nm, &ox, &oy);
  MMM_CHECK (is_colour (pixel_at (with, ox, oy), style.background, 0.05));
  Px rim = pixel_at (with, ox + 0.5 * style.marker_pt, oy);
  MMM_CHECK_MSG (rim.r + rim.g + rim.b < 1.2, "origin rim %.2f %.2f %.2f", rim.r, rim.g, rim.b);
  cairo_surface_destroy (with);
  cairo_surface_destroy (without);
}

/* Without a line or KPIs: no steady curves, and the markers that need them unavailable. */
static void
test_missing_parts (const MmmRunResult *res)
{
  MmmPlotRun run;
  MMM_CHECK (mmm_plot_run_from_results (res->grid, NULL, &res->kpis, "x", NULL, &run, NULL)
             == MMM_OK);
  MMM_CHECK (run.n_steady == 0 && run.steady == NULL);
  MMM_CHECK (!run.markers[MMM_PLOT_KPI_MAX_STEADY].available);
  MMM_CHECK (run.markers[MMM_PLOT_KPI_LIMIT].available);
  MMM_CHECK (strcmp (run.name, "x") == 0 && run.setup_name == NULL);
  mmm_plot_run_free_results (&run);
  MMM_CHECK (run.nodes == NULL);
  mmm_plot_run_free_results (&run); /* twice is harmless */

  MMM_CHECK (mmm_plot_run_from_results (res->grid, res->line, NULL, NULL, "s", &run, NULL)
             == MMM_OK);
  for (int m = 0; m < MMM_PLOT_KPI_COUNT; m++)
    MMM_CHECK (!run.markers[m].available);
  mmm_plot_run_free_results (&run);

  MmmKpis kpis = res->kpis;
  kpis.limit.ay_g = mmm_kpi_unavailable ("test");
  MMM_CHECK (mmm_plot_run_from_results (res->grid, res->line, &kpis, NULL, NULL, &run, NULL)
             == MMM_OK);
  MMM_CHECK (!run.markers[MMM_PLOT_KPI_LIMIT].available);
  mmm_plot_run_free_results (&run);
  MMM_CHECK (mmm_plot_run_from_results (NULL, NULL, NULL, NULL, NULL, &run, NULL) != MMM_OK);
}

static void
test_kpi_list (const MmmKpis *kpis)
{
  MmmKpiItem items[MMM_KPI_LIST_MAX];
  int n = mmm_kpi_list (kpis, items, MMM_KPI_LIST_MAX);
  MMM_CHECK (n >= 60 && n < MMM_KPI_LIST_MAX);
  int zone = 1;
  for (int i = 0; i < n; i++)
    {
      MMM_CHECK_MSG (items[i].zone >= zone, "zones out of order at %s", items[i].key);
      zone = items[i].zone;
      MMM_CHECK (mmm_kpi_list_find (items, n, items[i].key) == i); /* keys unique */
      MMM_CHECK (items[i].value.available || items[i].value.reason != NULL);
    }
  int grip = mmm_kpi_list_find (items, n, "limit.grip_g");
  MMM_CHECK (grip >= 0 && items[grip].value.value == kpis->limit.ay_g.value);
  MMM_CHECK (mmm_kpi_list_find (items, n, "limit_car_state.rr.fz_n") >= 0);
  MMM_CHECK (mmm_kpi_list (kpis, items, 5) == 5);
  for (int z = 1; z <= MMM_KPI_LIST_ZONES; z++)
    MMM_CHECK (strlen (mmm_kpi_list_zone_title (z)) > 0);
}

int
main (void)
{
  const char *data = getenv ("MMM_DATADIR");
  char path[4096];
  snprintf (path, sizeof path, "%s/setups/fsae.yaml", data ? data : "data");

  MmmRunResult res;
  MmmRunRequest req;
  mmm_run_request_init (&req);
  double last = 0;
  req.progress = progress_cb;
  req.progress_data = &last;
  MmmError error;
  MMM_CHECK (mmm_run_setup_file (path, &req, &res, &error) == MMM_OK);
  MMM_CHECK (last == 1.0);
  MMM_CHECK (res.grid != NULL && res.line != NULL && res.line_error[0] == '\0');

  MmmPlotRun run;
  MMM_CHECK (mmm_plot_run_from_results (res.grid, res.line, &res.kpis, "baseline", res.setup.name,
                                        &run, &error)
             == MMM_OK);
  test_nodes_and_markers (&res, &run);
  test_marker_pixels (&run);
  test_missing_parts (&res);
  test_kpi_list (&res.kpis);
  mmm_plot_run_free_results (&run);
  mmm_run_result_clear (&res);

  /* A cancelled run owns nothing and says so. */
  req.progress = cancel_cb;
  MMM_CHECK (mmm_run_setup_file (path, &req, &res, &error) == MMM_ERROR_CANCELLED);
  MMM_CHECK (res.grid == NULL && res.model == NULL);
  /* A missing file: the loader's error, nothing owned. */
  MMM_CHECK (mmm_run_setup_file ("/nonexistent/setup.yaml", NULL, &res, &error) == MMM_ERROR_IO);
  MMM_CHECK (res.grid == NULL);
  /* A speed override reaches the grid. */
  req.progress = NULL;
  req.speed_mps = 40 / 3.6;
  MMM_CHECK (mmm_run_setup_file (path, &req, &res, &error) == MMM_OK);
  MMM_CHECK_CLOSE (res.grid->speed_mps, 40 / 3.6, 1e-12, 0);
  MMM_CHECK_CLOSE (res.setup.simulation.speed_mps, 40 / 3.6, 1e-12, 0);
  mmm_run_result_clear (&res);

  /* Free the font caches so LeakSanitizer sees only our own leaks. */
  pango_cairo_font_map_set_default (NULL);
  cairo_debug_reset_static_data ();
  FcFini ();
  printf ("%d checks, %d failed\n", mmm_test_checks, mmm_test_failures);
  return mmm_test_failures ? 1 : 0;
}
