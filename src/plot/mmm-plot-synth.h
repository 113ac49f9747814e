/* A synthetic but physically shaped MMD run, for the benchmark, tests and demos without the
 * solver: a bicycle model with tanh-saturating axles and yaw damping, a few nodes that are not
 * valid (a corner of not-converged nodes, some with a lifted wheel, one rollover), the steady-state
 * line found by bisection, and the KPI markers. */
#pragma once

#include <stdbool.h>

#include "mmm-plot-data.h"

typedef struct
{
  MmmPlotRun run;             /* points into the arrays below */
  MmmPlotNode *nodes;         /* owned */
  double *delta_deg;          /* owned */
  double *beta_deg;           /* owned */
  MmmPlotSteadyPoint *steady; /* owned */
} MmmPlotSynth;

/* A grid of n_delta × n_beta nodes (each ≥ 1) over δ ∈ [−10, 10]°, β ∈ [−8, 8]° at speed_mps;
 * rear_grip scales the rear axle's grip (1: the default balance; higher: more understeer).
 * Returns false when out of memory (s is then empty). */
bool mmm_plot_synth_init (MmmPlotSynth *s, int n_delta, int n_beta, double speed_mps,
                          double rear_grip);

void mmm_plot_synth_clear (MmmPlotSynth *s);

/* The synthetic model itself: Ay (g) and N (N·m) at steer delta_deg and body slip beta_deg
 * (both deg), speed_mps (m/s, for the yaw damping). */
void mmm_plot_synth_eval (double delta_deg, double beta_deg, double speed_mps, double rear_grip,
                          double *ay_g, double *n_nm);
