/* The KPI table of `mmm-cli run` for a sidecar: left and right turns side by
 * side (MODEL.md §10), with the straight-line trim, the tip limits and the
 * grip ratio. */
#include <math.h>
#include <string.h>

#include "cli-run-output.h"

static void
mmm_cli_sc_cell (FILE *out, const MmmKpiValue *v, bool residual)
{
  char value[40];
  if (v->available)
    mmm_cli_run_format_value (value, sizeof value, v->value, residual);
  if (v->available)
    fprintf (out, " %14s", value);
  else
    fprintf (out, " %14s", "n/a");
}

/* One row: label, left value, right value, unit, and why a value is missing. */
static void
mmm_cli_sc_row (FILE *out, const char *label, const MmmKpiValue *l, const MmmKpiValue *r,
                const char *unit)
{
  fprintf (out, "  %-36s", label);
  bool residual = strstr (label, "residual") != NULL;
  mmm_cli_sc_cell (out, l, residual);
  mmm_cli_sc_cell (out, r, residual);
  fprintf (out, "  %s", unit);
  if (!l->available && !r->available && l->reason != NULL && r->reason != NULL
      && strcmp (l->reason, r->reason) == 0)
    fprintf (out, "  (%s)", l->reason);
  else
    {
      if (!l->available)
        fprintf (out, "  (left: %s)", l->reason != NULL ? l->reason : "n/a");
      if (!r->available)
        fprintf (out, "  (right: %s)", r->reason != NULL ? r->reason : "n/a");
    }
  fputc ('\n', out);
}

static void
mmm_cli_sc_single (FILE *out, const char *label, const MmmKpiValue *v, const char *unit)
{
  char value[40];
  if (v->available)
    mmm_cli_run_format_value (value, sizeof value, v->value, false);
  if (v->available)
    fprintf (out, "  %-36s %14s  %s\n", label, value, unit);
  else
    fprintf (out, "  %-36s %14s  (%s)\n", label, "n/a", v->reason);
}

static void
mmm_cli_sc_derivatives (FILE *out, const MmmKpiDerivatives *l, const MmmKpiDerivatives *r)
{
  mmm_cli_sc_row (out, "control dN/ddelta", &l->control_nm_per_deg, &r->control_nm_per_deg,
                  "N·m/deg");
  mmm_cli_sc_row (out, "stability dN/dbeta (> 0 restoring)", &l->stability_nm_per_deg,
                  &r->stability_nm_per_deg, "N·m/deg");
  mmm_cli_sc_row (out, "dN/dAy along iso-delta", &l->dn_day_iso_delta_nm_per_g,
                  &r->dn_day_iso_delta_nm_per_g, "N·m/g");
  mmm_cli_sc_row (out, "dN/dAy along iso-beta", &l->dn_day_iso_beta_nm_per_g,
                  &r->dn_day_iso_beta_nm_per_g, "N·m/g");
}

static void
mmm_cli_sc_location (FILE *out, const MmmKpiLocation *l, const MmmKpiLocation *r,
                     const char *ay_label, const char *n_label)
{
  mmm_cli_sc_row (out, "handlebar delta", &l->delta_deg, &r->delta_deg, "deg");
  mmm_cli_sc_row (out, "body slip beta", &l->beta_deg, &r->beta_deg, "deg");
  mmm_cli_sc_row (out, ay_label, &l->ay_g, &r->ay_g, "g");
  mmm_cli_sc_row (out, n_label, &l->n_nm, &r->n_nm, "N·m");
  mmm_cli_sc_row (out, "  as C_N", &l->cn, &r->cn, "-");
  if (l->at_grid_edge || r->at_grid_edge)
    fprintf (out, "  (on the grid's edge%s%s: the true extreme may lie outside the grid)\n",
             l->at_grid_edge ? ", left" : "", r->at_grid_edge ? ", right" : "");
}

static void
mmm_cli_sc_car_state (FILE *out, const MmmKpiCarState *l, const MmmKpiCarState *r)
{
  fprintf (out, "  %-6s %9s %8s %8s %7s   | %9s %8s %8s %7s\n", "", "left Fy N", "SA deg", "Fz N",
           "IA deg", "right Fy N", "SA deg", "Fz N", "IA deg");
  const MmmKpiCarState *s[2] = { l, r };
  int n = l->available ? l->n_wheels : r->available ? r->n_wheels : 0;
  for (int i = 0; i < n; i++)
    {
      fprintf (out, "  %-6s", l->available ? l->wheel_names[i] : r->wheel_names[i]);
      for (int k = 0; k < 2; k++)
        {
          if (k == 1)
            fputs ("   |", out);
          if (!s[k]->available)
            {
              fprintf (out, " %9s %8s %8s %7s", "n/a", "", "", "");
              continue;
            }
          const MmmKpiWheel *w = &s[k]->wheels[i];
          fprintf (out, " %9.1f %8.3f %8.1f %7.3f%s", w->fy_n.value, w->sa_deg.value, w->fz_n.value,
                   w->ia_deg.value, w->lifted ? "*" : "");
        }
      fputc ('\n', out);
    }
  if (!l->available || !r->available)
    fprintf (out, "  (%s)\n", !l->available ? l->reason : r->reason);
}

static const char *
mmm_cli_sc_balance (MmmKpiSide side, const MmmKpiLocation *loc)
{
  return loc->n_nm.available ? mmm_kpi_balance_name (side, loc->n_nm.value, loc->cn.value) : "n/a";
}

void
mmm_cli_run_print_sidecar_table (FILE *out, const MmmCliRunResult *r)
{
  const MmmSidecarKpis *sk = r->sidecar;
  const MmmKpis *L = &sk->left, *R = &sk->right;
  const MmmGrid *g = r->grid;
  mmm_cli_run_print_summary (out, NULL, r);

  const MmmSidecarTrim *t = &sk->trim;
  fprintf (out, "\nStraight-line trim (Ay = 0, N = 0)\n");
  if (t->available)
    fprintf (out, "  %-36s %14.4f  deg\n  %-36s %14.4f  deg\n", "handlebar delta", t->delta_deg,
             "body slip beta", t->beta_deg);
  else
    fprintf (out, "  n/a (%s)\n", t->reason);
  if (t->pull_available)
    fprintf (out, "  %-36s %14.4f  N·m (%s)\n", "pull: N at delta = beta = 0", t->pull_n_nm,
             t->pull_n_nm > 0   ? "pulls left"
             : t->pull_n_nm < 0 ? "pulls right"
                                : "none");

  fprintf (out, "\n  %-36s %14s %14s\n", "", "left turns", "right turns");
  mmm_cli_sc_row (out, "tip limit (a wheel lifts)", &sk->tip_limit_left_g, &sk->tip_limit_right_g,
                  "g");
  if (sk->tip_wheel_left >= 0 || sk->tip_wheel_right >= 0)
    fprintf (out, "  %-36s %14s %14s\n", "  lifting wheel",
             sk->tip_wheel_left >= 0 ? mmm_sidecar_wheel_name (sk->tip_wheel_left) : "-",
             sk->tip_wheel_right >= 0 ? mmm_sidecar_wheel_name (sk->tip_wheel_right) : "-");

  fprintf (out, "\n1. Corner entry (delta = beta = 0%s)\n",
           L->entry_from_grid ? ", grid differences" : ", fresh solves");
  mmm_cli_sc_single (out, "control dN/ddelta", &L->entry.control_nm_per_deg, "N·m/deg");
  mmm_cli_sc_single (out, "stability dN/dbeta (> 0 restoring)", &L->entry.stability_nm_per_deg,
                     "N·m/deg");
  mmm_cli_sc_single (out, "dN/dAy along iso-delta", &L->entry.dn_day_iso_delta_nm_per_g, "N·m/g");
  mmm_cli_sc_single (out, "dN/dAy along iso-beta", &L->entry.dn_day_iso_beta_nm_per_g, "N·m/g");

  fprintf (out, "\n2. Limit behaviour %22s %14s %14s\n", "", "left turns", "right turns");
  mmm_cli_sc_location (out, &L->limit, &R->limit, "grip", "balance N");
  const char *by_l = mmm_results_limited_by (g, L), *by_r = mmm_results_limited_by (g, R);
  fprintf (out, "  %-36s %14s %14s\n", "  limited by", by_l ? by_l : "n/a", by_r ? by_r : "n/a");
  fprintf (out, "  %-36s %14s %14s\n", "  balance",
           mmm_cli_sc_balance (MMM_KPI_SIDE_LEFT, &L->limit),
           mmm_cli_sc_balance (MMM_KPI_SIDE_RIGHT, &R->limit));
  mmm_cli_sc_derivatives (out, &L->limit_derivatives, &R->limit_derivatives);
  mmm_cli_sc_single (out, "grip ratio left / right", &sk->grip_ratio_limit, "-");

  fprintf (out, "\n3. Limit car state (* lifted)\n");
  mmm_cli_sc_car_state (out, &L->limit_state, &R->limit_state);

  fprintf (out, "\n4. Max steady state %21s %14s %14s\n", "", "left turns", "right turns");
  mmm_cli_sc_location (out, &L->steady, &R->steady, "Ay", "residual N");
  mmm_cli_sc_row (out, "yaw rate r", &L->steady_yaw_rate_radps, &R->steady_yaw_rate_radps, "rad/s");
  mmm_cli_sc_row (out, "radius R", &L->steady_radius_m, &R->steady_radius_m, "m");
  mmm_cli_sc_row (out, "stability index (< 0 stable)", &L->steady_stability_index_per_g,
                  &R->steady_stability_index_per_g, "1/g");
  mmm_cli_sc_derivatives (out, &L->steady_derivatives, &R->steady_derivatives);
  mmm_cli_sc_row (out, "best grid N = 0 crossing, Ay", &L->crossing.ay_g, &R->crossing.ay_g, "g");
  mmm_cli_sc_single (out, "grip ratio left / right", &sk->grip_ratio_steady, "-");
  if (r->line != NULL)
    fprintf (out, "  line: %d points from the trim; left turns end: %s; right turns end: %s\n",
             r->line->n_points, r->line->end_reason_positive, r->line->end_reason_negative);

  fprintf (out, "\n5. Max steady state car state (* lifted)\n");
  mmm_cli_sc_car_state (out, &L->steady_state, &R->steady_state);

  fprintf (out, "\n6. Max yaw moment %23s %14s %14s\n", "", "largest N", "smallest N");
  mmm_cli_sc_location (out, &L->yaw_max, &L->yaw_min, "Ay", "N");
  mmm_cli_sc_row (out, "N / I_zz", &L->yaw_max_accel_radps2, &L->yaw_min_accel_radps2, "rad/s²");

  fprintf (out, "\n7. Ride and roll %24s %14s %14s\n", "", "left turns", "right turns");
  mmm_cli_sc_single (out, "roll gradient (input)", &L->roll_gradient_deg_per_g, "deg/g");
  mmm_cli_sc_row (out, "understeer gradient (road wheel)", &L->understeer_gradient_road_deg_per_g,
                  &R->understeer_gradient_road_deg_per_g, "deg/g");
  mmm_cli_sc_row (out, "understeer gradient (handlebar)", &L->understeer_gradient_steer_deg_per_g,
                  &R->understeer_gradient_steer_deg_per_g, "deg/g");
}
