/* mmm-parallel.h: a grid solved on several threads is bit for bit the serial
 * mmm_grid_run's (every byte of every point, and the totals), whatever the
 * thread count; progress is reported on the calling thread only, ends at 1
 * and never goes back; a progress callback asking to stop cancels the run
 * with no grid and no leak. The bundled FSAE car (MF6.1) when its files are
 * found, else the linear test car. */
#include "mmm-test.h"
#include "core/mmm-test-cars.h"

#include <pthread.h>
#include <string.h>

#include "mmm-parallel.h"
#include "mmm-grid.h"
#include "mmm-setup-yaml.h"
#include "mmm-solver.h"
#include "mmm-vehicle-model.h"

typedef struct
{
  pthread_t caller;
  int calls;
  int stop_at; /* return false on this call (0: never) */
  double last;
  bool off_thread;
  bool backwards;
} MmmTestProgress;

static bool
mmm_test_progress_cb (double fraction, void *user_data)
{
  MmmTestProgress *p = user_data;
  p->calls++;
  if (!pthread_equal (pthread_self (), p->caller))
    p->off_thread = true;
  if (fraction < p->last || fraction > 1)
    p->backwards = true;
  p->last = fraction;
  return p->stop_at == 0 || p->calls < p->stop_at;
}

static bool
mmm_test_grids_equal (const MmmGrid *a, const MmmGrid *b)
{
  if (a->n_delta != b->n_delta || a->n_beta != b->n_beta
      || a->total_iterations != b->total_iterations || a->n_wheels != b->n_wheels)
    return false;
  long n = (long)a->n_delta * a->n_beta;
  /* Every point is memset before it is filled (mmm_solver_solve), so whole
   * bytes compare, padding included. */
  return memcmp (a->points, b->points, (size_t)n * sizeof *a->points) == 0
         && memcmp (a->delta_deg, b->delta_deg, (size_t)a->n_delta * sizeof (double)) == 0
         && memcmp (a->beta_deg, b->beta_deg, (size_t)a->n_beta * sizeof (double)) == 0;
}

int
main (void)
{
  MmmSetup setup;
  MmmError error;
  char path[4096];
  const char *datadir = getenv ("MMM_DATADIR");
  snprintf (path, sizeof path, "%s/setups/fsae.yaml", datadir != NULL ? datadir : "data");
  if (mmm_setup_load_file (path, &setup, &error) != MMM_OK)
    {
      printf ("%s not readable (%s): the linear test car\n", path, error.message);
      mmm_test_car_linear (&setup);
      setup.simulation.delta_min_deg = -2;
      setup.simulation.delta_step_deg = 0.25;
      setup.simulation.delta_max_deg = 2;
    }
  MmmSimulation *sim = &setup.simulation;
  MmmVehicleModel *model = malloc (sizeof *model);
  MMM_CHECK (model != NULL);
  if (model == NULL)
    return mmm_test_finish ();
  MmmSolver solver;
  MMM_CHECK (mmm_vehicle_model_init (model, &setup, &error) == MMM_OK);
  MMM_CHECK (mmm_solver_init (&solver, model, sim, NULL, &error) == MMM_OK);

  MmmGrid *serial = NULL;
  MMM_CHECK (mmm_grid_run (&solver, sim, NULL, &serial, &error) == MMM_OK);
  MMM_CHECK (serial != NULL);
  const int counts[] = { 1, 2, 3, 8, 1000 };
  for (size_t c = 0; serial != NULL && c < sizeof counts / sizeof counts[0]; c++)
    {
      MmmTestProgress progress = { .caller = pthread_self () };
      MmmRunOptions options = { mmm_test_progress_cb, &progress };
      MmmGrid *grid = NULL;
      MMM_CHECK (mmm_parallel_grid_run (&solver, sim, &options, counts[c], &grid, &error)
                 == MMM_OK);
      MMM_CHECK_MSG (grid != NULL && mmm_test_grids_equal (grid, serial),
                     "%d threads: not the serial grid", counts[c]);
      MMM_CHECK (!progress.off_thread && !progress.backwards);
      MMM_CHECK (progress.calls >= 1 && progress.last == 1.0);
      printf ("%d threads: identical, %d progress reports\n", counts[c], progress.calls);
      mmm_grid_free (grid);
    }
  mmm_grid_free (serial);

  /* Cancel on the first and on the second report: no grid, the status and
   * the message say so. */
  for (int stop = 1; stop <= 2; stop++)
    {
      MmmTestProgress progress = { .caller = pthread_self (), .stop_at = stop };
      MmmRunOptions options = { mmm_test_progress_cb, &progress };
      MmmGrid *grid = (MmmGrid *)&progress; /* must be reset */
      MmmStatus status = mmm_parallel_grid_run (&solver, sim, &options, 2, &grid, &error);
      MMM_CHECK (!progress.off_thread);
      /* How many reports a run makes depends on scheduling: on a loaded
       * machine the workers may finish every line before the calling thread
       * wakes, so the first report is also the last. Asking to stop on a
       * report that never comes cannot cancel; one that comes must. */
      if (progress.calls < stop)
        {
          MMM_CHECK (status == MMM_OK && grid != NULL && progress.last == 1.0);
          mmm_grid_free (grid);
        }
      else
        {
          MMM_CHECK (status == MMM_ERROR_CANCELLED);
          MMM_CHECK (grid == NULL && error.status == MMM_ERROR_CANCELLED);
          MMM_CHECK (progress.calls == stop);
        }
    }

  /* Bad ranges are the serial run's errors. */
  MmmSimulation bad = *sim;
  bad.beta_step_deg = 0;
  MmmGrid *grid = (MmmGrid *)&bad;
  MMM_CHECK (mmm_parallel_grid_run (&solver, &bad, NULL, 2, &grid, &error) == MMM_ERROR_RANGE);
  MMM_CHECK (grid == NULL && strcmp (error.field, "beta") == 0);
  MMM_CHECK (mmm_parallel_online_cpus () >= 1);

  free (model);
  mmm_setup_clear (&setup);
  return mmm_test_finish ();
}
