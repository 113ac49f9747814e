/* The view: data↔pixel round trips, zoom about a fixed point, pan, reset, clamping, and the
 * nice tick steps autoscale rounds to. */
#include "mmm-test.h"

#include "mmm-plot.h"

static void
test_nice_step (void)
{
  MMM_CHECK_CLOSE (mmm_plot_nice_step (10.0, 10), 1.0, 1e-12, 0.0);
  MMM_CHECK_CLOSE (mmm_plot_nice_step (10.0, 5), 2.0, 1e-12, 0.0);
  MMM_CHECK_CLOSE (mmm_plot_nice_step (10.0, 4), 2.5, 1e-12, 0.0);
  MMM_CHECK_CLOSE (mmm_plot_nice_step (10.0, 3), 5.0, 1e-12, 0.0);
  MMM_CHECK_CLOSE (mmm_plot_nice_step (0.037, 8), 0.005, 1e-12, 0.0);
  MMM_CHECK_CLOSE (mmm_plot_nice_step (12000.0, 6), 2000.0, 1e-12, 0.0);
  MMM_CHECK (mmm_plot_nice_step (NAN, 5) == 1.0);
  MMM_CHECK (mmm_plot_nice_step (-3.0, 5) == 1.0);
  MMM_CHECK (mmm_plot_nice_step (0.0, 5) == 1.0);
  /* A narrow axis still gets three ticks: 2.5 over [-1.4, 1.4] would give only 0. */
  MMM_CHECK (mmm_plot_tick_count (-1.4, 1.4, mmm_plot_nice_step_min (-1.4, 1.4, 2, 3)) >= 3);
  MMM_CHECK (mmm_plot_tick_count (-80, 80, mmm_plot_nice_step_min (-80, 80, 2, 3)) >= 3);
  /* Every step is {1, 2, 2.5, 5} × 10^k. */
  for (double span = 1e-4; span < 1e6; span *= 1.37)
    for (int target = 1; target < 20; target += 3)
      {
        double step = mmm_plot_nice_step (span, target);
        double m = step / pow (10.0, floor (log10 (step) + 1e-12));
        bool nice = fabs (m - 1) < 1e-9 || fabs (m - 2) < 1e-9 || fabs (m - 2.5) < 1e-9
                    || fabs (m - 5) < 1e-9 || fabs (m - 10) < 1e-9;
        MMM_CHECK_MSG (nice, "span %g target %d step %g", span, target, step);
        MMM_CHECK_MSG (span / step <= target * (1 + 1e-9), "span %g target %d step %g", span,
                       target, step);
      }
}

static MmmPlotView
test_view (void)
{
  MmmPlotView v;
  mmm_plot_view_init (&v);
  mmm_plot_view_set_area (&v, (MmmPlotRect){ 80.0, 60.0, 1000.0, 600.0 });
  mmm_plot_view_set_home (&v, -2.0, 2.0, -3000.0, 3000.0);
  return v;
}

static void
test_round_trip (void)
{
  MmmPlotView v = test_view ();
  double px, py, x, y;
  mmm_plot_view_to_pixel (&v, -2.0, 3000.0, &px, &py);
  MMM_CHECK_CLOSE (px, 80.0, 0, 1e-9);
  MMM_CHECK_CLOSE (py, 60.0, 0, 1e-9);
  mmm_plot_view_to_pixel (&v, 2.0, -3000.0, &px, &py);
  MMM_CHECK_CLOSE (px, 1080.0, 0, 1e-9);
  MMM_CHECK_CLOSE (py, 660.0, 0, 1e-9);
  mmm_plot_view_to_pixel (&v, 0.0, 0.0, &px, &py);
  MMM_CHECK_CLOSE (px, 580.0, 0, 1e-9);
  MMM_CHECK_CLOSE (py, 360.0, 0, 1e-9);
  for (double dx = -2.5; dx <= 2.5; dx += 0.37)
    for (double dy = -3500.0; dy <= 3500.0; dy += 777.0)
      {
        mmm_plot_view_to_pixel (&v, dx, dy, &px, &py);
        mmm_plot_view_to_data (&v, px, py, &x, &y);
        MMM_CHECK_CLOSE (x, dx, 1e-12, 1e-12);
        MMM_CHECK_CLOSE (y, dy, 1e-12, 1e-9);
      }
  MMM_CHECK (mmm_plot_view_contains (&v, 80.0, 60.0));
  MMM_CHECK (mmm_plot_view_contains (&v, 1080.0, 660.0));
  MMM_CHECK (!mmm_plot_view_contains (&v, 79.0, 100.0));
  MMM_CHECK (!mmm_plot_view_contains (&v, 100.0, 661.0));
}

static void
test_zoom_pan_reset (void)
{
  MmmPlotView v = test_view ();
  /* The data under the pointer stays under the pointer, zooming in and out. */
  double px = 300.0, py = 500.0, x0, y0, x1, y1;
  mmm_plot_view_to_data (&v, px, py, &x0, &y0);
  mmm_plot_view_zoom (&v, px, py, 2.0, 2.0);
  MMM_CHECK_CLOSE (v.x_max - v.x_min, 2.0, 1e-12, 0);
  MMM_CHECK_CLOSE (v.y_max - v.y_min, 3000.0, 1e-12, 0);
  mmm_plot_view_to_data (&v, px, py, &x1, &y1);
  MMM_CHECK_CLOSE (x1, x0, 1e-12, 1e-12);
  MMM_CHECK_CLOSE (y1, y0, 1e-12, 1e-9);
  mmm_plot_view_zoom (&v, 900.0, 100.0, 0.25, 1.0);
  MMM_CHECK_CLOSE (v.x_max - v.x_min, 8.0, 1e-12, 0);
  MMM_CHECK_CLOSE (v.y_max - v.y_min, 3000.0, 1e-12, 0);

  /* Pan: content follows the pointer, so the point under (px, py) moves by the drag. */
  v = test_view ();
  mmm_plot_view_to_data (&v, 500.0, 300.0, &x0, &y0);
  mmm_plot_view_pan (&v, 100.0, -50.0);
  double qx, qy;
  mmm_plot_view_to_pixel (&v, x0, y0, &qx, &qy);
  MMM_CHECK_CLOSE (qx, 600.0, 0, 1e-9);
  MMM_CHECK_CLOSE (qy, 250.0, 0, 1e-9);
  MMM_CHECK_CLOSE (v.x_max - v.x_min, 4.0, 1e-12, 0);

  mmm_plot_view_reset (&v);
  MMM_CHECK (v.x_min == -2.0 && v.x_max == 2.0 && v.y_min == -3000.0 && v.y_max == 3000.0);
}

static void
test_clamping (void)
{
  MmmPlotView v = test_view ();
  /* Zooming in for ever stops at MAX_ZOOM, and the window stays ordered and finite. */
  for (int i = 0; i < 200; i++)
    mmm_plot_view_zoom (&v, 123.0, 456.0, 3.0, 3.0);
  MMM_CHECK_CLOSE (v.x_max - v.x_min, 4.0 / MMM_PLOT_VIEW_MAX_ZOOM, 1e-9, 0);
  MMM_CHECK_CLOSE (v.y_max - v.y_min, 6000.0 / MMM_PLOT_VIEW_MAX_ZOOM, 1e-9, 0);
  MMM_CHECK (v.x_min < v.x_max && v.y_min < v.y_max);
  for (int i = 0; i < 200; i++)
    mmm_plot_view_zoom (&v, 700.0, 200.0, 0.2, 0.2);
  MMM_CHECK_CLOSE (v.x_max - v.x_min, 4.0 * MMM_PLOT_VIEW_MAX_ZOOM_OUT, 1e-9, 0);
  MMM_CHECK (isfinite (v.x_min) && isfinite (v.y_max));

  /* Panning for ever stops with the centre MAX_PAN home spans beyond the home window. */
  v = test_view ();
  for (int i = 0; i < 10000; i++)
    mmm_plot_view_pan (&v, -1000.0, 600.0);
  MMM_CHECK_CLOSE (0.5 * (v.x_min + v.x_max), 2.0 + MMM_PLOT_VIEW_MAX_PAN * 4.0, 1e-9, 0);
  /* Dragging down moves the content down: the window climbs. */
  MMM_CHECK_CLOSE (0.5 * (v.y_min + v.y_max), 3000.0 + MMM_PLOT_VIEW_MAX_PAN * 6000.0, 1e-9, 0);
  MMM_CHECK_CLOSE (v.x_max - v.x_min, 4.0, 1e-9, 0);

  /* Garbage in: nothing changes, nothing becomes NaN. */
  v = test_view ();
  MmmPlotView before = v;
  mmm_plot_view_zoom (&v, NAN, 100.0, 2.0, 2.0);
  mmm_plot_view_zoom (&v, 100.0, 100.0, 0.0, -1.0);
  mmm_plot_view_zoom (&v, 100.0, 100.0, INFINITY, NAN);
  mmm_plot_view_pan (&v, NAN, 3.0);
  mmm_plot_view_set_window (&v, NAN, 1.0, 2.0, INFINITY);
  MMM_CHECK (v.x_min == before.x_min && v.x_max == before.x_max);
  MMM_CHECK (v.y_min == before.y_min && v.y_max == before.y_max);

  /* Inverted and empty windows are put right. */
  mmm_plot_view_set_window (&v, 1.0, -1.0, 500.0, 500.0);
  MMM_CHECK (v.x_min == -1.0 && v.x_max == 1.0);
  MMM_CHECK (v.y_min < 500.0 && v.y_max > 500.0);
  mmm_plot_view_set_home (&v, 3.0, 3.0, 0.0, 0.0);
  MMM_CHECK (v.home_x_min < 3.0 && v.home_x_max > 3.0);
  MMM_CHECK (v.home_y_min < 0.0 && v.home_y_max > 0.0);

  /* A degenerate area becomes 1 × 1, never 0 (no division by zero). */
  mmm_plot_view_set_area (&v, (MmmPlotRect){ 0, 0, 0, -5 });
  MMM_CHECK (v.area.width == 1.0 && v.area.height == 1.0);
  double px, py;
  mmm_plot_view_to_pixel (&v, 3.0, 0.0, &px, &py);
  MMM_CHECK (isfinite (px) && isfinite (py));
}

static void
test_autoscale (void)
{
  MmmPlotView v;
  mmm_plot_view_init (&v);
  mmm_plot_view_autoscale (&v, -1.63, 1.58, -2410.0, 3120.0, 0.0);
  /* Rounded outwards to a nice step (the data inside, less than a step of white around). */
  MMM_CHECK (v.x_min <= -1.63 && v.x_min > -1.63 - 0.25);
  MMM_CHECK (v.x_max >= 1.58 && v.x_max < 1.58 + 0.25);
  MMM_CHECK (v.y_min <= -2410.0 && v.y_max >= 3120.0);
  double step = mmm_plot_nice_step (v.x_max - v.x_min, 16);
  MMM_CHECK_CLOSE (v.x_min / step, round (v.x_min / step), 0, 1e-9);
  MMM_CHECK (v.x_min == v.home_x_min && v.y_max == v.home_y_max);
  /* No data: a unit window, not NaN. */
  mmm_plot_view_autoscale (&v, NAN, NAN, INFINITY, -INFINITY, 0.03);
  MMM_CHECK (v.x_min < 0.0 && v.x_max > 0.0 && isfinite (v.y_min) && v.y_min < v.y_max);
  /* One point: a small window around it. */
  mmm_plot_view_autoscale (&v, 0.5, 0.5, 100.0, 100.0, 0.03);
  MMM_CHECK (v.x_min < 0.5 && v.x_max > 0.5 && v.y_min < 100.0 && v.y_max > 100.0);
}

int
main (void)
{
  test_nice_step ();
  test_round_trip ();
  test_zoom_pan_reset ();
  test_clamping ();
  test_autoscale ();
  return mmm_test_finish ();
}
