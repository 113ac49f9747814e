/* Default style, the iso-line gradients and the overlay palette. */
#include "mmm-plot-style.h"

#include <math.h>

void
mmm_plot_style_init (MmmPlotStyle *style)
{
  *style = (MmmPlotStyle){
    .scale = 1.0,
    .font_family = "Sans",
    .tick_font_pt = 11.0,
    .label_font_pt = 12.5,
    .title_font_pt = 15.0,
    .iso_line_pt = 1.1,
    .curve_line_pt = 2.0,
    .zero_line_pt = 1.8,
    .marker_pt = 10.0,
    .background = { 1.0, 1.0, 1.0 },
    .foreground = { 0.13, 0.13, 0.15 },
    .grid = { 0.88, 0.89, 0.90 },
    .zero_line = { 0.10, 0.10, 0.12 },
    .invalid = { 0.40, 0.40, 0.43 },
    .unstable = { 0.98, 0.90, 0.88 },
    .colouring = MMM_PLOT_COLOURING_AUTO,
    .show_title = true,
    .show_grid = true,
    .show_legend = true,
    .show_colourbars = true,
    .show_iso_delta = true,
    .show_iso_beta = true,
    .show_invalid = true,
    .show_markers = true,
  };
}

static MmmPlotRgb
mmm_plot_colour_mix (MmmPlotRgb a, MmmPlotRgb b, double t)
{
  if (!isfinite (t))
    t = 0.0;
  t = t < 0.0 ? 0.0 : (t > 1.0 ? 1.0 : t);
  return (MmmPlotRgb){ a.r + (b.r - a.r) * t, a.g + (b.g - a.g) * t, a.b + (b.b - a.b) * t };
}

/* The ends are dark enough to read on white: a pale pink would vanish in print. */
MmmPlotRgb
mmm_plot_colour_iso_delta (double t)
{
  return mmm_plot_colour_mix ((MmmPlotRgb){ 0.97, 0.56, 0.76 }, (MmmPlotRgb){ 0.72, 0.0, 0.06 }, t);
}

MmmPlotRgb
mmm_plot_colour_iso_beta (double t)
{
  return mmm_plot_colour_mix ((MmmPlotRgb){ 0.22, 0.70, 0.20 }, (MmmPlotRgb){ 0.05, 0.22, 0.82 },
                              t);
}

/* Okabe & Ito (2008), ordered for contrast on white; yellow is left out (unreadable on white). */
static const MmmPlotRunStyle mmm_plot_palette[] = {
  { { 0.0, 0.0, 0.0 }, MMM_PLOT_DASH_SOLID },
  { { 0.835, 0.369, 0.0 }, MMM_PLOT_DASH_DASHED },
  { { 0.0, 0.447, 0.698 }, MMM_PLOT_DASH_DASH_DOT },
  { { 0.0, 0.620, 0.451 }, MMM_PLOT_DASH_DOTTED },
  { { 0.800, 0.475, 0.655 }, MMM_PLOT_DASH_LONG_DASH },
  { { 0.902, 0.624, 0.0 }, MMM_PLOT_DASH_DASH_DOT_DOT },
  { { 0.337, 0.706, 0.914 }, MMM_PLOT_DASH_SOLID },
};

MmmPlotRunStyle
mmm_plot_run_style_default (int index)
{
  int n = (int)(sizeof mmm_plot_palette / sizeof mmm_plot_palette[0]);
  if (index < 0)
    index = 0;
  MmmPlotRunStyle s = mmm_plot_palette[index % n];
  /* A second lap through the colours shifts the dashes so no two runs look alike. */
  s.dash = (MmmPlotDash)(((int)s.dash + index / n) % MMM_PLOT_DASH_COUNT);
  return s;
}

bool
mmm_plot_style_uses_gradient (const MmmPlotStyle *style, int n_runs)
{
  switch (style->colouring)
    {
    case MMM_PLOT_COLOURING_GRADIENT: return true;
    case MMM_PLOT_COLOURING_RUN: return false;
    case MMM_PLOT_COLOURING_AUTO:
    default: return n_runs <= 1;
    }
}
