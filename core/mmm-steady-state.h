/* The steady-state line (MODEL.md §11), solved directly: the N = 0 points a
 * driver reaches from straight running, by continuation in δ from the
 * straight-line trim, with the stability index at each point.
 *
 * A line returned by mmm_steady_state_solve is immutable; free it with
 * mmm_steady_state_line_free. */
#pragma once

#include <stdbool.h>

#include "mmm-error.h"
#include "mmm-grid.h"
#include "mmm-setup.h"
#include "mmm-solver.h"

/* The β step of the stability index's central difference, deg. */
#define MMM_STEADY_STATE_SI_STEP_DEG 0.05

typedef struct
{
  double delta_deg;      /* steer input */
  double road_wheel_deg; /* mean front road-wheel angle of the steering map, toe excluded */
  double beta_deg;       /* β_ss, the N = 0 root */
  double ay_mps2;        /* Ay_ss */
  double ay_g;
  double yaw_rate_radps; /* r = Ay / (V cos β) */
  double radius_m; /* R = V / r, signed (negative in right turns); valid if radius_available */
  bool radius_available;        /* false on the straight (r = 0) */
  double n_residual_nm;         /* N left at the root */
  bool si_available;            /* the two fresh solves at β ± 0.05° converged */
  double stability_index_per_g; /* SI = ∂C_N/∂(Ay/g)|δ, negative = stable */
  double dn_dbeta_nm_per_deg;   /* ∂N/∂β|δ from the same difference (> 0 restoring) */
  double day_dbeta_mps2_per_deg;
  unsigned flags; /* MMM_POINT_* of the root's solve, plus MMM_POINT_OUTSIDE_GRID */
  MmmPoint point; /* the car state at the root */
} MmmSteadyStatePoint;

typedef struct
{
  int n_points;
  MmmSteadyStatePoint *points; /* ascending δ, owned */
  int trim_index; /* the straight-line trim (δ = 0; a sidecar: its trim, MODEL.md §10) */
  /* Why the line stops on the positive-δ (left-turn) and negative-δ side:
   * static English strings. */
  const char *end_reason_positive;
  const char *end_reason_negative;
  bool at_limit_positive; /* the line reached the grid's δ limit on that side */
  bool at_limit_negative;
  double step_deg;       /* continuation step */
  long total_iterations; /* vehicle evaluations spent */
} MmmSteadyStateLine;

/* Solves the line over sim's δ range (the grid's). options: progress only
 * (threads are not used). On success *line owns a new line. */
MmmStatus mmm_steady_state_solve (const MmmSolver *solver, const MmmSimulation *sim,
                                  const MmmRunOptions *options, MmmSteadyStateLine **line,
                                  MmmError *error);

void mmm_steady_state_line_free (MmmSteadyStateLine *line);

/* Finds the N = 0 root in β at steer delta_deg nearest beta_guess_deg, within
 * ±window_deg of it. slope_nm_per_deg is an estimate of ∂N/∂β (0 if unknown).
 * Fills *point (the root's solve) and returns true on success. For the line
 * and for KPI checks. */
bool mmm_steady_state_find_root (const MmmSolver *solver, double delta_deg, double beta_guess_deg,
                                 double slope_nm_per_deg, double window_deg,
                                 const MmmSolveGuess *ay_guess, MmmPoint *point, int *evaluations);
