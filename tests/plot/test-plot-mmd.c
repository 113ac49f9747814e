/* The N–Ay renderer into image surfaces: gradients in order, the N = 0 line and the markers
 * where the view transform puts them, nothing outside the plot area, messages for empty
 * data, overlays; and the time of a fine-grid draw. */
#include <stdint.h>
#include <stdlib.h>

#include "mmm-test.h"

#include "mmm-plot.h"
#include "plot-test-util.h"

#define W 1280
#define H 800

static MmmPlotView
test_view_for (const MmmPlotDiagram *d, const MmmPlotStyle *style)
{
  MmmPlotView v;
  mmm_plot_view_init (&v);
  mmm_plot_mmd_autoscale (d, &v);
  return mmm_plot_layout_view (MMM_PLOT_KIND_MMD, d, style, &v, W, H);
}

/* Distance from (x, y) to the segment (ax, ay)–(bx, by). */
static double
test_segment_distance (double x, double y, double ax, double ay, double bx, double by)
{
  double dx = bx - ax, dy = by - ay, l2 = dx * dx + dy * dy;
  double t = l2 > 0 ? ((x - ax) * dx + (y - ay) * dy) / l2 : 0.0;
  t = t < 0 ? 0 : (t > 1 ? 1 : t);
  return hypot (x - ax - t * dx, y - ay - t * dy);
}

/* Distance from pixel (x, y) to the nearest segment of the grid lines other than line `self`
 * (iso-δ lines when delta, else iso-β), and to the N = 0 row. */
static double
test_clearance (const MmmPlotRun *run, const MmmPlotView *v, bool delta, int self, double x,
                double y)
{
  double best = INFINITY, zx, zy;
  mmm_plot_view_to_pixel (v, 0.0, 0.0, &zx, &zy);
  best = fabs (y - zy);
  int n_lines = delta ? run->n_delta : run->n_beta, n_pts = delta ? run->n_beta : run->n_delta;
  for (int i = 0; i < n_lines; i++)
    {
      if (i == self)
        continue;
      for (int p = 0; p + 1 < n_pts; p++)
        {
          int j0 = delta ? i : p, k0 = delta ? p : i, j1 = delta ? i : p + 1,
              k1 = delta ? p + 1 : i;
          if (!mmm_plot_run_node_usable (run, j0, k0) || !mmm_plot_run_node_usable (run, j1, k1))
            continue;
          const MmmPlotNode *a = &run->nodes[j0 * run->n_beta + k0];
          const MmmPlotNode *b = &run->nodes[j1 * run->n_beta + k1];
          double ax, ay, bx, by;
          mmm_plot_view_to_pixel (v, a->ay_g, a->n_nm, &ax, &ay);
          mmm_plot_view_to_pixel (v, b->ay_g, b->n_nm, &bx, &by);
          best = fmin (best, test_segment_distance (x, y, ax, ay, bx, by));
        }
    }
  return best;
}

/* Each iso-line alone in the data layer, sampled mid-segment where no other line is near: its
 * colour is the gradient's at its value, and the gradient runs the right way. */
static void
test_gradient (bool delta)
{
  MmmPlotSynth synth;
  MMM_CHECK (mmm_plot_synth_init (&synth, 9, 7, 25.0, 1.0));
  MmmPlotDiagram d = { .runs = &synth.run, .n_runs = 1 };
  MmmPlotStyle style;
  mmm_plot_style_init (&style);
  style.show_iso_beta = !delta;
  style.show_iso_delta = delta;
  style.show_invalid = false;
  style.iso_line_pt = 4.0;
  MmmPlotView v = test_view_for (&d, &style);
  cairo_surface_t *s = test_surface (W, H);
  cairo_t *cr = cairo_create (s);
  mmm_plot_draw_mmd_data (&d, &v, &style, cr, W, H);
  test_write_png (s, delta ? "test-gradient-delta.png" : "test-gradient-beta.png");

  const MmmPlotRun *run = &synth.run;
  int n_lines = delta ? run->n_delta : run->n_beta, n_pts = delta ? run->n_beta : run->n_delta;
  int sampled = 0;
  double prev_g = INFINITY, prev_b = -INFINITY;
  for (int i = 0; i < n_lines; i++)
    {
      bool found = false;
      for (int p = 0; p + 1 < n_pts && !found; p++)
        {
          int j0 = delta ? i : p, k0 = delta ? p : i, j1 = delta ? i : p + 1,
              k1 = delta ? p + 1 : i;
          if (!mmm_plot_run_node_usable (run, j0, k0) || !mmm_plot_run_node_usable (run, j1, k1))
            continue;
          const MmmPlotNode *a = &run->nodes[j0 * run->n_beta + k0];
          const MmmPlotNode *b = &run->nodes[j1 * run->n_beta + k1];
          double x, y;
          mmm_plot_view_to_pixel (&v, 0.5 * (a->ay_g + b->ay_g), 0.5 * (a->n_nm + b->n_nm), &x, &y);
          if (test_clearance (run, &v, delta, i, x, y) < 8.0)
            continue;
          found = true;
          double t = (double)i / (n_lines - 1);
          MmmPlotRgb want = delta ? mmm_plot_colour_iso_delta (t) : mmm_plot_colour_iso_beta (t);
          TestPixel got = test_pixel (s, (int)floor (x), (int)floor (y));
          MMM_CHECK_MSG (got.a > 0.9, "line %d: alpha %g at (%g, %g)", i, got.a, x, y);
          MMM_CHECK_MSG (fabs (got.r - want.r) < 0.08 && fabs (got.g - want.g) < 0.08
                             && fabs (got.b - want.b) < 0.08,
                         "line %d: (%.2f %.2f %.2f), expected (%.2f %.2f %.2f)", i, got.r, got.g,
                         got.b, want.r, want.g, want.b);
          /* Pink → red loses green; green → blue gains blue. */
          if (delta)
            MMM_CHECK (got.g < prev_g + 0.02);
          else
            MMM_CHECK (got.b > prev_b - 0.02);
          prev_g = got.g;
          prev_b = got.b;
          sampled++;
        }
    }
  MMM_CHECK_MSG (sampled >= n_lines - 1, "sampled %d of %d lines", sampled, n_lines);
  /* The ends of the gradients are what the brief asks for. */
  MmmPlotRgb pink = mmm_plot_colour_iso_delta (0), red = mmm_plot_colour_iso_delta (1);
  MmmPlotRgb green = mmm_plot_colour_iso_beta (0), blue = mmm_plot_colour_iso_beta (1);
  MMM_CHECK (pink.r > 0.9 && pink.b > 0.6 && red.r > 0.6 && red.g < 0.1 && red.b < 0.15);
  MMM_CHECK (green.g > green.r && green.g > green.b && blue.b > blue.g && blue.b > blue.r);
  cairo_destroy (cr);
  cairo_surface_destroy (s);
  mmm_plot_synth_clear (&synth);
}

/* The N = 0 line alone: exactly on the row the view puts N = 0 at, across the whole area. */
static void
test_zero_line (void)
{
  MmmPlotSynth synth;
  MMM_CHECK (mmm_plot_synth_init (&synth, 21, 17, 25.0, 1.0));
  MmmPlotDiagram d = { .runs = &synth.run, .n_runs = 1 };
  MmmPlotStyle style;
  mmm_plot_style_init (&style);
  style.show_iso_beta = style.show_iso_delta = style.show_invalid = false;
  MmmPlotView v = test_view_for (&d, &style);
  /* Off-centre, so a line simply drawn at mid-height would fail. */
  mmm_plot_view_set_window (&v, v.x_min, v.x_max, v.y_min * 0.6, v.y_max * 1.3);
  cairo_surface_t *s = test_surface (W, H);
  cairo_t *cr = cairo_create (s);
  mmm_plot_draw_mmd_data (&d, &v, &style, cr, W, H);
  double px, py;
  mmm_plot_view_to_pixel (&v, 0.0, 0.0, &px, &py);
  int row = (int)floor (py);
  int hits = 0, columns = 0;
  for (int x = (int)v.area.x + 1; x < (int)(v.area.x + v.area.width) - 1; x += 7)
    {
      TestPixel on = test_pixel (s, x, row);
      hits += on.a > 0.5 && on.r < 0.3;
      columns++;
      MMM_CHECK (test_pixel (s, x, row - 4).a == 0.0 && test_pixel (s, x, row + 4).a == 0.0);
    }
  MMM_CHECK_MSG (hits == columns, "N = 0 row %d: %d of %d columns dark", row, hits, columns);
  cairo_destroy (cr);
  cairo_surface_destroy (s);
  mmm_plot_synth_clear (&synth);
}

/* Markers (overlay layer alone): dark at each KPI's pixel, the origin a hollow ring. */
static void
test_markers (void)
{
  MmmPlotSynth synth;
  MMM_CHECK (mmm_plot_synth_init (&synth, 41, 33, 25.0, 1.0));
  MmmPlotDiagram d = { .runs = &synth.run, .n_runs = 1 };
  MmmPlotStyle style;
  mmm_plot_style_init (&style);
  style.show_legend = false;
  MmmPlotView v = test_view_for (&d, &style);
  cairo_surface_t *s = test_surface (W, H);
  cairo_t *cr = cairo_create (s);
  mmm_plot_draw_mmd_overlay (&d, &v, &style, NULL, cr, W, H);
  test_write_png (s, "test-markers.png");
  for (int m = 0; m < MMM_PLOT_KPI_COUNT; m++)
    {
      const MmmPlotMarker *mk = &synth.run.markers[m];
      MMM_CHECK_MSG (mk->available, "%s", mmm_plot_kpi_name (m));
      double px, py;
      mmm_plot_view_to_pixel (&v, mk->ay_g, mk->n_nm, &px, &py);
      TestPixel c = test_pixel (s, (int)floor (px), (int)floor (py));
      if (m == MMM_PLOT_KPI_ORIGIN)
        {
          TestPixel ring = test_pixel (s, (int)floor (px + 0.5 * style.marker_pt), (int)floor (py));
          MMM_CHECK_MSG (c.a > 0.9 && c.r > 0.9 && c.g > 0.9, "origin centre not hollow");
          MMM_CHECK_MSG (ring.a > 0.5 && ring.r < 0.5, "origin ring missing");
        }
      else
        MMM_CHECK_MSG (c.a > 0.9 && c.r + c.g + c.b < 0.9,
                       "%s at (%.1f, %.1f): %.2f %.2f %.2f %.2f", mmm_plot_kpi_name (m), px, py,
                       c.r, c.g, c.b, c.a);
    }
  /* No marker where there is none: 40 px left of the origin, on the N = 0 row. */
  double ox, oy;
  mmm_plot_view_to_pixel (&v, 0.0, 0.0, &ox, &oy);
  MMM_CHECK (test_pixel (s, (int)ox - 40, (int)oy).a == 0.0);
  cairo_destroy (cr);
  cairo_surface_destroy (s);
  mmm_plot_synth_clear (&synth);
}

/* Zoomed in, the data and overlay layers leave every pixel outside the plot area untouched. */
static void
test_clip (void)
{
  MmmPlotSynth synth;
  MMM_CHECK (mmm_plot_synth_init (&synth, 41, 33, 25.0, 1.0));
  MmmPlotDiagram d = { .runs = &synth.run, .n_runs = 1 };
  MmmPlotView v = test_view_for (&d, NULL);
  mmm_plot_view_zoom (&v, v.area.x + 0.6 * v.area.width, v.area.y + 0.3 * v.area.height, 3.0, 3.0);
  MmmPlotCursor cursor = { true, v.area.x + 20.0, v.area.y + 20.0 };
  for (int layer = 0; layer < 2; layer++)
    {
      cairo_surface_t *s = test_surface (W, H);
      cairo_t *cr = cairo_create (s);
      if (layer == 0)
        mmm_plot_draw_mmd_data (&d, &v, NULL, cr, W, H);
      else
        mmm_plot_draw_mmd_overlay (&d, &v, NULL, &cursor, cr, W, H);
      long outside = 0, inside = 0;
      int x0 = (int)v.area.x, y0 = (int)v.area.y;
      int x1 = (int)ceil (v.area.x + v.area.width), y1 = (int)ceil (v.area.y + v.area.height);
      for (int y = 0; y < H; y++)
        for (int x = 0; x < W; x++)
          {
            bool in = x >= x0 && x < x1 && y >= y0 && y < y1;
            double a = test_pixel (s, x, y).a;
            if (in)
              inside += a > 0.0;
            else
              outside += a > 0.0;
          }
      MMM_CHECK_MSG (outside == 0, "layer %d: %ld pixels outside the plot area", layer, outside);
      MMM_CHECK_MSG (inside > 1000, "layer %d: only %ld pixels drawn inside", layer, inside);
      cairo_destroy (cr);
      cairo_surface_destroy (s);
    }
  mmm_plot_synth_clear (&synth);
}

/* Message "No valid points to plot" (dark text around the area's centre) and no crash. */
static void
test_empty_case (const MmmPlotDiagram *d, const char *name, long expected_usable)
{
  MMM_CHECK (mmm_plot_diagram_count_usable (d) == expected_usable);
  MmmPlotView v = test_view_for (d, NULL);
  MMM_CHECK (isfinite (v.x_min) && v.x_min < v.x_max && isfinite (v.y_min) && v.y_min < v.y_max);
  cairo_surface_t *s = test_surface (W, H);
  cairo_t *cr = cairo_create (s);
  mmm_plot_draw_mmd (d, &v, NULL, cr, W, H);
  MMM_CHECK (cairo_status (cr) == CAIRO_STATUS_SUCCESS);
  test_write_png (s, name);
  int cx = (int)(v.area.x + 0.5 * v.area.width), cy = (int)(v.area.y + 0.5 * v.area.height);
  long text = test_count_dark (s, cx - 150, cy - 30, cx + 150, cy + 5);
  MMM_CHECK_MSG (text > 200, "%s: %ld dark pixels where the message belongs", name, text);
  cairo_destroy (cr);
  cairo_surface_destroy (s);
}

static void
test_empty (void)
{
  MmmPlotDiagram none = { 0 };
  test_empty_case (&none, "test-empty-no-runs.png", 0);

  MmmPlotRun empty_run = { .name = "empty", .speed_mps = 20.0 };
  MmmPlotDiagram empty = { .runs = &empty_run, .n_runs = 1 };
  test_empty_case (&empty, "test-empty-no-nodes.png", 0);

  MmmPlotNode one = { 0.0, 0.0, 0.3, 120.0, 0.001, MMM_PLOT_NODE_VALID };
  MmmPlotRun single = { .setup_name = "single",
                        .speed_mps = 20.0,
                        .n_delta = 1,
                        .n_beta = 1,
                        .nodes = &one,
                        .cn_per_nm = 1e-4 };
  single.markers[MMM_PLOT_KPI_LIMIT] = (MmmPlotMarker){ true, 0.3, 120.0, NULL };
  MmmPlotDiagram d1 = { .runs = &single, .n_runs = 1 };
  test_empty_case (&d1, "test-empty-single.png", 1);

  /* A grid where nothing converged, and one whose "valid" nodes hold NaN. */
  MmmPlotNode bad[6];
  for (int i = 0; i < 6; i++)
    bad[i]
        = (MmmPlotNode){ i / 3, i % 3, NAN,
                         NAN,   NAN,   i % 2 ? MMM_PLOT_NODE_NOT_CONVERGED : MMM_PLOT_NODE_VALID };
  MmmPlotRun bad_run = { .n_delta = 2, .n_beta = 3, .nodes = bad, .speed_mps = 20.0 };
  MmmPlotDiagram dbad = { .runs = &bad_run, .n_runs = 1 };
  test_empty_case (&dbad, "test-empty-invalid.png", 0);
}

/* Baseline and variants: each in its own colour; all of them drawn. */
static void
test_overlay (void)
{
  MmmPlotSynth synth[3];
  MmmPlotRun runs[3];
  const char *names[3] = { "baseline", "rear grip +15 %", "rear grip −15 %" };
  double grips[3] = { 1.0, 1.15, 0.85 };
  for (int i = 0; i < 3; i++)
    {
      MMM_CHECK (mmm_plot_synth_init (&synth[i], 21, 17, 25.0, grips[i]));
      runs[i] = synth[i].run;
      runs[i].name = names[i];
    }
  MmmPlotDiagram d = { .runs = runs, .n_runs = 3 };
  MmmPlotView v = test_view_for (&d, NULL);
  cairo_surface_t *s = test_surface (W, H);
  cairo_t *cr = cairo_create (s);
  mmm_plot_draw_mmd (&d, &v, NULL, cr, W, H);
  test_write_png (s, "mmd-overlay.png");
  for (int i = 1; i < 3; i++)
    {
      MmmPlotRgb want = mmm_plot_run_style_default (i).colour;
      long n = 0;
      for (int y = (int)v.area.y; y < v.area.y + v.area.height; y++)
        for (int x = (int)v.area.x; x < v.area.x + v.area.width; x++)
          {
            TestPixel p = test_pixel (s, x, y);
            n += fabs (p.r - want.r) < 0.06 && fabs (p.g - want.g) < 0.06
                 && fabs (p.b - want.b) < 0.06;
          }
      MMM_CHECK_MSG (n > 300, "run %d: %ld pixels of its colour", i, n);
    }
  MMM_CHECK (mmm_plot_run_style_default (1).dash != mmm_plot_run_style_default (0).dash);
  MMM_CHECK (mmm_plot_run_style_default (7).dash != mmm_plot_run_style_default (0).dash);
  cairo_destroy (cr);
  cairo_surface_destroy (s);
  for (int i = 0; i < 3; i++)
    mmm_plot_synth_clear (&synth[i]);
}

/* The pictures for people, at 1280×800 and at 4K with scale 2. */
static void
test_pictures (void)
{
  MmmPlotSynth fine, coarse;
  MMM_CHECK (mmm_plot_synth_init (&fine, 161, 121, 100.0 / 3.6, 1.0));
  MMM_CHECK (mmm_plot_synth_init (&coarse, 21, 17, 100.0 / 3.6, 1.0));
  struct
  {
    MmmPlotSynth *synth;
    const char *name;
    int w, h;
    double scale;
  } cases[] = {
    { &coarse, "mmd.png", W, H, 1.0 },
    { &fine, "mmd-fine.png", W, H, 1.0 },
    { &coarse, "mmd-4k.png", 2 * W, 2 * H, 2.0 },
  };
  for (unsigned i = 0; i < sizeof cases / sizeof cases[0]; i++)
    {
      MmmPlotDiagram d = { .runs = &cases[i].synth->run, .n_runs = 1 };
      MmmPlotStyle style;
      mmm_plot_style_init (&style);
      style.scale = cases[i].scale;
      MmmPlotView v;
      mmm_plot_view_init (&v);
      mmm_plot_mmd_autoscale (&d, &v);
      MmmPlotView lv
          = mmm_plot_layout_view (MMM_PLOT_KIND_MMD, &d, &style, &v, cases[i].w, cases[i].h);
      MmmPlotCursor cursor
          = { true, lv.area.x + 0.7 * lv.area.width, lv.area.y + 0.62 * lv.area.height };
      cairo_surface_t *s = test_surface (cases[i].w, cases[i].h);
      cairo_t *cr = cairo_create (s);
      mmm_plot_draw_mmd_frame (&d, &v, &style, cr, cases[i].w, cases[i].h);
      mmm_plot_draw_mmd_data (&d, &v, &style, cr, cases[i].w, cases[i].h);
      mmm_plot_draw_mmd_overlay (&d, &v, &style, i == 0 ? &cursor : NULL, cr, cases[i].w,
                                 cases[i].h);
      MMM_CHECK (cairo_status (cr) == CAIRO_STATUS_SUCCESS);
      test_write_png (s, cases[i].name);
      cairo_destroy (cr);
      cairo_surface_destroy (s);
    }
  /* Scale 2 on a page twice the size: the same layout, twice as big. */
  MmmPlotStyle s1, s2;
  mmm_plot_style_init (&s1);
  mmm_plot_style_init (&s2);
  s2.scale = 2.0;
  MmmPlotDiagram d = { .runs = &coarse.run, .n_runs = 1 };
  MmmPlotRect a1 = mmm_plot_layout_area (MMM_PLOT_KIND_MMD, &d, &s1, W, H);
  MmmPlotRect a2 = mmm_plot_layout_area (MMM_PLOT_KIND_MMD, &d, &s2, 2 * W, 2 * H);
  MMM_CHECK_CLOSE (a2.x, 2 * a1.x, 1e-12, 0);
  MMM_CHECK_CLOSE (a2.width, 2 * a1.width, 1e-12, 0);
  MMM_CHECK_CLOSE (a2.height, 2 * a1.height, 1e-12, 0);
  mmm_plot_synth_clear (&fine);
  mmm_plot_synth_clear (&coarse);
}

/* A page narrower than MMM_PLOT_LAYOUT_COMPACT_BELOW_PT (a third of a 1366-px screen) keeps
 * its width for the data: the colour bars move under the x axis. */
static void
test_compact (void)
{
  MmmPlotSynth synth;
  MMM_CHECK (mmm_plot_synth_init (&synth, 21, 17, 100.0 / 3.6, 1.0));
  MmmPlotDiagram d = { .runs = &synth.run, .n_runs = 1 };
  MmmPlotStyle style;
  mmm_plot_style_init (&style);
  const int w = 420, h = 640;
  MmmPlotRect wide = mmm_plot_layout_area (MMM_PLOT_KIND_MMD, &d, &style, 1280, h);
  MmmPlotRect narrow = mmm_plot_layout_area (MMM_PLOT_KIND_MMD, &d, &style, w, h);
  /* No colour-bar margin on the right, a taller one at the bottom. */
  MMM_CHECK_CLOSE (1280 - (wide.x + wide.width) - (w - (narrow.x + narrow.width)), 128.0, 1e-9, 0);
  MMM_CHECK (narrow.height < wide.height);
  cairo_surface_t *s = test_surface (w, h);
  cairo_t *cr = cairo_create (s);
  MmmPlotView v = test_view_for (&d, &style);
  mmm_plot_draw_mmd (&d, &v, &style, cr, w, h);
  cairo_surface_flush (s);
  test_write_png (s, "test-compact.png");
  /* Saturated pixels under the x axis title: the bars are there. */
  long coloured = 0;
  int stride = cairo_image_surface_get_stride (s);
  const unsigned char *data = cairo_image_surface_get_data (s);
  for (int y = (int)(narrow.y + narrow.height + 60.0); y < h; y++)
    for (int x = 0; x < w; x++)
      {
        uint32_t p = *(const uint32_t *)(data + y * stride + 4 * x);
        int r = (p >> 16) & 0xff, g = (p >> 8) & 0xff, b = p & 0xff;
        coloured += abs (r - g) > 60 || abs (g - b) > 60 || abs (r - b) > 60;
      }
  MMM_CHECK (coloured > 500);
  cairo_destroy (cr);
  cairo_surface_destroy (s);
  mmm_plot_synth_clear (&synth);
}

/* A narrow page (a GUI at 1366 × 768): at least three labelled x ticks, and the legend
 * covers no KPI label, none of which is cut at the plot's edge. */
static void
test_narrow_layout (void)
{
  MmmPlotSynth synth;
  MMM_CHECK (mmm_plot_synth_init (&synth, 41, 33, 25.0, 1.0));
  MmmPlotDiagram d = { .runs = &synth.run, .n_runs = 1 };
  MmmPlotStyle style;
  mmm_plot_style_init (&style);
  const int widths[] = { 360, 460, 1280 };
  for (unsigned k = 0; k < sizeof widths / sizeof widths[0]; k++)
    {
      int w = widths[k], h = 620;
      MmmPlotView v;
      mmm_plot_view_init (&v);
      mmm_plot_mmd_autoscale (&d, &v);
      MmmPlotView lv = mmm_plot_layout_view (MMM_PLOT_KIND_MMD, &d, &style, &v, w, h);
      double ticks[64];
      int n_ticks = mmm_plot_axes_x_tick_labels (&lv, &style, ticks, 64);
      MMM_CHECK_MSG (n_ticks >= 3, "width %d: %d x tick labels", w, n_ticks);
      MmmPlotRect legend, labels[MMM_PLOT_KPI_COUNT];
      int n
          = mmm_plot_mmd_overlay_layout (&d, &v, &style, w, h, &legend, labels, MMM_PLOT_KPI_COUNT);
      MMM_CHECK_MSG (n >= 3, "width %d: %d labels", w, n);
      MMM_CHECK_MSG (w < 1000 || legend.width > 0.0, "width %d: no legend", w);
      for (int i = 0; i < n; i++)
        {
          const MmmPlotRect *r = &labels[i];
          bool hit = r->x < legend.x + legend.width && legend.x < r->x + r->width
                     && r->y < legend.y + legend.height && legend.y < r->y + r->height;
          MMM_CHECK_MSG (!hit, "width %d: legend covers label %d", w, i);
          MMM_CHECK_MSG (r->x >= lv.area.x - 0.5
                             && r->x + r->width <= lv.area.x + lv.area.width + 0.5,
                         "width %d: label %d cut", w, i);
        }
    }
  mmm_plot_synth_clear (&synth);
}

/* The target is well under 100 ms on an idle machine (about 40 ms measured). The check takes
 * the best of three and allows 200 ms, so a loaded build machine does not fail the suite while
 * a regression by a factor of several still does. */
static void
test_bench (void)
{
  double best = INFINITY;
  for (int i = 0; i < 3; i++)
    best = fmin (best, mmm_plot_bench_mmd_ms (161, 121));
  printf ("full MMD draw, 161 × 121 grid, 1280 × 800: %.1f ms (best of 3)\n", best);
  MMM_CHECK (best > 0.0);
#if !defined(__SANITIZE_ADDRESS__)
  MMM_CHECK_MSG (best < 200.0, "%.1f ms", best);
#endif
  MMM_CHECK (mmm_plot_bench_mmd_ms (0, 5) < 0.0);
}

int
main (void)
{
  test_gradient (true);
  test_gradient (false);
  test_zero_line ();
  test_markers ();
  test_clip ();
  test_empty ();
  test_overlay ();
  test_pictures ();
  test_compact ();
  test_narrow_layout ();
  test_bench ();
  test_release_fonts ();
  return mmm_test_finish ();
}
