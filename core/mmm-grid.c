/* The (δ, β) grid run. */
#include "mmm-grid.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int
mmm_grid_axis_count (double min, double step, double max)
{
  if (!(step > 0) || !(max >= min) || !isfinite (min) || !isfinite (max))
    return 0;
  /* Slack so that -6:0.5:6 has 25 nodes despite rounding. */
  double n = floor ((max - min) / step + 1e-9) + 1;
  if (n > 1e7)
    return 0;
  return (int)n;
}

MmmGrid *
mmm_grid_new (int n_delta, int n_beta)
{
  if (n_delta < 1 || n_beta < 1)
    return NULL;
  MmmGrid *grid = calloc (1, sizeof *grid);
  if (grid == NULL)
    return NULL;
  grid->n_delta = n_delta;
  grid->n_beta = n_beta;
  grid->delta_deg = calloc ((size_t)n_delta, sizeof *grid->delta_deg);
  grid->beta_deg = calloc ((size_t)n_beta, sizeof *grid->beta_deg);
  grid->points = calloc ((size_t)n_delta * (size_t)n_beta, sizeof *grid->points);
  if (grid->delta_deg == NULL || grid->beta_deg == NULL || grid->points == NULL)
    {
      mmm_grid_free (grid);
      return NULL;
    }
  return grid;
}

void
mmm_grid_free (MmmGrid *grid)
{
  if (grid == NULL)
    return;
  free (grid->delta_deg);
  free (grid->beta_deg);
  free (grid->points);
  free (grid);
}

/* Linear extrapolation along the line from the last two converged points. */
static void
mmm_grid_line_guess (const MmmPoint *prev, const MmmPoint *prev2, const MmmSolveGuess *last,
                     double beta_deg, MmmSolveGuess *guess)
{
  *guess = *last;
  if (prev == NULL || !prev->converged)
    {
      guess->ay_mps2 = 0;
      guess->have_slope = false;
      return;
    }
  guess->ay_mps2 = prev->ay_mps2;
  if (prev2 != NULL && prev2->converged && prev2->beta_deg != prev->beta_deg)
    guess->ay_mps2 += (prev->ay_mps2 - prev2->ay_mps2) * (beta_deg - prev->beta_deg)
                      / (prev->beta_deg - prev2->beta_deg);
}

void
mmm_grid_solve_line (const MmmSolver *solver, MmmGrid *grid, int j)
{
  int nb = grid->n_beta;
  MmmPoint *line = &grid->points[(long)j * nb];
  double delta = grid->delta_deg[j];

  /* Start where the car is most benign, β nearest 0, and walk outwards. */
  int k0 = 0;
  for (int k = 1; k < nb; k++)
    if (fabs (grid->beta_deg[k]) < fabs (grid->beta_deg[k0]))
      k0 = k;
  MmmSolveGuess guess = { 0 }, next;
  mmm_solver_solve (solver, delta, grid->beta_deg[k0], &guess, &line[k0], &next);
  MmmSolveGuess start = next;
  for (int k = k0 + 1; k < nb; k++)
    {
      mmm_grid_line_guess (&line[k - 1], k - 2 >= k0 ? &line[k - 2] : NULL, &next,
                           grid->beta_deg[k], &guess);
      mmm_solver_solve (solver, delta, grid->beta_deg[k], &guess, &line[k], &next);
    }
  next = start;
  for (int k = k0 - 1; k >= 0; k--)
    {
      mmm_grid_line_guess (&line[k + 1], k + 2 <= k0 ? &line[k + 2] : NULL, &next,
                           grid->beta_deg[k], &guess);
      mmm_solver_solve (solver, delta, grid->beta_deg[k], &guess, &line[k], &next);
    }
}

MmmStatus
mmm_grid_prepare (const MmmSolver *solver, const MmmSimulation *sim, MmmGrid **out, MmmError *error)
{
  *out = NULL;
  int nd = mmm_grid_axis_count (sim->delta_min_deg, sim->delta_step_deg, sim->delta_max_deg);
  int nb = mmm_grid_axis_count (sim->beta_min_deg, sim->beta_step_deg, sim->beta_max_deg);
  if (nd == 0)
    return mmm_error_set (error, MMM_ERROR_RANGE, NULL, 0, 0, "delta",
                          "the steer range needs min <= max and a positive step");
  if (nb == 0)
    return mmm_error_set (error, MMM_ERROR_RANGE, NULL, 0, 0, "beta",
                          "the body-slip range needs min <= max and a positive step");
  if (!(sim->beta_min_deg > -90 && sim->beta_max_deg < 90))
    return mmm_error_set (error, MMM_ERROR_RANGE, NULL, 0, 0, "beta",
                          "body slip must stay within ±90°");
  MmmGrid *grid = mmm_grid_new (nd, nb);
  if (grid == NULL)
    return mmm_error_set (error, MMM_ERROR_NOMEM, NULL, 0, 0, NULL, "out of memory for the grid");
  for (int j = 0; j < nd; j++)
    grid->delta_deg[j] = sim->delta_min_deg + j * sim->delta_step_deg;
  for (int k = 0; k < nb; k++)
    grid->beta_deg[k] = sim->beta_min_deg + k * sim->beta_step_deg;
  const MmmVehicleModel *model = solver->model;
  grid->delta_step_deg = sim->delta_step_deg;
  grid->beta_step_deg = sim->beta_step_deg;
  grid->n_wheels = model->n_wheels;
  for (int i = 0; i < model->n_wheels; i++)
    memcpy (grid->wheel_names[i], model->wheels[i].name, sizeof grid->wheel_names[i]);
  grid->speed_mps = solver->speed_mps;
  grid->mass_kg = model->mass_kg;
  grid->wheelbase_m = model->wheelbase_m;
  grid->yaw_inertia_kgm2 = model->yaw_inertia_kgm2;
  grid->tolerance_mps2 = solver->tolerance_mps2;
  *out = grid;
  return MMM_OK;
}

MmmStatus
mmm_grid_run (const MmmSolver *solver, const MmmSimulation *sim, const MmmRunOptions *options,
              MmmGrid **out, MmmError *error)
{
  *out = NULL;
  MmmGrid *grid = NULL;
  MmmStatus status = mmm_grid_prepare (solver, sim, &grid, error);
  if (status != MMM_OK)
    return status;
  MmmProgressFunc progress = options != NULL ? options->progress : NULL;
  void *data = options != NULL ? options->progress_data : NULL;
  for (int j = 0; j < grid->n_delta; j++)
    {
      mmm_grid_solve_line (solver, grid, j);
      if (progress != NULL && !progress ((double)(j + 1) / grid->n_delta, data))
        {
          mmm_grid_free (grid);
          return mmm_error_set (error, MMM_ERROR_CANCELLED, NULL, 0, 0, NULL, "cancelled");
        }
    }
  mmm_grid_finish (grid);
  *out = grid;
  return MMM_OK;
}

void
mmm_grid_finish (MmmGrid *grid)
{
  long total = 0;
  for (long i = 0; i < (long)grid->n_delta * grid->n_beta; i++)
    total += grid->points[i].iterations;
  grid->total_iterations = total;
}
