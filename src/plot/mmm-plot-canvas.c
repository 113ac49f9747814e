/* Text, line and number helpers shared by the renderers. */
#include "mmm-plot-canvas.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

void
mmm_plot_canvas_init (MmmPlotCanvas *c, cairo_t *cr, const MmmPlotStyle *style,
                      MmmPlotStyle *storage)
{
  if (!style)
    {
      mmm_plot_style_init (storage);
      style = storage;
    }
  c->cr = cr;
  c->style = style;
  c->s = isfinite (style->scale) && style->scale > 0.0 ? style->scale : 1.0;
  c->layout = pango_cairo_create_layout (cr);
  c->font = pango_font_description_new ();
  pango_font_description_set_family (c->font, style->font_family ? style->font_family : "Sans");
}

void
mmm_plot_canvas_clear (MmmPlotCanvas *c)
{
  if (c->layout)
    g_object_unref (c->layout);
  if (c->font)
    pango_font_description_free (c->font);
  c->layout = NULL;
  c->font = NULL;
}

void
mmm_plot_canvas_set_text (MmmPlotCanvas *c, const char *text, bool markup, double size_pt,
                          bool bold, double *w, double *h)
{
  /* Absolute sizes: a label is size_pt user units tall whatever the surface's resolution. */
  pango_font_description_set_absolute_size (c->font, size_pt * c->s * PANGO_SCALE);
  pango_font_description_set_weight (c->font, bold ? PANGO_WEIGHT_BOLD : PANGO_WEIGHT_NORMAL);
  pango_layout_set_font_description (c->layout, c->font);
  if (markup)
    pango_layout_set_markup (c->layout, text ? text : "", -1);
  else
    {
      pango_layout_set_attributes (c->layout, NULL);
      pango_layout_set_text (c->layout, text ? text : "", -1);
    }
  int pw, ph;
  pango_layout_get_size (c->layout, &pw, &ph);
  if (w)
    *w = (double)pw / PANGO_SCALE;
  if (h)
    *h = (double)ph / PANGO_SCALE;
}

void
mmm_plot_canvas_show (MmmPlotCanvas *c, double x, double y, double ax, double ay, MmmPlotRgb colour,
                      bool halo)
{
  int pw, ph;
  pango_layout_get_size (c->layout, &pw, &ph);
  double x0 = x - ax * pw / PANGO_SCALE;
  double y0 = y - ay * ph / PANGO_SCALE;
  cairo_t *cr = c->cr;
  cairo_save (cr);
  if (halo)
    {
      cairo_move_to (cr, x0, y0);
      pango_cairo_layout_path (cr, c->layout);
      mmm_plot_canvas_rgb (c, c->style->background, 0.9);
      cairo_set_line_width (cr, mmm_plot_canvas_pt (c, 3.0));
      cairo_set_line_join (cr, CAIRO_LINE_JOIN_ROUND);
      cairo_stroke (cr);
    }
  cairo_move_to (cr, x0, y0);
  mmm_plot_canvas_rgb (c, colour, 1.0);
  pango_cairo_show_layout (cr, c->layout);
  cairo_restore (cr);
}

void
mmm_plot_canvas_text (MmmPlotCanvas *c, const char *text, bool markup, double size_pt, bool bold,
                      double x, double y, double ax, double ay, MmmPlotRgb colour, bool halo)
{
  mmm_plot_canvas_set_text (c, text, markup, size_pt, bold, NULL, NULL);
  mmm_plot_canvas_show (c, x, y, ax, ay, colour, halo);
}

void
mmm_plot_canvas_rgb (MmmPlotCanvas *c, MmmPlotRgb colour, double alpha)
{
  cairo_set_source_rgba (c->cr, colour.r, colour.g, colour.b, alpha);
}

void
mmm_plot_canvas_line (MmmPlotCanvas *c, double width_pt, MmmPlotDash dash)
{
  double w = mmm_plot_canvas_pt (c, width_pt);
  /* Patterns in multiples of a width of at least one point, so thin lines keep visible dashes. */
  double u = fmax (w, c->s);
  double pattern[6];
  int n = 0;
  switch (dash)
    {
    case MMM_PLOT_DASH_SOLID:
    case MMM_PLOT_DASH_COUNT: n = 0; break;
    case MMM_PLOT_DASH_DASHED:
      pattern[0] = 5 * u, pattern[1] = 3 * u;
      n = 2;
      break;
    case MMM_PLOT_DASH_DASH_DOT:
      pattern[0] = 6 * u, pattern[1] = 2.5 * u, pattern[2] = 1.2 * u, pattern[3] = 2.5 * u;
      n = 4;
      break;
    case MMM_PLOT_DASH_DOTTED:
      pattern[0] = 1.2 * u, pattern[1] = 2.2 * u;
      n = 2;
      break;
    case MMM_PLOT_DASH_LONG_DASH:
      pattern[0] = 10 * u, pattern[1] = 4 * u;
      n = 2;
      break;
    case MMM_PLOT_DASH_DASH_DOT_DOT:
      pattern[0] = 6 * u, pattern[1] = 2 * u, pattern[2] = 1.2 * u, pattern[3] = 2 * u;
      pattern[4] = 1.2 * u, pattern[5] = 2 * u;
      n = 6;
      break;
    }
  cairo_set_line_width (c->cr, w);
  cairo_set_dash (c->cr, pattern, n, 0.0);
  cairo_set_line_cap (c->cr, n > 0 ? CAIRO_LINE_CAP_BUTT : CAIRO_LINE_CAP_ROUND);
  cairo_set_line_join (c->cr, CAIRO_LINE_JOIN_ROUND);
}

void
mmm_plot_format_fixed (double v, int decimals, char *buf, size_t size)
{
  if (!isfinite (v))
    {
      snprintf (buf, size, "%s", "–");
      return;
    }
  char digits[64];
  snprintf (digits, sizeof digits, "%.*f", decimals, fabs (v));
  /* "−0.0" helps nobody: a value that prints as zero has no sign. */
  bool zero = strspn (digits, "0.") == strlen (digits);
  snprintf (buf, size, "%s%s", v < 0.0 && !zero ? "\u2212" : "", digits);
}

void
mmm_plot_format_tick (double v, double step, char *buf, size_t size)
{
  int decimals = 0;
  if (isfinite (step) && step > 0.0)
    while (decimals < 8)
      {
        double scaled = step * pow (10.0, decimals);
        if (fabs (scaled - round (scaled)) < 1e-6 * scaled)
          break;
        decimals++;
      }
  if (fabs (v) < 1e-9 * (isfinite (step) ? step : 1.0))
    v = 0.0;
  mmm_plot_format_fixed (v, decimals, buf, size);
}
