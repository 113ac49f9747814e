/* kpi.json: every KPI zone, with units in the key names. A KPI that is not
 * available is {"available": false, "reason": "..."}, never a made-up number. */
#include <math.h>
#include <string.h>

#include "cli-run-output.h"

static void
mmm_cli_json_string (FILE *out, const char *s)
{
  fputc ('"', out);
  for (const unsigned char *p = (const unsigned char *)s; *p; p++)
    {
      if (*p == '"' || *p == '\\')
        fprintf (out, "\\%c", *p);
      else if (*p < 0x20)
        fprintf (out, "\\u%04x", *p);
      else
        fputc (*p, out);
    }
  fputc ('"', out);
}

static void
mmm_cli_json_key (FILE *out, int indent, const char *key, bool *first)
{
  fprintf (out, "%s\n%*s", *first ? "" : ",", indent, "");
  *first = false;
  mmm_cli_json_string (out, key);
  fputs (": ", out);
}

static void
mmm_cli_json_number (FILE *out, double v)
{
  if (isfinite (v))
    fprintf (out, "%.10g", v);
  else
    fputs ("null", out);
}

static void
mmm_cli_json_value (FILE *out, int indent, const char *key, const MmmKpiValue *v, bool *first)
{
  mmm_cli_json_key (out, indent, key, first);
  if (v->available)
    {
      fputs ("{\"available\": true, \"value\": ", out);
      mmm_cli_json_number (out, v->value);
      fputs ("}", out);
    }
  else
    {
      fputs ("{\"available\": false, \"reason\": ", out);
      mmm_cli_json_string (out, v->reason != NULL ? v->reason : "not computed");
      fputs ("}", out);
    }
}

static void
mmm_cli_json_bool (FILE *out, int indent, const char *key, bool v, bool *first)
{
  mmm_cli_json_key (out, indent, key, first);
  fputs (v ? "true" : "false", out);
}

static void
mmm_cli_json_location (FILE *out, int indent, const MmmKpiLocation *loc, const char *ay_name,
                       const char *ay_g_name, const char *n_name, const char *cn_name, bool *first)
{
  mmm_cli_json_value (out, indent, "delta_deg", &loc->delta_deg, first);
  mmm_cli_json_value (out, indent, "beta_deg", &loc->beta_deg, first);
  mmm_cli_json_value (out, indent, ay_name, &loc->ay_mps2, first);
  mmm_cli_json_value (out, indent, ay_g_name, &loc->ay_g, first);
  mmm_cli_json_value (out, indent, n_name, &loc->n_nm, first);
  mmm_cli_json_value (out, indent, cn_name, &loc->cn, first);
  mmm_cli_json_bool (out, indent, "at_grid_edge", loc->at_grid_edge, first);
}

static void
mmm_cli_json_derivatives (FILE *out, int indent, const MmmKpiDerivatives *d, bool *first)
{
  mmm_cli_json_value (out, indent, "control_nm_per_deg", &d->control_nm_per_deg, first);
  mmm_cli_json_value (out, indent, "control_cn_per_deg", &d->control_cn_per_deg, first);
  mmm_cli_json_value (out, indent, "stability_nm_per_deg", &d->stability_nm_per_deg, first);
  mmm_cli_json_value (out, indent, "stability_cn_per_deg", &d->stability_cn_per_deg, first);
  mmm_cli_json_value (out, indent, "dn_day_iso_delta_nm_per_g", &d->dn_day_iso_delta_nm_per_g,
                      first);
  mmm_cli_json_value (out, indent, "dcn_day_iso_delta_per_g", &d->dcn_day_iso_delta_per_g, first);
  mmm_cli_json_value (out, indent, "dn_day_iso_beta_nm_per_g", &d->dn_day_iso_beta_nm_per_g, first);
  mmm_cli_json_value (out, indent, "dcn_day_iso_beta_per_g", &d->dcn_day_iso_beta_per_g, first);
}

static void
mmm_cli_json_car_state (FILE *out, int indent, const char *key, const MmmKpiCarState *s,
                        bool *first)
{
  mmm_cli_json_key (out, indent, key, first);
  fputs ("{", out);
  bool f = true;
  mmm_cli_json_bool (out, indent + 2, "available", s->available, &f);
  if (!s->available)
    {
      mmm_cli_json_key (out, indent + 2, "reason", &f);
      mmm_cli_json_string (out, s->reason != NULL ? s->reason : "not computed");
    }
  else
    for (int i = 0; i < s->n_wheels; i++)
      {
        const MmmKpiWheel *w = &s->wheels[i];
        mmm_cli_json_key (out, indent + 2, s->wheel_names[i], &f);
        fputs ("{", out);
        bool g = true;
        mmm_cli_json_value (out, indent + 4, "fy_n", &w->fy_n, &g);
        mmm_cli_json_value (out, indent + 4, "sa_deg", &w->sa_deg, &g);
        mmm_cli_json_value (out, indent + 4, "fz_n", &w->fz_n, &g);
        mmm_cli_json_value (out, indent + 4, "ia_deg", &w->ia_deg, &g);
        mmm_cli_json_value (out, indent + 4, "fx_n", &w->fx_n, &g);
        mmm_cli_json_value (out, indent + 4, "mz_nm", &w->mz_nm, &g);
        mmm_cli_json_bool (out, indent + 4, "lifted", w->lifted, &g);
        fprintf (out, "\n%*s}", indent + 2, "");
      }
  fprintf (out, "\n%*s}", indent, "");
}

static void
mmm_cli_json_open (FILE *out, int indent, const char *key, bool *first)
{
  mmm_cli_json_key (out, indent, key, first);
  fputs ("{", out);
}

static void
mmm_cli_json_close (FILE *out, int indent)
{
  fprintf (out, "\n%*s}", indent, "");
}

int
mmm_cli_run_write_kpi_json (FILE *out, const MmmCliRunResult *r)
{
  const MmmKpis *k = r->kpis;
  const MmmGrid *grid = r->grid;
  bool first = true, f;
  fputs ("{", out);
  mmm_cli_json_key (out, 2, "setup", &first);
  mmm_cli_json_string (out, r->setup->name);
  mmm_cli_json_key (out, 2, "vehicle", &first);
  mmm_cli_json_string (out, r->setup->vehicle_type == MMM_VEHICLE_CAR ? "car" : "sidecar");
  mmm_cli_json_key (out, 2, "side", &first);
  mmm_cli_json_string (out, "left_turn");
  mmm_cli_json_key (out, 2, "speed_kph", &first);
  mmm_cli_json_number (out, grid->speed_mps * 3.6);

  mmm_cli_json_open (out, 2, "grid", &first);
  f = true;
  int valid = 0, unconverged = 0, rollover = 0;
  for (long i = 0; i < (long)grid->n_delta * grid->n_beta; i++)
    {
      const MmmPoint *p = &grid->points[i];
      valid += mmm_point_is_valid (p);
      unconverged += !p->converged;
      rollover += (p->flags & MMM_POINT_ROLLOVER) != 0;
    }
  mmm_cli_json_key (out, 4, "delta_min_deg", &f);
  mmm_cli_json_number (out, grid->delta_deg[0]);
  mmm_cli_json_key (out, 4, "delta_max_deg", &f);
  mmm_cli_json_number (out, grid->delta_deg[grid->n_delta - 1]);
  mmm_cli_json_key (out, 4, "delta_step_deg", &f);
  mmm_cli_json_number (out, grid->delta_step_deg);
  mmm_cli_json_key (out, 4, "beta_min_deg", &f);
  mmm_cli_json_number (out, grid->beta_deg[0]);
  mmm_cli_json_key (out, 4, "beta_max_deg", &f);
  mmm_cli_json_number (out, grid->beta_deg[grid->n_beta - 1]);
  mmm_cli_json_key (out, 4, "beta_step_deg", &f);
  mmm_cli_json_number (out, grid->beta_step_deg);
  mmm_cli_json_key (out, 4, "points", &f);
  fprintf (out, "%d", grid->n_delta * grid->n_beta);
  mmm_cli_json_key (out, 4, "valid_points", &f);
  fprintf (out, "%d", valid);
  mmm_cli_json_key (out, 4, "not_converged_points", &f);
  fprintf (out, "%d", unconverged);
  mmm_cli_json_key (out, 4, "rollover_points", &f);
  fprintf (out, "%d", rollover);
  mmm_cli_json_key (out, 4, "tolerance_mps2", &f);
  mmm_cli_json_number (out, grid->tolerance_mps2);
  mmm_cli_json_key (out, 4, "iterations", &f);
  fprintf (out, "%ld", grid->total_iterations);
  mmm_cli_json_close (out, 2);

  mmm_cli_json_open (out, 2, "corner_entry", &first);
  f = true;
  mmm_cli_json_bool (out, 4, "from_grid", k->entry_from_grid, &f);
  mmm_cli_json_derivatives (out, 4, &k->entry, &f);
  mmm_cli_json_close (out, 2);

  mmm_cli_json_open (out, 2, "limit", &first);
  f = true;
  mmm_cli_json_location (out, 4, &k->limit, "grip_mps2", "grip_g", "balance_nm", "balance_cn", &f);
  mmm_cli_json_derivatives (out, 4, &k->limit_derivatives, &f);
  mmm_cli_json_close (out, 2);
  mmm_cli_json_car_state (out, 2, "limit_car_state", &k->limit_state, &first);

  mmm_cli_json_open (out, 2, "max_steady_state", &first);
  f = true;
  mmm_cli_json_location (out, 4, &k->steady, "ay_mps2", "ay_g", "residual_n_nm", "residual_cn", &f);
  mmm_cli_json_value (out, 4, "yaw_rate_radps", &k->steady_yaw_rate_radps, &f);
  mmm_cli_json_value (out, 4, "radius_m", &k->steady_radius_m, &f);
  mmm_cli_json_value (out, 4, "stability_index_per_g", &k->steady_stability_index_per_g, &f);
  mmm_cli_json_derivatives (out, 4, &k->steady_derivatives, &f);
  mmm_cli_json_open (out, 4, "grid_crossing", &f);
  bool g = true;
  mmm_cli_json_key (out, 6, "line", &g);
  mmm_cli_json_string (out, k->crossing.ay_mps2.available
                                ? (k->crossing_iso_delta ? "iso_delta" : "iso_beta")
                                : "none");
  mmm_cli_json_key (out, 6, "crossings", &g);
  fprintf (out, "%d", k->n_crossings);
  mmm_cli_json_location (out, 6, &k->crossing, "ay_interpolated_mps2", "ay_interpolated_g",
                         "residual_n_nm", "residual_cn", &g);
  mmm_cli_json_value (out, 6, "ay_fresh_mps2", &k->crossing_ay_fresh_mps2, &g);
  mmm_cli_json_close (out, 4);
  mmm_cli_json_close (out, 2);
  mmm_cli_json_car_state (out, 2, "max_steady_state_car_state", &k->steady_state, &first);

  mmm_cli_json_open (out, 2, "max_yaw_moment", &first);
  f = true;
  mmm_cli_json_open (out, 4, "max", &f);
  g = true;
  mmm_cli_json_location (out, 6, &k->yaw_max, "ay_mps2", "ay_g", "n_nm", "cn", &g);
  mmm_cli_json_value (out, 6, "yaw_acceleration_radps2", &k->yaw_max_accel_radps2, &g);
  mmm_cli_json_close (out, 4);
  mmm_cli_json_open (out, 4, "min", &f);
  g = true;
  mmm_cli_json_location (out, 6, &k->yaw_min, "ay_mps2", "ay_g", "n_nm", "cn", &g);
  mmm_cli_json_value (out, 6, "yaw_acceleration_radps2", &k->yaw_min_accel_radps2, &g);
  mmm_cli_json_close (out, 4);
  mmm_cli_json_close (out, 2);

  mmm_cli_json_open (out, 2, "ride_and_roll", &first);
  f = true;
  mmm_cli_json_value (out, 4, "roll_gradient_deg_per_g", &k->roll_gradient_deg_per_g, &f);
  mmm_cli_json_value (out, 4, "tlltd_percent", &k->tlltd_percent, &f);
  mmm_cli_json_value (out, 4, "roll_stiffness_front_nm_per_deg",
                      &k->roll_stiffness_front_nm_per_deg, &f);
  mmm_cli_json_value (out, 4, "roll_stiffness_rear_nm_per_deg", &k->roll_stiffness_rear_nm_per_deg,
                      &f);
  mmm_cli_json_value (out, 4, "understeer_gradient_road_deg_per_g",
                      &k->understeer_gradient_road_deg_per_g, &f);
  mmm_cli_json_value (out, 4, "understeer_gradient_steer_deg_per_g",
                      &k->understeer_gradient_steer_deg_per_g, &f);
  mmm_cli_json_key (out, 4, "understeer_points", &f);
  fprintf (out, "%d", k->understeer_points);
  mmm_cli_json_close (out, 2);

  if (r->line != NULL)
    {
      mmm_cli_json_open (out, 2, "steady_state_line", &first);
      f = true;
      mmm_cli_json_key (out, 4, "points", &f);
      fprintf (out, "%d", r->line->n_points);
      mmm_cli_json_key (out, 4, "step_deg", &f);
      mmm_cli_json_number (out, r->line->step_deg);
      mmm_cli_json_key (out, 4, "end_reason_left_turn", &f);
      mmm_cli_json_string (out, r->line->end_reason_positive);
      mmm_cli_json_key (out, 4, "end_reason_right_turn", &f);
      mmm_cli_json_string (out, r->line->end_reason_negative);
      mmm_cli_json_close (out, 2);
    }
  fputs ("\n}\n", out);
  return ferror (out) ? -1 : 0;
}
