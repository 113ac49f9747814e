/* The zoom/pan view: a data window mapped onto a pixel rectangle, kept sane by clamping. */
#include "mmm-plot-view.h"

#include <math.h>

/* Ranges narrower than this relative to their magnitude lose every digit of a tick label. */
#define MMM_PLOT_VIEW_MIN_RELATIVE_SPAN 1e-9

static double
mmm_plot_view_clamp (double v, double lo, double hi)
{
  return v < lo ? lo : (v > hi ? hi : v);
}

/* Puts [*lo, *hi] in order and widens an empty or vanishing range around its middle. */
static void
mmm_plot_view_sanitise_range (double *lo, double *hi)
{
  if (*lo > *hi)
    {
      double t = *lo;
      *lo = *hi;
      *hi = t;
    }
  double mid = 0.5 * (*lo + *hi);
  double min_span = MMM_PLOT_VIEW_MIN_RELATIVE_SPAN * fmax (1.0, fabs (mid));
  if (*hi - *lo < min_span)
    {
      /* A single value: show it with a tenth of its magnitude around it, or ±1 at zero. */
      double half = fabs (mid) > 1e-300 ? 0.1 * fabs (mid) : 1.0;
      *lo = mid - half;
      *hi = mid + half;
    }
}

/* Clamps one axis of a window [*lo, *hi] against its home [home_lo, home_hi]. */
static void
mmm_plot_view_clamp_axis (double *lo, double *hi, double home_lo, double home_hi)
{
  double home_span = home_hi - home_lo;
  double span = *hi - *lo;
  double mid = 0.5 * (*lo + *hi);
  double min_span = fmax (home_span / MMM_PLOT_VIEW_MAX_ZOOM,
                          MMM_PLOT_VIEW_MIN_RELATIVE_SPAN * fmax (1.0, fabs (mid)));
  double max_span = home_span * MMM_PLOT_VIEW_MAX_ZOOM_OUT;
  double new_span = mmm_plot_view_clamp (span, min_span, max_span);
  if (new_span != span)
    {
      *lo = mid - 0.5 * new_span;
      *hi = mid + 0.5 * new_span;
    }
  double mid_lo = home_lo - MMM_PLOT_VIEW_MAX_PAN * home_span;
  double mid_hi = home_hi + MMM_PLOT_VIEW_MAX_PAN * home_span;
  double new_mid = mmm_plot_view_clamp (0.5 * (*lo + *hi), mid_lo, mid_hi);
  double shift = new_mid - 0.5 * (*lo + *hi);
  *lo += shift;
  *hi += shift;
}

void
mmm_plot_view_init (MmmPlotView *view)
{
  view->area = (MmmPlotRect){ 0.0, 0.0, 1.0, 1.0 };
  view->x_min = view->home_x_min = 0.0;
  view->x_max = view->home_x_max = 1.0;
  view->y_min = view->home_y_min = 0.0;
  view->y_max = view->home_y_max = 1.0;
}

void
mmm_plot_view_set_area (MmmPlotView *view, MmmPlotRect area)
{
  view->area.x = isfinite (area.x) ? area.x : 0.0;
  view->area.y = isfinite (area.y) ? area.y : 0.0;
  view->area.width = isfinite (area.width) && area.width >= 1.0 ? area.width : 1.0;
  view->area.height = isfinite (area.height) && area.height >= 1.0 ? area.height : 1.0;
}

void
mmm_plot_view_set_home (MmmPlotView *view, double x_min, double x_max, double y_min, double y_max)
{
  if (isfinite (x_min) && isfinite (x_max))
    {
      mmm_plot_view_sanitise_range (&x_min, &x_max);
      view->home_x_min = x_min;
      view->home_x_max = x_max;
    }
  if (isfinite (y_min) && isfinite (y_max))
    {
      mmm_plot_view_sanitise_range (&y_min, &y_max);
      view->home_y_min = y_min;
      view->home_y_max = y_max;
    }
  mmm_plot_view_reset (view);
}

double
mmm_plot_nice_step (double span, int target)
{
  if (!isfinite (span) || span <= 0.0)
    return 1.0;
  if (target < 1)
    target = 1;
  double raw = span / target;
  double decade = pow (10.0, floor (log10 (raw)));
  static const double mantissas[] = { 1.0, 2.0, 2.5, 5.0, 10.0 };
  for (unsigned i = 0; i < sizeof mantissas / sizeof mantissas[0]; i++)
    if (mantissas[i] * decade >= raw * (1.0 - 1e-9))
      return mantissas[i] * decade;
  return 10.0 * decade;
}

int
mmm_plot_tick_count (double lo, double hi, double step)
{
  if (!isfinite (lo) || !isfinite (hi) || !isfinite (step) || step <= 0.0 || hi < lo)
    return 0;
  double first = ceil (lo / step - 1e-6), last = floor (hi / step + 1e-6);
  return last >= first ? (int)fmin (last - first + 1.0, 1e6) : 0;
}

double
mmm_plot_nice_step_min (double lo, double hi, int target, int min_ticks)
{
  double step = mmm_plot_nice_step (hi - lo, target);
  /* Each larger target gives the same or the next smaller nice step. */
  for (int t = target < 1 ? 1 : target; t < target + 64; t++)
    {
      double next = mmm_plot_nice_step (hi - lo, t);
      if (next < step)
        step = next;
      if (mmm_plot_tick_count (lo, hi, step) >= min_ticks)
        break;
    }
  return step;
}

/* Pads [*lo, *hi] and rounds it outwards to multiples of a nice step. */
static void
mmm_plot_view_nice_range (double *lo, double *hi, double pad)
{
  mmm_plot_view_sanitise_range (lo, hi);
  double span = *hi - *lo;
  if (isfinite (pad) && pad > 0.0)
    {
      *lo -= pad * span;
      *hi += pad * span;
    }
  /* Half a typical tick step: fine enough not to waste a fifth of the plot on white. */
  double step = mmm_plot_nice_step (*hi - *lo, 16);
  /* The small tolerance keeps a limit that is already on a tick from growing a step. */
  *lo = floor (*lo / step + 1e-6) * step;
  *hi = ceil (*hi / step - 1e-6) * step;
  mmm_plot_view_sanitise_range (lo, hi);
}

void
mmm_plot_view_autoscale (MmmPlotView *view, double x0, double x1, double y0, double y1, double pad)
{
  if (!isfinite (x0) || !isfinite (x1))
    x0 = -1.0, x1 = 1.0;
  if (!isfinite (y0) || !isfinite (y1))
    y0 = -1.0, y1 = 1.0;
  mmm_plot_view_nice_range (&x0, &x1, pad);
  mmm_plot_view_nice_range (&y0, &y1, pad);
  mmm_plot_view_set_home (view, x0, x1, y0, y1);
}

void
mmm_plot_view_set_window (MmmPlotView *view, double x_min, double x_max, double y_min, double y_max)
{
  if (isfinite (x_min) && isfinite (x_max))
    {
      mmm_plot_view_sanitise_range (&x_min, &x_max);
      mmm_plot_view_clamp_axis (&x_min, &x_max, view->home_x_min, view->home_x_max);
      view->x_min = x_min;
      view->x_max = x_max;
    }
  if (isfinite (y_min) && isfinite (y_max))
    {
      mmm_plot_view_sanitise_range (&y_min, &y_max);
      mmm_plot_view_clamp_axis (&y_min, &y_max, view->home_y_min, view->home_y_max);
      view->y_min = y_min;
      view->y_max = y_max;
    }
}

void
mmm_plot_view_reset (MmmPlotView *view)
{
  view->x_min = view->home_x_min;
  view->x_max = view->home_x_max;
  view->y_min = view->home_y_min;
  view->y_max = view->home_y_max;
}

/* Zooms one axis about the data value c: clamps the new span first so that c stays fixed. */
static void
mmm_plot_view_zoom_axis (double *lo, double *hi, double c, double factor, double home_lo,
                         double home_hi)
{
  if (!isfinite (factor) || factor <= 0.0 || factor == 1.0 || !isfinite (c))
    return;
  double span = *hi - *lo;
  double home_span = home_hi - home_lo;
  double mid = 0.5 * (*lo + *hi);
  double min_span = fmax (home_span / MMM_PLOT_VIEW_MAX_ZOOM,
                          MMM_PLOT_VIEW_MIN_RELATIVE_SPAN * fmax (1.0, fabs (mid)));
  double new_span
      = mmm_plot_view_clamp (span / factor, min_span, home_span * MMM_PLOT_VIEW_MAX_ZOOM_OUT);
  double ratio = new_span / span;
  double new_lo = c - (c - *lo) * ratio;
  double new_hi = new_lo + new_span;
  mmm_plot_view_clamp_axis (&new_lo, &new_hi, home_lo, home_hi);
  *lo = new_lo;
  *hi = new_hi;
}

void
mmm_plot_view_zoom (MmmPlotView *view, double px, double py, double factor_x, double factor_y)
{
  /* A pointer without a position cannot anchor a zoom on either axis. */
  if (!isfinite (px) || !isfinite (py))
    return;
  double x, y;
  mmm_plot_view_to_data (view, px, py, &x, &y);
  mmm_plot_view_zoom_axis (&view->x_min, &view->x_max, x, factor_x, view->home_x_min,
                           view->home_x_max);
  mmm_plot_view_zoom_axis (&view->y_min, &view->y_max, y, factor_y, view->home_y_min,
                           view->home_y_max);
}

void
mmm_plot_view_pan (MmmPlotView *view, double dx_px, double dy_px)
{
  if (!isfinite (dx_px) || !isfinite (dy_px))
    return;
  double dx = -dx_px * (view->x_max - view->x_min) / view->area.width;
  double dy = dy_px * (view->y_max - view->y_min) / view->area.height;
  mmm_plot_view_set_window (view, view->x_min + dx, view->x_max + dx, view->y_min + dy,
                            view->y_max + dy);
}

void
mmm_plot_view_to_pixel (const MmmPlotView *view, double x, double y, double *px, double *py)
{
  *px = view->area.x + (x - view->x_min) / (view->x_max - view->x_min) * view->area.width;
  *py = view->area.y + (view->y_max - y) / (view->y_max - view->y_min) * view->area.height;
}

void
mmm_plot_view_to_data (const MmmPlotView *view, double px, double py, double *x, double *y)
{
  *x = view->x_min + (px - view->area.x) / view->area.width * (view->x_max - view->x_min);
  *y = view->y_max - (py - view->area.y) / view->area.height * (view->y_max - view->y_min);
}

bool
mmm_plot_view_contains (const MmmPlotView *view, double px, double py)
{
  return px >= view->area.x && px <= view->area.x + view->area.width && py >= view->area.y
         && py <= view->area.y + view->area.height;
}
