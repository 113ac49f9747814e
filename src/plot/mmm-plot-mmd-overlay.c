/* The N–Ay diagram's overlay layer: KPI markers with their labels, and the legend. */
#include "mmm-plot-mmd.h"

#include <math.h>
#include <stdio.h>

#include "mmm-plot-axes-private.h"
#include "mmm-plot-crosshair.h"
#include "mmm-plot-legend.h"
#include "mmm-plot-mmd-private.h"

/* Legend placement: usable nodes and mid-segments of iso-δ lines inside the box. */
typedef struct
{
  const MmmPlotDiagram *d;
  const MmmPlotView *v;
} MmmPlotMmdCount;

static long
mmm_plot_mmd_count_cb (const MmmPlotRect *box, void *data)
{
  const MmmPlotMmdCount *mc = data;
  long count = 0;
  for (int r = 0; r < mmm_plot_mmd_n_runs (mc->d); r++)
    {
      const MmmPlotRun *run = &mc->d->runs[r];
      if (!mmm_plot_mmd_run_has_grid (run))
        continue;
      for (int j = 0; j < run->n_delta; j++)
        for (int k = 0; k < run->n_beta; k++)
          {
            const MmmPlotNode *a = &run->nodes[(long)j * run->n_beta + k];
            if (!mmm_plot_run_node_usable (run, j, k))
              continue;
            /* Up to four samples per node along its iso-δ segment catch coarse grids too. */
            bool next = k + 1 < run->n_beta && mmm_plot_run_node_usable (run, j, k + 1);
            const MmmPlotNode *b = next ? a + 1 : a;
            for (int i = 0; i < (next ? 4 : 1); i++)
              {
                double t = i / 4.0, px, py;
                mmm_plot_view_to_pixel (mc->v, a->ay_g + t * (b->ay_g - a->ay_g),
                                        a->n_nm + t * (b->n_nm - a->n_nm), &px, &py);
                count += px >= box->x && px <= box->x + box->width && py >= box->y
                         && py <= box->y + box->height;
              }
          }
    }
  return count;
}

typedef struct
{
  double x, y, w, h;
} MmmPlotBox;

static bool
mmm_plot_box_overlaps (const MmmPlotBox *a, const MmmPlotBox *b)
{
  return a->x < b->x + b->w && b->x < a->x + a->w && a->y < b->y + b->h && b->y < a->y + a->h;
}

/* A KPI label beside its marker: the first of eight positions that stays inside the area
 * and clear of the labels and markers placed before. */
static void
mmm_plot_mmd_place_label (MmmPlotCanvas *c, const MmmPlotView *v, const char *text, double px,
                          double py, MmmPlotBox *placed, int *n_placed)
{
  double w, h, off = mmm_plot_canvas_pt (c, 8.0);
  mmm_plot_canvas_set_text (c, text, false, c->style->tick_font_pt, true, &w, &h);
  static const double dirs[8][2] = { { 1, -1 },   { 1, 1 },   { -1, -1 }, { -1, 1 },
                                     { 0, -1.4 }, { 0, 1.4 }, { 1.3, 0 }, { -1.3, 0 } };
  MmmPlotBox best = { 0 };
  for (int i = 0; i < 8; i++)
    {
      double cx = px + dirs[i][0] * off, cy = py + dirs[i][1] * off;
      MmmPlotBox b = { dirs[i][0] > 0 ? cx : (dirs[i][0] < 0 ? cx - w : cx - 0.5 * w),
                       dirs[i][1] > 0 ? cy : (dirs[i][1] < 0 ? cy - h : cy - 0.5 * h), w, h };
      if (i == 0)
        best = b;
      bool inside = b.x >= v->area.x && b.y >= v->area.y && b.x + w <= v->area.x + v->area.width
                    && b.y + h <= v->area.y + v->area.height;
      bool clear = true;
      for (int p = 0; p < *n_placed && clear; p++)
        clear = !mmm_plot_box_overlaps (&b, &placed[p]);
      if (inside && clear)
        {
          best = b;
          break;
        }
    }
  mmm_plot_canvas_show (c, best.x, best.y, 0.0, 0.0, c->style->foreground, true);
  placed[(*n_placed)++] = best;
}

static void
mmm_plot_mmd_default_label (const MmmPlotStrings *t, const MmmPlotRun *run, int m, char *buf,
                            size_t size)
{
  const MmmPlotMarker *mk = &run->markers[m];
  char v[48];
  if (mk->label)
    snprintf (buf, size, "%s", mk->label);
  else if (m == MMM_PLOT_KPI_LIMIT || m == MMM_PLOT_KPI_MAX_STEADY)
    {
      mmm_plot_format_fixed (mk->ay_g, 2, v, sizeof v);
      snprintf (buf, size, "%s %s g", t->kpi_names[m], v);
    }
  else if (m == MMM_PLOT_KPI_MAX_N || m == MMM_PLOT_KPI_MIN_N)
    {
      mmm_plot_format_fixed (mk->n_nm, 0, v, sizeof v);
      snprintf (buf, size, "%s %s N·m", t->kpi_names[m], v);
    }
  else
    snprintf (buf, size, "%s", t->kpi_names[m]);
}

static void
mmm_plot_mmd_draw_markers (MmmPlotCanvas *c, const MmmPlotDiagram *d, const MmmPlotView *v)
{
  cairo_t *cr = c->cr;
  int n_runs = mmm_plot_mmd_n_runs (d);
  double size = mmm_plot_canvas_pt (c, c->style->marker_pt);
  MmmPlotBox placed[2 * MMM_PLOT_KPI_COUNT];
  int n_placed = 0;
  /* Markers of every run first, so no marker hides a label. */
  for (int r = n_runs - 1; r >= 0; r--)
    for (int m = 0; m < MMM_PLOT_KPI_COUNT; m++)
      {
        const MmmPlotMarker *mk = &d->runs[r].markers[m];
        if (!mk->available || !isfinite (mk->ay_g) || !isfinite (mk->n_nm))
          continue;
        double px, py;
        mmm_plot_view_to_pixel (v, mk->ay_g, mk->n_nm, &px, &py);
        MmmPlotRgb fill
            = n_runs > 1 ? mmm_plot_diagram_run_style (d, r).colour : c->style->foreground;
        mmm_plot_mark_path (cr, mmm_plot_mmd_kpi_mark (m), px, py, size);
        /* The origin is hollow: it is a reference, not a result. */
        mmm_plot_canvas_rgb (c, m == MMM_PLOT_KPI_ORIGIN ? c->style->background : fill, 1.0);
        cairo_fill_preserve (cr);
        cairo_set_dash (cr, NULL, 0, 0.0);
        cairo_set_line_width (cr, mmm_plot_canvas_pt (c, m == MMM_PLOT_KPI_ORIGIN ? 1.8 : 1.2));
        if (m == MMM_PLOT_KPI_ORIGIN)
          mmm_plot_canvas_rgb (c, fill, 1.0);
        else
          mmm_plot_canvas_rgb (c, c->style->background, 1.0);
        cairo_stroke (cr);
        if (r == 0 && n_placed < 2 * MMM_PLOT_KPI_COUNT)
          placed[n_placed++]
              = (MmmPlotBox){ px - 0.6 * size, py - 0.6 * size, 1.2 * size, 1.2 * size };
      }
  if (n_runs <= 0)
    return;
  /* Labels for the baseline only: overlays would bury the diagram in text. */
  const MmmPlotRun *run = &d->runs[0];
  for (int m = 0; m < MMM_PLOT_KPI_COUNT; m++)
    {
      const MmmPlotMarker *mk = &run->markers[m];
      if (!mk->available || !isfinite (mk->ay_g) || !isfinite (mk->n_nm))
        continue;
      double px, py;
      char text[160];
      mmm_plot_view_to_pixel (v, mk->ay_g, mk->n_nm, &px, &py);
      if (!mmm_plot_view_contains (v, px, py))
        continue;
      mmm_plot_mmd_default_label (&c->style->strings, run, m, text, sizeof text);
      if (n_placed < 2 * MMM_PLOT_KPI_COUNT)
        mmm_plot_mmd_place_label (c, v, text, px, py, placed, &n_placed);
    }
}

static void
mmm_plot_mmd_draw_legend (MmmPlotCanvas *c, const MmmPlotDiagram *d, const MmmPlotView *v)
{
  int n_runs = mmm_plot_mmd_n_runs (d);
  if (n_runs == 0)
    return;
  bool gradient = mmm_plot_style_uses_gradient (c->style, n_runs);
  const MmmPlotStrings *t = &c->style->strings;
  /* A narrow plot (the compact layout's) has its colour bars for the ranges: the legend
   * names the line families only, so it does not cover half the data. */
  bool terse = v->area.width < 420.0 * c->s;
  MmmPlotLegendItem items[32];
  char texts[32][256]; /* room for translations in a 3-byte UTF-8 script */
  int n = 0;
  const MmmPlotRun *run0 = &d->runs[0];
  double w = c->style->iso_line_pt;
  if (gradient)
    {
      char lo[32], hi[32];
      if (c->style->show_iso_delta && run0->n_delta > 0)
        {
          mmm_plot_format_tick (mmm_plot_run_delta (run0, 0), 0.1, lo, sizeof lo);
          mmm_plot_format_tick (mmm_plot_run_delta (run0, run0->n_delta - 1), 0.1, hi, sizeof hi);
          double major = mmm_plot_mmd_major_step (mmm_plot_run_delta (run0, 0),
                                                  mmm_plot_run_delta (run0, run0->n_delta - 1),
                                                  run0->n_delta);
          char every[128] = "";
          if (major > 0.0)
            {
              char step[32];
              mmm_plot_format_tick (major, major, step, sizeof step);
              snprintf (every, sizeof every, ", %s %s°", t->legend_bold_every, step);
            }
          if (terse)
            snprintf (texts[n], sizeof texts[n], "%s", t->legend_iso_delta);
          else
            snprintf (texts[n], sizeof texts[n], "%s, %s° … %s°%s", t->legend_iso_delta, lo, hi,
                      every);
          items[n] = (MmmPlotLegendItem){
            MMM_PLOT_SWATCH_GRADIENT_DELTA, texts[n], { 0, 0, 0 }, 0, w, 1, 0
          };
          n++;
        }
      if (c->style->show_iso_beta && run0->n_beta > 0)
        {
          mmm_plot_format_tick (mmm_plot_run_beta (run0, 0), 0.1, lo, sizeof lo);
          mmm_plot_format_tick (mmm_plot_run_beta (run0, run0->n_beta - 1), 0.1, hi, sizeof hi);
          double major
              = mmm_plot_mmd_major_step (mmm_plot_run_beta (run0, 0),
                                         mmm_plot_run_beta (run0, run0->n_beta - 1), run0->n_beta);
          char every[128] = "";
          if (major > 0.0)
            {
              char step[32];
              mmm_plot_format_tick (major, major, step, sizeof step);
              snprintf (every, sizeof every, ", %s %s°", t->legend_bold_every, step);
            }
          if (terse)
            snprintf (texts[n], sizeof texts[n], "%s", t->legend_iso_beta);
          else
            snprintf (texts[n], sizeof texts[n], "%s, %s° … %s°%s", t->legend_iso_beta, lo, hi,
                      every);
          items[n] = (MmmPlotLegendItem){
            MMM_PLOT_SWATCH_GRADIENT_BETA, texts[n], { 0, 0, 0 }, 0, w, 1, 0
          };
          n++;
        }
    }
  else
    {
      for (int r = 0; r < n_runs && n < 20; r++)
        {
          const MmmPlotRun *run = &d->runs[r];
          MmmPlotRunStyle rs = mmm_plot_diagram_run_style (d, r);
          const char *name
              = run->name ? run->name : (run->setup_name ? run->setup_name : t->legend_run);
          char *esc = g_markup_escape_text (name, -1);
          snprintf (texts[n], sizeof texts[n], "%s", esc);
          g_free (esc);
          items[n] = (MmmPlotLegendItem){
            MMM_PLOT_SWATCH_LINE, texts[n], rs.colour, rs.dash, 1.6, 1.0, 0
          };
          n++;
        }
      items[n++] = (MmmPlotLegendItem){ MMM_PLOT_SWATCH_LINE,
                                        t->legend_iso_delta,
                                        c->style->foreground,
                                        MMM_PLOT_DASH_SOLID,
                                        1.2,
                                        0.95,
                                        0 };
      items[n++] = (MmmPlotLegendItem){ MMM_PLOT_SWATCH_LINE,
                                        t->legend_iso_beta_lighter,
                                        c->style->foreground,
                                        MMM_PLOT_DASH_SOLID,
                                        1.0,
                                        0.4,
                                        0 };
    }
  items[n++] = (MmmPlotLegendItem){ MMM_PLOT_SWATCH_LINE,
                                    t->legend_steady_state,
                                    c->style->zero_line,
                                    MMM_PLOT_DASH_SOLID,
                                    c->style->zero_line_pt,
                                    0.85,
                                    0 };
  if (c->style->show_invalid)
    {
      long counts[MMM_PLOT_NODE_STATUS_COUNT];
      mmm_plot_mmd_status_counts (d, counts);
      for (int st = MMM_PLOT_NODE_VALID + 1; st < MMM_PLOT_NODE_STATUS_COUNT; st++)
        if (counts[st] > 0)
          {
            snprintf (texts[n], sizeof texts[n], "%s (%ld)", t->status_names[st], counts[st]);
            items[n] = (MmmPlotLegendItem){
              MMM_PLOT_SWATCH_MARK,         texts[n], c->style->invalid, 0, 6.0, 1.0,
              mmm_plot_mmd_status_mark (st)
            };
            n++;
          }
    }
  MmmPlotMmdCount mc = { d, v };
  mmm_plot_legend_draw (c, v, items, n, mmm_plot_mmd_count_cb, &mc);
}

void
mmm_plot_draw_mmd_overlay (const MmmPlotDiagram *d, const MmmPlotView *view,
                           const MmmPlotStyle *style, const MmmPlotCursor *cursor, cairo_t *cr,
                           int width, int height)
{
  MmmPlotStyle storage;
  MmmPlotCanvas c;
  mmm_plot_canvas_init (&c, cr, style, &storage);
  MmmPlotView v = mmm_plot_layout_view (MMM_PLOT_KIND_MMD, d, c.style, view, width, height);
  cairo_save (cr);
  mmm_plot_axes_clip (&c, &v);
  if (mmm_plot_diagram_count_usable (d) >= 2)
    {
      if (c.style->show_markers)
        mmm_plot_mmd_draw_markers (&c, d, &v);
      mmm_plot_mmd_draw_legend (&c, d, &v);
    }
  cairo_restore (cr);
  mmm_plot_canvas_clear (&c);
  mmm_plot_draw_crosshair (MMM_PLOT_KIND_MMD, d, view, c.style, cursor, cr, width, height);
}
