/* Benchmark of the N–Ay renderer. */
#include "mmm-plot-bench.h"

#include <cairo.h>
#include <time.h>

#include "mmm-plot-mmd.h"
#include "mmm-plot-synth.h"

static double
mmm_plot_bench_now_ms (void)
{
  struct timespec ts;
  clock_gettime (CLOCK_MONOTONIC, &ts);
  return ts.tv_sec * 1e3 + ts.tv_nsec * 1e-6;
}

double
mmm_plot_bench_mmd_ms (int n_delta, int n_beta)
{
  MmmPlotSynth synth;
  if (!mmm_plot_synth_init (&synth, n_delta, n_beta, 100.0 / 3.6, 1.0))
    return -1.0;
  cairo_surface_t *surface = cairo_image_surface_create (CAIRO_FORMAT_ARGB32, 1280, 800);
  if (cairo_surface_status (surface) != CAIRO_STATUS_SUCCESS)
    {
      cairo_surface_destroy (surface);
      mmm_plot_synth_clear (&synth);
      return -1.0;
    }
  MmmPlotDiagram d = { .runs = &synth.run, .n_runs = 1 };
  MmmPlotView view;
  mmm_plot_view_init (&view);
  mmm_plot_mmd_autoscale (&d, &view);
  cairo_t *cr = cairo_create (surface);
  /* The first draw loads fonts and glyph caches, which a widget pays once. */
  mmm_plot_draw_mmd (&d, &view, NULL, cr, 1280, 800);
  int runs = 5;
  double t0 = mmm_plot_bench_now_ms ();
  for (int i = 0; i < runs; i++)
    mmm_plot_draw_mmd (&d, &view, NULL, cr, 1280, 800);
  cairo_surface_flush (surface);
  double ms = (mmm_plot_bench_now_ms () - t0) / runs;
  cairo_destroy (cr);
  cairo_surface_destroy (surface);
  mmm_plot_synth_clear (&synth);
  return ms;
}
