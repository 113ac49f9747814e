#include "mmm-study-names.h"

#include <glib/gi18n.h>
#include <math.h>
#include <string.h>

#include "mmm-setup-path.h"

/* Ranges a race engineer would try first; the few that depend on the car
 * (CG height, total roll stiffness) start around its own value. */
static const MmmStudyParamName mmm_study_params[] = {
  { "derived.roll_stiffness_front_share_pct", N_ ("Front roll stiffness share"), 40, 5, 60 },
  { "derived.roll_stiffness_total_nm_per_deg", N_ ("Total roll stiffness"), NAN, 0, 0 },
  { "derived.ackermann_factor", N_ ("Ackermann factor"), 0, 0.25, 1 },
  { "derived.static_toe_front_deg", N_ ("Front toe"), -0.5, 0.25, 0.5 },
  { "derived.static_toe_rear_deg", N_ ("Rear toe"), -0.5, 0.25, 0.5 },
  { "derived.static_camber_front_deg", N_ ("Front camber"), -3, 0.5, 0 },
  { "derived.static_camber_rear_deg", N_ ("Rear camber"), -3, 0.5, 0 },
  { "derived.tyre_pressure_kpa", N_ ("Tyre pressure"), 70, 10, 110 },
  { "derived.friction_scale", N_ ("Friction scale"), 0.9, 0.05, 1.1 },
  { "derived.cg_height_m", N_ ("CG height"), NAN, 0, 0 },
  { "derived.aero_balance_front_pct", N_ ("Aero balance (front share)"), 40, 5, 60 },
  { "derived.speed_kph", N_ ("Speed"), 40, 20, 100 },
  { NULL, NULL, 0, 0, 0 },
};

static const MmmStudyKpiName mmm_study_kpis[] = {
  { "grip_g", N_ ("Grip (limit lateral acceleration)"), N_ ("Grip"), TRUE },
  { "balance_nm", N_ ("Balance (yaw moment at the limit)"), N_ ("Balance"), TRUE },
  { "max_steady_ay_g", N_ ("Maximum steady-state lateral acceleration"), N_ ("Max steady Ay"),
    TRUE },
  { "understeer_gradient_deg_per_g", N_ ("Understeer gradient"), N_ ("US gradient"), TRUE },
  { "stability_index_per_g", N_ ("Stability index at maximum steady state"), N_ ("Stability index"),
    TRUE },
  { "yaw_max_nm", N_ ("Maximum yaw moment"), N_ ("Max yaw moment"), FALSE },
  { "entry_control_nm_per_deg", N_ ("Control at corner entry"), N_ ("Entry control"), FALSE },
  { "entry_stability_nm_per_deg", N_ ("Stability at corner entry"), N_ ("Entry stability"), FALSE },
  { "limit_control_nm_per_deg", N_ ("Control at the limit"), N_ ("Limit control"), FALSE },
  { "tlltd_pct", N_ ("Front lateral load transfer share"), N_ ("TLLTD"), FALSE },
  { "roll_gradient_deg_per_g", N_ ("Roll gradient"), N_ ("Roll gradient"), FALSE },
  { NULL, NULL, NULL, FALSE },
};

const MmmStudyParamName *
mmm_study_param_names (void)
{
  return mmm_study_params;
}

gboolean
mmm_study_param_name_applies (const char *path, MmmVehicleType type)
{
  for (const MmmSetupDerivedInfo *d = mmm_setup_derived_list (); d->path != NULL; d++)
    if (strcmp (d->path, path) == 0)
      return type == MMM_VEHICLE_SIDECAR ? d->sidecar : d->car;
  return TRUE;
}

const MmmStudyKpiName *
mmm_study_kpi_names (void)
{
  return mmm_study_kpis;
}

const MmmStudyKpiName *
mmm_study_kpi_name_find (const char *name)
{
  for (const MmmStudyKpiName *k = mmm_study_kpis; k->name != NULL; k++)
    if (g_strcmp0 (k->name, name) == 0)
      return k;
  return NULL;
}
