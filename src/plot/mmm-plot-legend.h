/* Private: the legend box placed in the emptiest corner of the plot area, and the δ / β
 * colour bars of the N–Ay diagram. */
#pragma once

#include "mmm-plot-axes-private.h"
#include "mmm-plot-marks.h"

typedef enum
{
  MMM_PLOT_SWATCH_LINE = 0,       /* a line in colour, dash, width_pt, alpha */
  MMM_PLOT_SWATCH_GRADIENT_DELTA, /* the iso-δ gradient */
  MMM_PLOT_SWATCH_GRADIENT_BETA,  /* the iso-β gradient */
  MMM_PLOT_SWATCH_MARK,           /* one mark in colour */
} MmmPlotSwatch;

typedef struct
{
  MmmPlotSwatch swatch;
  const char *text; /* Pango markup, borrowed */
  MmmPlotRgb colour;
  MmmPlotDash dash;
  double width_pt;
  double alpha;
  MmmPlotMark mark;
} MmmPlotLegendItem;

/* How many data points lie in box (pixels), so the legend can avoid covering data. */
typedef long (*MmmPlotLegendCountFunc) (const MmmPlotRect *box, void *data);

/* Draws the n items in the corner of view->area where count reports the fewest points (count
 * NULL: the top-left corner). Returns the box drawn ({0} when n is 0). */
MmmPlotRect mmm_plot_legend_draw (MmmPlotCanvas *c, const MmmPlotView *view,
                                  const MmmPlotLegendItem *items, int n,
                                  MmmPlotLegendCountFunc count, void *data);

/* Where mmm_plot_legend_draw would put the items, without drawing; score (may be NULL) gets
 * count's value there. And drawing them in box. */
MmmPlotRect mmm_plot_legend_place (MmmPlotCanvas *c, const MmmPlotView *view,
                                   const MmmPlotLegendItem *items, int n,
                                   MmmPlotLegendCountFunc count, void *data, long *score);
void mmm_plot_legend_paint (MmmPlotCanvas *c, const MmmPlotLegendItem *items, int n,
                            MmmPlotRect box);

/* A vertical colour bar in rect: one stripe per grid value of run's δ (delta) or β (!delta),
 * lowest at the bottom, ticked at nice values on its right, title (markup) above. */
void mmm_plot_colourbar_draw (MmmPlotCanvas *c, MmmPlotRect rect, const char *title,
                              const MmmPlotRun *run, bool delta);

/* The same bar lying in rect (compact layout): lowest on the left, ticked below, title (markup)
 * above its left end. */
void mmm_plot_colourbar_draw_horizontal (MmmPlotCanvas *c, MmmPlotRect rect, const char *title,
                                         const MmmPlotRun *run, bool delta);
