/* Private: what every renderer needs during one draw — the cairo context, the style, and one
 * Pango layout reused for all text (creating a layout per label costs more than the lines). */
#pragma once

#include <cairo.h>
#include <pango/pangocairo.h>
#include <stdbool.h>
#include <stddef.h>

#include "mmm-plot-style.h"

typedef struct
{
  cairo_t *cr;                /* borrowed */
  const MmmPlotStyle *style;  /* borrowed */
  double s;                   /* style->scale, sanitised */
  PangoLayout *layout;        /* owned, freed by mmm_plot_canvas_clear */
  PangoFontDescription *font; /* owned */
} MmmPlotCanvas;

/* style may be NULL (the defaults are used; then the canvas owns a copy). */
void mmm_plot_canvas_init (MmmPlotCanvas *c, cairo_t *cr, const MmmPlotStyle *style,
                           MmmPlotStyle *storage);
void mmm_plot_canvas_clear (MmmPlotCanvas *c);

/* Points to user units. */
static inline double
mmm_plot_canvas_pt (const MmmPlotCanvas *c, double pt)
{
  return pt * c->s;
}

/* Sets the text of the shared layout (Pango markup when markup), at size_pt, bold or not;
 * returns its logical size in *w and *h (either may be NULL). */
void mmm_plot_canvas_set_text (MmmPlotCanvas *c, const char *text, bool markup, double size_pt,
                               bool bold, double *w, double *h);

/* Shows the layout set last with its anchor (ax, ay) at (x, y): (0, 0) puts its top-left
 * corner there, (0.5, 0.5) its centre, (1, 1) its bottom-right corner. halo strokes an outline
 * in the background colour first, so labels stay readable over lines. */
void mmm_plot_canvas_show (MmmPlotCanvas *c, double x, double y, double ax, double ay,
                           MmmPlotRgb colour, bool halo);

/* set_text + show. */
void mmm_plot_canvas_text (MmmPlotCanvas *c, const char *text, bool markup, double size_pt,
                           bool bold, double x, double y, double ax, double ay, MmmPlotRgb colour,
                           bool halo);

void mmm_plot_canvas_rgb (MmmPlotCanvas *c, MmmPlotRgb colour, double alpha);

/* Line width in points and the dash pattern (scaled to the width, so dots stay dots). */
void mmm_plot_canvas_line (MmmPlotCanvas *c, double width_pt, MmmPlotDash dash);

/* v formatted for a tick at the given step: just enough decimals, a real minus sign. */
void mmm_plot_format_tick (double v, double step, char *buf, size_t size);

/* v with the given decimals and a real minus sign. */
void mmm_plot_format_fixed (double v, int decimals, char *buf, size_t size);
