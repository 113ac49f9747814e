/* Legend box and colour bars. */
#include "mmm-plot-legend.h"

#include <math.h>

static void
mmm_plot_legend_swatch (MmmPlotCanvas *c, const MmmPlotLegendItem *it, double x, double y, double w)
{
  cairo_t *cr = c->cr;
  cairo_save (cr);
  switch (it->swatch)
    {
    case MMM_PLOT_SWATCH_LINE:
      mmm_plot_canvas_line (c, it->width_pt, it->dash);
      mmm_plot_canvas_rgb (c, it->colour, it->alpha > 0.0 ? it->alpha : 1.0);
      cairo_move_to (cr, x, y);
      cairo_line_to (cr, x + w, y);
      cairo_stroke (cr);
      break;
    case MMM_PLOT_SWATCH_GRADIENT_DELTA:
    case MMM_PLOT_SWATCH_GRADIENT_BETA:
      {
        /* A fan of short lines in the gradient's colours, as the diagram shows them. */
        int n = 5;
        mmm_plot_canvas_line (c, fmax (it->width_pt, 1.6), MMM_PLOT_DASH_SOLID);
        for (int i = 0; i < n; i++)
          {
            double t = (double)i / (n - 1);
            MmmPlotRgb col = it->swatch == MMM_PLOT_SWATCH_GRADIENT_DELTA
                                 ? mmm_plot_colour_iso_delta (t)
                                 : mmm_plot_colour_iso_beta (t);
            double x0 = x + t * (w - w / n);
            mmm_plot_canvas_rgb (c, col, 1.0);
            cairo_move_to (cr, x0, y + 4.0 * c->s);
            cairo_line_to (cr, x0 + w / n, y - 4.0 * c->s);
            cairo_stroke (cr);
          }
        break;
      }
    case MMM_PLOT_SWATCH_MARK:
      mmm_plot_canvas_rgb (c, it->colour, 1.0);
      mmm_plot_mark_path (cr, it->mark, x + 0.5 * w, y, mmm_plot_canvas_pt (c, it->width_pt));
      if (mmm_plot_mark_is_stroked (it->mark))
        {
          cairo_set_line_width (cr, 1.3 * c->s);
          cairo_stroke (cr);
        }
      else
        cairo_fill (cr);
      break;
    }
  cairo_restore (cr);
}

/* The row height and the box size of the n items. */
static double
mmm_plot_legend_measure (MmmPlotCanvas *c, const MmmPlotLegendItem *items, int n, MmmPlotRect *box)
{
  double s = c->s, pad = 7.0 * s, swatch_w = 30.0 * s, gap = 7.0 * s;
  double text_w = 0.0, row_h = 0.0;
  for (int i = 0; i < n; i++)
    {
      double w, h;
      mmm_plot_canvas_set_text (c, items[i].text, true, c->style->tick_font_pt, false, &w, &h);
      text_w = fmax (text_w, w);
      row_h = fmax (row_h, h);
    }
  row_h = fmax (row_h + 2.0 * s, 15.0 * s);
  box->width = pad + swatch_w + gap + text_w + pad;
  box->height = pad + n * row_h + pad;
  return row_h;
}

MmmPlotRect
mmm_plot_legend_place (MmmPlotCanvas *c, const MmmPlotView *view, const MmmPlotLegendItem *items,
                       int n, MmmPlotLegendCountFunc count, void *data, long *score)
{
  MmmPlotRect box = { 0 };
  if (score)
    *score = 0;
  if (n <= 0 || !c->style->show_legend)
    return box;
  double inset = 10.0 * c->s;
  mmm_plot_legend_measure (c, items, n, &box);

  /* Corners first, then the middles of the edges; the first with the fewest points wins. */
  const MmmPlotRect *a = &view->area;
  double left = a->x + inset, right = a->x + a->width - inset - box.width;
  double top = a->y + inset, bottom = a->y + a->height - inset - box.height;
  double centre_x = a->x + 0.5 * (a->width - box.width);
  double centre_y = a->y + 0.5 * (a->height - box.height);
  const double spots[8][2] = {
    { left, top },     { right, top },       { right, bottom },  { left, bottom },
    { centre_x, top }, { centre_x, bottom }, { left, centre_y }, { right, centre_y },
  };
  box.x = spots[0][0];
  box.y = spots[0][1];
  if (count)
    {
      long best = -1;
      for (int i = 0; i < 8; i++)
        {
          MmmPlotRect r = { spots[i][0], spots[i][1], box.width, box.height };
          long k = count (&r, data);
          if (best < 0 || k < best)
            best = k, box = r;
        }
      if (score)
        *score = best;
    }
  return box;
}

void
mmm_plot_legend_paint (MmmPlotCanvas *c, const MmmPlotLegendItem *items, int n, MmmPlotRect box)
{
  if (n <= 0 || box.width <= 0.0)
    return;
  MmmPlotRect size;
  double s = c->s, pad = 7.0 * s, swatch_w = 30.0 * s, gap = 7.0 * s;
  double row_h = mmm_plot_legend_measure (c, items, n, &size);
  cairo_t *cr = c->cr;
  cairo_save (cr);
  cairo_rectangle (cr, round (box.x) + 0.5, round (box.y) + 0.5, round (box.width),
                   round (box.height));
  mmm_plot_canvas_rgb (c, c->style->background, 0.93);
  cairo_fill_preserve (cr);
  cairo_set_line_width (cr, 1.0 * s);
  mmm_plot_canvas_rgb (c, (MmmPlotRgb){ 0.70, 0.71, 0.73 }, 1.0);
  cairo_stroke (cr);
  for (int i = 0; i < n; i++)
    {
      double cy = box.y + pad + (i + 0.5) * row_h;
      mmm_plot_legend_swatch (c, &items[i], box.x + pad, cy, swatch_w);
      mmm_plot_canvas_text (c, items[i].text, true, c->style->tick_font_pt, false,
                            box.x + pad + swatch_w + gap, cy, 0.0, 0.5, c->style->foreground,
                            false);
    }
  cairo_restore (cr);
}

MmmPlotRect
mmm_plot_legend_draw (MmmPlotCanvas *c, const MmmPlotView *view, const MmmPlotLegendItem *items,
                      int n, MmmPlotLegendCountFunc count, void *data)
{
  MmmPlotRect box = mmm_plot_legend_place (c, view, items, n, count, data, NULL);
  mmm_plot_legend_paint (c, items, n, box);
  return box;
}

/* The value range a bar of run's δ or β spans; false when there is nothing to draw. */
static bool
mmm_plot_colourbar_range (const MmmPlotRun *run, bool delta, double *lo, double *hi)
{
  int n = delta ? run->n_delta : run->n_beta;
  if (n <= 0)
    return false;
  *lo = delta ? mmm_plot_run_delta (run, 0) : mmm_plot_run_beta (run, 0);
  *hi = delta ? mmm_plot_run_delta (run, n - 1) : mmm_plot_run_beta (run, n - 1);
  if (!isfinite (*lo) || !isfinite (*hi))
    return false;
  if (*hi <= *lo)
    {
      /* One line (or a degenerate grid): a single colour stripe labelled with its value. */
      *hi = *lo + 0.5, *lo -= 0.5;
    }
  return true;
}

/* Stripe i spans [f0, f1] of the bar (0 = lo, 1 = hi), between midpoints of neighbouring
 * values so uneven grids show as they are; false for a value that is not finite. */
static bool
mmm_plot_colourbar_stripe (const MmmPlotRun *run, bool delta, int i, double lo, double hi,
                           double *f0, double *f1, MmmPlotRgb *colour)
{
  int n = delta ? run->n_delta : run->n_beta;
  double v = delta ? mmm_plot_run_delta (run, i) : mmm_plot_run_beta (run, i);
  double v_prev
      = i > 0 ? (delta ? mmm_plot_run_delta (run, i - 1) : mmm_plot_run_beta (run, i - 1)) : lo;
  double v_next
      = i < n - 1 ? (delta ? mmm_plot_run_delta (run, i + 1) : mmm_plot_run_beta (run, i + 1)) : hi;
  if (!isfinite (v))
    return false;
  double a0 = i > 0 ? 0.5 * (v_prev + v) : lo;
  double a1 = i < n - 1 ? 0.5 * (v + v_next) : hi;
  double t = (v - lo) / (hi - lo);
  *f0 = (a0 - lo) / (hi - lo);
  *f1 = (a1 - lo) / (hi - lo);
  *colour = delta ? mmm_plot_colour_iso_delta (t) : mmm_plot_colour_iso_beta (t);
  return true;
}

void
mmm_plot_colourbar_draw (MmmPlotCanvas *c, MmmPlotRect rect, const char *title,
                         const MmmPlotRun *run, bool delta)
{
  double lo, hi;
  if (!mmm_plot_colourbar_range (run, delta, &lo, &hi))
    return;
  int n = delta ? run->n_delta : run->n_beta;
  cairo_t *cr = c->cr;
  double s = c->s;
  cairo_save (cr);
  mmm_plot_canvas_text (c, title, true, c->style->tick_font_pt, true, rect.x + 0.5 * rect.width,
                        rect.y - 6.0 * s, 0.5, 1.0, c->style->foreground, false);
  for (int i = 0; i < n; i++)
    {
      double f0, f1;
      MmmPlotRgb colour;
      if (!mmm_plot_colourbar_stripe (run, delta, i, lo, hi, &f0, &f1, &colour))
        continue;
      double y0 = rect.y + rect.height * (1.0 - f1);
      double y1 = rect.y + rect.height * (1.0 - f0);
      mmm_plot_canvas_rgb (c, colour, 1.0);
      /* Overlap by a fraction of a pixel so antialiasing leaves no seams. */
      cairo_rectangle (cr, rect.x, y0 - 0.3, rect.width, y1 - y0 + 0.6);
      cairo_fill (cr);
    }
  cairo_set_line_width (cr, 1.0 * s);
  mmm_plot_canvas_rgb (c, c->style->foreground, 1.0);
  cairo_rectangle (cr, rect.x, rect.y, rect.width, rect.height);
  cairo_stroke (cr);

  double step = mmm_plot_nice_step_min (lo, hi, (int)fmax (2.0, rect.height / (40.0 * s)), 3);
  char buf[64];
  for (double v = ceil (lo / step - 1e-6) * step; v <= hi + 1e-6 * step; v += step)
    {
      double y = rect.y + rect.height * (1.0 - (v - lo) / (hi - lo));
      cairo_move_to (cr, rect.x + rect.width, y);
      cairo_line_to (cr, rect.x + rect.width + 4.0 * s, y);
      cairo_stroke (cr);
      mmm_plot_format_tick (v, step, buf, sizeof buf);
      mmm_plot_canvas_text (c, buf, false, c->style->tick_font_pt, false,
                            rect.x + rect.width + 6.0 * s, y, 0.0, 0.5, c->style->foreground,
                            false);
    }
  cairo_restore (cr);
}

void
mmm_plot_colourbar_draw_horizontal (MmmPlotCanvas *c, MmmPlotRect rect, const char *title,
                                    const MmmPlotRun *run, bool delta)
{
  double lo, hi;
  if (!mmm_plot_colourbar_range (run, delta, &lo, &hi))
    return;
  int n = delta ? run->n_delta : run->n_beta;
  cairo_t *cr = c->cr;
  double s = c->s;
  cairo_save (cr);
  mmm_plot_canvas_text (c, title, true, c->style->tick_font_pt, true, rect.x, rect.y - 4.0 * s, 0.0,
                        1.0, c->style->foreground, false);
  for (int i = 0; i < n; i++)
    {
      double f0, f1;
      MmmPlotRgb colour;
      if (!mmm_plot_colourbar_stripe (run, delta, i, lo, hi, &f0, &f1, &colour))
        continue;
      double x0 = rect.x + rect.width * f0, x1 = rect.x + rect.width * f1;
      mmm_plot_canvas_rgb (c, colour, 1.0);
      cairo_rectangle (cr, x0 - 0.3, rect.y, x1 - x0 + 0.6, rect.height);
      cairo_fill (cr);
    }
  cairo_set_line_width (cr, 1.0 * s);
  mmm_plot_canvas_rgb (c, c->style->foreground, 1.0);
  cairo_rectangle (cr, rect.x, rect.y, rect.width, rect.height);
  cairo_stroke (cr);

  /* Tick labels are wider than tall: fewer of them than on an upright bar. */
  double step = mmm_plot_nice_step_min (lo, hi, (int)fmax (2.0, rect.width / (28.0 * s)), 3);
  double pos[MMM_PLOT_AXES_MAX_TICKS], half[MMM_PLOT_AXES_MAX_TICKS], vals[MMM_PLOT_AXES_MAX_TICKS];
  bool keep[MMM_PLOT_AXES_MAX_TICKS];
  char buf[64];
  int n_ticks = 0;
  for (double v = ceil (lo / step - 1e-6) * step;
       v <= hi + 1e-6 * step && n_ticks < MMM_PLOT_AXES_MAX_TICKS; v += step)
    {
      double w;
      pos[n_ticks] = rect.x + rect.width * (v - lo) / (hi - lo);
      mmm_plot_format_tick (v, step, buf, sizeof buf);
      mmm_plot_canvas_set_text (c, buf, false, c->style->tick_font_pt, false, &w, NULL);
      half[n_ticks] = 0.5 * w;
      vals[n_ticks++] = v;
    }
  /* Long translated or wide labels on a short bar: fewer labels, never overlapping ones. */
  mmm_plot_label_thin (pos, half, n_ticks, 3.0 * s, keep);
  for (int i = 0; i < n_ticks; i++)
    {
      double x = pos[i];
      cairo_move_to (cr, x, rect.y + rect.height);
      cairo_line_to (cr, x, rect.y + rect.height + 4.0 * s);
      cairo_stroke (cr);
      if (!keep[i])
        continue;
      mmm_plot_format_tick (vals[i], step, buf, sizeof buf);
      mmm_plot_canvas_text (c, buf, false, c->style->tick_font_pt, false, x,
                            rect.y + rect.height + 5.0 * s, 0.5, 0.0, c->style->foreground, false);
    }
  cairo_restore (cr);
}
