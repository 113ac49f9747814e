/* MmmKpis flattened into named scalars (mmm-kpi-list.h). */
#include "mmm-kpi-list.h"

#include <stddef.h>
#include <stdio.h>
#include <string.h>

#define MMM_KPI_NONE ((size_t)-1)

typedef struct
{
  const char *key;
  int zone;
  const char *label;
  const char *unit;
  size_t offset;      /* of the MmmKpiValue in MmmKpis */
  size_t edge_offset; /* of the location's at_grid_edge, or MMM_KPI_NONE */
} MmmKpiScalar;

#define OFF(field) offsetof (MmmKpis, field)

/* The tables below read best one row per line, which clang-format would reflow. */
/* clang-format off */

/* A point's control, stability and slopes (MmmKpiDerivatives) under prefix. */
#define MMM_KPI_DERIVATIVES(prefix, zone, field)                                                   \
  { prefix ".control_nm_per_deg", zone, "control dN/ddelta", "N·m/deg",                           \
    OFF (field.control_nm_per_deg), MMM_KPI_NONE },                                                \
  { prefix ".control_cn_per_deg", zone, "control dC_N/ddelta", "1/deg",                           \
    OFF (field.control_cn_per_deg), MMM_KPI_NONE },                                                \
  { prefix ".stability_nm_per_deg", zone, "stability dN/dbeta (> 0 restoring)", "N·m/deg",        \
    OFF (field.stability_nm_per_deg), MMM_KPI_NONE },                                              \
  { prefix ".stability_cn_per_deg", zone, "stability dC_N/dbeta", "1/deg",                        \
    OFF (field.stability_cn_per_deg), MMM_KPI_NONE },                                              \
  { prefix ".dn_day_iso_delta_nm_per_g", zone, "dN/dAy along iso-delta", "N·m/g",                 \
    OFF (field.dn_day_iso_delta_nm_per_g), MMM_KPI_NONE },                                         \
  { prefix ".dcn_day_iso_delta_per_g", zone, "dC_N/dAy along iso-delta", "1/g",                   \
    OFF (field.dcn_day_iso_delta_per_g), MMM_KPI_NONE },                                           \
  { prefix ".dn_day_iso_beta_nm_per_g", zone, "dN/dAy along iso-beta", "N·m/g",                   \
    OFF (field.dn_day_iso_beta_nm_per_g), MMM_KPI_NONE },                                          \
  { prefix ".dcn_day_iso_beta_per_g", zone, "dC_N/dAy along iso-beta", "1/g",                     \
    OFF (field.dcn_day_iso_beta_per_g), MMM_KPI_NONE }

/* δ, β, Ay, N and C_N of a point (MmmKpiLocation), keyed as in kpi.json; where tells apart
 * two points of a zone. */
#define MMM_KPI_LOCATION(prefix, zone, field, where, ay_key, ay_label, n_key, n_label, cn_key)   \
  { prefix ".delta_deg", zone, where "handwheel delta", "deg", OFF (field.delta_deg),              \
    OFF (field.at_grid_edge) },                                                                    \
  { prefix ".beta_deg", zone, where "body slip beta", "deg", OFF (field.beta_deg),                 \
    OFF (field.at_grid_edge) },                                                                    \
  { prefix "." ay_key, zone, ay_label, "g", OFF (field.ay_g), OFF (field.at_grid_edge) },         \
  { prefix "." n_key, zone, n_label, "N·m", OFF (field.n_nm), OFF (field.at_grid_edge) },         \
  { prefix "." cn_key, zone, n_label " as C_N", "-", OFF (field.cn), OFF (field.at_grid_edge) }

/* Keys are kpi.json's paths, flattened with dots (docs/output-format.md), so compare.csv,
 * study.csv and kpi.json join on them. */
static const MmmKpiScalar mmm_kpi_scalars[] = {
  MMM_KPI_DERIVATIVES ("corner_entry", 1, entry),

  MMM_KPI_LOCATION ("limit", 2, limit, "", "grip_g", "grip", "balance_nm",
                    "balance (< 0 understeer)", "balance_cn"),
  MMM_KPI_DERIVATIVES ("limit", 2, limit_derivatives),

  MMM_KPI_LOCATION ("max_steady_state", 4, steady, "", "ay_g", "max steady-state Ay",
                    "residual_n_nm", "residual N", "residual_cn"),
  { "max_steady_state.yaw_rate_radps", 4, "yaw rate r", "rad/s", OFF (steady_yaw_rate_radps),
    MMM_KPI_NONE },
  { "max_steady_state.radius_m", 4, "radius R", "m", OFF (steady_radius_m), MMM_KPI_NONE },
  { "max_steady_state.stability_index_per_g", 4, "stability index (< 0 stable)", "1/g",
    OFF (steady_stability_index_per_g), MMM_KPI_NONE },
  MMM_KPI_DERIVATIVES ("max_steady_state", 4, steady_derivatives),
  MMM_KPI_LOCATION ("max_steady_state.grid_crossing", 4, crossing, "crossing: ",
                    "ay_interpolated_g", "best grid N = 0 crossing Ay", "residual_n_nm",
                    "crossing residual N", "residual_cn"),

  MMM_KPI_LOCATION ("max_yaw_moment.max", 6, yaw_max, "largest N: ", "ay_g", "Ay at largest N",
                    "n_nm", "largest N", "cn"),
  { "max_yaw_moment.max.yaw_acceleration_radps2", 6, "largest N / I_zz", "rad/s²",
    OFF (yaw_max_accel_radps2), MMM_KPI_NONE },
  MMM_KPI_LOCATION ("max_yaw_moment.min", 6, yaw_min, "smallest N: ", "ay_g", "Ay at smallest N",
                    "n_nm", "smallest N", "cn"),
  { "max_yaw_moment.min.yaw_acceleration_radps2", 6, "smallest N / I_zz", "rad/s²",
    OFF (yaw_min_accel_radps2), MMM_KPI_NONE },

  { "ride_and_roll.roll_gradient_deg_per_g", 7, "roll gradient", "deg/g",
    OFF (roll_gradient_deg_per_g), MMM_KPI_NONE },
  { "ride_and_roll.tlltd_percent", 7, "TLLTD (front share)", "%", OFF (tlltd_percent),
    MMM_KPI_NONE },
  { "ride_and_roll.roll_stiffness_front_nm_per_deg", 7, "roll stiffness front", "N·m/deg",
    OFF (roll_stiffness_front_nm_per_deg), MMM_KPI_NONE },
  { "ride_and_roll.roll_stiffness_rear_nm_per_deg", 7, "roll stiffness rear", "N·m/deg",
    OFF (roll_stiffness_rear_nm_per_deg), MMM_KPI_NONE },
  { "ride_and_roll.understeer_gradient_road_deg_per_g", 7, "understeer gradient (road wheel)",
    "deg/g", OFF (understeer_gradient_road_deg_per_g), MMM_KPI_NONE },
  { "ride_and_roll.understeer_gradient_steer_deg_per_g", 7, "understeer gradient (handwheel)",
    "deg/g", OFF (understeer_gradient_steer_deg_per_g), MMM_KPI_NONE },
};

static const char *const mmm_kpi_zone_titles[MMM_KPI_LIST_ZONES] = {
  "Corner entry (delta = beta = 0)", "Limit behaviour", "Limit car state", "Max steady state",
  "Max steady state car state",      "Max yaw moment",  "Ride and roll",
};
/* clang-format on */

const char *
mmm_kpi_list_zone_title (int zone)
{
  if (zone == 0)
    return "Sidecar: trim, tip limits, grip ratio";
  return zone >= 1 && zone <= MMM_KPI_LIST_ZONES ? mmm_kpi_zone_titles[zone - 1] : "";
}

static void
mmm_kpi_list_add (MmmKpiItem *items, int max, int *n, const char *key, int zone, const char *label,
                  const char *unit, MmmKpiValue value, bool edge)
{
  if (*n >= max)
    return;
  MmmKpiItem *it = &items[(*n)++];
  snprintf (it->key, sizeof it->key, "%s", key);
  snprintf (it->label, sizeof it->label, "%s", label);
  it->zone = zone;
  it->unit = unit;
  it->value = value;
  it->at_grid_edge = edge;
}

/* Zones 3 and 5: Fy, SA, Fz, IA per wheel, all unavailable with the state's reason when the
 * state is. */
static void
mmm_kpi_list_car_state (const MmmKpiCarState *s, const char *prefix, int zone, MmmKpiItem *items,
                        int max, int *n)
{
  static const struct
  {
    const char *key, *label, *unit;
    size_t offset;
  } fields[] = {
    { "fy_n", "Fy", "N", offsetof (MmmKpiWheel, fy_n) },
    { "sa_deg", "SA", "deg", offsetof (MmmKpiWheel, sa_deg) },
    { "fz_n", "Fz", "N", offsetof (MmmKpiWheel, fz_n) },
    { "ia_deg", "IA", "deg", offsetof (MmmKpiWheel, ia_deg) },
  };
  /* An unavailable state still lists a car's four wheels, so keys match an available one. */
  static const char *const car_wheels[] = { "fl", "fr", "rl", "rr" };
  int n_wheels = s->available ? s->n_wheels : 4;
  for (int w = 0; w < n_wheels && w < MMM_MAX_WHEELS; w++)
    {
      const char *wheel = s->available ? s->wheel_names[w] : car_wheels[w];
      for (size_t f = 0; f < sizeof fields / sizeof fields[0]; f++)
        {
          char key[MMM_KPI_LIST_KEY_MAX], label[64];
          snprintf (key, sizeof key, "%s.%s.%s", prefix, wheel, fields[f].key);
          snprintf (label, sizeof label, "%s %s", wheel, fields[f].label);
          MmmKpiValue v
              = s->available
                    ? *(const MmmKpiValue *)((const char *)&s->wheels[w] + fields[f].offset)
                    : mmm_kpi_unavailable (s->reason ? s->reason : "not computed");
          mmm_kpi_list_add (items, max, n, key, zone, label, fields[f].unit, v, false);
        }
    }
}

int
mmm_kpi_list (const MmmKpis *kpis, MmmKpiItem *items, int max)
{
  int n = 0;
  const char *base = (const char *)kpis;
  size_t n_scalars = sizeof mmm_kpi_scalars / sizeof mmm_kpi_scalars[0];
  /* Car states go after their zone's scalars: zone 3 after 2, zone 5 after 4. */
  for (int zone = 1; zone <= MMM_KPI_LIST_ZONES; zone++)
    {
      if (zone == 3)
        mmm_kpi_list_car_state (&kpis->limit_state, "limit_car_state", 3, items, max, &n);
      else if (zone == 5)
        mmm_kpi_list_car_state (&kpis->steady_state, "max_steady_state_car_state", 5, items, max,
                                &n);
      for (size_t i = 0; i < n_scalars; i++)
        {
          const MmmKpiScalar *s = &mmm_kpi_scalars[i];
          if (s->zone != zone)
            continue;
          MmmKpiValue v = *(const MmmKpiValue *)(base + s->offset);
          if (!v.available && v.reason == NULL)
            v.reason = "not computed";
          bool edge = s->edge_offset != MMM_KPI_NONE && *(const bool *)(base + s->edge_offset);
          mmm_kpi_list_add (items, max, &n, s->key, s->zone, s->label, s->unit, v, edge);
        }
    }
  return n;
}

int
mmm_kpi_list_find (const MmmKpiItem *items, int n, const char *key)
{
  for (int i = 0; i < n; i++)
    if (strcmp (items[i].key, key) == 0)
      return i;
  return -1;
}

/* "handwheel" → "handlebar" in a sidecar's label (its steer input). */
static void
mmm_kpi_list_handlebar (char *label, size_t size)
{
  char *p = strstr (label, "handwheel");
  if (p != NULL && (size_t)(p - label) + 9 <= size)
    memcpy (p, "handlebar", 9);
}

int
mmm_kpi_list_sidecar (const MmmSidecarKpis *kpis, MmmKpiItem *items, int max)
{
  int n = 0;
  MmmKpiItem side[MMM_KPI_LIST_MAX];
  for (int s = 0; s < 2; s++)
    {
      const char *name = s == 0 ? "left" : "right";
      int m = mmm_kpi_list (s == 0 ? &kpis->left : &kpis->right, side, MMM_KPI_LIST_MAX);
      for (int i = 0; i < m && n < max; i++)
        {
          MmmKpiItem *it = &items[n++];
          *it = side[i];
          snprintf (it->key, sizeof it->key, "%s.%.*s", name,
                    (int)(sizeof it->key - strlen (name) - 2), side[i].key);
          snprintf (it->label, sizeof it->label, "%s %.*s", name,
                    (int)(sizeof it->label - strlen (name) - 2), side[i].label);
          mmm_kpi_list_handlebar (it->label, sizeof it->label);
          /* In right turns N > 0 is understeer (mmm-kpi.h). */
          char *sign = s == 1 ? strstr (it->label, "(< 0 understeer)") : NULL;
          if (sign != NULL)
            sign[1] = '>';
        }
    }
  const MmmSidecarTrim *t = &kpis->trim;
  const char *no_trim = t->reason != NULL ? t->reason : "not computed";
  MmmKpiValue trim_delta
      = t->available ? mmm_kpi_value (t->delta_deg) : mmm_kpi_unavailable (no_trim);
  MmmKpiValue trim_beta
      = t->available ? mmm_kpi_value (t->beta_deg) : mmm_kpi_unavailable (no_trim);
  MmmKpiValue pull = t->pull_available ? mmm_kpi_value (t->pull_n_nm)
                                       : mmm_kpi_unavailable ("the pull could not be solved");
  mmm_kpi_list_add (items, max, &n, "left_right_grip_ratio.limit", 0, "grip ratio L/R, limit", "-",
                    kpis->grip_ratio_limit, false);
  mmm_kpi_list_add (items, max, &n, "left_right_grip_ratio.max_steady_state", 0,
                    "grip ratio L/R, steady state", "-", kpis->grip_ratio_steady, false);
  mmm_kpi_list_add (items, max, &n, "straight_line_trim.delta_deg", 0, "trim: handlebar delta",
                    "deg", trim_delta, false);
  mmm_kpi_list_add (items, max, &n, "straight_line_trim.beta_deg", 0, "trim: body slip beta", "deg",
                    trim_beta, false);
  mmm_kpi_list_add (items, max, &n, "straight_line_trim.pull_n_nm", 0, "pull N at delta = beta = 0",
                    "N·m", pull, false);
  mmm_kpi_list_add (items, max, &n, "tip_limit.left_turn.ay_g", 0, "tip limit, left turns", "g",
                    kpis->tip_limit_left_g, false);
  mmm_kpi_list_add (items, max, &n, "tip_limit.right_turn.ay_g", 0, "tip limit, right turns", "g",
                    kpis->tip_limit_right_g, false);
  return n;
}
