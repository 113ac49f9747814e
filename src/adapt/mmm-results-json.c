/* kpi.json: every KPI zone, with units in the key names. A KPI that is not
 * available is {"available": false, "reason": "..."}, never a made-up number. */
#include "mmm-results-json.h"

#include <math.h>
#include <stdbool.h>
#include <string.h>

static void
mmm_results_json_string (FILE *out, const char *s)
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
mmm_results_json_key (FILE *out, int indent, const char *key, bool *first)
{
  fprintf (out, "%s\n%*s", *first ? "" : ",", indent, "");
  *first = false;
  mmm_results_json_string (out, key);
  fputs (": ", out);
}

static void
mmm_results_json_number (FILE *out, double v)
{
  if (isfinite (v))
    mmm_results_write_number (out, 10, v);
  else
    fputs ("null", out);
}

static void
mmm_results_json_value (FILE *out, int indent, const char *key, const MmmKpiValue *v, bool *first)
{
  mmm_results_json_key (out, indent, key, first);
  if (v->available)
    {
      fputs ("{\"available\": true, \"value\": ", out);
      mmm_results_json_number (out, v->value);
      fputs ("}", out);
    }
  else
    {
      fputs ("{\"available\": false, \"reason\": ", out);
      mmm_results_json_string (out, v->reason != NULL ? v->reason : "not computed");
      fputs ("}", out);
    }
}

static void
mmm_results_json_bool (FILE *out, int indent, const char *key, bool v, bool *first)
{
  mmm_results_json_key (out, indent, key, first);
  fputs (v ? "true" : "false", out);
}

static void
mmm_results_json_location (FILE *out, int indent, const MmmKpiLocation *loc, const char *ay_name,
                           const char *ay_g_name, const char *n_name, const char *cn_name,
                           bool *first)
{
  mmm_results_json_value (out, indent, "delta_deg", &loc->delta_deg, first);
  mmm_results_json_value (out, indent, "beta_deg", &loc->beta_deg, first);
  mmm_results_json_value (out, indent, ay_name, &loc->ay_mps2, first);
  mmm_results_json_value (out, indent, ay_g_name, &loc->ay_g, first);
  mmm_results_json_value (out, indent, n_name, &loc->n_nm, first);
  mmm_results_json_value (out, indent, cn_name, &loc->cn, first);
  mmm_results_json_bool (out, indent, "at_grid_edge", loc->at_grid_edge, first);
}

static void
mmm_results_json_derivatives (FILE *out, int indent, const MmmKpiDerivatives *d, bool *first)
{
  mmm_results_json_value (out, indent, "control_nm_per_deg", &d->control_nm_per_deg, first);
  mmm_results_json_value (out, indent, "control_cn_per_deg", &d->control_cn_per_deg, first);
  mmm_results_json_value (out, indent, "stability_nm_per_deg", &d->stability_nm_per_deg, first);
  mmm_results_json_value (out, indent, "stability_cn_per_deg", &d->stability_cn_per_deg, first);
  mmm_results_json_value (out, indent, "dn_day_iso_delta_nm_per_g", &d->dn_day_iso_delta_nm_per_g,
                          first);
  mmm_results_json_value (out, indent, "dcn_day_iso_delta_per_g", &d->dcn_day_iso_delta_per_g,
                          first);
  mmm_results_json_value (out, indent, "dn_day_iso_beta_nm_per_g", &d->dn_day_iso_beta_nm_per_g,
                          first);
  mmm_results_json_value (out, indent, "dcn_day_iso_beta_per_g", &d->dcn_day_iso_beta_per_g, first);
}

static void
mmm_results_json_car_state (FILE *out, int indent, const char *key, const MmmKpiCarState *s,
                            bool *first)
{
  mmm_results_json_key (out, indent, key, first);
  fputs ("{", out);
  bool f = true;
  mmm_results_json_bool (out, indent + 2, "available", s->available, &f);
  if (!s->available)
    {
      mmm_results_json_key (out, indent + 2, "reason", &f);
      mmm_results_json_string (out, s->reason != NULL ? s->reason : "not computed");
    }
  else
    for (int i = 0; i < s->n_wheels; i++)
      {
        const MmmKpiWheel *w = &s->wheels[i];
        mmm_results_json_key (out, indent + 2, s->wheel_names[i], &f);
        fputs ("{", out);
        bool g = true;
        mmm_results_json_value (out, indent + 4, "fy_n", &w->fy_n, &g);
        mmm_results_json_value (out, indent + 4, "sa_deg", &w->sa_deg, &g);
        mmm_results_json_value (out, indent + 4, "fz_n", &w->fz_n, &g);
        mmm_results_json_value (out, indent + 4, "ia_deg", &w->ia_deg, &g);
        mmm_results_json_value (out, indent + 4, "fx_n", &w->fx_n, &g);
        mmm_results_json_value (out, indent + 4, "mz_nm", &w->mz_nm, &g);
        mmm_results_json_bool (out, indent + 4, "lifted", w->lifted, &g);
        fprintf (out, "\n%*s}", indent + 2, "");
      }
  fprintf (out, "\n%*s}", indent, "");
}

static void
mmm_results_json_open (FILE *out, int indent, const char *key, bool *first)
{
  mmm_results_json_key (out, indent, key, first);
  fputs ("{", out);
}

static void
mmm_results_json_close (FILE *out, int indent)
{
  fprintf (out, "\n%*s}", indent, "");
}

/* The seven zones of one turn direction, as members of the object being
 * written at indent base. */
static void
mmm_results_json_zones (FILE *out, int base, const MmmGrid *grid, const MmmKpis *k, bool *first)
{
  bool f, g;
  mmm_results_json_open (out, base, "corner_entry", first);
  f = true;
  mmm_results_json_bool (out, base + 2, "from_grid", k->entry_from_grid, &f);
  mmm_results_json_derivatives (out, base + 2, &k->entry, &f);
  mmm_results_json_close (out, base);

  mmm_results_json_open (out, base, "limit", first);
  f = true;
  mmm_results_json_location (out, base + 2, &k->limit, "grip_mps2", "grip_g", "balance_nm",
                             "balance_cn", &f);
  /* What the number means: a tyre limit, or rollover / wheel lift / the grid's edge. */
  const char *limited_by = mmm_results_limited_by (grid, k);
  mmm_results_json_key (out, base + 2, "limited_by", &f);
  mmm_results_json_string (out, limited_by != NULL ? limited_by : "unknown");
  mmm_results_json_derivatives (out, base + 2, &k->limit_derivatives, &f);
  mmm_results_json_close (out, base);
  mmm_results_json_car_state (out, base, "limit_car_state", &k->limit_state, first);

  mmm_results_json_open (out, base, "max_steady_state", first);
  f = true;
  mmm_results_json_location (out, base + 2, &k->steady, "ay_mps2", "ay_g", "residual_n_nm",
                             "residual_cn", &f);
  mmm_results_json_value (out, base + 2, "yaw_rate_radps", &k->steady_yaw_rate_radps, &f);
  mmm_results_json_value (out, base + 2, "radius_m", &k->steady_radius_m, &f);
  mmm_results_json_value (out, base + 2, "stability_index_per_g", &k->steady_stability_index_per_g,
                          &f);
  mmm_results_json_derivatives (out, base + 2, &k->steady_derivatives, &f);
  mmm_results_json_open (out, base + 2, "grid_crossing", &f);
  g = true;
  mmm_results_json_key (out, base + 4, "line", &g);
  mmm_results_json_string (out, k->crossing.ay_mps2.available
                                    ? (k->crossing_iso_delta ? "iso_delta" : "iso_beta")
                                    : "none");
  mmm_results_json_key (out, base + 4, "crossings", &g);
  fprintf (out, "%d", k->n_crossings);
  mmm_results_json_location (out, base + 4, &k->crossing, "ay_interpolated_mps2",
                             "ay_interpolated_g", "residual_n_nm", "residual_cn", &g);
  mmm_results_json_value (out, base + 4, "ay_fresh_mps2", &k->crossing_ay_fresh_mps2, &g);
  mmm_results_json_close (out, base + 2);
  mmm_results_json_close (out, base);
  mmm_results_json_car_state (out, base, "max_steady_state_car_state", &k->steady_state, first);

  mmm_results_json_open (out, base, "max_yaw_moment", first);
  f = true;
  mmm_results_json_open (out, base + 2, "max", &f);
  g = true;
  mmm_results_json_location (out, base + 4, &k->yaw_max, "ay_mps2", "ay_g", "n_nm", "cn", &g);
  mmm_results_json_value (out, base + 4, "yaw_acceleration_radps2", &k->yaw_max_accel_radps2, &g);
  mmm_results_json_close (out, base + 2);
  mmm_results_json_open (out, base + 2, "min", &f);
  g = true;
  mmm_results_json_location (out, base + 4, &k->yaw_min, "ay_mps2", "ay_g", "n_nm", "cn", &g);
  mmm_results_json_value (out, base + 4, "yaw_acceleration_radps2", &k->yaw_min_accel_radps2, &g);
  mmm_results_json_close (out, base + 2);
  mmm_results_json_close (out, base);

  mmm_results_json_open (out, base, "ride_and_roll", first);
  f = true;
  mmm_results_json_value (out, base + 2, "roll_gradient_deg_per_g", &k->roll_gradient_deg_per_g,
                          &f);
  mmm_results_json_value (out, base + 2, "tlltd_percent", &k->tlltd_percent, &f);
  mmm_results_json_value (out, base + 2, "roll_stiffness_front_nm_per_deg",
                          &k->roll_stiffness_front_nm_per_deg, &f);
  mmm_results_json_value (out, base + 2, "roll_stiffness_rear_nm_per_deg",
                          &k->roll_stiffness_rear_nm_per_deg, &f);
  mmm_results_json_value (out, base + 2, "understeer_gradient_road_deg_per_g",
                          &k->understeer_gradient_road_deg_per_g, &f);
  mmm_results_json_value (out, base + 2, "understeer_gradient_steer_deg_per_g",
                          &k->understeer_gradient_steer_deg_per_g, &f);
  mmm_results_json_key (out, base + 2, "understeer_points", &f);
  fprintf (out, "%d", k->understeer_points);
  mmm_results_json_close (out, base);
}

/* A sidecar: both turn directions with the same zones, their grip ratio,
 * the straight-line trim and pull, and the tip limits (MODEL.md §10). */
static void
mmm_results_json_sidecar (FILE *out, const MmmGrid *grid, const MmmSidecarKpis *sk, bool *first)
{
  const MmmKpis *sides[2] = { &sk->left, &sk->right };
  const char *names[2] = { "left", "right" };
  for (int i = 0; i < 2; i++)
    {
      mmm_results_json_open (out, 2, names[i], first);
      bool f = true;
      mmm_results_json_key (out, 4, "turns", &f);
      mmm_results_json_string (out, i == 0 ? "Ay > 0; balance N < 0 is understeer"
                                           : "Ay < 0; balance N > 0 is understeer");
      mmm_results_json_key (out, 4, "balance", &f);
      const MmmKpiLocation *lim = &sides[i]->limit;
      mmm_results_json_string (
          out, lim->n_nm.available ? mmm_kpi_balance_name (
                   i ? MMM_KPI_SIDE_RIGHT : MMM_KPI_SIDE_LEFT, lim->n_nm.value, lim->cn.value)
                                   : "unknown");
      mmm_results_json_zones (out, 4, grid, sides[i], &f);
      mmm_results_json_close (out, 2);
    }
  mmm_results_json_open (out, 2, "left_right_grip_ratio", first);
  bool f = true;
  mmm_results_json_value (out, 4, "limit", &sk->grip_ratio_limit, &f);
  mmm_results_json_value (out, 4, "max_steady_state", &sk->grip_ratio_steady, &f);
  mmm_results_json_close (out, 2);

  const MmmSidecarTrim *t = &sk->trim;
  mmm_results_json_open (out, 2, "straight_line_trim", first);
  f = true;
  mmm_results_json_bool (out, 4, "available", t->available, &f);
  if (!t->available)
    {
      mmm_results_json_key (out, 4, "reason", &f);
      mmm_results_json_string (out, t->reason != NULL ? t->reason : "not computed");
    }
  else
    {
      mmm_results_json_key (out, 4, "delta_deg", &f);
      mmm_results_json_number (out, t->delta_deg);
      mmm_results_json_key (out, 4, "beta_deg", &f);
      mmm_results_json_number (out, t->beta_deg);
      mmm_results_json_key (out, 4, "residual_ay_mps2", &f);
      mmm_results_json_number (out, t->ay_mps2);
      mmm_results_json_key (out, 4, "residual_n_nm", &f);
      mmm_results_json_number (out, t->n_nm);
    }
  mmm_results_json_bool (out, 4, "pull_available", t->pull_available, &f);
  if (t->pull_available)
    {
      mmm_results_json_key (out, 4, "pull_n_nm", &f);
      mmm_results_json_number (out, t->pull_n_nm);
      mmm_results_json_key (out, 4, "pull_direction", &f);
      mmm_results_json_string (out, t->pull_n_nm > 0   ? "left"
                                    : t->pull_n_nm < 0 ? "right"
                                                       : "none");
      mmm_results_json_key (out, 4, "pull_ay_mps2", &f);
      mmm_results_json_number (out, t->pull_ay_mps2);
    }
  mmm_results_json_close (out, 2);

  mmm_results_json_open (out, 2, "tip_limit", first);
  f = true;
  for (int i = 0; i < 2; i++)
    {
      mmm_results_json_open (out, 4, i == 0 ? "left_turn" : "right_turn", &f);
      bool g = true;
      mmm_results_json_value (out, 6, "ay_mps2",
                              i ? &sk->tip_limit_right_mps2 : &sk->tip_limit_left_mps2, &g);
      mmm_results_json_value (out, 6, "ay_g", i ? &sk->tip_limit_right_g : &sk->tip_limit_left_g,
                              &g);
      int wheel = i ? sk->tip_wheel_right : sk->tip_wheel_left;
      mmm_results_json_key (out, 6, "lifting_wheel", &g);
      mmm_results_json_string (out, wheel >= 0 ? mmm_sidecar_wheel_name (wheel) : "none");
      mmm_results_json_close (out, 4);
    }
  mmm_results_json_close (out, 2);
}

int
mmm_results_write_kpi_json (FILE *out, const MmmResultsView *r)
{
  const MmmKpis *k = r->kpis;
  const MmmGrid *grid = r->grid;
  bool first = true, f;
  fputs ("{", out);
  mmm_results_json_key (out, 2, "setup", &first);
  mmm_results_json_string (out, r->setup->name);
  mmm_results_json_key (out, 2, "vehicle", &first);
  mmm_results_json_string (out, r->setup->vehicle_type == MMM_VEHICLE_CAR ? "car" : "sidecar");
  mmm_results_json_key (out, 2, "side", &first);
  mmm_results_json_string (out, r->sidecar != NULL ? "left_and_right_turns" : "left_turn");
  mmm_results_json_key (out, 2, "speed_kph", &first);
  mmm_results_json_number (out, grid->speed_mps * 3.6);

  mmm_results_json_open (out, 2, "grid", &first);
  f = true;
  int valid = 0, unconverged = 0, rollover = 0, extrapolated = 0;
  for (long i = 0; i < (long)grid->n_delta * grid->n_beta; i++)
    {
      const MmmPoint *p = &grid->points[i];
      valid += mmm_point_is_valid (p);
      unconverged += !p->converged;
      rollover += (p->flags & MMM_POINT_ROLLOVER) != 0;
      extrapolated += mmm_point_is_valid (p) && (p->flags & MMM_POINT_TYRE_OUT_OF_RANGE) != 0;
    }
  mmm_results_json_key (out, 4, "delta_min_deg", &f);
  mmm_results_json_number (out, grid->delta_deg[0]);
  mmm_results_json_key (out, 4, "delta_max_deg", &f);
  mmm_results_json_number (out, grid->delta_deg[grid->n_delta - 1]);
  mmm_results_json_key (out, 4, "delta_step_deg", &f);
  mmm_results_json_number (out, grid->delta_step_deg);
  mmm_results_json_key (out, 4, "beta_min_deg", &f);
  mmm_results_json_number (out, grid->beta_deg[0]);
  mmm_results_json_key (out, 4, "beta_max_deg", &f);
  mmm_results_json_number (out, grid->beta_deg[grid->n_beta - 1]);
  mmm_results_json_key (out, 4, "beta_step_deg", &f);
  mmm_results_json_number (out, grid->beta_step_deg);
  mmm_results_json_key (out, 4, "points", &f);
  fprintf (out, "%d", grid->n_delta * grid->n_beta);
  mmm_results_json_key (out, 4, "valid_points", &f);
  fprintf (out, "%d", valid);
  mmm_results_json_key (out, 4, "not_converged_points", &f);
  fprintf (out, "%d", unconverged);
  mmm_results_json_key (out, 4, "rollover_points", &f);
  fprintf (out, "%d", rollover);
  mmm_results_json_key (out, 4, "extrapolated_valid_points", &f);
  fprintf (out, "%d", extrapolated);
  mmm_results_json_key (out, 4, "tolerance_mps2", &f);
  mmm_results_json_number (out, grid->tolerance_mps2);
  mmm_results_json_key (out, 4, "iterations", &f);
  fprintf (out, "%ld", grid->total_iterations);
  mmm_results_json_close (out, 2);

  if (r->sidecar == NULL)
    mmm_results_json_zones (out, 2, grid, k, &first);
  else
    mmm_results_json_sidecar (out, grid, r->sidecar, &first);

  if (r->line != NULL)
    {
      mmm_results_json_open (out, 2, "steady_state_line", &first);
      f = true;
      mmm_results_json_key (out, 4, "points", &f);
      fprintf (out, "%d", r->line->n_points);
      mmm_results_json_key (out, 4, "step_deg", &f);
      mmm_results_json_number (out, r->line->step_deg);
      mmm_results_json_key (out, 4, "end_reason_left_turn", &f);
      mmm_results_json_string (out, r->line->end_reason_positive);
      mmm_results_json_key (out, 4, "end_reason_right_turn", &f);
      mmm_results_json_string (out, r->line->end_reason_negative);
      mmm_results_json_close (out, 2);
    }
  fputs ("\n}\n", out);
  return ferror (out) ? -1 : 0;
}
