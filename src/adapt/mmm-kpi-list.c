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

/* δ, β, Ay, N and C_N of a point (MmmKpiLocation); where tells apart two points of a zone. */
#define MMM_KPI_LOCATION(prefix, zone, field, where, ay_label, n_label)                            \
  { prefix ".delta_deg", zone, where "steer delta", "deg", OFF (field.delta_deg),                  \
    OFF (field.at_grid_edge) },                                                                    \
  { prefix ".beta_deg", zone, where "body slip beta", "deg", OFF (field.beta_deg),                 \
    OFF (field.at_grid_edge) },                                                                    \
  { prefix ".ay_g", zone, ay_label, "g", OFF (field.ay_g), OFF (field.at_grid_edge) },             \
  { prefix ".n_nm", zone, n_label, "N·m", OFF (field.n_nm), OFF (field.at_grid_edge) },            \
  { prefix ".cn", zone, n_label " as C_N", "-", OFF (field.cn), OFF (field.at_grid_edge) }

static const MmmKpiScalar mmm_kpi_scalars[] = {
  MMM_KPI_DERIVATIVES ("entry", 1, entry),

  MMM_KPI_LOCATION ("limit", 2, limit, "", "grip", "balance (< 0 understeer)"),
  MMM_KPI_DERIVATIVES ("limit", 2, limit_derivatives),

  MMM_KPI_LOCATION ("steady", 4, steady, "", "max steady-state Ay", "residual N"),
  { "steady.yaw_rate_radps", 4, "yaw rate r", "rad/s", OFF (steady_yaw_rate_radps), MMM_KPI_NONE },
  { "steady.radius_m", 4, "radius R", "m", OFF (steady_radius_m), MMM_KPI_NONE },
  { "steady.stability_index_per_g", 4, "stability index (< 0 stable)", "1/g",
    OFF (steady_stability_index_per_g), MMM_KPI_NONE },
  MMM_KPI_DERIVATIVES ("steady", 4, steady_derivatives),
  MMM_KPI_LOCATION ("crossing", 4, crossing, "crossing: ", "best grid N = 0 crossing Ay",
                    "crossing residual N"),

  MMM_KPI_LOCATION ("yaw_max", 6, yaw_max, "largest N: ", "Ay at largest N", "largest N"),
  { "yaw_max.accel_radps2", 6, "largest N / I_zz", "rad/s²", OFF (yaw_max_accel_radps2),
    MMM_KPI_NONE },
  MMM_KPI_LOCATION ("yaw_min", 6, yaw_min, "smallest N: ", "Ay at smallest N", "smallest N"),
  { "yaw_min.accel_radps2", 6, "smallest N / I_zz", "rad/s²", OFF (yaw_min_accel_radps2),
    MMM_KPI_NONE },

  { "roll.gradient_deg_per_g", 7, "roll gradient", "deg/g", OFF (roll_gradient_deg_per_g),
    MMM_KPI_NONE },
  { "roll.tlltd_percent", 7, "TLLTD (front share)", "%", OFF (tlltd_percent), MMM_KPI_NONE },
  { "roll.stiffness_front_nm_per_deg", 7, "roll stiffness front", "N·m/deg",
    OFF (roll_stiffness_front_nm_per_deg), MMM_KPI_NONE },
  { "roll.stiffness_rear_nm_per_deg", 7, "roll stiffness rear", "N·m/deg",
    OFF (roll_stiffness_rear_nm_per_deg), MMM_KPI_NONE },
  { "roll.understeer_gradient_road_deg_per_g", 7, "understeer gradient (road wheel)", "deg/g",
    OFF (understeer_gradient_road_deg_per_g), MMM_KPI_NONE },
  { "roll.understeer_gradient_steer_deg_per_g", 7, "understeer gradient (steer input)", "deg/g",
    OFF (understeer_gradient_steer_deg_per_g), MMM_KPI_NONE },
};

static const char *const mmm_kpi_zone_titles[MMM_KPI_LIST_ZONES] = {
  "Corner entry (delta = beta = 0)", "Limit behaviour", "Limit car state", "Max steady state",
  "Max steady state car state",      "Max yaw moment",  "Ride and roll",
};
/* clang-format on */

const char *
mmm_kpi_list_zone_title (int zone)
{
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
          char key[48], label[64];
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
        mmm_kpi_list_car_state (&kpis->limit_state, "limit_state", 3, items, max, &n);
      else if (zone == 5)
        mmm_kpi_list_car_state (&kpis->steady_state, "steady_state", 5, items, max, &n);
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
