/* The KPI zones of a run (MODEL.md §11), for one turn direction: the car's
 * left-turn side, or either side of a sidecar (mmm-sidecar-kpi.h).
 *
 * Every number is an MmmKpiValue: a KPI that cannot be computed says so and
 * why, it is never 0 or NaN. Yaw moments are given in N·m and as
 * C_N = N / (m g l); steer derivatives are per degree of the steer input (the
 * unit the user entered: handwheel). Slopes on the diagram are per g of Ay.
 *
 * MmmKpis is a plain value (reason strings are static), no freeing needed. */
#pragma once

#include <stdbool.h>

#include "mmm-error.h"
#include "mmm-grid.h"
#include "mmm-solver.h"
#include "mmm-steady-state.h"

typedef struct
{
  bool available;
  double value;       /* valid only when available */
  const char *reason; /* static English text when not available, NULL otherwise */
} MmmKpiValue;

/* Control, stability and the diagram's slopes at one point. */
typedef struct
{
  MmmKpiValue control_nm_per_deg; /* ∂N/∂δ|β */
  MmmKpiValue control_cn_per_deg;
  MmmKpiValue stability_nm_per_deg; /* ∂N/∂β|δ, > 0 restoring */
  MmmKpiValue stability_cn_per_deg;
  MmmKpiValue dn_day_iso_delta_nm_per_g; /* ∂N/∂Ay along the iso-δ line (β varying) */
  MmmKpiValue dcn_day_iso_delta_per_g;   /* = the stability index there; < 0 stable */
  MmmKpiValue dn_day_iso_beta_nm_per_g;  /* ∂N/∂Ay along the iso-β line (δ varying) */
  MmmKpiValue dcn_day_iso_beta_per_g;
} MmmKpiDerivatives;

/* A point of the diagram. */
typedef struct
{
  MmmKpiValue delta_deg, beta_deg, ay_mps2, ay_g, n_nm, cn;
  bool at_grid_edge; /* on the grid's boundary: the true extreme may lie outside */
} MmmKpiLocation;

typedef struct
{
  MmmKpiValue fy_n, sa_deg, fz_n, ia_deg, fx_n, mz_nm;
  bool lifted;
} MmmKpiWheel;

typedef struct
{
  bool available;
  const char *reason; /* when not available */
  int n_wheels;
  char wheel_names[MMM_MAX_WHEELS][8];
  MmmKpiWheel wheels[MMM_MAX_WHEELS];
} MmmKpiCarState;

/* A sign change of N between two neighbouring valid grid nodes. */
typedef struct
{
  bool iso_delta; /* along an iso-δ line (β varies), else along iso-β */
  int j, k;       /* lower node of the segment (the other is j, k+1 or j+1, k) */
  double delta_deg, beta_deg, ay_mps2; /* linear interpolation at N = 0 */
  bool at_grid_edge;                   /* the segment lies on the grid's boundary */
} MmmKpiCrossing;

typedef struct
{
  /* 1. Corner entry, at δ = β = 0. */
  MmmKpiDerivatives entry;
  bool entry_from_grid; /* the origin is a node: grid differences, else fresh solves */

  /* 2. Limit: grip = the largest Ay of the valid points, balance = N there. */
  MmmKpiLocation limit; /* ay = grip, n = balance (< 0 understeer) */
  MmmKpiDerivatives limit_derivatives;

  /* 3. */
  MmmKpiCarState limit_state;

  /* 4. Max steady state: the largest Ay along the solved steady-state line. */
  MmmKpiLocation steady; /* n_nm is the root's residual */
  MmmKpiValue steady_yaw_rate_radps;
  MmmKpiValue steady_radius_m;
  MmmKpiValue steady_stability_index_per_g;
  MmmKpiDerivatives steady_derivatives;
  /* and the best grid crossing of N = 0 (largest interpolated Ay), solved afresh */
  MmmKpiLocation crossing; /* ay = interpolated, n = the fresh solve's residual N */
  MmmKpiValue crossing_ay_fresh_mps2;
  bool crossing_iso_delta;
  int n_crossings;

  /* 5. */
  MmmKpiCarState steady_state;

  /* 6. Max yaw moment, both directions. */
  MmmKpiLocation yaw_max;           /* largest N */
  MmmKpiValue yaw_max_accel_radps2; /* N / I_zz */
  MmmKpiLocation yaw_min;           /* smallest (most negative) N */
  MmmKpiValue yaw_min_accel_radps2;

  /* 7. Ride and roll. */
  MmmKpiValue roll_gradient_deg_per_g;
  MmmKpiValue tlltd_percent;
  MmmKpiValue roll_stiffness_front_nm_per_deg;
  MmmKpiValue roll_stiffness_rear_nm_per_deg;
  MmmKpiValue understeer_gradient_road_deg_per_g;  /* LS slope of δ_ss - l/V², road-wheel */
  MmmKpiValue understeer_gradient_steer_deg_per_g; /* the same in steer-input degrees */
  int understeer_points;                           /* steady-state points used */
} MmmKpis;

/* Which turn direction the zones are for. Control, stability, the diagram's
 * slopes, the stability index and the understeer gradient keep their sign
 * convention on both sides; N (balance) does not: in right turns N > 0 is
 * understeer. */
typedef enum
{
  MMM_KPI_SIDE_LEFT = 0, /* left turns, Ay > 0 (a car's KPIs) */
  MMM_KPI_SIDE_RIGHT,    /* right turns, Ay < 0: grip is the most negative Ay */
} MmmKpiSide;

typedef struct
{
  const MmmGrid *grid;            /* required */
  const MmmSteadyStateLine *line; /* may be NULL: zones 4, 5 and the understeer gradient
                                     are then unavailable */
  const MmmSolver *solver;        /* may be NULL: whatever needs a fresh solve or the
                                     vehicle's constants is then unavailable */
} MmmKpiInputs;

/* Fills *kpis for left turns (a car). Fails only on bad arguments. */
MmmStatus mmm_kpi_compute (const MmmKpiInputs *inputs, MmmKpis *kpis, MmmError *error);

/* The same for one side. one_sided_understeer false (a car): the understeer
 * gradient fits both turn directions; true (a sidecar): only the side's
 * points and the line's trim point. */
MmmStatus mmm_kpi_compute_side (const MmmKpiInputs *inputs, MmmKpiSide side,
                                bool one_sided_understeer, MmmKpis *kpis, MmmError *error);

/* Grid differences at node (j, k): central, one-sided at the edges or next
 * to invalid nodes (mmm-kpi-grid.c). */
void mmm_kpi_grid_derivatives (const MmmGrid *grid, int j, int k, MmmKpiDerivatives *d);

/* Central differences of fresh solves at ± half_delta_deg and ± half_beta_deg. */
void mmm_kpi_solve_derivatives (const MmmSolver *solver, double delta_deg, double beta_deg,
                                double ay_guess_mps2, double half_delta_deg, double half_beta_deg,
                                MmmKpiDerivatives *d);

/* Every N sign change along every iso-δ and iso-β line into crossings
 * (at most max); returns how many there are in all. */
int mmm_kpi_grid_crossings (const MmmGrid *grid, MmmKpiCrossing *crossings, int max);

MmmKpiValue mmm_kpi_value (double value);
MmmKpiValue mmm_kpi_unavailable (const char *reason);
