/* mmm-cli bench, plot part: the time to draw the N–Ay diagram of a real run of the bundled car
 * (default and fine grid), solved once, then drawn into a 1280 × 800 image surface as an export
 * or a widget's full redraw does. */
#include <cairo.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "mmm-adapt-plot.h"
#include "mmm-cli.h"
#include "mmm-data-path.h"
#include "mmm-plot.h"
#include "mmm-run.h"
#include "mmm-setup-yaml.h"

#define MMM_BENCH_PLOT_WIDTH 1280
#define MMM_BENCH_PLOT_HEIGHT 800

static double
mmm_cli_bench_plot_now (void)
{
  struct timespec ts;
  clock_gettime (CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* Mean ms per full draw (frame, data, overlay) over repeats draws after a warm-up one, which
 * pays for font loading and caches. Negative when the surface cannot be made. */
static double
mmm_cli_bench_plot_draw_ms (const MmmPlotRun *run, int repeats)
{
  cairo_surface_t *surface = cairo_image_surface_create (CAIRO_FORMAT_ARGB32, MMM_BENCH_PLOT_WIDTH,
                                                         MMM_BENCH_PLOT_HEIGHT);
  if (cairo_surface_status (surface) != CAIRO_STATUS_SUCCESS)
    {
      cairo_surface_destroy (surface);
      return -1;
    }
  cairo_t *cr = cairo_create (surface);
  MmmPlotDiagram d = { run, 1, NULL, NULL };
  MmmPlotView view;
  mmm_plot_view_init (&view);
  mmm_plot_mmd_autoscale (&d, &view);
  mmm_plot_draw_mmd (&d, &view, NULL, cr, MMM_BENCH_PLOT_WIDTH, MMM_BENCH_PLOT_HEIGHT);
  cairo_surface_flush (surface);
  double t0 = mmm_cli_bench_plot_now ();
  for (int i = 0; i < repeats; i++)
    mmm_plot_draw_mmd (&d, &view, NULL, cr, MMM_BENCH_PLOT_WIDTH, MMM_BENCH_PLOT_HEIGHT);
  /* Cairo may defer rasterising until the surface is read. */
  cairo_surface_flush (surface);
  double ms = 1e3 * (mmm_cli_bench_plot_now () - t0) / repeats;
  cairo_destroy (cr);
  cairo_surface_destroy (surface);
  return ms;
}

/* Solves setup on a δ_step × β_step grid and times its draw. */
static int
mmm_cli_bench_plot_run (FILE *out, const char *label, const MmmSetup *base, double delta_step_deg,
                        double beta_step_deg, int repeats)
{
  MmmSetup *setup = malloc (sizeof *setup);
  MmmRunResult *result = calloc (1, sizeof *result);
  MmmError error;
  mmm_error_clear (&error);
  int status = 1;
  if (setup == NULL || result == NULL || mmm_setup_copy (setup, base) != MMM_OK)
    {
      fprintf (out, "  %s: out of memory\n", label);
      free (setup);
      free (result);
      return 1;
    }
  MmmSimulation *sim = &setup->simulation;
  sim->delta_min_deg = -80, sim->delta_step_deg = delta_step_deg, sim->delta_max_deg = 80;
  sim->beta_min_deg = -6, sim->beta_step_deg = beta_step_deg, sim->beta_max_deg = 6;
  MmmPlotRun run;
  if (mmm_run_setup (setup, NULL, result, &error) != MMM_OK
      || mmm_plot_run_from_results (result->grid, result->line, &result->kpis, NULL, setup->name,
                                    &run, &error)
             != MMM_OK)
    {
      char buf[2048];
      fprintf (out, "  %s: %s\n", label, mmm_error_format (&error, buf, sizeof buf));
    }
  else
    {
      double ms = mmm_cli_bench_plot_draw_ms (&run, repeats);
      if (ms >= 0)
        {
          char grid[64];
          snprintf (grid, sizeof grid, "%s %d x %d", label, run.n_delta, run.n_beta);
          fprintf (out, "  %-28s %6ld points  %8.2f ms per draw  (%s, %d draws)\n", grid,
                   (long)run.n_delta * run.n_beta, ms, setup->name, repeats);
          status = 0;
        }
      else
        fprintf (out, "  %s: no image surface\n", label);
      mmm_plot_run_free_results (&run);
    }
  mmm_run_result_clear (result);
  mmm_setup_clear (setup);
  free (result);
  free (setup);
  return status;
}

int
mmm_cli_bench_plot (FILE *out)
{
  fprintf (out, "plot (N-Ay diagram, full draw into a %d x %d image surface, one thread):\n",
           MMM_BENCH_PLOT_WIDTH, MMM_BENCH_PLOT_HEIGHT);
  char path[4096];
  mmm_data_path ("setups/fsae.yaml", path, sizeof path);
  MmmSetup *setup = malloc (sizeof *setup);
  MmmError error;
  int status = 0;
  if (setup != NULL && mmm_setup_load_file (path, setup, &error) == MMM_OK)
    {
      status |= mmm_cli_bench_plot_run (out, "seed grid", setup, 5, 0.5, 20);
      status |= mmm_cli_bench_plot_run (out, "fine grid", setup, 1, 0.1, 10);
      mmm_setup_clear (setup);
    }
  else if (setup != NULL)
    {
      char buf[2048];
      fprintf (out, "  bundled car: %s\n", mmm_error_format (&error, buf, sizeof buf));
    }
  free (setup);
  /* The synthetic grid needs no setup: a figure even when the data folder is missing. */
  double synth = mmm_plot_bench_mmd_ms (161, 121);
  if (synth >= 0)
    fprintf (out, "  %-28s %6d points  %8.2f ms per draw  (synthetic run)\n", "fine grid 161 x 121",
             161 * 121, synth);
  else
    status = 1;
  return status;
}
