/* Private: the line plot both the steady-state plots and the tyre curves are made of —
 * series on nice axes, an emphasised y = 0 line, an optional shaded y > 0 region, a legend
 * in the emptiest corner, or a message when there is nothing to draw. */
#pragma once

#include "mmm-plot-axes-private.h"

typedef struct
{
  const MmmPlotSeries *series; /* n_series, borrowed */
  int n_series;
  const MmmPlotRunStyle *styles; /* n_series styles, or NULL for the default palette */
  MmmPlotAxesSpec axes;
  const char *title;          /* plain text, may be NULL */
  const char *detail;         /* plain text, may be NULL */
  bool include_zero;          /* autoscale keeps y = 0 in view (a reference line) */
  bool shade_positive;        /* shade y > 0 with style->unstable */
  const char *positive_label; /* plain text in the shaded region ("unstable"); may be NULL */
  const char *negative_label; /* plain text below zero ("stable"); may be NULL */
  bool end_marks;             /* a dot where each series ends (a fold of the line) */
  const char *empty_message;  /* drawn when no series has two finite points */
  const char *empty_detail;
} MmmPlotXy;

/* Sets view's home around every finite point (and y = 0 if include_zero). */
void mmm_plot_xy_autoscale (const MmmPlotXy *xy, MmmPlotView *view);

/* Draws the whole plot; v's area must already be laid out. */
void mmm_plot_xy_draw (MmmPlotCanvas *c, const MmmPlotView *v, const MmmPlotXy *xy, int width,
                       int height);
