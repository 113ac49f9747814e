/* The crosshair over any plot: two thin lines through the pointer and a read-out of the data
 * coordinates under it, in the plot's units. Part of the overlay layer. */
#pragma once

#include <cairo.h>

#include "mmm-plot-axes.h"

/* Draws nothing when cursor is NULL, inactive, or outside the plot area. d may be NULL (for
 * MMM_PLOT_KIND_MMD it supplies the C_N factor); view's area is laid out as for kind. */
void mmm_plot_draw_crosshair (MmmPlotKind kind, const MmmPlotDiagram *d, const MmmPlotView *view,
                              const MmmPlotStyle *style, const MmmPlotCursor *cursor, cairo_t *cr,
                              int width, int height);
