#include "mmm-kpi-rows.h"

#include <glib/gi18n.h>
#include <math.h>

#define OFF(member) G_STRUCT_OFFSET (MmmKpis, member)
#define NONE MMM_KPI_NO_OFFSET
#define RAD_TO_DEG (180.0 / G_PI)

/* Derivative rows shared by zones 1, 2 and 4. */
#define DERIVATIVE_ROWS(prefix, zone, member)                                                      \
  { prefix ".control",                                                                             \
    zone,                                                                                          \
    N_ ("Control ∂N/∂δ"),                                                                          \
    N_ ("N·m/deg"),                                                                                \
    OFF (member.control_nm_per_deg),                                                               \
    OFF (member.control_cn_per_deg),                                                               \
    NONE,                                                                                          \
    1.0,                                                                                           \
    1,                                                                                             \
    MMM_KPI_BETTER_HIGHER },                                                                       \
  {                                                                                                \
    prefix ".stability", zone, N_ ("Stability ∂N/∂β"), N_ ("N·m/deg"),                             \
        OFF (member.stability_nm_per_deg), OFF (member.stability_cn_per_deg), NONE, 1.0, 1,        \
        MMM_KPI_BETTER_HIGHER                                                                      \
  }

static const MmmKpiRow mmm_kpi_row_table[] = {
  DERIVATIVE_ROWS ("entry", MMM_KPI_ZONE_ENTRY, entry),
  { "entry.dn_day_iso_delta", MMM_KPI_ZONE_ENTRY, N_ ("∂N/∂Ay (iso-δ)"), N_ ("N·m/g"),
    OFF (entry.dn_day_iso_delta_nm_per_g), OFF (entry.dcn_day_iso_delta_per_g), NONE, 1.0, 0,
    MMM_KPI_BETTER_NONE },
  { "entry.dn_day_iso_beta", MMM_KPI_ZONE_ENTRY, N_ ("∂N/∂Ay (iso-β)"), N_ ("N·m/g"),
    OFF (entry.dn_day_iso_beta_nm_per_g), OFF (entry.dcn_day_iso_beta_per_g), NONE, 1.0, 0,
    MMM_KPI_BETTER_NONE },

  { "limit.grip", MMM_KPI_ZONE_LIMIT, N_ ("Grip Ay"), N_ ("g"), OFF (limit.ay_g), NONE,
    OFF (limit.at_grid_edge), 1.0, 3, MMM_KPI_BETTER_HIGHER },
  { "limit.balance", MMM_KPI_ZONE_LIMIT, N_ ("Balance N"), N_ ("N·m"), OFF (limit.n_nm),
    OFF (limit.cn), NONE, 1.0, 0, MMM_KPI_BETTER_SMALLER_MAGNITUDE },
  { "limit.delta", MMM_KPI_ZONE_LIMIT, N_ ("at steer δ"), N_ ("deg"), OFF (limit.delta_deg), NONE,
    NONE, 1.0, 1, MMM_KPI_BETTER_NONE },
  { "limit.beta", MMM_KPI_ZONE_LIMIT, N_ ("at body slip β"), N_ ("deg"), OFF (limit.beta_deg), NONE,
    NONE, 1.0, 2, MMM_KPI_BETTER_NONE },
  DERIVATIVE_ROWS ("limit", MMM_KPI_ZONE_LIMIT, limit_derivatives),

  { "steady.grip", MMM_KPI_ZONE_STEADY, N_ ("Steady-state Ay"), N_ ("g"), OFF (steady.ay_g), NONE,
    OFF (steady.at_grid_edge), 1.0, 3, MMM_KPI_BETTER_HIGHER },
  { "steady.delta", MMM_KPI_ZONE_STEADY, N_ ("at steer δ"), N_ ("deg"), OFF (steady.delta_deg),
    NONE, NONE, 1.0, 1, MMM_KPI_BETTER_NONE },
  { "steady.beta", MMM_KPI_ZONE_STEADY, N_ ("at body slip β"), N_ ("deg"), OFF (steady.beta_deg),
    NONE, NONE, 1.0, 2, MMM_KPI_BETTER_NONE },
  { "steady.yaw_rate", MMM_KPI_ZONE_STEADY, N_ ("Yaw rate r"), N_ ("deg/s"),
    OFF (steady_yaw_rate_radps), NONE, NONE, RAD_TO_DEG, 1, MMM_KPI_BETTER_NONE },
  { "steady.radius", MMM_KPI_ZONE_STEADY, N_ ("Radius R"), N_ ("m"), OFF (steady_radius_m), NONE,
    NONE, 1.0, 1, MMM_KPI_BETTER_NONE },
  { "steady.stability_index", MMM_KPI_ZONE_STEADY, N_ ("Stability index"), N_ ("1/g"),
    OFF (steady_stability_index_per_g), NONE, NONE, 1.0, 4, MMM_KPI_BETTER_LOWER },
  DERIVATIVE_ROWS ("steady", MMM_KPI_ZONE_STEADY, steady_derivatives),
  { "steady.crossing", MMM_KPI_ZONE_STEADY, N_ ("N = 0 crossing"), N_ ("g"), OFF (crossing.ay_g),
    NONE, OFF (crossing.at_grid_edge), 1.0, 3, MMM_KPI_BETTER_NONE },
  { "steady.crossing_residual", MMM_KPI_ZONE_STEADY, N_ ("its residual N"), N_ ("N·m"),
    OFF (crossing.n_nm), NONE, NONE, 1.0, 1, MMM_KPI_BETTER_NONE },

  { "yaw.max", MMM_KPI_ZONE_YAW, N_ ("Largest N"), N_ ("N·m"), OFF (yaw_max.n_nm), OFF (yaw_max.cn),
    OFF (yaw_max.at_grid_edge), 1.0, 0, MMM_KPI_BETTER_HIGHER },
  { "yaw.max_delta", MMM_KPI_ZONE_YAW, N_ ("at steer δ"), N_ ("deg"), OFF (yaw_max.delta_deg), NONE,
    NONE, 1.0, 1, MMM_KPI_BETTER_NONE },
  { "yaw.max_beta", MMM_KPI_ZONE_YAW, N_ ("at body slip β"), N_ ("deg"), OFF (yaw_max.beta_deg),
    NONE, NONE, 1.0, 2, MMM_KPI_BETTER_NONE },
  { "yaw.max_ay", MMM_KPI_ZONE_YAW, N_ ("at Ay"), N_ ("g"), OFF (yaw_max.ay_g), NONE, NONE, 1.0, 3,
    MMM_KPI_BETTER_NONE },
  { "yaw.max_accel", MMM_KPI_ZONE_YAW, N_ ("N / Izz"), N_ ("rad/s²"), OFF (yaw_max_accel_radps2),
    NONE, NONE, 1.0, 2, MMM_KPI_BETTER_HIGHER },
  { "yaw.min", MMM_KPI_ZONE_YAW, N_ ("Smallest N"), N_ ("N·m"), OFF (yaw_min.n_nm),
    OFF (yaw_min.cn), OFF (yaw_min.at_grid_edge), 1.0, 0, MMM_KPI_BETTER_LOWER },
  { "yaw.min_delta", MMM_KPI_ZONE_YAW, N_ ("at steer δ"), N_ ("deg"), OFF (yaw_min.delta_deg), NONE,
    NONE, 1.0, 1, MMM_KPI_BETTER_NONE },
  { "yaw.min_beta", MMM_KPI_ZONE_YAW, N_ ("at body slip β"), N_ ("deg"), OFF (yaw_min.beta_deg),
    NONE, NONE, 1.0, 2, MMM_KPI_BETTER_NONE },
  { "yaw.min_ay", MMM_KPI_ZONE_YAW, N_ ("at Ay"), N_ ("g"), OFF (yaw_min.ay_g), NONE, NONE, 1.0, 3,
    MMM_KPI_BETTER_NONE },

  { "roll.gradient", MMM_KPI_ZONE_ROLL, N_ ("Roll gradient"), N_ ("deg/g"),
    OFF (roll_gradient_deg_per_g), NONE, NONE, 1.0, 2, MMM_KPI_BETTER_SMALLER_MAGNITUDE },
  { "roll.tlltd", MMM_KPI_ZONE_ROLL, N_ ("TLLTD (front)"), N_ ("%"), OFF (tlltd_percent), NONE,
    NONE, 1.0, 1, MMM_KPI_BETTER_NONE },
  { "roll.stiffness_front", MMM_KPI_ZONE_ROLL, N_ ("Roll stiffness front"), N_ ("N·m/deg"),
    OFF (roll_stiffness_front_nm_per_deg), NONE, NONE, 1.0, 0, MMM_KPI_BETTER_NONE },
  { "roll.stiffness_rear", MMM_KPI_ZONE_ROLL, N_ ("Roll stiffness rear"), N_ ("N·m/deg"),
    OFF (roll_stiffness_rear_nm_per_deg), NONE, NONE, 1.0, 0, MMM_KPI_BETTER_NONE },
  { "roll.understeer_road", MMM_KPI_ZONE_ROLL, N_ ("Understeer gradient (road wheel)"),
    N_ ("deg/g"), OFF (understeer_gradient_road_deg_per_g), NONE, NONE, 1.0, 3,
    MMM_KPI_BETTER_NONE },
  { "roll.understeer_steer", MMM_KPI_ZONE_ROLL, N_ ("Understeer gradient (steer input)"),
    N_ ("deg/g"), OFF (understeer_gradient_steer_deg_per_g), NONE, NONE, 1.0, 2,
    MMM_KPI_BETTER_NONE },
};

#undef OFF
#undef NONE

const MmmKpiRow *
mmm_kpi_rows (guint *n_rows)
{
  *n_rows = G_N_ELEMENTS (mmm_kpi_row_table);
  return mmm_kpi_row_table;
}

const MmmKpiValue *
mmm_kpi_row_value (const MmmKpiRow *row, const MmmKpis *kpis)
{
  return &G_STRUCT_MEMBER (MmmKpiValue, kpis, row->offset);
}

const MmmKpiValue *
mmm_kpi_row_cn (const MmmKpiRow *row, const MmmKpis *kpis)
{
  if (row->cn_offset == MMM_KPI_NO_OFFSET)
    return NULL;
  return &G_STRUCT_MEMBER (MmmKpiValue, kpis, row->cn_offset);
}

gboolean
mmm_kpi_row_at_grid_edge (const MmmKpiRow *row, const MmmKpis *kpis)
{
  if (row->edge_offset == MMM_KPI_NO_OFFSET)
    return FALSE;
  return G_STRUCT_MEMBER (bool, kpis, row->edge_offset);
}

int
mmm_kpi_row_compare (const MmmKpiRow *row, double variant, double baseline)
{
  /* Differences below the shown precision are not a change. */
  double resolution = 0.5 * pow (10.0, -row->digits) / row->scale;

  if (fabs (variant - baseline) < resolution)
    return 0;
  switch (row->better)
    {
    case MMM_KPI_BETTER_HIGHER: return variant > baseline ? 1 : -1;
    case MMM_KPI_BETTER_LOWER: return variant < baseline ? 1 : -1;
    case MMM_KPI_BETTER_SMALLER_MAGNITUDE: return fabs (variant) < fabs (baseline) ? 1 : -1;
    case MMM_KPI_BETTER_NONE:
    default: return 0;
    }
}

const MmmKpiCarState *
mmm_kpi_zone_car_state (MmmKpiZone zone, const MmmKpis *kpis)
{
  return zone == MMM_KPI_ZONE_LIMIT_STATE ? &kpis->limit_state : &kpis->steady_state;
}

/* Explanations for labels kept short enough not to be cut in a narrow panel. */
static const struct
{
  const char *key;
  const char *tooltip;
} mmm_kpi_row_tooltips[] = {
  { "entry.dn_day_iso_delta",
    N_ ("∂N/∂Ay along iso-δ: how the yaw moment changes with lateral acceleration at a fixed "
        "steer angle δ") },
  { "entry.dn_day_iso_beta",
    N_ ("∂N/∂Ay along iso-β: how the yaw moment changes with lateral acceleration at a fixed "
        "body slip angle β") },
  { "steady.crossing",
    N_ ("Best grid N = 0 crossing: the largest lateral acceleration, interpolated along a grid "
        "line, where the yaw moment crosses zero; below it, the residual N of a fresh solve "
        "there") },
};

const char *
mmm_kpi_row_tooltip (const MmmKpiRow *row)
{
  g_return_val_if_fail (row != NULL, NULL);

  for (gsize i = 0; i < G_N_ELEMENTS (mmm_kpi_row_tooltips); i++)
    if (g_strcmp0 (row->key, mmm_kpi_row_tooltips[i].key) == 0)
      return mmm_kpi_row_tooltips[i].tooltip;
  return row->label;
}
