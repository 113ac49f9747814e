/* The KPI columns of a study (mmm-study-runner.h): the KPI list of mmm-kpi-list.h,
 * both sides of a sidecar, and the short names a study's `kpis:` may use. */
#include <stdio.h>
#include <string.h>

#include "mmm-study-runner.h"
#include "mmm-edit-distance.h"
#include "mmm-setup-path.h"

/* Short names for the KPIs plotted most, each a key of mmm_kpi_list. */
static const char *const mmm_study_runner_aliases[] = {
  "grip_g",
  "limit.grip_g",
  "balance_nm",
  "limit.balance_nm",
  "balance_cn",
  "limit.balance_cn",
  "limit_control_nm_per_deg",
  "limit.control_nm_per_deg",
  "limit_stability_nm_per_deg",
  "limit.stability_nm_per_deg",
  "entry_control_nm_per_deg",
  "corner_entry.control_nm_per_deg",
  "entry_stability_nm_per_deg",
  "corner_entry.stability_nm_per_deg",
  "max_steady_ay_g",
  "max_steady_state.ay_g",
  "steady_delta_deg",
  "max_steady_state.delta_deg",
  "steady_radius_m",
  "max_steady_state.radius_m",
  "stability_index_per_g",
  "max_steady_state.stability_index_per_g",
  "yaw_max_nm",
  "max_yaw_moment.max.n_nm",
  "yaw_min_nm",
  "max_yaw_moment.min.n_nm",
  "roll_gradient_deg_per_g",
  "ride_and_roll.roll_gradient_deg_per_g",
  "tlltd_pct",
  "ride_and_roll.tlltd_percent",
  "roll_stiffness_front_nm_per_deg",
  "ride_and_roll.roll_stiffness_front_nm_per_deg",
  "roll_stiffness_rear_nm_per_deg",
  "ride_and_roll.roll_stiffness_rear_nm_per_deg",
  "understeer_gradient_deg_per_g",
  "ride_and_roll.understeer_gradient_road_deg_per_g",
  "understeer_gradient_steer_deg_per_g",
  "ride_and_roll.understeer_gradient_steer_deg_per_g",
  /* a sidecar's extras, by their names before the keys followed kpi.json */
  "grip_ratio_limit",
  "left_right_grip_ratio.limit",
  "grip_ratio_steady",
  "left_right_grip_ratio.max_steady_state",
  "tip_limit_left_g",
  "tip_limit.left_turn.ay_g",
  "tip_limit_right_g",
  "tip_limit.right_turn.ay_g",
  NULL,
  NULL,
};

const char *const *
mmm_study_runner_kpi_aliases (void)
{
  return mmm_study_runner_aliases;
}

int
mmm_study_runner_kpi_items (const MmmRunResult *run, const MmmSidecarKpis *sidecar,
                            MmmKpiItem *items, int max)
{
  if (sidecar == NULL)
    return mmm_kpi_list (&run->kpis, items, max);
  return mmm_kpi_list_sidecar (sidecar, items, max);
}

/* A sidecar's extras: keys without a side. */
static bool
mmm_study_runner_kpi_extra (const char *key)
{
  return strncmp (key, "left_right_grip_ratio.", 22) == 0
         || strncmp (key, "straight_line_trim.", 19) == 0 || strncmp (key, "tip_limit.", 10) == 0;
}

/* Whether key is one of the list's (a car's run, or a sidecar's extras). */
static bool
mmm_study_runner_kpi_known (const char *key)
{
  if (mmm_study_runner_kpi_extra (key))
    {
      static const MmmSidecarKpis empty_sidecar;
      MmmKpiItem items[MMM_KPI_LIST_SIDECAR_MAX];
      int n = mmm_kpi_list_sidecar (&empty_sidecar, items, MMM_KPI_LIST_SIDECAR_MAX);
      return mmm_kpi_list_find (items, n, key) >= 0;
    }
  /* The list's keys, from an empty KPI set (its key set does not depend on
     the values; car states list the four wheels fl..rr). */
  static const MmmKpis empty;
  MmmKpiItem items[MMM_KPI_LIST_MAX];
  int n = mmm_kpi_list (&empty, items, MMM_KPI_LIST_MAX);
  return mmm_kpi_list_find (items, n, key) >= 0;
}

int
mmm_study_runner_kpi_resolve (const char *name, bool sidecar, char keys[2][64],
                              const char **suggestion)
{
  *suggestion = NULL;
  const char *key = name;
  for (const char *const *a = mmm_study_runner_aliases; *a != NULL; a += 2)
    if (strcmp (a[0], name) == 0)
      key = a[1];
  /* "left.grip_g" / "right.limit.ay_g" pick one side of a sidecar. */
  const char *side = NULL;
  if (sidecar && (strncmp (name, "left.", 5) == 0 || strncmp (name, "right.", 6) == 0))
    {
      side = name[0] == 'l' ? "left" : "right";
      const char *rest = name + strlen (side) + 1;
      key = rest;
      for (const char *const *a = mmm_study_runner_aliases; *a != NULL; a += 2)
        if (strcmp (a[0], rest) == 0)
          key = a[1];
    }
  if (mmm_study_runner_kpi_known (key))
    {
      bool extra = mmm_study_runner_kpi_extra (key);
      if (!sidecar || extra)
        {
          snprintf (keys[0], 64, "%s", key);
          return 1;
        }
      if (side != NULL)
        {
          snprintf (keys[0], 64, "%s.%.56s", side, key);
          return 1;
        }
      snprintf (keys[0], 64, "left.%.56s", key);
      snprintf (keys[1], 64, "right.%.56s", key);
      return 2;
    }
  size_t best = (size_t)-1;
  for (const char *const *a = mmm_study_runner_aliases; *a != NULL; a += 2)
    for (int i = 0; i < 2; i++)
      {
        size_t d = mmm_edit_distance (name, a[i]);
        if (d < best)
          best = d, *suggestion = a[0];
      }
  if (best > strlen (name) / 2)
    *suggestion = NULL;
  return 0;
}
