/* Private: the frame every plot shares — background, grid, axes with ticks and units, an
 * optional secondary y axis, the title block, and the "nothing to plot" message. */
#pragma once

#include "mmm-plot-axes.h"
#include "mmm-plot-canvas.h"

typedef struct
{
  const char *x_label;  /* Pango markup, with unit */
  const char *y_label;  /* Pango markup, with unit */
  const char *y2_label; /* Pango markup of the right axis; NULL: none */
  double y2_per_y;      /* right-axis value per left-axis value (e.g. C_N per N·m); 0: none */
} MmmPlotAxesSpec;

/* Most ticks an axis draws. */
#define MMM_PLOT_AXES_MAX_TICKS 64

/* The tick steps of the x and y axes of view at scale s: at least three ticks each. */
double mmm_plot_axes_x_step (const MmmPlotView *view, double s);
double mmm_plot_axes_y_step (const MmmPlotView *view, double s);

/* Which of n tick labels centred at pos (along the axis) with half-extents half to draw
 * (keep): every k-th for the smallest k that clears them by gap, and always the last one.
 * Returns how many are kept. */
int mmm_plot_label_thin (const double *pos, const double *half, int n, double gap, bool *keep);

/* The x-axis tick values that get a label (at most max), as mmm_plot_axes_draw draws them. */
int mmm_plot_axes_x_labels (MmmPlotCanvas *c, const MmmPlotView *view, double *values, int max);

/* Fills the page with the background, then draws grid, frame, ticks, tick labels and axis
 * titles around view->area. */
void mmm_plot_axes_draw (MmmPlotCanvas *c, const MmmPlotView *view, const MmmPlotAxesSpec *spec,
                         int width, int height);

/* The title block above the plot area: title (bold) and a detail line (both plain text,
 * either may be NULL). Does nothing when the style hides titles. */
void mmm_plot_axes_draw_title (MmmPlotCanvas *c, const MmmPlotView *view, const char *title,
                               const char *detail);

/* An explanatory message centred in the plot area, in place of data. */
void mmm_plot_axes_draw_message (MmmPlotCanvas *c, const MmmPlotView *view, const char *message,
                                 const char *detail);

/* A horizontal line at data value y across the plot area (clipped by the caller). */
void mmm_plot_axes_hline (MmmPlotCanvas *c, const MmmPlotView *view, double y);

/* Clips the context to the plot area (the caller saves and restores). */
void mmm_plot_axes_clip (MmmPlotCanvas *c, const MmmPlotView *view);

/* Right-margin widths the layout reserves, in points. */
#define MMM_PLOT_LAYOUT_Y2_PT 74.0
#define MMM_PLOT_LAYOUT_COLOURBAR_PT 64.0

/* Below this page width (points) the N–Ay diagram is laid out compactly: its two colour bars
 * lie side by side under the x axis instead of right of the plot, where they would take 128 pt
 * of a plot only a few hundred points wide (a third of a 1366-px screen). */
#define MMM_PLOT_LAYOUT_COMPACT_BELOW_PT 720.0
/* The bottom margin the compact colour bars add: title, bar, ticks and their labels. */
#define MMM_PLOT_LAYOUT_COMPACT_BARS_PT 48.0
/* Where the compact bars start below the plot area (under the x axis title). */
#define MMM_PLOT_LAYOUT_COMPACT_BARS_TOP_PT 58.0

/* Whether a page width pixels wide (style's scale) gets the compact layout. */
bool mmm_plot_layout_compact (const MmmPlotStyle *style, int width);
