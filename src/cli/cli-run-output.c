/* The KPI table and the summary of `mmm-cli run`. */
#include <math.h>
#include <stdbool.h>
#include <string.h>

#include "cli-run-output.h"

/* A KPI value in 14 columns: 5 significant figures (3045.2, 57.446, 0.1176; e-notation below
 * 1e-3), a residual below 5e-4 as 0.000, never a negative zero. */
void
mmm_cli_run_format_value (char *buf, size_t size, double v, bool residual)
{
  double a = fabs (v);
  if (residual && a < 5e-4)
    snprintf (buf, size, "0.000");
  else if (a != 0 && (a < 1e-3 || a >= 1e6))
    snprintf (buf, size, "%.4e", v);
  else
    snprintf (buf, size, "%.*f", a >= 1000 ? 1 : a >= 100 ? 2 : a >= 10 ? 3 : 4, v);
  if (buf[0] == '-' && strspn (buf + 1, "0.") == strlen (buf + 1))
    memmove (buf, buf + 1, strlen (buf));
}

static void
mmm_cli_table_row (FILE *out, const char *label, const MmmKpiValue *v, const char *unit)
{
  char value[40];
  if (v->available)
    mmm_cli_run_format_value (value, sizeof value, v->value, strstr (label, "residual") != NULL);
  if (v->available)
    fprintf (out, "  %-36s %14s  %s\n", label, value, unit);
  else
    fprintf (out, "  %-36s %14s  (%s)\n", label, "n/a", v->reason);
}

static void
mmm_cli_table_derivatives (FILE *out, const MmmKpiDerivatives *d)
{
  mmm_cli_table_row (out, "control dN/ddelta", &d->control_nm_per_deg, "N·m/deg");
  mmm_cli_table_row (out, "control dC_N/ddelta", &d->control_cn_per_deg, "1/deg");
  mmm_cli_table_row (out, "stability dN/dbeta (> 0 restoring)", &d->stability_nm_per_deg,
                     "N·m/deg");
  mmm_cli_table_row (out, "stability dC_N/dbeta", &d->stability_cn_per_deg, "1/deg");
  mmm_cli_table_row (out, "dN/dAy along iso-delta", &d->dn_day_iso_delta_nm_per_g, "N·m/g");
  mmm_cli_table_row (out, "dN/dAy along iso-beta", &d->dn_day_iso_beta_nm_per_g, "N·m/g");
}

static void
mmm_cli_table_location (FILE *out, const MmmKpiLocation *l, const char *ay_label,
                        const char *n_label)
{
  mmm_cli_table_row (out, "handwheel delta", &l->delta_deg, "deg");
  mmm_cli_table_row (out, "body slip beta", &l->beta_deg, "deg");
  mmm_cli_table_row (out, ay_label, &l->ay_g, "g");
  mmm_cli_table_row (out, n_label, &l->n_nm, "N·m");
  mmm_cli_table_row (out, "  as C_N", &l->cn, "-");
  if (l->at_grid_edge)
    fprintf (out, "  (on the grid's edge: the true extreme may lie outside the grid)\n");
}

static void
mmm_cli_table_car_state (FILE *out, const MmmKpiCarState *s)
{
  if (!s->available)
    {
      fprintf (out, "  n/a (%s)\n", s->reason);
      return;
    }
  fprintf (out, "  %-6s %10s %10s %10s %10s   (SA vehicle sense: +SA gives +Fy; IA < 0 top in)\n",
           "wheel", "Fy N", "SA deg", "Fz N", "IA deg");
  for (int i = 0; i < s->n_wheels; i++)
    {
      const MmmKpiWheel *w = &s->wheels[i];
      fprintf (out, "  %-6s %10.1f %10.3f %10.1f %10.3f%s\n", s->wheel_names[i], w->fy_n.value,
               w->sa_deg.value, w->fz_n.value, w->ia_deg.value, w->lifted ? "  lifted" : "");
    }
}

void
mmm_cli_run_print_summary (FILE *out, FILE *warn, const MmmCliRunResult *r)
{
  const MmmGrid *g = r->grid;
  long n = (long)g->n_delta * g->n_beta, valid = 0, extrapolated = 0, rollover = 0, lifted = 0,
       unconverged = 0;
  for (long i = 0; i < n; i++)
    {
      const MmmPoint *p = &g->points[i];
      bool ok = mmm_point_is_valid (p);
      valid += ok;
      extrapolated += ok && (p->flags & MMM_POINT_TYRE_OUT_OF_RANGE) != 0;
      rollover += (p->flags & MMM_POINT_ROLLOVER) != 0;
      lifted += (p->flags & MMM_POINT_WHEEL_LIFTED) != 0;
      unconverged += !p->converged;
    }
  if (out != NULL)
    {
      fprintf (out, "%s%s at %.1f km/h: %d x %d points, %ld valid", r->setup->name,
               r->sidecar != NULL ? " (sidecar)" : "", g->speed_mps * 3.6, g->n_delta, g->n_beta,
               valid);
      if (extrapolated > 0)
        fprintf (out, " (%ld with a tyre input outside its .tir range: extrapolated)",
                 extrapolated);
      fprintf (out, ", %ld rolled over, %ld iterations\n", rollover, g->total_iterations);
    }
  if (warn != NULL && 2 * valid < n)
    fprintf (warn,
             "mmm-cli run: warning: only %ld of %ld grid points are valid (%ld rolled over, "
             "%ld with a lifted wheel, %ld not converged): the grid reaches far beyond the "
             "limit; try --auto-range, a smaller --delta range or a steering ratio "
             "(steering left_c1/right_c1, e.g. 0.2 for 1:5)\n",
             valid, n, rollover, lifted, unconverged);
}

void
mmm_cli_run_print_table (FILE *out, const MmmCliRunResult *r)
{
  if (r->sidecar != NULL)
    {
      mmm_cli_run_print_sidecar_table (out, r);
      return;
    }
  const MmmKpis *k = r->kpis;
  const MmmGrid *g = r->grid;
  mmm_cli_run_print_summary (out, NULL, r);

  fprintf (out, "\n1. Corner entry (delta = beta = 0%s)\n",
           k->entry_from_grid ? ", grid differences" : ", fresh solves");
  mmm_cli_table_derivatives (out, &k->entry);

  fprintf (out, "\n2. Limit behaviour\n");
  mmm_cli_table_location (out, &k->limit, "grip", "balance (< 0 understeer)");
  const char *limited_by = mmm_results_limited_by (g, k);
  if (limited_by != NULL)
    fprintf (out, "  %-36s %14s\n", "limited by", limited_by);
  mmm_cli_table_derivatives (out, &k->limit_derivatives);

  fprintf (out, "\n3. Limit car state\n");
  mmm_cli_table_car_state (out, &k->limit_state);

  fprintf (out, "\n4. Max steady state\n");
  mmm_cli_table_location (out, &k->steady, "Ay", "residual N");
  mmm_cli_table_row (out, "yaw rate r", &k->steady_yaw_rate_radps, "rad/s");
  mmm_cli_table_row (out, "radius R", &k->steady_radius_m, "m");
  mmm_cli_table_row (out, "stability index (< 0 stable)", &k->steady_stability_index_per_g, "1/g");
  mmm_cli_table_derivatives (out, &k->steady_derivatives);
  fprintf (out, "  best grid N = 0 crossing (%d crossings)%s\n", k->n_crossings,
           k->crossing.ay_mps2.available
               ? (k->crossing_iso_delta ? ", on an iso-delta line" : ", on an iso-beta line")
               : "");
  mmm_cli_table_location (out, &k->crossing, "Ay interpolated", "residual N (fresh solve)");
  if (r->line != NULL)
    fprintf (out, "  line: %d points; left turns end: %s; right turns end: %s\n", r->line->n_points,
             r->line->end_reason_positive, r->line->end_reason_negative);

  fprintf (out, "\n5. Max steady state car state\n");
  mmm_cli_table_car_state (out, &k->steady_state);

  fprintf (out, "\n6. Max yaw moment\n");
  mmm_cli_table_location (out, &k->yaw_max, "Ay", "largest N");
  mmm_cli_table_row (out, "N / I_zz", &k->yaw_max_accel_radps2, "rad/s²");
  mmm_cli_table_location (out, &k->yaw_min, "Ay", "smallest N");
  mmm_cli_table_row (out, "N / I_zz", &k->yaw_min_accel_radps2, "rad/s²");

  fprintf (out, "\n7. Ride and roll\n");
  mmm_cli_table_row (out, "roll gradient", &k->roll_gradient_deg_per_g, "deg/g");
  mmm_cli_table_row (out, "TLLTD (front share)", &k->tlltd_percent, "%");
  mmm_cli_table_row (out, "roll stiffness front", &k->roll_stiffness_front_nm_per_deg, "N·m/deg");
  mmm_cli_table_row (out, "roll stiffness rear", &k->roll_stiffness_rear_nm_per_deg, "N·m/deg");
  mmm_cli_table_row (out, "understeer gradient (road wheel)",
                     &k->understeer_gradient_road_deg_per_g, "deg/g");
  mmm_cli_table_row (out, "understeer gradient (handwheel)",
                     &k->understeer_gradient_steer_deg_per_g, "deg/g");
}
