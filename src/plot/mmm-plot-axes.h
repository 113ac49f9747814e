/* Plot kinds and the page layout: where the plot area lies inside a width × height page.
 *
 * Renderers and widgets call the same layout function, so a widget's pointer mapping matches
 * what the renderer drew. Margins are fixed in points (scaled by style->scale), not measured
 * from text, so they are known without a cairo context. */
#pragma once

#include "mmm-plot-data.h"
#include "mmm-plot-style.h"
#include "mmm-plot-view.h"

typedef enum
{
  MMM_PLOT_KIND_MMD = 0, /* yaw moment N vs Ay, the Milliken Moment Diagram */
  MMM_PLOT_KIND_SI,      /* stability index vs steady-state Ay */
  MMM_PLOT_KIND_DELTA,   /* steer δ vs steady-state Ay */
  MMM_PLOT_KIND_BETA,    /* body slip β vs steady-state Ay */
  MMM_PLOT_KIND_CURVES,  /* generic (x, y) curves: tyre characteristics */
  MMM_PLOT_KIND_COUNT,
} MmmPlotKind;

/* The plot area of a kind of plot on a width × height page (user units). d may be NULL (the
 * MMD then reserves room for the C_N axis and the colour bars); style NULL means defaults. */
MmmPlotRect mmm_plot_layout_area (MmmPlotKind kind, const MmmPlotDiagram *d,
                                  const MmmPlotStyle *style, int width, int height);

/* A copy of view with its area set by mmm_plot_layout_area, as the renderers use it. */
MmmPlotView mmm_plot_layout_view (MmmPlotKind kind, const MmmPlotDiagram *d,
                                  const MmmPlotStyle *style, const MmmPlotView *view, int width,
                                  int height);

/* The x-axis tick values the axes label for view (area set by the layout) in style (NULL:
 * defaults); at most max are stored in values. Returns their number. */
int mmm_plot_axes_x_tick_labels (const MmmPlotView *view, const MmmPlotStyle *style, double *values,
                                 int max);

/* A short English name of the kind ("mmd", "si", "delta", "beta", "curves"), for file names
 * and command lines; and back (returns MMM_PLOT_KIND_COUNT when unknown). */
const char *mmm_plot_kind_name (MmmPlotKind kind);
MmmPlotKind mmm_plot_kind_from_name (const char *name);
