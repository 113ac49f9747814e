/* A sidecar's two-sided KPIs, MODEL.md §10-§11. */
#include "mmm-sidecar-kpi.h"

#include "mmm-i18n.h"

#include <math.h>
#include <string.h>

const char *
mmm_kpi_balance_name (MmmKpiSide side, double n_nm, double cn)
{
  if (fabs (cn) < 1e-4)
    return "neutral";
  /* N turning the vehicle out of the turn is understeer. */
  double into_turn = side == MMM_KPI_SIDE_RIGHT ? -n_nm : n_nm;
  return into_turn < 0 ? "understeer" : "oversteer";
}

static MmmKpiValue
mmm_sidecar_kpi_ratio (const MmmKpiValue *left, const MmmKpiValue *right)
{
  if (!left->available)
    return mmm_kpi_unavailable (MMM_N_ ("no left-turn grip"));
  if (!right->available)
    return mmm_kpi_unavailable (MMM_N_ ("no right-turn grip"));
  if (right->value == 0)
    return mmm_kpi_unavailable (MMM_N_ ("no right-turn grip"));
  return mmm_kpi_value (fabs (left->value / right->value));
}

MmmStatus
mmm_sidecar_kpi_compute (const MmmKpiInputs *inputs, MmmSidecarKpis *kpis, MmmError *error)
{
  memset (kpis, 0, sizeof *kpis);
  if (inputs == NULL || inputs->solver == NULL
      || inputs->solver->model->type != MMM_VEHICLE_SIDECAR)
    return mmm_error_set (error, MMM_ERROR_MISSING, NULL, 0, 0, NULL,
                          "the sidecar's KPIs need its solver");
  MmmStatus status = mmm_kpi_compute_side (inputs, MMM_KPI_SIDE_LEFT, true, &kpis->left, error);
  if (status != MMM_OK)
    return status;
  status = mmm_kpi_compute_side (inputs, MMM_KPI_SIDE_RIGHT, true, &kpis->right, error);
  if (status != MMM_OK)
    return status;

  kpis->grip_ratio_limit
      = mmm_sidecar_kpi_ratio (&kpis->left.limit.ay_mps2, &kpis->right.limit.ay_mps2);
  kpis->grip_ratio_steady
      = mmm_sidecar_kpi_ratio (&kpis->left.steady.ay_mps2, &kpis->right.steady.ay_mps2);
  mmm_sidecar_trim_solve (inputs->solver, &kpis->trim);

  const MmmSolver *solver = inputs->solver;
  const MmmSidecarModel *sc = &solver->model->sidecar;
  double g = 9.80665;
  for (int side = 0; side < 2; side++)
    {
      double ay;
      int wheel = -1;
      bool found
          = mmm_sidecar_model_tip_limit (sc, solver->terms.downforce_n, side ? -1 : 1, &ay, &wheel);
      MmmKpiValue v
          = found ? mmm_kpi_value (ay) : mmm_kpi_unavailable (MMM_N_ ("no wheel lifts below 5 g"));
      MmmKpiValue vg = found ? mmm_kpi_value (ay / g) : v;
      if (side == 0)
        kpis->tip_limit_left_mps2 = v, kpis->tip_limit_left_g = vg,
        kpis->tip_wheel_left = found ? wheel : -1;
      else
        kpis->tip_limit_right_mps2 = v, kpis->tip_limit_right_g = vg,
        kpis->tip_wheel_right = found ? wheel : -1;
    }
  return MMM_OK;
}
