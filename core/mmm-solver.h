/* The Moment Method point solver (MODEL.md §9): for one steer input δ and body
 * slip β at constant speed, find the lateral acceleration Ay at which the
 * imposed Ay (that sets yaw rate, loads and camber) equals the Ay the tyres
 * produce, and report the yaw moment N and every wheel's state there.
 *
 * A solver is a plain value that borrows its vehicle model; solving is pure
 * (no allocation, no globals), so one solver may be used from many threads at
 * once. */
#pragma once

#include <stdbool.h>

#include "mmm-error.h"
#include "mmm-setup.h"
#include "mmm-vehicle-model.h"

/* Bits in MmmPoint.flags. */
enum
{
  MMM_POINT_WHEEL_LIFTED = 1u << 0,      /* at least one wheel carries no load */
  MMM_POINT_ROLLOVER = 1u << 1,          /* both inside wheels lifted: invalid */
  MMM_POINT_TYRE_OUT_OF_RANGE = 1u << 2, /* a tyre input outside its .tir ranges */
  MMM_POINT_WHEEL_BACKWARDS = 1u << 3,   /* a wheel rolls backwards (V_cx <= 0): no solution */
  MMM_POINT_NOT_CONVERGED = 1u << 4,     /* no fixed point within tolerance */
  MMM_POINT_BRACKETED = 1u << 5,         /* found by the bracketing fallback */
  MMM_POINT_OUTSIDE_GRID = 1u << 6,      /* steady-state line: β outside the grid's range */
  /* With drive (MODEL.md §8): a driven wheel carries no load or the driven
   * tyres cannot deliver the force that holds the speed. Invalid, like a
   * rollover. */
  MMM_POINT_NO_DRIVE = 1u << 7,
};

/* One wheel at a solved point. Forces in the wheel's axes (x along its heading,
 * y left), as the tyre gives them; with drive, fx_n is the wheel's whole
 * longitudinal force (the tyre's Fx at kappa plus its rolling resistance). */
typedef struct
{
  double fz_n;   /* vertical load, >= 0 */
  double sa_deg; /* vehicle-sense slip angle α_i (positive pushes the car left) */
  double ia_deg; /* vehicle camber γ_v (negative = top toward the centreline) */
  double fx_n;
  double fy_n;
  double mz_nm;
  double kappa;     /* longitudinal slip, 0 unless driven (MODEL.md §8) */
  double delta_deg; /* road-wheel angle with toe */
  bool lifted;
  unsigned out_of_range; /* MMM_MF61_OUT_OF_RANGE_* bits */
} MmmWheelResult;

typedef struct
{
  double delta_deg; /* steer input (handwheel / handlebar) */
  double beta_deg;  /* body slip */
  double ay_mps2;   /* lateral acceleration (the imposed value at convergence) */
  double ay_g;
  double ay_residual_mps2; /* Ay_calc - Ay; |.| <= tolerance when converged */
  double n_nm;             /* yaw moment about the CG, positive turns left */
  double cn;               /* N / (m g l) */
  double yaw_rate_radps;   /* r = Ay / (V cos β) */
  double roll_rad;
  bool converged;
  int iterations; /* vehicle evaluations; each evaluates every tyre once */
  unsigned flags; /* MMM_POINT_* */
  int n_wheels;
  MmmWheelResult wheels[MMM_MAX_WHEELS];
} MmmPoint;

/* A point counts for KPIs when it converged, is not a rollover (or tip-over)
 * and, with drive, holds its speed (no MMM_POINT_NO_DRIVE). */
bool mmm_point_is_valid (const MmmPoint *point);

typedef enum
{
  MMM_ROOT_FINDER_SECANT = 0, /* secant from a warm start (default), bracketing when it fails */
  MMM_ROOT_FINDER_RELAXED,    /* the seed tool's Ay <- Ay + p_r (Ay_calc - Ay), then bracketing */
} MmmRootFinder;

typedef struct
{
  MmmRootFinder root_finder;
  bool no_bracketing; /* true: no fallback when the iteration fails (for tests) */
} MmmSolverOptions;

typedef struct
{
  const MmmVehicleModel *model; /* borrowed: must outlive the solver */
  MmmVehicleSpeedTerms terms;   /* speed and static loads */
  double speed_mps;
  double tolerance_mps2;
  double relaxation;
  int max_iterations;
  MmmSolverOptions options;
  double ay_bound_mps2; /* bracket for the fallback, ±this */
} MmmSolver;

/* Where to start a point: the converged neighbour's Ay, and the slope of
 * h(Ay) = Ay_calc - Ay it found (a first secant step), when known. */
typedef struct
{
  double ay_mps2;
  double slope; /* dh/dAy, valid when have_slope */
  bool have_slope;
} MmmSolveGuess;

/* Takes speed, tolerance, relaxation and max_iterations from sim (validated).
 * options may be NULL for the defaults. */
MmmStatus mmm_solver_init (MmmSolver *solver, const MmmVehicleModel *model,
                           const MmmSimulation *sim, const MmmSolverOptions *options,
                           MmmError *error);

/* Solves the point (delta_deg, beta_deg). guess may be NULL (start at Ay = 0).
 * When next is not NULL it receives a guess for a neighbouring point. */
void mmm_solver_solve (const MmmSolver *solver, double delta_deg, double beta_deg,
                       const MmmSolveGuess *guess, MmmPoint *point, MmmSolveGuess *next);

/* Evaluates the vehicle at an imposed ay_mps2 without iterating (for tests and
 * diagnostics): point->ay_mps2 is the imposed value, ay_residual_mps2 the
 * mismatch. */
void mmm_solver_evaluate (const MmmSolver *solver, double delta_deg, double beta_deg,
                          double ay_mps2, MmmPoint *point, MmmVehicleState *state);
