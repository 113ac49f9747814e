/* Private: the small symbols of the plots — KPI markers, marks of invalid nodes, and their
 * legend swatches. Each adds a path; the caller fills or strokes it. */
#pragma once

#include <cairo.h>
#include <stdbool.h>

typedef enum
{
  MMM_PLOT_MARK_CIRCLE = 0,
  MMM_PLOT_MARK_DIAMOND,
  MMM_PLOT_MARK_SQUARE,
  MMM_PLOT_MARK_TRIANGLE_UP,
  MMM_PLOT_MARK_TRIANGLE_DOWN,
  MMM_PLOT_MARK_CROSS, /* ×, stroked */
  MMM_PLOT_MARK_PLUS,  /* +, stroked */
} MmmPlotMark;

/* Adds the path of mark centred at (x, y), size wide (user units). */
void mmm_plot_mark_path (cairo_t *cr, MmmPlotMark mark, double x, double y, double size);

/* Whether the mark is made of strokes only (× and +) rather than a fillable outline. */
bool mmm_plot_mark_is_stroked (MmmPlotMark mark);
