/* The steady-state plots against steady-state Ay: stability index (MMM_PLOT_KIND_SI; < 0 is
 * stable, the unstable side shaded), steer δ (MMM_PLOT_KIND_DELTA) and body slip β
 * (MMM_PLOT_KIND_BETA). One line per run of d, overlays told apart by colour and dash, with a
 * legend of the runs' names when there are several.
 *
 * kind must be one of those three (others draw the "nothing to plot" message). view's area is
 * replaced by mmm_plot_layout_area (kind, d, style, width, height); style may be NULL. The
 * whole page is painted; a run needs two finite points to show a line. */
#pragma once

#include <cairo.h>

#include "mmm-plot-axes.h"

void mmm_plot_steady_autoscale (MmmPlotKind kind, const MmmPlotDiagram *d, MmmPlotView *view);

void mmm_plot_draw_steady (MmmPlotKind kind, const MmmPlotDiagram *d, const MmmPlotView *view,
                           const MmmPlotStyle *style, cairo_t *cr, int width, int height);
