/* Default style, the iso-line gradients and the overlay palette. */
#include "mmm-plot-style.h"

#include <math.h>

static const MmmPlotStrings mmm_plot_strings_en = {
  .mmd_title = "Yaw moment diagram",
  .mmd_x_label = "Lateral acceleration <i>A</i><sub>y</sub> (g)",
  .mmd_y_label = "Yaw moment <i>N</i> (N·m)",
  .mmd_y2_label = "Yaw moment coefficient <i>C</i><sub>N</sub>",
  .mmd_subtitle = "constant speed",
  .overlay = "overlay",
  .runs = "runs",
  .speed_unit = "km/h",
  .colourbar_delta = "δ (°)",
  .colourbar_beta = "β (°)",
  .legend_iso_delta = "iso-δ (steer)",
  .legend_iso_beta = "iso-β (body slip)",
  .legend_iso_beta_lighter = "iso-β (body slip), lighter",
  .legend_bold_every = "bold every",
  .legend_steady_state = "<i>N</i> = 0: steady state",
  .legend_run = "run",
  .status_names = { "valid", "not converged", "wheel lifted", "rollover" },
  .kpi_names = { "Origin", "Limit", "Max steady state", "Max N", "Min N" },
  .mmd_empty = "No valid points to plot",
  .mmd_empty_one_point = "Only one grid point converged: lines need two.",
  .mmd_empty_no_point = "The run has no converged grid points.",
  .steady_titles = { "Stability index vs steady-state Ay", "Steer vs steady-state Ay",
                     "Body slip vs steady-state Ay" },
  .steady_y_labels = {
    "Stability index SI = ∂<i>C</i><sub>N</sub>/∂(<i>A</i><sub>y</sub>/g) (1/g)",
    "Steer <i>δ</i> (°)",
    "Body slip <i>β</i> (°)",
  },
  .steady_x_label = "Steady-state lateral acceleration <i>A</i><sub>y</sub> (g)",
  .steady_subtitle = "steady state (N = 0)",
  .si_negative_is_stable = "negative is stable",
  .si_unstable = "unstable (SI > 0)",
  .si_stable = "stable (SI < 0)",
  .steady_empty = "No steady-state line to plot",
  .steady_empty_detail = "The run has fewer than two solved steady-state points.",
  .curves_empty = "No curves to plot",
  .curves_empty_detail = "No series has two finite points.",
  .nothing_to_plot = "Nothing to plot",
};

const MmmPlotStrings *
mmm_plot_strings_english (void)
{
  return &mmm_plot_strings_en;
}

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
    .strings = mmm_plot_strings_en,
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
