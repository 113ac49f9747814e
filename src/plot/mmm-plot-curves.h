/* Tyre curves (Fy–α, Mz–α, Fx–κ at several loads) and any other set of (x, y) series on one
 * pair of axes, with a legend of the series' labels.
 *
 * view's area is replaced by mmm_plot_layout_area (MMM_PLOT_KIND_CURVES, NULL, style, width,
 * height); style may be NULL. The whole page is painted. */
#pragma once

#include <cairo.h>

#include "mmm-plot-axes.h"

void mmm_plot_curves_autoscale (const MmmPlotCurves *curves, MmmPlotView *view);

void mmm_plot_draw_curves (const MmmPlotCurves *curves, const MmmPlotView *view,
                           const MmmPlotStyle *style, cairo_t *cr, int width, int height);
