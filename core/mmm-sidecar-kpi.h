/* A sidecar's KPIs (MODEL.md §10, §11): every zone for left turns (Ay > 0)
 * and right turns (Ay < 0), their grip ratio, the straight-line trim and
 * pull, and the tip limit on each side. The zones come from mmm_kpi_compute
 * with the side set, so car and sidecar share one KPI code path.
 *
 * A plain value (reason strings are static), no freeing needed. */
#pragma once

#include "mmm-kpi.h"
#include "mmm-sidecar-trim.h"

typedef struct
{
  MmmKpis left;  /* left turns, Ay > 0: balance N < 0 is understeer */
  MmmKpis right; /* right turns, Ay < 0: balance N > 0 is understeer */

  /* |grip left| / |grip right|: > 1 grips more turning left. */
  MmmKpiValue grip_ratio_limit;  /* zone 2, the grid's largest |Ay| per side */
  MmmKpiValue grip_ratio_steady; /* zone 4, the steady-state line's */

  MmmSidecarTrim trim; /* straight-line trim and the pull at δ = β = 0 */

  /* The |Ay| at which a wheel lifts, per side, from the load model alone
   * (signed: < 0 for right turns), and the wheel that lifts. */
  MmmKpiValue tip_limit_left_mps2, tip_limit_left_g;
  MmmKpiValue tip_limit_right_mps2, tip_limit_right_g;
  int tip_wheel_left, tip_wheel_right; /* MMM_SIDECAR_*, -1 when unavailable */
} MmmSidecarKpis;

/* Fills *kpis for the sidecar of inputs->solver (required, type SIDECAR):
 * mmm_kpi_compute_side for each side with the understeer gradient fitted per
 * side. The trim is solved afresh. */
MmmStatus mmm_sidecar_kpi_compute (const MmmKpiInputs *inputs, MmmSidecarKpis *kpis,
                                   MmmError *error);

/* "understeer", "oversteer" or "neutral" for balance n_nm on side (|C_N| <
 * 1e-4 is neutral). */
const char *mmm_kpi_balance_name (MmmKpiSide side, double n_nm, double cn);
