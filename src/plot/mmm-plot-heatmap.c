/* The heat map renderer (mmm-plot-heatmap.h). */
#include "mmm-plot-heatmap.h"

#include <math.h>
#include <stdio.h>

#include "mmm-plot-canvas.h"

/* Samples of matplotlib's viridis at 0, 0.25, 0.5, 0.75, 1: even in
   lightness, readable in grey scale and by colour-blind readers. */
static const MmmPlotRgb mmm_plot_heatmap_stops[5] = {
  { 0.267, 0.005, 0.329 }, { 0.229, 0.322, 0.546 }, { 0.128, 0.567, 0.551 },
  { 0.369, 0.789, 0.383 }, { 0.993, 0.906, 0.144 },
};

MmmPlotRgb
mmm_plot_heatmap_colour (double t)
{
  t = isfinite (t) ? fmin (1.0, fmax (0.0, t)) : 0.0;
  double u = t * 4.0;
  int i = u >= 4.0 ? 3 : (int)u;
  double f = u - i;
  const MmmPlotRgb *a = &mmm_plot_heatmap_stops[i], *b = &mmm_plot_heatmap_stops[i + 1];
  return (MmmPlotRgb){ a->r + f * (b->r - a->r), a->g + f * (b->g - a->g),
                       a->b + f * (b->b - a->b) };
}

/* Enough decimals to tell the cells apart over the span. */
static int
mmm_plot_heatmap_decimals (double span)
{
  if (!(span > 0))
    return 3;
  int d = 2 - (int)floor (log10 (span));
  return d < 0 ? 0 : d > 6 ? 6 : d;
}

/* The smallest gap between neighbouring values: the tick labels' precision. */
static double
mmm_plot_heatmap_gap (const double *v, int n)
{
  double gap = INFINITY;
  for (int i = 1; i < n; i++)
    if (fabs (v[i] - v[i - 1]) > 0)
      gap = fmin (gap, fabs (v[i] - v[i - 1]));
  return isfinite (gap) ? gap : 1.0;
}

void
mmm_plot_draw_heatmap (const MmmPlotHeatmap *map, const MmmPlotStyle *style, cairo_t *cr, int width,
                       int height)
{
  MmmPlotStyle storage;
  MmmPlotCanvas c;
  mmm_plot_canvas_init (&c, cr, style, &storage);
  const MmmPlotStyle *st = c.style;
  mmm_plot_canvas_rgb (&c, st->background, 1);
  cairo_paint (cr);

  double lo = INFINITY, hi = -INFINITY;
  for (int i = 0; i < map->nx * map->ny; i++)
    if (isfinite (map->values[i]))
      lo = fmin (lo, map->values[i]), hi = fmax (hi, map->values[i]);
  double span = hi > lo ? hi - lo : 0;

  double pt = mmm_plot_canvas_pt (&c, 1);
  double left = 90 * pt, right = width - 130 * pt, top = 70 * pt, bottom = height - 70 * pt;
  if (map->title != NULL)
    mmm_plot_canvas_text (&c, map->title, false, st->title_font_pt, true, width / 2.0, 14 * pt, 0.5,
                          0, st->foreground, false);
  if (map->subtitle != NULL)
    mmm_plot_canvas_text (&c, map->subtitle, false, st->tick_font_pt, false, width / 2.0, 40 * pt,
                          0.5, 0, st->foreground, false);
  if (map->nx < 1 || map->ny < 1 || right <= left || bottom <= top)
    {
      mmm_plot_canvas_clear (&c);
      return;
    }
  double cw = (right - left) / map->nx, ch = (bottom - top) / map->ny;
  int decimals = mmm_plot_heatmap_decimals (span > 0 ? span : fabs (hi));
  char text[64];
  for (int i = 0; i < map->nx; i++)
    for (int j = 0; j < map->ny; j++)
      {
        double v = map->values[i * map->ny + j];
        /* y grows upwards, as on the other plots. */
        double x0 = left + i * cw, y0 = bottom - (j + 1) * ch;
        double t = span > 0 ? (v - lo) / span : 0.5;
        MmmPlotRgb colour = isfinite (v) ? mmm_plot_heatmap_colour (t) : st->invalid;
        mmm_plot_canvas_rgb (&c, colour, 1);
        cairo_rectangle (cr, x0, y0, cw, ch);
        cairo_fill (cr);
        if (isfinite (v))
          mmm_plot_format_fixed (v, decimals, text, sizeof text);
        else
          snprintf (text, sizeof text, "n/a");
        /* Dark text on the light end of the scale, light on the dark end. */
        MmmPlotRgb ink
            = isfinite (v) && t > 0.6 ? (MmmPlotRgb){ 0, 0, 0 } : (MmmPlotRgb){ 1, 1, 1 };
        if (cw > 30 * pt && ch > 14 * pt)
          mmm_plot_canvas_text (&c, text, false, st->tick_font_pt, false, x0 + cw / 2, y0 + ch / 2,
                                0.5, 0.5, ink, false);
      }
  mmm_plot_canvas_rgb (&c, st->foreground, 1);
  mmm_plot_canvas_line (&c, 1, MMM_PLOT_DASH_SOLID);
  cairo_rectangle (cr, left, top, right - left, bottom - top);
  cairo_stroke (cr);

  /* Tick labels at the cell centres, thinned to fit. */
  int every_x = (int)ceil (50 * pt / cw), every_y = (int)ceil (18 * pt / ch);
  for (int i = 0; i<map->nx; i += every_x> 1 ? every_x : 1)
    {
      mmm_plot_format_tick (map->x[i], mmm_plot_heatmap_gap (map->x, map->nx), text, sizeof text);
      mmm_plot_canvas_text (&c, text, false, st->tick_font_pt, false, left + (i + 0.5) * cw,
                            bottom + 6 * pt, 0.5, 0, st->foreground, false);
    }
  for (int j = 0; j<map->ny; j += every_y> 1 ? every_y : 1)
    {
      mmm_plot_format_tick (map->y[j], mmm_plot_heatmap_gap (map->y, map->ny), text, sizeof text);
      mmm_plot_canvas_text (&c, text, false, st->tick_font_pt, false, left - 6 * pt,
                            bottom - (j + 0.5) * ch, 1, 0.5, st->foreground, false);
    }
  if (map->x_label != NULL)
    mmm_plot_canvas_text (&c, map->x_label, false, st->label_font_pt, false, (left + right) / 2,
                          bottom + 30 * pt, 0.5, 0, st->foreground, false);
  if (map->y_label != NULL)
    {
      cairo_save (cr);
      cairo_translate (cr, 22 * pt, (top + bottom) / 2);
      cairo_rotate (cr, -M_PI / 2);
      mmm_plot_canvas_text (&c, map->y_label, false, st->label_font_pt, false, 0, 0, 0.5, 0.5,
                            st->foreground, false);
      cairo_restore (cr);
    }

  /* Colour bar: low at the bottom, as the y axis. */
  double bx = right + 30 * pt, bw = 18 * pt;
  for (int s = 0; s < 100; s++)
    {
      double y0 = bottom - (s + 1) * (bottom - top) / 100.0;
      mmm_plot_canvas_rgb (&c, mmm_plot_heatmap_colour ((s + 0.5) / 100.0), 1);
      cairo_rectangle (cr, bx, y0, bw, (bottom - top) / 100.0 + 0.5);
      cairo_fill (cr);
    }
  if (isfinite (lo))
    {
      mmm_plot_format_fixed (lo, decimals, text, sizeof text);
      mmm_plot_canvas_text (&c, text, false, st->tick_font_pt, false, bx + bw + 4 * pt, bottom, 0,
                            0.5, st->foreground, false);
      mmm_plot_format_fixed (hi, decimals, text, sizeof text);
      mmm_plot_canvas_text (&c, text, false, st->tick_font_pt, false, bx + bw + 4 * pt, top, 0, 0.5,
                            st->foreground, false);
    }
  if (map->value_label != NULL)
    {
      cairo_save (cr);
      cairo_translate (cr, bx + bw + 60 * pt, (top + bottom) / 2);
      cairo_rotate (cr, -M_PI / 2);
      mmm_plot_canvas_text (&c, map->value_label, false, st->label_font_pt, false, 0, 0, 0.5, 0.5,
                            st->foreground, false);
      cairo_restore (cr);
    }
  mmm_plot_canvas_clear (&c);
}

MmmStatus
mmm_plot_heatmap_export_png (const MmmPlotHeatmap *map, const MmmPlotStyle *style, const char *path,
                             int width, int height, MmmError *error)
{
  cairo_surface_t *surface = cairo_image_surface_create (CAIRO_FORMAT_ARGB32, width, height);
  cairo_t *cr = cairo_create (surface);
  mmm_plot_draw_heatmap (map, style, cr, width, height);
  cairo_destroy (cr);
  cairo_status_t status = cairo_surface_write_to_png (surface, path);
  cairo_surface_destroy (surface);
  if (status != CAIRO_STATUS_SUCCESS)
    return mmm_error_set (error, MMM_ERROR_IO, path, 0, 0, NULL, "cannot write the PNG: %s",
                          cairo_status_to_string (status));
  return MMM_OK;
}
