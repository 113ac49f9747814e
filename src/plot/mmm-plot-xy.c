/* Line plots of (x, y) series. */
#include "mmm-plot-xy.h"

#include <math.h>

#include "mmm-plot-legend.h"

static bool
mmm_plot_xy_point_ok (const MmmPlotSeries *s, int i)
{
  return isfinite (s->x[i]) && isfinite (s->y[i]);
}

static int
mmm_plot_xy_count_finite (const MmmPlotSeries *s)
{
  int n = 0;
  for (int i = 0; s->x && s->y && i < s->n; i++)
    n += mmm_plot_xy_point_ok (s, i);
  return n;
}

void
mmm_plot_xy_autoscale (const MmmPlotXy *xy, MmmPlotView *view)
{
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
  for (int k = 0; xy->series && k < xy->n_series; k++)
    {
      const MmmPlotSeries *s = &xy->series[k];
      for (int i = 0; s->x && s->y && i < s->n; i++)
        if (mmm_plot_xy_point_ok (s, i))
          {
            x0 = fmin (x0, s->x[i]), x1 = fmax (x1, s->x[i]);
            y0 = fmin (y0, s->y[i]), y1 = fmax (y1, s->y[i]);
          }
    }
  if (x0 > x1)
    x0 = x1 = NAN;
  if (y0 > y1)
    y0 = y1 = NAN;
  else if (xy->include_zero)
    y0 = fmin (y0, 0.0), y1 = fmax (y1, 0.0);
  mmm_plot_view_autoscale (view, x0, x1, y0, y1, 0.03);
}

static MmmPlotRunStyle
mmm_plot_xy_style (const MmmPlotXy *xy, int k)
{
  return xy->styles ? xy->styles[k] : mmm_plot_run_style_default (k);
}

typedef struct
{
  const MmmPlotXy *xy;
  const MmmPlotView *v;
} MmmPlotXyCount;

/* Points of every series inside box, with segment midpoints so sparse curves count too. */
static long
mmm_plot_xy_count_cb (const MmmPlotRect *box, void *data)
{
  const MmmPlotXyCount *xc = data;
  long count = 0;
  for (int k = 0; k < xc->xy->n_series; k++)
    {
      const MmmPlotSeries *s = &xc->xy->series[k];
      for (int i = 0; s->x && s->y && i < s->n; i++)
        {
          if (!mmm_plot_xy_point_ok (s, i))
            continue;
          bool next = i + 1 < s->n && mmm_plot_xy_point_ok (s, i + 1);
          for (int q = 0; q < (next ? 4 : 1); q++)
            {
              double t = q / 4.0, px, py;
              double x = s->x[i] + (next ? t * (s->x[i + 1] - s->x[i]) : 0.0);
              double y = s->y[i] + (next ? t * (s->y[i + 1] - s->y[i]) : 0.0);
              mmm_plot_view_to_pixel (xc->v, x, y, &px, &py);
              count += px >= box->x && px <= box->x + box->width && py >= box->y
                       && py <= box->y + box->height;
            }
        }
    }
  return count;
}

static void
mmm_plot_xy_draw_series (MmmPlotCanvas *c, const MmmPlotView *v, const MmmPlotXy *xy, int k)
{
  cairo_t *cr = c->cr;
  const MmmPlotSeries *s = &xy->series[k];
  MmmPlotRunStyle rs = mmm_plot_xy_style (xy, k);
  bool down = false;
  int first = -1, last = -1;
  for (int i = 0; i < s->n; i++)
    {
      if (!mmm_plot_xy_point_ok (s, i))
        {
          down = false;
          continue;
        }
      double px, py;
      mmm_plot_view_to_pixel (v, s->x[i], s->y[i], &px, &py);
      if (down)
        cairo_line_to (cr, px, py);
      else
        cairo_move_to (cr, px, py);
      down = true;
      if (first < 0)
        first = i;
      last = i;
    }
  mmm_plot_canvas_line (c, c->style->curve_line_pt, rs.dash);
  mmm_plot_canvas_rgb (c, rs.colour, 1.0);
  cairo_stroke (cr);
  if (xy->end_marks && first >= 0)
    {
      int ends[2] = { first, last };
      for (int e = 0; e < 2; e++)
        {
          double px, py;
          mmm_plot_view_to_pixel (v, s->x[ends[e]], s->y[ends[e]], &px, &py);
          cairo_new_sub_path (cr);
          cairo_arc (cr, px, py, mmm_plot_canvas_pt (c, 3.0), 0.0, 2.0 * M_PI);
        }
      cairo_fill (cr);
    }
}

void
mmm_plot_xy_draw (MmmPlotCanvas *c, const MmmPlotView *v, const MmmPlotXy *xy, int width,
                  int height)
{
  cairo_t *cr = c->cr;
  const MmmPlotStyle *st = c->style;
  mmm_plot_axes_draw (c, v, &xy->axes, width, height);
  mmm_plot_axes_draw_title (c, v, xy->title, xy->detail);

  int drawable = 0;
  for (int k = 0; xy->series && k < xy->n_series; k++)
    drawable += mmm_plot_xy_count_finite (&xy->series[k]) >= 2;

  cairo_save (cr);
  mmm_plot_axes_clip (c, v);
  double px0, py0;
  mmm_plot_view_to_pixel (v, 0.0, 0.0, &px0, &py0);
  if (xy->shade_positive)
    {
      /* y > 0 is the unstable side: shade it so the sign reads at a glance. */
      double top = v->area.y, bottom = fmin (fmax (py0, top), v->area.y + v->area.height);
      mmm_plot_canvas_rgb (c, st->unstable, 0.85);
      cairo_rectangle (cr, v->area.x, top, v->area.width, bottom - top);
      cairo_fill (cr);
      MmmPlotRgb grey = { 0.55, 0.30, 0.28 };
      double pad = mmm_plot_canvas_pt (c, 8.0);
      if (xy->positive_label && py0 - top > 3.0 * pad)
        mmm_plot_canvas_text (c, xy->positive_label, false, st->tick_font_pt, true,
                              v->area.x + v->area.width - pad, py0 - pad, 1.0, 1.0, grey, false);
      if (xy->negative_label && v->area.y + v->area.height - py0 > 3.0 * pad)
        mmm_plot_canvas_text (c, xy->negative_label, false, st->tick_font_pt, true,
                              v->area.x + v->area.width - pad, py0 + pad, 1.0, 0.0,
                              (MmmPlotRgb){ 0.30, 0.42, 0.32 }, false);
    }
  if (drawable == 0)
    {
      mmm_plot_axes_draw_message (
          c, v, xy->empty_message ? xy->empty_message : st->strings.nothing_to_plot,
          xy->empty_detail);
      cairo_restore (cr);
      return;
    }
  mmm_plot_canvas_line (c, xy->shade_positive ? st->zero_line_pt : 1.2, MMM_PLOT_DASH_SOLID);
  mmm_plot_canvas_rgb (c, st->zero_line, xy->shade_positive ? 0.85 : 0.6);
  mmm_plot_axes_hline (c, v, 0.0);
  cairo_stroke (cr);

  /* Baseline last, on top. */
  for (int k = xy->n_series - 1; k >= 0; k--)
    if (xy->series[k].x && xy->series[k].y)
      mmm_plot_xy_draw_series (c, v, xy, k);

  MmmPlotLegendItem items[24];
  char texts[24][160];
  int n = 0;
  for (int k = 0; k < xy->n_series && n < 24; k++)
    {
      const MmmPlotSeries *s = &xy->series[k];
      if (!s->label)
        continue;
      MmmPlotRunStyle rs = mmm_plot_xy_style (xy, k);
      char *esc = g_markup_escape_text (s->label, -1);
      g_strlcpy (texts[n], esc, sizeof texts[n]);
      g_free (esc);
      items[n] = (MmmPlotLegendItem){ MMM_PLOT_SWATCH_LINE, texts[n], rs.colour, rs.dash,
                                      st->curve_line_pt,    1.0,      0 };
      n++;
    }
  /* One unnamed series needs no legend. */
  if (n > 1 || (n == 1 && xy->n_series > 1))
    {
      MmmPlotXyCount xc = { xy, v };
      mmm_plot_legend_draw (c, v, items, n, mmm_plot_xy_count_cb, &xc);
    }
  cairo_restore (cr);
}
