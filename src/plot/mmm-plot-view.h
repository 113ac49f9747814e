/* The zoom/pan view of a plot: which data window shows in which pixel rectangle.
 *
 * A plain value object: widgets forward pointer events to it, renderers read it. The window
 * is always finite and non-empty with min < max; zoom and pan are clamped relative to the
 * home window (the autoscaled one that reset returns to) so that a view can neither collapse
 * nor run away: spans stay within [home span / MMM_PLOT_VIEW_MAX_ZOOM, home span *
 * MMM_PLOT_VIEW_MAX_ZOOM_OUT] and the window's centre within MMM_PLOT_VIEW_MAX_PAN home spans
 * of the home window. Pixels are cairo user units, y grows downwards. */
#pragma once

#include <stdbool.h>

#define MMM_PLOT_VIEW_MAX_ZOOM 1000.0
#define MMM_PLOT_VIEW_MAX_ZOOM_OUT 20.0
#define MMM_PLOT_VIEW_MAX_PAN 5.0

typedef struct
{
  double x, y;          /* top-left corner, user units */
  double width, height; /* ≥ 1 */
} MmmPlotRect;

typedef struct
{
  MmmPlotRect area;              /* the plot area the window maps to */
  double x_min, x_max;           /* visible data window along x, data units */
  double y_min, y_max;           /* along y (y_max at the top of the area) */
  double home_x_min, home_x_max; /* the window reset returns to */
  double home_y_min, home_y_max;
} MmmPlotView;

/* A unit window [0, 1]² as home, in a 1×1 area. */
void mmm_plot_view_init (MmmPlotView *view);

/* Sets the pixel area; width and height below 1 (or not finite) become 1. */
void mmm_plot_view_set_area (MmmPlotView *view, MmmPlotRect area);

/* Sets the home window and shows it. Non-finite limits are ignored (the old ones kept);
 * swapped limits are put in order; an empty range is widened around its value. */
void mmm_plot_view_set_home (MmmPlotView *view, double x_min, double x_max, double y_min,
                             double y_max);

/* The home window around the data range [x0, x1] × [y0, y1] with a margin of pad (a fraction
 * of the span on each side, e.g. 0.03) and limits rounded outwards to nice tick steps. */
void mmm_plot_view_autoscale (MmmPlotView *view, double x0, double x1, double y0, double y1,
                              double pad);

/* Shows the given window, clamped as described above. */
void mmm_plot_view_set_window (MmmPlotView *view, double x_min, double x_max, double y_min,
                               double y_max);

/* Back to the home window. */
void mmm_plot_view_reset (MmmPlotView *view);

/* Zooms by factor_x, factor_y (> 1 zooms in, 1 keeps that axis) keeping the data point under
 * pixel (px, py) where it is. Clamping may stop it short; non-finite or ≤ 0 factors do nothing. */
void mmm_plot_view_zoom (MmmPlotView *view, double px, double py, double factor_x, double factor_y);

/* Moves the content by (dx, dy) pixels, as a drag does (the data follows the pointer). */
void mmm_plot_view_pan (MmmPlotView *view, double dx_px, double dy_px);

/* Data (x, y) to pixel (px, py) and back. */
void mmm_plot_view_to_pixel (const MmmPlotView *view, double x, double y, double *px, double *py);
void mmm_plot_view_to_data (const MmmPlotView *view, double px, double py, double *x, double *y);

/* Whether the pixel lies inside the plot area. */
bool mmm_plot_view_contains (const MmmPlotView *view, double px, double py);

/* A tick step from {1, 2, 2.5, 5} × 10^k that splits span into about target (≥ 1) intervals. */
double mmm_plot_nice_step (double span, int target);

/* A nice step for ticks over [lo, hi] aiming at target ticks, made smaller until at least
 * min_ticks multiples of it lie in [lo, hi] (a narrow axis still gets a few labels). */
double mmm_plot_nice_step_min (double lo, double hi, int target, int min_ticks);

/* How many multiples of step lie in [lo, hi]. */
int mmm_plot_tick_count (double lo, double hi, double step);

/* The pointer over a plot, for the crosshair and its read-out. */
typedef struct
{
  bool active;       /* false: no crosshair */
  double x_px, y_px; /* pointer position, user units of the page */
} MmmPlotCursor;
