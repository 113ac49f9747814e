/* A run over the (δ, β) grid at one speed (MODEL.md §9, §11): every point of
 * the Milliken Moment Diagram with its car state.
 *
 * A grid returned by mmm_grid_run is immutable; free it with mmm_grid_free.
 * Lines of constant δ are solved independently (each warm-started along β
 * from the point nearest β = 0), so the result does not depend on how many
 * threads solve it: a caller with workers can hand lines to
 * mmm_grid_solve_line itself (the core starts no threads). */
#pragma once

#include <stdbool.h>

#include "mmm-error.h"
#include "mmm-setup.h"
#include "mmm-solver.h"

/* Called from the thread that called the run, after each finished part;
 * fraction in [0, 1]. Return false to stop: the run returns
 * MMM_ERROR_CANCELLED. */
typedef bool (*MmmProgressFunc) (double fraction, void *user_data);

typedef struct
{
  MmmProgressFunc progress; /* may be NULL */
  void *progress_data;      /* passed to progress, borrowed */
} MmmRunOptions;

typedef struct
{
  int n_delta;           /* nodes along δ (steer input) */
  int n_beta;            /* nodes along β */
  double *delta_deg;     /* n_delta values, ascending, owned */
  double *beta_deg;      /* n_beta values, ascending, owned */
  MmmPoint *points;      /* n_delta * n_beta, point (j, k) at j * n_beta + k, owned */
  double delta_step_deg; /* the grid's steps as requested */
  double beta_step_deg;
  int n_wheels;
  char wheel_names[MMM_MAX_WHEELS][8]; /* "fl", ..., or "front", "rear", "side" */
  double speed_mps;
  double mass_kg; /* for C_N and KPIs */
  double wheelbase_m;
  double yaw_inertia_kgm2; /* 0 when not given */
  double tolerance_mps2;
  long total_iterations; /* sum of the points' iterations */
} MmmGrid;

/* Number of nodes min, min + step, ... <= max (+ rounding slack); 0 if invalid. */
int mmm_grid_axis_count (double min, double step, double max);

/* A zero-filled grid with its axes allocated (delta_deg[j] and beta_deg[k] are
 * for the caller to fill), for the solver and for tests building synthetic
 * grids. NULL when out of memory. */
MmmGrid *mmm_grid_new (int n_delta, int n_beta);

void mmm_grid_free (MmmGrid *grid);

static inline const MmmPoint *
mmm_grid_point (const MmmGrid *grid, int j, int k)
{
  return &grid->points[(long)j * grid->n_beta + k];
}

/* Solves the grid of sim (δ and β ranges) with solver. options may be NULL.
 * On success *grid owns a new grid. */
MmmStatus mmm_grid_run (const MmmSolver *solver, const MmmSimulation *sim,
                        const MmmRunOptions *options, MmmGrid **grid, MmmError *error);

/* Solves iso-δ line j of a grid being built (its axes filled): what
 * mmm_grid_run does per line, for callers that spread lines over their own
 * workers. Lines are independent; distinct j may run concurrently. */
void mmm_grid_solve_line (const MmmSolver *solver, MmmGrid *grid, int j);

/* The two ends of mmm_grid_run for callers that solve the lines themselves:
 * mmm_grid_prepare checks sim's ranges and returns in *grid a new grid with
 * its axes and run constants filled and no point solved (free it with
 * mmm_grid_free); once every line is solved, mmm_grid_finish sums the
 * iterations. prepare, every line, finish: the same grid as mmm_grid_run. */
MmmStatus mmm_grid_prepare (const MmmSolver *solver, const MmmSimulation *sim, MmmGrid **grid,
                            MmmError *error);
void mmm_grid_finish (MmmGrid *grid);
