/* Marker shapes: distinct outlines, so KPIs differ without relying on colour. */
#include "mmm-plot-marks.h"

#include <math.h>

bool
mmm_plot_mark_is_stroked (MmmPlotMark mark)
{
  return mark == MMM_PLOT_MARK_CROSS || mark == MMM_PLOT_MARK_PLUS;
}

void
mmm_plot_mark_path (cairo_t *cr, MmmPlotMark mark, double x, double y, double size)
{
  double r = 0.5 * size;
  switch (mark)
    {
    case MMM_PLOT_MARK_CIRCLE:
      cairo_new_sub_path (cr);
      cairo_arc (cr, x, y, r, 0.0, 2.0 * M_PI);
      cairo_close_path (cr);
      break;
    case MMM_PLOT_MARK_DIAMOND:
      cairo_move_to (cr, x, y - 1.2 * r);
      cairo_line_to (cr, x + r, y);
      cairo_line_to (cr, x, y + 1.2 * r);
      cairo_line_to (cr, x - r, y);
      cairo_close_path (cr);
      break;
    case MMM_PLOT_MARK_SQUARE:
      cairo_rectangle (cr, x - 0.85 * r, y - 0.85 * r, 1.7 * r, 1.7 * r);
      break;
    case MMM_PLOT_MARK_TRIANGLE_UP:
      /* The centroid, not the bounding box, sits on the point. */
      cairo_move_to (cr, x, y - 1.15 * r);
      cairo_line_to (cr, x + r, y + 0.6 * r);
      cairo_line_to (cr, x - r, y + 0.6 * r);
      cairo_close_path (cr);
      break;
    case MMM_PLOT_MARK_TRIANGLE_DOWN:
      cairo_move_to (cr, x, y + 1.15 * r);
      cairo_line_to (cr, x + r, y - 0.6 * r);
      cairo_line_to (cr, x - r, y - 0.6 * r);
      cairo_close_path (cr);
      break;
    case MMM_PLOT_MARK_CROSS:
      cairo_move_to (cr, x - r, y - r);
      cairo_line_to (cr, x + r, y + r);
      cairo_move_to (cr, x - r, y + r);
      cairo_line_to (cr, x + r, y - r);
      break;
    case MMM_PLOT_MARK_PLUS:
      cairo_move_to (cr, x - r, y);
      cairo_line_to (cr, x + r, y);
      cairo_move_to (cr, x, y - r);
      cairo_line_to (cr, x, y + r);
      break;
    }
}
