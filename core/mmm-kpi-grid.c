/* What the KPIs read off the grid and from fresh solves: derivatives and the
 * N = 0 crossings (MODEL.md §11). */
#include "mmm-kpi.h"

#include "mmm-i18n.h"

#include <math.h>
#include <string.h>

MmmKpiValue
mmm_kpi_value (double value)
{
  if (!isfinite (value))
    return mmm_kpi_unavailable (MMM_N_ ("the value is not finite"));
  MmmKpiValue v = { true, value, NULL };
  return v;
}

MmmKpiValue
mmm_kpi_unavailable (const char *reason)
{
  MmmKpiValue v = { false, 0.0, reason };
  return v;
}

static void
mmm_kpi_derivatives_unavailable (MmmKpiDerivatives *d, const char *reason)
{
  MmmKpiValue u = mmm_kpi_unavailable (reason);
  d->control_nm_per_deg = d->control_cn_per_deg = u;
  d->stability_nm_per_deg = d->stability_cn_per_deg = u;
  d->dn_day_iso_delta_nm_per_g = d->dcn_day_iso_delta_per_g = u;
  d->dn_day_iso_beta_nm_per_g = d->dcn_day_iso_beta_per_g = u;
}

/* From differences dN, dAy over an interval dx of δ (along iso-β) or β. */
static void
mmm_kpi_derivatives_set (MmmKpiDerivatives *d, bool along_delta, double dn, double day, double dx,
                         double mgl)
{
  MmmKpiValue *per_deg = along_delta ? &d->control_nm_per_deg : &d->stability_nm_per_deg;
  MmmKpiValue *per_deg_cn = along_delta ? &d->control_cn_per_deg : &d->stability_cn_per_deg;
  MmmKpiValue *per_g = along_delta ? &d->dn_day_iso_beta_nm_per_g : &d->dn_day_iso_delta_nm_per_g;
  MmmKpiValue *per_g_cn = along_delta ? &d->dcn_day_iso_beta_per_g : &d->dcn_day_iso_delta_per_g;
  *per_deg = mmm_kpi_value (dn / dx);
  *per_deg_cn = mmm_kpi_value (dn / dx / mgl);
  if (day == 0)
    {
      *per_g = *per_g_cn = mmm_kpi_unavailable (MMM_N_ ("Ay does not change along the line"));
      return;
    }
  double slope = dn / day * MMM_GRAVITY_MPS2;
  *per_g = mmm_kpi_value (slope);
  *per_g_cn = mmm_kpi_value (slope / mgl);
}

void
mmm_kpi_grid_derivatives (const MmmGrid *grid, int j, int k, MmmKpiDerivatives *d)
{
  memset (d, 0, sizeof *d);
  const double mgl = grid->mass_kg * MMM_GRAVITY_MPS2 * grid->wheelbase_m;
  const MmmPoint *c = mmm_grid_point (grid, j, k);
  if (!mmm_point_is_valid (c))
    {
      mmm_kpi_derivatives_unavailable (d, MMM_N_ ("the point is not valid"));
      return;
    }
  for (int axis = 0; axis < 2; axis++)
    {
      bool along_delta = axis == 0;
      int n = along_delta ? grid->n_delta : grid->n_beta;
      int i = along_delta ? j : k;
      const MmmPoint *lo = NULL, *hi = NULL;
      if (i > 0)
        lo = along_delta ? mmm_grid_point (grid, j - 1, k) : mmm_grid_point (grid, j, k - 1);
      if (i + 1 < n)
        hi = along_delta ? mmm_grid_point (grid, j + 1, k) : mmm_grid_point (grid, j, k + 1);
      if (lo != NULL && !mmm_point_is_valid (lo))
        lo = NULL;
      if (hi != NULL && !mmm_point_is_valid (hi))
        hi = NULL;
      /* Central where both neighbours are valid, one-sided otherwise. */
      const MmmPoint *a = lo != NULL ? lo : c, *b = hi != NULL ? hi : c;
      if (a == b)
        {
          const char *why = along_delta ? MMM_N_ ("no valid neighbour along δ")
                                        : MMM_N_ ("no valid neighbour along β");
          MmmKpiValue u = mmm_kpi_unavailable (why);
          if (along_delta)
            d->control_nm_per_deg = d->control_cn_per_deg = d->dn_day_iso_beta_nm_per_g
                = d->dcn_day_iso_beta_per_g = u;
          else
            d->stability_nm_per_deg = d->stability_cn_per_deg = d->dn_day_iso_delta_nm_per_g
                = d->dcn_day_iso_delta_per_g = u;
          continue;
        }
      double dx = along_delta ? b->delta_deg - a->delta_deg : b->beta_deg - a->beta_deg;
      mmm_kpi_derivatives_set (d, along_delta, b->n_nm - a->n_nm, b->ay_mps2 - a->ay_mps2, dx, mgl);
    }
}

void
mmm_kpi_solve_derivatives (const MmmSolver *solver, double delta_deg, double beta_deg,
                           double ay_guess_mps2, double half_delta_deg, double half_beta_deg,
                           MmmKpiDerivatives *d)
{
  memset (d, 0, sizeof *d);
  if (solver == NULL)
    {
      mmm_kpi_derivatives_unavailable (d, MMM_N_ ("needs fresh solves, and no solver was given"));
      return;
    }
  const MmmVehicleModel *model = solver->model;
  const double mgl = model->mass_kg * MMM_GRAVITY_MPS2 * model->wheelbase_m;
  MmmSolveGuess guess = { ay_guess_mps2, 0, false };
  MmmPoint p[4];
  mmm_solver_solve (solver, delta_deg - half_delta_deg, beta_deg, &guess, &p[0], NULL);
  mmm_solver_solve (solver, delta_deg + half_delta_deg, beta_deg, &guess, &p[1], NULL);
  mmm_solver_solve (solver, delta_deg, beta_deg - half_beta_deg, &guess, &p[2], NULL);
  mmm_solver_solve (solver, delta_deg, beta_deg + half_beta_deg, &guess, &p[3], NULL);
  for (int axis = 0; axis < 2; axis++)
    {
      const MmmPoint *a = &p[2 * axis], *b = &p[2 * axis + 1];
      bool along_delta = axis == 0;
      if (!mmm_point_is_valid (a) || !mmm_point_is_valid (b))
        {
          MmmKpiDerivatives tmp;
          mmm_kpi_derivatives_unavailable (&tmp, MMM_N_ ("a fresh solve beside the point failed"));
          if (along_delta)
            {
              d->control_nm_per_deg = tmp.control_nm_per_deg;
              d->control_cn_per_deg = tmp.control_cn_per_deg;
              d->dn_day_iso_beta_nm_per_g = tmp.dn_day_iso_beta_nm_per_g;
              d->dcn_day_iso_beta_per_g = tmp.dcn_day_iso_beta_per_g;
            }
          else
            {
              d->stability_nm_per_deg = tmp.stability_nm_per_deg;
              d->stability_cn_per_deg = tmp.stability_cn_per_deg;
              d->dn_day_iso_delta_nm_per_g = tmp.dn_day_iso_delta_nm_per_g;
              d->dcn_day_iso_delta_per_g = tmp.dcn_day_iso_delta_per_g;
            }
          continue;
        }
      double dx = along_delta ? 2 * half_delta_deg : 2 * half_beta_deg;
      mmm_kpi_derivatives_set (d, along_delta, b->n_nm - a->n_nm, b->ay_mps2 - a->ay_mps2, dx, mgl);
    }
}

/* A sign change between valid points a and b (N of a <= 0 < N of b or the
 * reverse); returns false when there is none. */
static bool
mmm_kpi_crossing_between (const MmmPoint *a, const MmmPoint *b, MmmKpiCrossing *c)
{
  if (!mmm_point_is_valid (a) || !mmm_point_is_valid (b))
    return false;
  double na = a->n_nm, nb = b->n_nm;
  if (!((na <= 0 && nb > 0) || (na >= 0 && nb < 0) || (na > 0 && nb == 0) || (na < 0 && nb == 0)))
    return false;
  if (na == 0 && nb == 0)
    return false;
  double t = na / (na - nb);
  c->delta_deg = a->delta_deg + t * (b->delta_deg - a->delta_deg);
  c->beta_deg = a->beta_deg + t * (b->beta_deg - a->beta_deg);
  c->ay_mps2 = a->ay_mps2 + t * (b->ay_mps2 - a->ay_mps2);
  return true;
}

int
mmm_kpi_grid_crossings (const MmmGrid *grid, MmmKpiCrossing *crossings, int max)
{
  int count = 0;
  for (int j = 0; j < grid->n_delta; j++)
    for (int k = 0; k < grid->n_beta; k++)
      for (int axis = 0; axis < 2; axis++)
        {
          bool iso_delta = axis == 0;
          if (iso_delta ? k + 1 >= grid->n_beta : j + 1 >= grid->n_delta)
            continue;
          const MmmPoint *a = mmm_grid_point (grid, j, k);
          const MmmPoint *b
              = iso_delta ? mmm_grid_point (grid, j, k + 1) : mmm_grid_point (grid, j + 1, k);
          MmmKpiCrossing c;
          if (!mmm_kpi_crossing_between (a, b, &c))
            continue;
          c.iso_delta = iso_delta;
          c.j = j;
          c.k = k;
          c.at_grid_edge
              = iso_delta ? (j == 0 || j == grid->n_delta - 1) : (k == 0 || k == grid->n_beta - 1);
          if (count < max)
            crossings[count] = c;
          count++;
        }
  return count;
}
