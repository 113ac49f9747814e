/* The KPI table and the CSV files of `mmm-cli run`. */
#include <math.h>
#include <string.h>

#include "cli-run-output.h"

int
mmm_cli_run_write_grid_csv (FILE *out, const MmmGrid *grid)
{
  fputs ("delta_deg,beta_deg,ay_mps2,ay_g,n_nm,cn,converged,iterations,flags", out);
  for (int i = 0; i < grid->n_wheels; i++)
    {
      const char *w = grid->wheel_names[i];
      fprintf (out, ",%s_fz_n,%s_sa_deg,%s_ia_deg,%s_fx_n,%s_fy_n,%s_mz_nm", w, w, w, w, w, w);
    }
  fputc ('\n', out);
  for (int j = 0; j < grid->n_delta; j++)
    for (int k = 0; k < grid->n_beta; k++)
      {
        const MmmPoint *p = mmm_grid_point (grid, j, k);
        fprintf (out, "%.10g,%.10g,%.10g,%.10g,%.10g,%.10g,%d,%d,%u", p->delta_deg, p->beta_deg,
                 p->ay_mps2, p->ay_g, p->n_nm, p->cn, p->converged ? 1 : 0, p->iterations,
                 p->flags);
        for (int i = 0; i < grid->n_wheels; i++)
          {
            const MmmWheelResult *w = &p->wheels[i];
            fprintf (out, ",%.10g,%.10g,%.10g,%.10g,%.10g,%.10g", w->fz_n, w->sa_deg, w->ia_deg,
                     w->fx_n, w->fy_n, w->mz_nm);
          }
        fputc ('\n', out);
      }
  return ferror (out) ? -1 : 0;
}

int
mmm_cli_run_write_steady_state_csv (FILE *out, const MmmSteadyStateLine *line)
{
  fputs ("delta_deg,ay_ss_mps2,beta_ss_deg,stability_index_per_g,ay_ss_g,road_wheel_deg,"
         "yaw_rate_radps,radius_m,residual_n_nm,dn_dbeta_nm_per_deg,flags\n",
         out);
  for (int i = 0; i < line->n_points; i++)
    {
      const MmmSteadyStatePoint *p = &line->points[i];
      fprintf (out, "%.10g,%.10g,%.10g,", p->delta_deg, p->ay_mps2, p->beta_deg);
      if (p->si_available)
        fprintf (out, "%.10g", p->stability_index_per_g);
      fprintf (out, ",%.10g,%.10g,%.10g,", p->ay_g, p->road_wheel_deg, p->yaw_rate_radps);
      /* empty on the straight, where R is infinite */
      if (p->radius_available)
        fprintf (out, "%.10g", p->radius_m);
      fprintf (out, ",%.6g,%.10g,%u\n", p->n_residual_nm, p->dn_dbeta_nm_per_deg, p->flags);
    }
  return ferror (out) ? -1 : 0;
}

static void
mmm_cli_table_row (FILE *out, const char *label, const MmmKpiValue *v, const char *unit)
{
  if (v->available)
    fprintf (out, "  %-36s %14.4f  %s\n", label, v->value, unit);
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
  mmm_cli_table_row (out, "steer delta", &l->delta_deg, "deg");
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
  fprintf (out, "  %-6s %10s %10s %10s %10s\n", "wheel", "Fy N", "SA deg", "Fz N", "IA deg");
  for (int i = 0; i < s->n_wheels; i++)
    {
      const MmmKpiWheel *w = &s->wheels[i];
      fprintf (out, "  %-6s %10.1f %10.3f %10.1f %10.3f%s\n", s->wheel_names[i], w->fy_n.value,
               w->sa_deg.value, w->fz_n.value, w->ia_deg.value, w->lifted ? "  lifted" : "");
    }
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
  int valid = 0;
  for (long i = 0; i < (long)g->n_delta * g->n_beta; i++)
    valid += mmm_point_is_valid (&g->points[i]);
  fprintf (out, "%s at %.1f km/h: %d x %d points, %d valid, %ld iterations\n", r->setup->name,
           g->speed_mps * 3.6, g->n_delta, g->n_beta, valid, g->total_iterations);

  fprintf (out, "\n1. Corner entry (delta = beta = 0%s)\n",
           k->entry_from_grid ? ", grid differences" : ", fresh solves");
  mmm_cli_table_derivatives (out, &k->entry);

  fprintf (out, "\n2. Limit behaviour\n");
  mmm_cli_table_location (out, &k->limit, "grip", "balance (< 0 understeer)");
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
  mmm_cli_table_row (out, "understeer gradient (steer input)",
                     &k->understeer_gradient_steer_deg_per_g, "deg/g");
}
