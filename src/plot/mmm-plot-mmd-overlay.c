/* The N–Ay diagram's overlay layer: KPI markers with their labels, and the legend. */
#include "mmm-plot-mmd.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "mmm-plot-axes-private.h"
#include "mmm-plot-crosshair.h"
#include "mmm-plot-legend.h"
#include "mmm-plot-mmd-private.h"

/* Legend placement: usable nodes and mid-segments of iso-δ lines inside the box. */
typedef struct
{
  double x, y, w, h;
} MmmPlotBox;

typedef struct
{
  const MmmPlotDiagram *d;
  const MmmPlotView *v;
  const MmmPlotBox *obstacles; /* KPI markers and their labels: never to be covered */
  int n_obstacles;
} MmmPlotMmdCount;

/* What covering one marker or label costs, in data points: more than any plot has. */
#define MMM_PLOT_MMD_OBSTACLE_WEIGHT 100000L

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
  for (int i = 0; i < mc->n_obstacles; i++)
    {
      const MmmPlotBox *o = &mc->obstacles[i];
      if (o->x < box->x + box->width && box->x < o->x + o->w && o->y < box->y + box->height
          && box->y < o->y + o->h)
        count += MMM_PLOT_MMD_OBSTACLE_WEIGHT;
    }
  return count;
}

static bool
mmm_plot_box_overlaps (const MmmPlotBox *a, const MmmPlotBox *b)
{
  return a->x < b->x + b->w && b->x < a->x + a->w && a->y < b->y + b->h && b->y < a->y + a->h;
}

/* A KPI label of size w × h beside its marker at (px, py): the first of eight positions (the
 * four quadrants first) inside the area and clear of the n obstacles; failing that, the inside
 * position overlapping the fewest; failing that, the first one moved inside the area. */
static MmmPlotBox
mmm_plot_mmd_place_label (MmmPlotCanvas *c, const MmmPlotView *v, double w, double h, double px,
                          double py, const MmmPlotBox *obstacles, int n, int heavy)
{
  double off = mmm_plot_canvas_pt (c, 8.0);
  static const double dirs[8][2] = { { 1, -1 },   { 1, 1 },   { -1, -1 }, { -1, 1 },
                                     { 0, -1.4 }, { 0, 1.4 }, { 1.3, 0 }, { -1.3, 0 } };
  const MmmPlotRect *a = &v->area;
  MmmPlotBox best = { 0 };
  int best_hits = -1;
  for (int pass = 0; pass < 2 && best_hits != 0; pass++)
    for (int i = 0; i < 8; i++)
      {
        double cx = px + dirs[i][0] * off, cy = py + dirs[i][1] * off;
        MmmPlotBox b = { dirs[i][0] > 0 ? cx : (dirs[i][0] < 0 ? cx - w : cx - 0.5 * w),
                         dirs[i][1] > 0 ? cy : (dirs[i][1] < 0 ? cy - h : cy - 0.5 * h), w, h };
        bool inside = b.x >= a->x && b.y >= a->y && b.x + w <= a->x + a->width
                      && b.y + h <= a->y + a->height;
        /* Second pass: the positions cut at the edge, slid back inside the area. */
        if (inside == (pass == 1))
          continue;
        b.x = fmax (a->x, fmin (b.x, a->x + a->width - w));
        b.y = fmax (a->y, fmin (b.y, a->y + a->height - h));
        int hits = 0;
        for (int p = 0; p < n; p++)
          hits += mmm_plot_box_overlaps (&b, &obstacles[p]) ? (p == heavy ? 100 : 1) : 0;
        if (best_hits < 0 || hits < best_hits)
          best = b, best_hits = hits;
        if (hits == 0)
          break;
      }
  return best;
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

#define MMM_PLOT_MMD_MAX_MARKS 64

/* Where the overlay puts its KPI markers, their labels and the legend. */
typedef struct
{
  MmmPlotBox marks[MMM_PLOT_MMD_MAX_MARKS]; /* every run's markers */
  int n_marks;
  char texts[MMM_PLOT_KPI_COUNT][160]; /* the baseline's labels */
  double w[MMM_PLOT_KPI_COUNT], h[MMM_PLOT_KPI_COUNT];
  double px[MMM_PLOT_KPI_COUNT], py[MMM_PLOT_KPI_COUNT];
  MmmPlotBox labels[MMM_PLOT_KPI_COUNT];
  int n_labels;
  MmmPlotRect legend;
} MmmPlotMmdLayout;

/* Draws (paint) every run's markers and records their boxes; measures the baseline's labels. */
static void
mmm_plot_mmd_draw_markers (MmmPlotCanvas *c, const MmmPlotDiagram *d, const MmmPlotView *v,
                           bool paint, MmmPlotMmdLayout *lay)
{
  cairo_t *cr = c->cr;
  int n_runs = mmm_plot_mmd_n_runs (d);
  double size = mmm_plot_canvas_pt (c, c->style->marker_pt);
  /* Markers of every run first, so no marker hides a label. */
  for (int r = n_runs - 1; r >= 0; r--)
    for (int m = 0; m < MMM_PLOT_KPI_COUNT; m++)
      {
        const MmmPlotMarker *mk = &d->runs[r].markers[m];
        if (!mk->available || !isfinite (mk->ay_g) || !isfinite (mk->n_nm))
          continue;
        double px, py;
        mmm_plot_view_to_pixel (v, mk->ay_g, mk->n_nm, &px, &py);
        if (lay->n_marks < MMM_PLOT_MMD_MAX_MARKS)
          lay->marks[lay->n_marks++]
              = (MmmPlotBox){ px - 0.6 * size, py - 0.6 * size, 1.2 * size, 1.2 * size };
        if (!paint)
          continue;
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
      int i = lay->n_labels;
      mmm_plot_view_to_pixel (v, mk->ay_g, mk->n_nm, &lay->px[i], &lay->py[i]);
      if (!mmm_plot_view_contains (v, lay->px[i], lay->py[i]))
        continue;
      mmm_plot_mmd_default_label (&c->style->strings, run, m, lay->texts[i], sizeof lay->texts[i]);
      mmm_plot_canvas_set_text (c, lay->texts[i], false, c->style->tick_font_pt, true, &lay->w[i],
                                &lay->h[i]);
      lay->n_labels++;
    }
}

/* Places the labels in turn, clear of the markers, the legend (when it has a size) and the
 * labels before. */
static void
mmm_plot_mmd_place_labels (MmmPlotCanvas *c, const MmmPlotView *v, MmmPlotMmdLayout *lay)
{
  MmmPlotBox obstacles[MMM_PLOT_MMD_MAX_MARKS + 1 + MMM_PLOT_KPI_COUNT];
  int n = 0, heavy = -1;
  for (int i = 0; i < lay->n_marks; i++)
    obstacles[n++] = lay->marks[i];
  if (lay->legend.width > 0.0)
    heavy = n, obstacles[n++] = (MmmPlotBox){ lay->legend.x, lay->legend.y, lay->legend.width,
                                              lay->legend.height };
  for (int i = 0; i < lay->n_labels; i++)
    {
      lay->labels[i] = mmm_plot_mmd_place_label (c, v, lay->w[i], lay->h[i], lay->px[i], lay->py[i],
                                                 obstacles, n, heavy);
      obstacles[n++] = lay->labels[i];
    }
}

/* A line family's legend text: its name, then (unless terse) its range and
 * the step of the bold lines, e.g. "iso-δ (steer), −80° … 80°, bold every 20°". */
static void
mmm_plot_mmd_family_text (const MmmPlotStrings *t, const char *family, double first, double last,
                          int count, bool terse, char *buf, size_t size)
{
  if (terse)
    {
      snprintf (buf, size, "%s", family);
      return;
    }
  char lo[32], hi[32];
  mmm_plot_format_tick (first, 0.1, lo, sizeof lo);
  mmm_plot_format_tick (last, 0.1, hi, sizeof hi);
  double major = mmm_plot_mmd_major_step (first, last, count);
  char every[128] = "";
  if (major > 0.0)
    {
      char step[32];
      mmm_plot_format_tick (major, major, step, sizeof step);
      snprintf (every, sizeof every, ", %s %s°", t->legend_bold_every, step);
    }
  snprintf (buf, size, "%s, %s° … %s°%s", family, lo, hi, every);
}

/* The legend's items (texts in texts), terse: the line families only. Returns their number. */
static int
mmm_plot_mmd_legend_items (MmmPlotCanvas *c, const MmmPlotDiagram *d, const MmmPlotView *v,
                           bool terse, MmmPlotLegendItem items[32], char texts[32][256])
{
  int n_runs = mmm_plot_mmd_n_runs (d);
  if (n_runs == 0)
    return 0;
  bool gradient = mmm_plot_style_uses_gradient (c->style, n_runs);
  const MmmPlotStrings *t = &c->style->strings;
  /* A narrow plot (the compact layout's) has its colour bars for the ranges: the legend
   * names the line families only, so it does not cover half the data. */
  terse = terse || v->area.width < 420.0 * c->s;
  int n = 0;
  const MmmPlotRun *run0 = &d->runs[0];
  double w = c->style->iso_line_pt;
  if (gradient)
    {
      if (c->style->show_iso_delta && run0->n_delta > 0)
        {
          mmm_plot_mmd_family_text (t, t->legend_iso_delta, mmm_plot_run_delta (run0, 0),
                                    mmm_plot_run_delta (run0, run0->n_delta - 1), run0->n_delta,
                                    terse, texts[n], sizeof texts[n]);
          items[n] = (MmmPlotLegendItem){
            MMM_PLOT_SWATCH_GRADIENT_DELTA, texts[n], { 0, 0, 0 }, 0, w, 1, 0
          };
          n++;
        }
      if (c->style->show_iso_beta && run0->n_beta > 0)
        {
          mmm_plot_mmd_family_text (t, t->legend_iso_beta, mmm_plot_run_beta (run0, 0),
                                    mmm_plot_run_beta (run0, run0->n_beta - 1), run0->n_beta, terse,
                                    texts[n], sizeof texts[n]);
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
  return n;
}

/* Markers, labels and legend laid out so that the legend covers no marker and no label: it
 * takes the place covering the fewest data points among those clear of them, shrinks to one
 * line per family when there is none, and the labels then move clear of it. */
static void
mmm_plot_mmd_overlay_layout_run (MmmPlotCanvas *c, const MmmPlotDiagram *d, const MmmPlotView *v,
                                 bool paint, MmmPlotMmdLayout *lay)
{
  memset (lay, 0, sizeof *lay);
  if (c->style->show_markers)
    mmm_plot_mmd_draw_markers (c, d, v, paint, lay);
  mmm_plot_mmd_place_labels (c, v, lay);

  MmmPlotLegendItem items[32];
  char texts[32][256]; /* room for translations in a 3-byte UTF-8 script */
  MmmPlotBox obstacles[MMM_PLOT_MMD_MAX_MARKS + MMM_PLOT_KPI_COUNT];
  int n_obstacles = 0;
  for (int i = 0; i < lay->n_marks; i++)
    obstacles[n_obstacles++] = lay->marks[i];
  for (int i = 0; i < lay->n_labels; i++)
    obstacles[n_obstacles++] = lay->labels[i];
  MmmPlotMmdCount mc = { d, v, obstacles, n_obstacles };
  long score = 0;
  int n = mmm_plot_mmd_legend_items (c, d, v, false, items, texts);
  lay->legend = mmm_plot_legend_place (c, v, items, n, mmm_plot_mmd_count_cb, &mc, &score);
  if (score >= MMM_PLOT_MMD_OBSTACLE_WEIGHT)
    {
      long terse_score = 0;
      int n_terse = mmm_plot_mmd_legend_items (c, d, v, true, items, texts);
      MmmPlotRect terse
          = mmm_plot_legend_place (c, v, items, n_terse, mmm_plot_mmd_count_cb, &mc, &terse_score);
      if (terse_score < score)
        lay->legend = terse, score = terse_score, n = n_terse;
      else
        n = mmm_plot_mmd_legend_items (c, d, v, false, items, texts);
    }
  /* Labels the legend still covers move clear of it. */
  if (score >= MMM_PLOT_MMD_OBSTACLE_WEIGHT)
    {
      mmm_plot_mmd_place_labels (c, v, lay);
      /* A label with no room clear of the legend (its marker under it): a label matters more
       * than the key, so on so small a plot the legend is left out. */
      for (int i = 0; i < lay->n_labels; i++)
        {
          const MmmPlotBox *b = &lay->labels[i];
          MmmPlotBox lg = { lay->legend.x, lay->legend.y, lay->legend.width, lay->legend.height };
          if (mmm_plot_box_overlaps (b, &lg))
            lay->legend = (MmmPlotRect){ 0 };
        }
    }
  if (!paint)
    return;
  for (int i = 0; i < lay->n_labels; i++)
    {
      mmm_plot_canvas_set_text (c, lay->texts[i], false, c->style->tick_font_pt, true, NULL, NULL);
      mmm_plot_canvas_show (c, lay->labels[i].x, lay->labels[i].y, 0.0, 0.0, c->style->foreground,
                            true);
    }
  mmm_plot_legend_paint (c, items, n, lay->legend);
}

int
mmm_plot_mmd_overlay_layout (const MmmPlotDiagram *d, const MmmPlotView *view,
                             const MmmPlotStyle *style, int width, int height, MmmPlotRect *legend,
                             MmmPlotRect *labels, int max_labels)
{
  cairo_surface_t *surface = cairo_image_surface_create (CAIRO_FORMAT_ARGB32, 1, 1);
  cairo_t *cr = cairo_create (surface);
  MmmPlotStyle storage;
  MmmPlotCanvas c;
  mmm_plot_canvas_init (&c, cr, style, &storage);
  MmmPlotView v = mmm_plot_layout_view (MMM_PLOT_KIND_MMD, d, c.style, view, width, height);
  MmmPlotMmdLayout lay;
  memset (&lay, 0, sizeof lay);
  if (mmm_plot_diagram_count_usable (d) >= 2)
    mmm_plot_mmd_overlay_layout_run (&c, d, &v, false, &lay);
  if (legend)
    *legend = lay.legend;
  int n = 0;
  for (; n < lay.n_labels && n < max_labels; n++)
    labels[n] = (MmmPlotRect){ lay.labels[n].x, lay.labels[n].y, lay.labels[n].w, lay.labels[n].h };
  mmm_plot_canvas_clear (&c);
  cairo_destroy (cr);
  cairo_surface_destroy (surface);
  return lay.n_labels;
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
      MmmPlotMmdLayout lay;
      mmm_plot_mmd_overlay_layout_run (&c, d, &v, true, &lay);
    }
  cairo_restore (cr);
  mmm_plot_canvas_clear (&c);
  mmm_plot_draw_crosshair (MMM_PLOT_KIND_MMD, d, view, c.style, cursor, cr, width, height);
}
