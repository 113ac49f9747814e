/* The N–Ay diagram: shared tables, autoscale, the frame and data layers. */
#include "mmm-plot-mmd.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "mmm-plot-axes-private.h"
#include "mmm-plot-crosshair.h"
#include "mmm-plot-legend.h"
#include "mmm-plot-mmd-private.h"

/* Shapes, so markers differ in shape as well as position. */
static const MmmPlotMark mmm_plot_kpi_marks[MMM_PLOT_KPI_COUNT] = {
  MMM_PLOT_MARK_CIRCLE,      MMM_PLOT_MARK_DIAMOND,       MMM_PLOT_MARK_SQUARE,
  MMM_PLOT_MARK_TRIANGLE_UP, MMM_PLOT_MARK_TRIANGLE_DOWN,
};

static const MmmPlotMark mmm_plot_status_marks[MMM_PLOT_NODE_STATUS_COUNT] = {
  MMM_PLOT_MARK_CIRCLE,
  MMM_PLOT_MARK_CROSS,
  MMM_PLOT_MARK_PLUS,
  MMM_PLOT_MARK_TRIANGLE_UP,
};

const char *
mmm_plot_kpi_name (MmmPlotKpi kpi)
{
  return kpi >= 0 && kpi < MMM_PLOT_KPI_COUNT ? mmm_plot_strings_english ()->kpi_names[kpi] : "";
}

int
mmm_plot_mmd_n_runs (const MmmPlotDiagram *d)
{
  return d && d->runs && d->n_runs > 0 ? d->n_runs : 0;
}

bool
mmm_plot_mmd_run_has_grid (const MmmPlotRun *run)
{
  return run->nodes && run->n_delta > 0 && run->n_beta > 0;
}

void
mmm_plot_mmd_status_counts (const MmmPlotDiagram *d, long counts[MMM_PLOT_NODE_STATUS_COUNT])
{
  for (int i = 0; i < MMM_PLOT_NODE_STATUS_COUNT; i++)
    counts[i] = 0;
  for (int r = 0; r < mmm_plot_mmd_n_runs (d); r++)
    {
      const MmmPlotRun *run = &d->runs[r];
      if (!mmm_plot_mmd_run_has_grid (run))
        continue;
      for (long i = 0; i < (long)run->n_delta * run->n_beta; i++)
        {
          int st = run->nodes[i].status;
          if (st > MMM_PLOT_NODE_VALID && st < MMM_PLOT_NODE_STATUS_COUNT)
            counts[st]++;
        }
    }
}

MmmPlotMark
mmm_plot_mmd_status_mark (int status)
{
  return status > MMM_PLOT_NODE_VALID && status < MMM_PLOT_NODE_STATUS_COUNT
             ? mmm_plot_status_marks[status]
             : MMM_PLOT_MARK_CROSS;
}

const char *
mmm_plot_mmd_status_name (int status)
{
  return status >= 0 && status < MMM_PLOT_NODE_STATUS_COUNT
             ? mmm_plot_strings_english ()->status_names[status]
             : "";
}

MmmPlotMark
mmm_plot_mmd_kpi_mark (int kpi)
{
  return kpi >= 0 && kpi < MMM_PLOT_KPI_COUNT ? mmm_plot_kpi_marks[kpi] : MMM_PLOT_MARK_CIRCLE;
}

void
mmm_plot_mmd_autoscale (const MmmPlotDiagram *d, MmmPlotView *view)
{
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (int r = 0; r < mmm_plot_mmd_n_runs (d); r++)
    {
      const MmmPlotRun *run = &d->runs[r];
      if (mmm_plot_mmd_run_has_grid (run))
        for (int j = 0; j < run->n_delta; j++)
          for (int k = 0; k < run->n_beta; k++)
            if (mmm_plot_run_node_usable (run, j, k))
              {
                const MmmPlotNode *n = &run->nodes[(long)j * run->n_beta + k];
                x0 = fmin (x0, n->ay_g), x1 = fmax (x1, n->ay_g);
                y0 = fmin (y0, n->n_nm), y1 = fmax (y1, n->n_nm);
              }
      for (int m = 0; m < MMM_PLOT_KPI_COUNT; m++)
        {
          const MmmPlotMarker *mk = &run->markers[m];
          if (mk->available && isfinite (mk->ay_g) && isfinite (mk->n_nm))
            {
              x0 = fmin (x0, mk->ay_g), x1 = fmax (x1, mk->ay_g);
              y0 = fmin (y0, mk->n_nm), y1 = fmax (y1, mk->n_nm);
            }
        }
    }
  if (x0 > x1)
    x0 = x1 = NAN;
  if (y0 > y1)
    y0 = y1 = NAN;
  mmm_plot_view_autoscale (view, x0, x1, y0, y1, 0.03);
}

/* Pixel positions of a run's nodes, NAN where a node is not usable: computed once, used by
 * the iso-δ and the iso-β pass and by the legend's placement. */
static double *
mmm_plot_mmd_pixels (const MmmPlotRun *run, const MmmPlotView *v)
{
  long n = (long)run->n_delta * run->n_beta;
  double *xy = malloc ((size_t)n * 2 * sizeof *xy);
  if (!xy)
    return NULL;
  double sx = v->area.width / (v->x_max - v->x_min);
  double sy = v->area.height / (v->y_max - v->y_min);
  for (long i = 0; i < n; i++)
    {
      const MmmPlotNode *node = &run->nodes[i];
      bool ok
          = node->status == MMM_PLOT_NODE_VALID && isfinite (node->ay_g) && isfinite (node->n_nm);
      xy[2 * i] = ok ? v->area.x + (node->ay_g - v->x_min) * sx : NAN;
      xy[2 * i + 1] = ok ? v->area.y + (v->y_max - node->n_nm) * sy : NAN;
    }
  return xy;
}

/* A polyline through the usable nodes first, first + stride, ...: broken at unusable ones so
 * no segment crosses a node the solver could not resolve. */
static void
mmm_plot_mmd_polyline (cairo_t *cr, const double *xy, long first, long stride, int count)
{
  bool down = false;
  for (int i = 0; i < count; i++)
    {
      const double *p = &xy[2 * (first + i * stride)];
      if (isnan (p[0]))
        {
          down = false;
          continue;
        }
      if (down)
        cairo_line_to (cr, p[0], p[1]);
      else
        cairo_move_to (cr, p[0], p[1]);
      down = true;
    }
}

/* Fine grids: lines closer than a point apart would merge into a solid patch, whichever
 * family is drawn last hiding the other. So, as contour maps do, every line is drawn as a
 * thin minor line and the lines at round values (the colour bar's ticks) as major lines on
 * top. Coarse grids (≤ 25 lines a family) draw every line as a major one. */
#define MMM_PLOT_MMD_ALL_MAJOR 25

static double
mmm_plot_mmd_minor_width (const MmmPlotStyle *st, const MmmPlotRun *run)
{
  int n = run->n_delta > run->n_beta ? run->n_delta : run->n_beta;
  return st->iso_line_pt * fmax (2.0 * MMM_PLOT_MMD_ALL_MAJOR / (3.0 * n), 0.3);
}

static double
mmm_plot_mmd_t (double v, double lo, double hi, int i, int n)
{
  if (isfinite (v) && isfinite (lo) && isfinite (hi) && hi > lo)
    return (v - lo) / (hi - lo);
  return n > 1 ? (double)i / (n - 1) : 1.0;
}

double
mmm_plot_mmd_major_step (double lo, double hi, int n)
{
  if (n <= MMM_PLOT_MMD_ALL_MAJOR || !(hi > lo))
    return 0.0;
  return mmm_plot_nice_step (hi - lo, 10);
}

bool
mmm_plot_mmd_is_major (double v, double lo, double hi, int n)
{
  double step = mmm_plot_mmd_major_step (lo, hi, n);
  if (step == 0.0 || !isfinite (v))
    return true;
  /* The line nearest a round value: within half a grid cell of it. */
  double half_cell = 0.5 * (hi - lo) / (n - 1);
  return fabs (v - round (v / step) * step) < half_cell * (1.0 - 1e-9);
}

/* One family of iso-lines: iso-δ (delta, rows) or iso-β (columns); majors or minors. */
static void
mmm_plot_mmd_draw_family (MmmPlotCanvas *c, const MmmPlotRun *run, const double *xy, bool gradient,
                          MmmPlotRunStyle rs, bool delta, bool major)
{
  cairo_t *cr = c->cr;
  int nd = run->n_delta, nb = run->n_beta, n = delta ? nd : nb;
  double lo = delta ? mmm_plot_run_delta (run, 0) : mmm_plot_run_beta (run, 0);
  double hi = delta ? mmm_plot_run_delta (run, n - 1) : mmm_plot_run_beta (run, n - 1);
  double w = major ? c->style->iso_line_pt : mmm_plot_mmd_minor_width (c->style, run);
  /* Overlays tell iso-β from iso-δ by weight: lighter and thinner. */
  mmm_plot_canvas_line (c, gradient || delta ? w : 0.8 * w, rs.dash);
  /* Minor lines of a fine grid are hairlines drawn by the hundred: cairo's fast antialiasing
   * looks the same at that width and cuts the draw by about a third. Vector surfaces ignore it. */
  cairo_antialias_t antialias = cairo_get_antialias (cr);
  if (!major)
    cairo_set_antialias (cr, CAIRO_ANTIALIAS_FAST);
  for (int i = 0; i < n; i++)
    {
      double v = delta ? mmm_plot_run_delta (run, i) : mmm_plot_run_beta (run, i);
      bool is_major = mmm_plot_mmd_is_major (v, lo, hi, n);
      if (is_major != major)
        continue;
      double t = mmm_plot_mmd_t (v, lo, hi, i, n);
      if (gradient)
        mmm_plot_canvas_rgb (c,
                             delta ? mmm_plot_colour_iso_delta (t) : mmm_plot_colour_iso_beta (t),
                             major ? 1.0 : 0.7);
      else
        mmm_plot_canvas_rgb (c, rs.colour, delta ? 0.95 : 0.4);
      if (delta)
        mmm_plot_mmd_polyline (cr, xy, (long)i * nb, 1, nb);
      else
        mmm_plot_mmd_polyline (cr, xy, i, nb, nd);
      cairo_stroke (cr);
    }
  cairo_set_antialias (cr, antialias);
}

static void
mmm_plot_mmd_draw_run_lines (MmmPlotCanvas *c, const MmmPlotRun *run, const double *xy,
                             bool gradient, MmmPlotRunStyle rs)
{
  for (int major = 0; major < 2; major++)
    {
      if (c->style->show_iso_beta)
        mmm_plot_mmd_draw_family (c, run, xy, gradient, rs, false, major);
      if (c->style->show_iso_delta)
        mmm_plot_mmd_draw_family (c, run, xy, gradient, rs, true, major);
    }
}

/* Marks of nodes that are not valid, where their (Ay, N) is known at all; counts per status. */
static void
mmm_plot_mmd_draw_invalid (MmmPlotCanvas *c, const MmmPlotRun *run, const MmmPlotView *v,
                           long counts[MMM_PLOT_NODE_STATUS_COUNT])
{
  cairo_t *cr = c->cr;
  long n = (long)run->n_delta * run->n_beta;
  double size = mmm_plot_canvas_pt (c, 6.0);
  for (long i = 0; i < n; i++)
    {
      const MmmPlotNode *node = &run->nodes[i];
      int status = node->status;
      if (status <= MMM_PLOT_NODE_VALID || status >= MMM_PLOT_NODE_STATUS_COUNT)
        continue;
      counts[status]++;
      if (!isfinite (node->ay_g) || !isfinite (node->n_nm))
        continue;
      double px, py;
      mmm_plot_view_to_pixel (v, node->ay_g, node->n_nm, &px, &py);
      mmm_plot_mark_path (cr, mmm_plot_mmd_status_mark (status), px, py, size);
    }
  mmm_plot_canvas_line (c, 1.3, MMM_PLOT_DASH_SOLID);
  mmm_plot_canvas_rgb (c, c->style->invalid, 1.0);
  cairo_stroke (cr);
}

void
mmm_plot_draw_mmd_frame (const MmmPlotDiagram *d, const MmmPlotView *view,
                         const MmmPlotStyle *style, cairo_t *cr, int width, int height)
{
  MmmPlotStyle storage;
  MmmPlotCanvas c;
  mmm_plot_canvas_init (&c, cr, style, &storage);
  MmmPlotView v = mmm_plot_layout_view (MMM_PLOT_KIND_MMD, d, c.style, view, width, height);
  int n_runs = mmm_plot_mmd_n_runs (d);
  const MmmPlotRun *run0 = n_runs > 0 ? &d->runs[0] : NULL;
  double k = run0 && isfinite (run0->cn_per_nm) && run0->cn_per_nm > 0.0 ? run0->cn_per_nm : 0.0;
  const MmmPlotStrings *t = &c.style->strings;
  MmmPlotAxesSpec spec = {
    .x_label = t->mmd_x_label,
    .y_label = t->mmd_y_label,
    .y2_label = k > 0.0 ? t->mmd_y2_label : NULL,
    .y2_per_y = k,
  };
  mmm_plot_axes_draw (&c, &v, &spec, width, height);

  char title[256], detail[320];
  if (d && d->title)
    snprintf (title, sizeof title, "%s", d->title);
  else if (run0 && run0->setup_name)
    snprintf (title, sizeof title, "%s — %s", t->mmd_title, run0->setup_name);
  else
    snprintf (title, sizeof title, "%s", t->mmd_title);
  bool same_speed = true;
  for (int r = 1; r < n_runs; r++)
    same_speed = same_speed && fabs (d->runs[r].speed_mps - run0->speed_mps) < 1e-6;
  if (run0 && same_speed && isfinite (run0->speed_mps))
    snprintf (detail, sizeof detail, "%.0f %s%s%s · %s%s%s", run0->speed_mps * 3.6, t->speed_unit,
              run0->date ? " · " : "", run0->date ? run0->date : "", t->mmd_subtitle,
              n_runs > 1 ? " · " : "", n_runs > 1 ? t->overlay : "");
  else
    snprintf (detail, sizeof detail, "%d %s · %s", n_runs, t->runs, t->mmd_subtitle);
  mmm_plot_axes_draw_title (&c, &v, title, run0 ? detail : NULL);

  /* Colour bars only beside lines: a message alone needs no key. */
  if (run0 && c.style->show_colourbars && mmm_plot_style_uses_gradient (c.style, n_runs)
      && mmm_plot_mmd_run_has_grid (run0) && mmm_plot_diagram_count_usable (d) >= 2)
    {
      double s = c.s;
      if (mmm_plot_layout_compact (c.style, width))
        {
          /* Side by side under the x axis, each half the plot's width. */
          double gap = 18.0 * s, w = 0.5 * (v.area.width - gap);
          MmmPlotRect bar
              = { v.area.x,
                  v.area.y + v.area.height + (MMM_PLOT_LAYOUT_COMPACT_BARS_TOP_PT + 16.0) * s, w,
                  9.0 * s };
          mmm_plot_colourbar_draw_horizontal (&c, bar, t->colourbar_delta, run0, true);
          bar.x += w + gap;
          mmm_plot_colourbar_draw_horizontal (&c, bar, t->colourbar_beta, run0, false);
        }
      else
        {
          double x
              = v.area.x + v.area.width + (k > 0.0 ? MMM_PLOT_LAYOUT_Y2_PT * s : 0.0) + 14.0 * s;
          MmmPlotRect bar = { x, v.area.y + 24.0 * s, 13.0 * s, v.area.height - 24.0 * s };
          mmm_plot_colourbar_draw (&c, bar, t->colourbar_delta, run0, true);
          bar.x += MMM_PLOT_LAYOUT_COLOURBAR_PT * s;
          mmm_plot_colourbar_draw (&c, bar, t->colourbar_beta, run0, false);
        }
    }
  mmm_plot_canvas_clear (&c);
}

void
mmm_plot_draw_mmd_data (const MmmPlotDiagram *d, const MmmPlotView *view, const MmmPlotStyle *style,
                        cairo_t *cr, int width, int height)
{
  MmmPlotStyle storage;
  MmmPlotCanvas c;
  mmm_plot_canvas_init (&c, cr, style, &storage);
  MmmPlotView v = mmm_plot_layout_view (MMM_PLOT_KIND_MMD, d, c.style, view, width, height);
  int n_runs = mmm_plot_mmd_n_runs (d);
  long usable = mmm_plot_diagram_count_usable (d);
  bool gradient = mmm_plot_style_uses_gradient (c.style, n_runs);

  cairo_save (cr);
  mmm_plot_axes_clip (&c, &v);
  if (usable < 2)
    {
      mmm_plot_axes_draw_message (&c, &v, c.style->strings.mmd_empty,
                                  usable == 1 ? c.style->strings.mmd_empty_one_point
                                              : c.style->strings.mmd_empty_no_point);
      cairo_restore (cr);
      mmm_plot_canvas_clear (&c);
      return;
    }
  /* Overlays first, baseline last: the baseline stays on top. */
  for (int r = n_runs - 1; r >= 0; r--)
    {
      const MmmPlotRun *run = &d->runs[r];
      if (!mmm_plot_mmd_run_has_grid (run))
        continue;
      double *xy = mmm_plot_mmd_pixels (run, &v);
      if (!xy)
        continue;
      mmm_plot_mmd_draw_run_lines (&c, run, xy, gradient, mmm_plot_diagram_run_style (d, r));
      free (xy);
    }
  if (c.style->show_invalid)
    {
      long counts[MMM_PLOT_NODE_STATUS_COUNT] = { 0 };
      for (int r = 0; r < n_runs; r++)
        if (mmm_plot_mmd_run_has_grid (&d->runs[r]))
          mmm_plot_mmd_draw_invalid (&c, &d->runs[r], &v, counts);
    }
  /* N = 0 is where the steady states lie: on top, so every crossing reads against it. */
  mmm_plot_canvas_line (&c, c.style->zero_line_pt, MMM_PLOT_DASH_SOLID);
  mmm_plot_canvas_rgb (&c, c.style->zero_line, 0.85);
  mmm_plot_axes_hline (&c, &v, 0.0);
  cairo_stroke (cr);
  cairo_restore (cr);
  mmm_plot_canvas_clear (&c);
}

void
mmm_plot_draw_mmd (const MmmPlotDiagram *d, const MmmPlotView *view, const MmmPlotStyle *style,
                   cairo_t *cr, int width, int height)
{
  mmm_plot_draw_mmd_frame (d, view, style, cr, width, height);
  mmm_plot_draw_mmd_data (d, view, style, cr, width, height);
  mmm_plot_draw_mmd_overlay (d, view, style, NULL, cr, width, height);
}
