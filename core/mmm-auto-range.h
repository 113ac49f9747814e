/* Automatic simulation ranges (`delta_deg: auto`, `beta_deg: auto`,
 * `relaxation: auto` in a setup, or `mmm-cli run --auto-range`): a coarse
 * pre-scan of the diagram that finds where the limit points lie, so that a
 * new user never tunes a grid or p_r by hand.
 *
 * The scan solves a 13 × 13 grid and the steady-state line over it; while the
 * largest |Ay| of either turn direction (the limit, MODEL.md §11 zone 2) lies
 * on the grid's edge, or the steady-state line's largest |Ay| (zone 4) is cut
 * by the δ range or runs past the β range, the range on that axis grows by
 * half, up to MMM_AUTO_RANGE_DELTA_CAP_DEG and MMM_AUTO_RANGE_BETA_CAP_DEG.
 * The result spans ±(1.25 × the farthest of those points), symmetric (both
 * turn directions), with a round step giving about the seed's 33 × 25 nodes.
 * p_r is the largest relaxation that is still safe at every converged coarse
 * point: 1/(1 - g') with g' = dAy_calc/dAy, the relaxed iteration's optimum
 * (MODEL.md §9), capped to [0.05, 1].
 *
 * Plain numerics over a solver (borrowed, read-only); no threads. */
#pragma once

#include <stdbool.h>

#include "mmm-error.h"
#include "mmm-setup.h"
#include "mmm-solver.h"

#define MMM_AUTO_RANGE_DELTA_CAP_DEG 720.0
#define MMM_AUTO_RANGE_BETA_CAP_DEG 30.0

typedef struct
{
  double delta_min_deg, delta_step_deg, delta_max_deg;
  double beta_min_deg, beta_step_deg, beta_max_deg;
  double relaxation;
  /* What the scan found (steer input and body slip, deg): the farthest of
   * the two limit points and the two max steady-state points. */
  double delta_reach_deg, beta_reach_deg;
  int scans;         /* coarse grids solved */
  bool delta_capped; /* the cap stopped the growth: the limit may lie beyond */
  bool beta_capped;
  bool steady_found;     /* a steady-state line was solved in the last scan */
  int relaxation_points; /* points the relaxation was estimated at */
} MmmAutoRange;

/* Scans the diagram of solver over sim's ranges (as a start) and fills
 * *range with the ranges and p_r to use. Fails when not one coarse point
 * converges. */
MmmStatus mmm_auto_range_find (const MmmSolver *solver, const MmmSimulation *sim,
                               MmmAutoRange *range, MmmError *error);

/* Replaces the parts of *sim marked auto (delta_auto, beta_auto,
 * relaxation_auto) with range's and clears those flags. force_all: replace
 * all three whatever the flags (--auto-range). */
void mmm_auto_range_apply (const MmmAutoRange *range, bool force_all, MmmSimulation *sim);

/* Whether sim asks for any automatic part. */
bool mmm_auto_range_wanted (const MmmSimulation *sim);

/* For callers holding a model: mmm_auto_range_find with a solver on sim,
 * mmm_auto_range_apply, and *solver re-initialised on the new sim (p_r is
 * copied into the solver at init). Does nothing unless force_all or
 * mmm_auto_range_wanted. range may be NULL. */
MmmStatus mmm_auto_range_prepare (MmmSolver *solver, MmmSimulation *sim, bool force_all,
                                  MmmAutoRange *range, MmmError *error);
