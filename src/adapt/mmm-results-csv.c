/* grid.csv and steady_state.csv. */
#include "mmm-results-csv.h"

#include <stdbool.h>

/* ",v" (or "v" first in its row) with v in %.10g, empty when not finite. */
static void
mmm_results_csv_field (FILE *out, bool comma, double v)
{
  if (comma)
    fputc (',', out);
  mmm_results_write_number (out, 10, v);
}

int
mmm_results_write_grid_csv (FILE *out, const MmmGrid *grid)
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
        const double values[] = { p->delta_deg, p->beta_deg, p->ay_mps2, p->ay_g, p->n_nm, p->cn };
        for (size_t v = 0; v < sizeof values / sizeof values[0]; v++)
          mmm_results_csv_field (out, v > 0, values[v]);
        fprintf (out, ",%d,%d,%u", p->converged ? 1 : 0, p->iterations, p->flags);
        for (int i = 0; i < grid->n_wheels; i++)
          {
            const MmmWheelResult *w = &p->wheels[i];
            const double wv[] = { w->fz_n, w->sa_deg, w->ia_deg, w->fx_n, w->fy_n, w->mz_nm };
            for (size_t v = 0; v < sizeof wv / sizeof wv[0]; v++)
              mmm_results_csv_field (out, true, wv[v]);
          }
        fputc ('\n', out);
      }
  return ferror (out) ? -1 : 0;
}

int
mmm_results_write_steady_state_csv (FILE *out, const MmmSteadyStateLine *line)
{
  fputs ("delta_deg,ay_ss_mps2,beta_ss_deg,stability_index_per_g,ay_ss_g,road_wheel_deg,"
         "yaw_rate_radps,radius_m,residual_n_nm,dn_dbeta_nm_per_deg,flags\n",
         out);
  for (int i = 0; i < line->n_points; i++)
    {
      const MmmSteadyStatePoint *p = &line->points[i];
      mmm_results_csv_field (out, false, p->delta_deg);
      mmm_results_csv_field (out, true, p->ay_mps2);
      mmm_results_csv_field (out, true, p->beta_deg);
      fputc (',', out);
      if (p->si_available)
        mmm_results_write_number (out, 10, p->stability_index_per_g);
      mmm_results_csv_field (out, true, p->ay_g);
      mmm_results_csv_field (out, true, p->road_wheel_deg);
      mmm_results_csv_field (out, true, p->yaw_rate_radps);
      fputc (',', out);
      /* empty on the straight, where R is infinite */
      if (p->radius_available)
        mmm_results_write_number (out, 10, p->radius_m);
      fputc (',', out);
      mmm_results_write_number (out, 6, p->n_residual_nm);
      mmm_results_csv_field (out, true, p->dn_dbeta_nm_per_deg);
      fprintf (out, ",%u\n", p->flags);
    }
  return ferror (out) ? -1 : 0;
}
