/* The N–Ay diagram (Milliken Moment Diagram): iso-δ and iso-β lines of one or more runs, the
 * N = 0 steady-state line, marks of invalid nodes, KPI markers, legend and colour bars.
 *
 * Drawn in three layers so a widget can cache the expensive ones:
 *   frame   — background, grid, axes (Ay in g, N in N·m, C_N on the right), title block,
 *             colour bars; paints the whole page;
 *   data    — iso-lines, invalid marks, the N = 0 line, or the "no valid points" message;
 *             clipped to the plot area, nothing outside it is touched (transparent on a
 *             cleared surface);
 *   overlay — KPI markers with labels, legend, crosshair; cheap, drawn every frame.
 * mmm_plot_draw_mmd draws all three. Every function reads only its arguments: view's area is
 * replaced by mmm_plot_layout_area (MMM_PLOT_KIND_MMD, d, style, width, height); style may
 * be NULL (defaults); d may hold no runs or no valid points (a message is drawn). */
#pragma once

#include <cairo.h>

#include "mmm-plot-axes.h"

/* Sets view's home window (and window) around every usable node and available marker of d,
 * with a small margin and nice limits. */
void mmm_plot_mmd_autoscale (const MmmPlotDiagram *d, MmmPlotView *view);

void mmm_plot_draw_mmd_frame (const MmmPlotDiagram *d, const MmmPlotView *view,
                              const MmmPlotStyle *style, cairo_t *cr, int width, int height);

void mmm_plot_draw_mmd_data (const MmmPlotDiagram *d, const MmmPlotView *view,
                             const MmmPlotStyle *style, cairo_t *cr, int width, int height);

/* cursor may be NULL (no crosshair). */
void mmm_plot_draw_mmd_overlay (const MmmPlotDiagram *d, const MmmPlotView *view,
                                const MmmPlotStyle *style, const MmmPlotCursor *cursor, cairo_t *cr,
                                int width, int height);

void mmm_plot_draw_mmd (const MmmPlotDiagram *d, const MmmPlotView *view, const MmmPlotStyle *style,
                        cairo_t *cr, int width, int height);

/* Where the overlay puts its legend (legend, {0} when none) and the baseline's KPI labels
 * (up to max_labels in labels), in the page's user units. Returns the number of labels. */
int mmm_plot_mmd_overlay_layout (const MmmPlotDiagram *d, const MmmPlotView *view,
                                 const MmmPlotStyle *style, int width, int height,
                                 MmmPlotRect *legend, MmmPlotRect *labels, int max_labels);

/* The short English name of a KPI marker ("Limit", "Max steady state", ...). */
const char *mmm_plot_kpi_name (MmmPlotKpi kpi);
