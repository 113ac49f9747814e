/* The KPI columns of a study (cli-study.h): the KPI list of mmm-kpi-list.h,
 * both sides of a sidecar, and the short names a study's `kpis:` may use. */
#include <stdio.h>
#include <string.h>

#include "cli-study.h"
#include "mmm-setup-path.h"

/* Short names for the KPIs plotted most, each a key of mmm_kpi_list. */
static const char *const mmm_cli_study_aliases[] = {
  "grip_g", "limit.ay_g",
  "balance_nm", "limit.n_nm",
  "balance_cn", "limit.cn",
  "limit_control_nm_per_deg", "limit.control_nm_per_deg",
  "limit_stability_nm_per_deg", "limit.stability_nm_per_deg",
  "entry_control_nm_per_deg", "entry.control_nm_per_deg",
  "entry_stability_nm_per_deg", "entry.stability_nm_per_deg",
  "max_steady_ay_g", "steady.ay_g",
  "steady_delta_deg", "steady.delta_deg",
  "steady_radius_m", "steady.radius_m",
  "stability_index_per_g", "steady.stability_index_per_g",
  "yaw_max_nm", "yaw_max.n_nm",
  "yaw_min_nm", "yaw_min.n_nm",
  "roll_gradient_deg_per_g", "roll.gradient_deg_per_g",
  "tlltd_pct", "roll.tlltd_percent",
  "roll_stiffness_front_nm_per_deg", "roll.stiffness_front_nm_per_deg",
  "roll_stiffness_rear_nm_per_deg", "roll.stiffness_rear_nm_per_deg",
  "understeer_gradient_deg_per_g", "roll.understeer_gradient_road_deg_per_g",
  "understeer_gradient_steer_deg_per_g", "roll.understeer_gradient_steer_deg_per_g",
  NULL, NULL,
};

const char *const *
mmm_cli_study_kpi_aliases (void)
{
  return mmm_cli_study_aliases;
}

static void
mmm_cli_study_kpi_add (MmmKpiItem *items, int max, int *n, const char *key, const char *label,
                       const char *unit, MmmKpiValue value)
{
  if (*n >= max)
    return;
  MmmKpiItem *it = &items[(*n)++];
  memset (it, 0, sizeof *it);
  snprintf (it->key, sizeof it->key, "%s", key);
  snprintf (it->label, sizeof it->label, "%s", label);
  it->zone = 2;
  it->unit = unit;
  it->value = value;
}

int
mmm_cli_study_kpi_items (const MmmRunResult *run, const MmmSidecarKpis *sidecar,
                         MmmKpiItem *items, int max)
{
  if (sidecar == NULL)
    return mmm_kpi_list (&run->kpis, items, max);
  int n = 0;
  MmmKpiItem side[MMM_KPI_LIST_MAX];
  for (int s = 0; s < 2; s++)
    {
      int m = mmm_kpi_list (s == 0 ? &sidecar->left : &sidecar->right, side, MMM_KPI_LIST_MAX);
      for (int i = 0; i < m && n < max; i++)
        {
          items[n] = side[i];
          snprintf (items[n].key, sizeof items[n].key, "%s.%.40s", s == 0 ? "left" : "right",
                    side[i].key);
          snprintf (items[n].label, sizeof items[n].label, "%s %.50s", s == 0 ? "left" : "right",
                    side[i].label);
          n++;
        }
    }
  mmm_cli_study_kpi_add (items, max, &n, "grip_ratio_limit", "grip ratio left / right (limit)",
                         "-", sidecar->grip_ratio_limit);
  mmm_cli_study_kpi_add (items, max, &n, "grip_ratio_steady",
                         "grip ratio left / right (steady state)", "-",
                         sidecar->grip_ratio_steady);
  mmm_cli_study_kpi_add (items, max, &n, "tip_limit_left_g", "tip limit left", "g",
                         sidecar->tip_limit_left_g);
  mmm_cli_study_kpi_add (items, max, &n, "tip_limit_right_g", "tip limit right", "g",
                         sidecar->tip_limit_right_g);
  return n;
}

/* Whether key is one of the list's (a car's run, or a sidecar's extras). */
static bool
mmm_cli_study_kpi_known (const char *key)
{
  static const char *const extras[]
      = { "grip_ratio_limit", "grip_ratio_steady", "tip_limit_left_g", "tip_limit_right_g", NULL };
  for (const char *const *e = extras; *e != NULL; e++)
    if (strcmp (*e, key) == 0)
      return true;
  /* The list's keys, from an empty KPI set (its key set does not depend on
     the values; car states list the four wheels fl..rr). */
  static const MmmKpis empty;
  MmmKpiItem items[MMM_KPI_LIST_MAX];
  int n = mmm_kpi_list (&empty, items, MMM_KPI_LIST_MAX);
  return mmm_kpi_list_find (items, n, key) >= 0;
}

int
mmm_cli_study_kpi_resolve (const char *name, bool sidecar, char keys[2][64],
                           const char **suggestion)
{
  *suggestion = NULL;
  const char *key = name;
  for (const char *const *a = mmm_cli_study_aliases; *a != NULL; a += 2)
    if (strcmp (a[0], name) == 0)
      key = a[1];
  /* "left.grip_g" / "right.limit.ay_g" pick one side of a sidecar. */
  const char *side = NULL;
  if (sidecar && (strncmp (name, "left.", 5) == 0 || strncmp (name, "right.", 6) == 0))
    {
      side = name[0] == 'l' ? "left" : "right";
      const char *rest = name + strlen (side) + 1;
      key = rest;
      for (const char *const *a = mmm_cli_study_aliases; *a != NULL; a += 2)
        if (strcmp (a[0], rest) == 0)
          key = a[1];
    }
  if (mmm_cli_study_kpi_known (key))
    {
      bool extra = strncmp (key, "grip_ratio", 10) == 0 || strncmp (key, "tip_limit", 9) == 0;
      if (!sidecar || extra)
        {
          snprintf (keys[0], 64, "%s", key);
          return 1;
        }
      if (side != NULL)
        {
          snprintf (keys[0], 64, "%s.%.50s", side, key);
          return 1;
        }
      snprintf (keys[0], 64, "left.%.50s", key);
      snprintf (keys[1], 64, "right.%.50s", key);
      return 2;
    }
  size_t best = (size_t)-1;
  for (const char *const *a = mmm_cli_study_aliases; *a != NULL; a += 2)
    for (int i = 0; i < 2; i++)
      {
        size_t d = mmm_setup_name_distance (name, a[i]);
        if (d < best)
          best = d, *suggestion = a[0];
      }
  if (best > strlen (name) / 2)
    *suggestion = NULL;
  return 0;
}
