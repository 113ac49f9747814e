/* mmm-cli bench, solver part: the seed tool's default grid and a fine grid on
 * the bundled car, timed on the calling thread, and the fine grid on two
 * threads (mmm-parallel.h). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "mmm-parallel.h"
#include "mmm-cli.h"
#include "mmm-data-path.h"
#include "mmm-grid.h"
#include "mmm-setup-yaml.h"
#include "mmm-solver.h"
#include "mmm-vehicle-model.h"

#define MMM_BENCH_DEG (M_PI / 180.0)

static double
mmm_cli_bench_now (void)
{
  struct timespec ts;
  clock_gettime (CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

/* A FSAE car in C for when the bundled setup cannot be read, on the bundled
 * tyre. */
static MmmStatus
mmm_cli_bench_car (MmmSetup *setup, MmmError *error)
{
  char path[4096];
  mmm_setup_init (setup);
  MmmCarParams *c = &setup->car;
  MmmStatus status = mmm_tir_load_file (
      mmm_data_path ("tyres/fsae-10in-slick.tir", path, sizeof path), &c->tyre_front.tir, error);
  if (status != MMM_OK)
    return status;
  snprintf (setup->name, sizeof setup->name, "FSAE car built in C");
  c->mass_kg = 280;
  c->front_weight_fraction = 0.47;
  c->cg_height_m = 0.30;
  c->yaw_inertia_kgm2 = 110;
  c->wheelbase_m = 1.55;
  c->track_front_m = 1.22;
  c->track_rear_m = 1.18;
  c->unsprung_mass_front_kg = c->unsprung_mass_rear_kg = 16;
  c->unsprung_cg_height_front_m = c->unsprung_cg_height_rear_m = 0.23;
  c->roll_centre_height_front_m = 0.03;
  c->roll_centre_height_rear_m = 0.05;
  c->roll_stiffness_front_nm_per_rad = 400 / MMM_BENCH_DEG;
  c->roll_stiffness_rear_nm_per_rad = 350 / MMM_BENCH_DEG;
  c->steer_left_c1 = c->steer_right_c1 = 0.22;
  c->steer_left_c2 = 0.0004;
  c->steer_right_c2 = -0.0004;
  c->static_camber_front_rad = -1.5 * MMM_BENCH_DEG;
  c->static_camber_rear_rad = -1.0 * MMM_BENCH_DEG;
  c->roll_camber_front_c1 = -0.7;
  c->roll_camber_rear_c1 = -0.6;
  c->kpi_front_c0_deg = 6;
  c->caster_front_c0_deg = 5;
  c->downforce_cla_m2 = 2.5;
  c->aero_balance_front = 0.45;
  c->tyre_front.model = MMM_TYRE_MODEL_MF61;
  c->tyre_front.friction_scale = 0.65;
  c->tyre_front.mirror = MMM_TYRE_MIRROR_AUTO;
  c->tyre_rear = c->tyre_front;
  return MMM_OK;
}

/* Best of `repeats` runs of one grid on n_threads threads (1: mmm_grid_run
 * on the calling thread). */
static int
mmm_cli_bench_grid (FILE *out, const char *label, const MmmSolver *solver, const MmmSimulation *sim,
                    int repeats, int n_threads)
{
  double best = INFINITY;
  MmmGrid *grid = NULL;
  for (int r = 0; r < repeats; r++)
    {
      MmmError error;
      mmm_grid_free (grid);
      grid = NULL;
      double t0 = mmm_cli_bench_now ();
      if (mmm_parallel_grid_run (solver, sim, NULL, n_threads, &grid, &error) != MMM_OK)
        {
          char buf[2048];
          fprintf (out, "  %s: %s\n", label, mmm_error_format (&error, buf, sizeof buf));
          return 1;
        }
      best = fmin (best, mmm_cli_bench_now () - t0);
    }
  long n = (long)grid->n_delta * grid->n_beta;
  int unconverged = 0, bracketed = 0;
  for (long i = 0; i < n; i++)
    {
      unconverged += !grid->points[i].converged;
      bracketed += (grid->points[i].flags & MMM_POINT_BRACKETED) != 0;
    }
  double per_point = (double)grid->total_iterations / n;
  fprintf (out,
           "  %-28s %6ld points  %8.2f ms  %9.0f points/s  %5.2f iterations/point  "
           "%5.2f tyre evaluations/point  (%d not converged, %d bracketed)\n",
           label, n, 1e3 * best, n / best, per_point, per_point * grid->n_wheels, unconverged,
           bracketed);
  mmm_grid_free (grid);
  return 0;
}

int
mmm_cli_bench_solver (FILE *out)
{
  MmmSetup setup;
  MmmError error;
  char path[4096];
  mmm_data_path ("setups/fsae.yaml", path, sizeof path);
  if (mmm_setup_load_file (path, &setup, &error) != MMM_OK)
    {
      if (mmm_cli_bench_car (&setup, &error) != MMM_OK)
        {
          char buf[2048];
          fprintf (out, "solver benchmark: no car to run (%s)\n",
                   mmm_error_format (&error, buf, sizeof buf));
          return 1;
        }
    }
  MmmVehicleModel *model = malloc (sizeof *model);
  if (model == NULL)
    return 1;
  MmmSolver solver;
  int status = 1;
  if (mmm_vehicle_model_init (model, &setup, &error) != MMM_OK
      || mmm_solver_init (&solver, model, &setup.simulation, NULL, &error) != MMM_OK)
    {
      char buf[2048];
      fprintf (out, "solver benchmark: %s\n", mmm_error_format (&error, buf, sizeof buf));
      goto out;
    }
  fprintf (out, "solver (%s, %.0f km/h, tolerance %g m/s², one thread unless stated):\n",
           setup.name, setup.simulation.speed_mps * 3.6, setup.simulation.tolerance_mps2);
  MmmSimulation sim = setup.simulation;
  sim.delta_min_deg = -80, sim.delta_step_deg = 5, sim.delta_max_deg = 80;
  sim.beta_min_deg = -6, sim.beta_step_deg = 0.5, sim.beta_max_deg = 6;
  status = mmm_cli_bench_grid (out, "seed grid 5° x 0.5°", &solver, &sim, 20, 1);
  sim.delta_step_deg = 1;
  sim.beta_step_deg = 0.1;
  status |= mmm_cli_bench_grid (out, "fine grid 1° x 0.1°", &solver, &sim, 3, 1);
  /* The same grid on 2 threads (mmm-cli run --threads): lines are handed out
   * one at a time, so the speed-up shows what the iso-δ split gives. */
  status |= mmm_cli_bench_grid (out, "fine grid, 2 threads", &solver, &sim, 3, 2);
out:
  free (model);
  mmm_setup_clear (&setup);
  return status;
}
