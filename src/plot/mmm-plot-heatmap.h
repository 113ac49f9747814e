/* A heat map: a value over a grid of two parameters (a study's KPI against
 * its two swept parameters), one cell per pair, coloured on a perceptually
 * even scale (viridis-like) with the value printed in each cell, a colour bar
 * and the parameters' values as tick labels (they need not be evenly spaced).
 *
 * Like every renderer it reads only its arguments; the whole page is painted.
 * Cells whose value is not finite are drawn as the invalid colour, marked
 * "n/a". */
#pragma once

#include <cairo.h>

#include "mmm-error.h"
#include "mmm-plot-style.h"

typedef struct
{
  const char *title;       /* plain text, may be NULL */
  const char *subtitle;    /* may be NULL */
  const char *x_label;     /* the first parameter, with its unit */
  const char *y_label;     /* the second parameter */
  const char *value_label; /* the colour bar's title: the KPI with its unit */
  int nx, ny;              /* cells along x and y, >= 1 */
  const double *x;         /* nx values, borrowed */
  const double *y;         /* ny values, borrowed */
  const double *values;    /* nx * ny values, cell (i, j) at values[i * ny + j], borrowed */
} MmmPlotHeatmap;

/* The colour of t in [0, 1] on the map's scale (dark blue → green → yellow). */
MmmPlotRgb mmm_plot_heatmap_colour (double t);

void mmm_plot_draw_heatmap (const MmmPlotHeatmap *map, const MmmPlotStyle *style, cairo_t *cr,
                            int width, int height);

/* Writes the heat map as a PNG of width × height pixels. */
MmmStatus mmm_plot_heatmap_export_png (const MmmPlotHeatmap *map, const MmmPlotStyle *style,
                                       const char *path, int width, int height, MmmError *error);
