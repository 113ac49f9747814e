/* The seven KPI zones for one turn direction, MODEL.md §11: s = +1 for
 * left turns, -1 for right turns multiplies Ay wherever "largest" means
 * "furthest into the turn". */
#include "mmm-kpi.h"

#include "mmm-i18n.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define MMM_DEG (M_PI / 180.0)

static const char *const mmm_kpi_no_solver
    = MMM_N_ ("needs the vehicle model, and no solver was given");

/* The inputs with the side they are computed for. */
typedef struct
{
  const MmmGrid *grid;
  const MmmSteadyStateLine *line;
  const MmmSolver *solver;
  MmmKpiSide side;
  bool understeer_one_side;
} MmmKpiJob;

static double
mmm_kpi_sign (const MmmKpiJob *in)
{
  return in->side == MMM_KPI_SIDE_RIGHT ? -1.0 : 1.0;
}

static void
mmm_kpi_location_unavailable (MmmKpiLocation *loc, const char *reason)
{
  MmmKpiValue u = mmm_kpi_unavailable (reason);
  loc->delta_deg = loc->beta_deg = loc->ay_mps2 = loc->ay_g = loc->n_nm = loc->cn = u;
  loc->at_grid_edge = false;
}

static void
mmm_kpi_location_set (MmmKpiLocation *loc, double delta, double beta, double ay, double n,
                      double mgl, bool at_edge)
{
  loc->delta_deg = mmm_kpi_value (delta);
  loc->beta_deg = mmm_kpi_value (beta);
  loc->ay_mps2 = mmm_kpi_value (ay);
  loc->ay_g = mmm_kpi_value (ay / MMM_GRAVITY_MPS2);
  loc->n_nm = mmm_kpi_value (n);
  loc->cn = mmm_kpi_value (n / mgl);
  loc->at_grid_edge = at_edge;
}

static void
mmm_kpi_car_state_unavailable (MmmKpiCarState *s, const char *reason)
{
  memset (s, 0, sizeof *s);
  s->available = false;
  s->reason = reason;
}

static void
mmm_kpi_car_state_set (MmmKpiCarState *s, const MmmGrid *grid, const MmmPoint *p)
{
  memset (s, 0, sizeof *s);
  s->available = true;
  s->n_wheels = p->n_wheels;
  for (int i = 0; i < p->n_wheels; i++)
    {
      const MmmWheelResult *w = &p->wheels[i];
      memcpy (s->wheel_names[i], grid->wheel_names[i], sizeof s->wheel_names[i]);
      s->wheels[i].fy_n = mmm_kpi_value (w->fy_n);
      s->wheels[i].sa_deg = mmm_kpi_value (w->sa_deg);
      s->wheels[i].fz_n = mmm_kpi_value (w->fz_n);
      s->wheels[i].ia_deg = mmm_kpi_value (w->ia_deg);
      s->wheels[i].fx_n = mmm_kpi_value (w->fx_n);
      s->wheels[i].mz_nm = mmm_kpi_value (w->mz_nm);
      s->wheels[i].lifted = w->lifted;
    }
}

static bool
mmm_kpi_on_edge (const MmmGrid *grid, int j, int k)
{
  return j == 0 || k == 0 || j == grid->n_delta - 1 || k == grid->n_beta - 1;
}

/* Zone 1 at δ = β = 0. */
static void
mmm_kpi_entry (const MmmKpiJob *in, MmmKpis *kpis)
{
  const MmmGrid *grid = in->grid;
  int j0 = -1, k0 = -1;
  for (int j = 0; j < grid->n_delta; j++)
    if (fabs (grid->delta_deg[j]) < 1e-9)
      j0 = j;
  for (int k = 0; k < grid->n_beta; k++)
    if (fabs (grid->beta_deg[k]) < 1e-9)
      k0 = k;
  if (j0 >= 0 && k0 >= 0 && mmm_point_is_valid (mmm_grid_point (grid, j0, k0)))
    {
      kpis->entry_from_grid = true;
      mmm_kpi_grid_derivatives (grid, j0, k0, &kpis->entry);
      return;
    }
  kpis->entry_from_grid = false;
  mmm_kpi_solve_derivatives (in->solver, 0.0, 0.0, 0.0, 0.5 * grid->delta_step_deg,
                             0.5 * grid->beta_step_deg, &kpis->entry);
}

/* Zones 2, 3 and 6: extremes over the valid points. */
static void
mmm_kpi_extremes (const MmmKpiJob *in, MmmKpis *kpis, double mgl)
{
  const MmmGrid *grid = in->grid;
  const double s = mmm_kpi_sign (in);
  int lj = -1, lk = -1, xj = -1, xk = -1, nj = -1, nk = -1;
  double ay_best = 0, n_max = -INFINITY, n_min = INFINITY;
  for (int j = 0; j < grid->n_delta; j++)
    for (int k = 0; k < grid->n_beta; k++)
      {
        const MmmPoint *p = mmm_grid_point (grid, j, k);
        if (!mmm_point_is_valid (p))
          continue;
        if (s * p->ay_mps2 > ay_best)
          ay_best = s * p->ay_mps2, lj = j, lk = k;
        if (p->n_nm > n_max)
          n_max = p->n_nm, xj = j, xk = k;
        if (p->n_nm < n_min)
          n_min = p->n_nm, nj = j, nk = k;
      }

  if (lj < 0)
    {
      const char *why = s > 0 ? MMM_N_ ("no valid point with Ay > 0 on the grid")
                              : MMM_N_ ("no valid point with Ay < 0 on the grid");
      mmm_kpi_location_unavailable (&kpis->limit, why);
      MmmKpiDerivatives *d = &kpis->limit_derivatives;
      MmmKpiValue u = mmm_kpi_unavailable (why);
      d->control_nm_per_deg = d->control_cn_per_deg = d->stability_nm_per_deg
          = d->stability_cn_per_deg = d->dn_day_iso_delta_nm_per_g = d->dcn_day_iso_delta_per_g
          = d->dn_day_iso_beta_nm_per_g = d->dcn_day_iso_beta_per_g = u;
      mmm_kpi_car_state_unavailable (&kpis->limit_state, why);
    }
  else
    {
      const MmmPoint *p = mmm_grid_point (grid, lj, lk);
      mmm_kpi_location_set (&kpis->limit, p->delta_deg, p->beta_deg, p->ay_mps2, p->n_nm, mgl,
                            mmm_kpi_on_edge (grid, lj, lk));
      mmm_kpi_grid_derivatives (grid, lj, lk, &kpis->limit_derivatives);
      mmm_kpi_car_state_set (&kpis->limit_state, grid, p);
    }

  const char *no_valid = MMM_N_ ("no valid point on the grid");
  const char *no_izz = MMM_N_ ("the yaw inertia I_zz is not given");
  if (xj < 0)
    {
      mmm_kpi_location_unavailable (&kpis->yaw_max, no_valid);
      mmm_kpi_location_unavailable (&kpis->yaw_min, no_valid);
      kpis->yaw_max_accel_radps2 = kpis->yaw_min_accel_radps2 = mmm_kpi_unavailable (no_valid);
      return;
    }
  const MmmPoint *px = mmm_grid_point (grid, xj, xk), *pn = mmm_grid_point (grid, nj, nk);
  mmm_kpi_location_set (&kpis->yaw_max, px->delta_deg, px->beta_deg, px->ay_mps2, px->n_nm, mgl,
                        mmm_kpi_on_edge (grid, xj, xk));
  mmm_kpi_location_set (&kpis->yaw_min, pn->delta_deg, pn->beta_deg, pn->ay_mps2, pn->n_nm, mgl,
                        mmm_kpi_on_edge (grid, nj, nk));
  if (grid->yaw_inertia_kgm2 > 0)
    {
      kpis->yaw_max_accel_radps2 = mmm_kpi_value (px->n_nm / grid->yaw_inertia_kgm2);
      kpis->yaw_min_accel_radps2 = mmm_kpi_value (pn->n_nm / grid->yaw_inertia_kgm2);
    }
  else
    kpis->yaw_max_accel_radps2 = kpis->yaw_min_accel_radps2 = mmm_kpi_unavailable (no_izz);
}

/* Zone 4's cross-check: the best N = 0 crossing of the grid, solved afresh. */
static void
mmm_kpi_crossing (const MmmKpiJob *in, MmmKpis *kpis, double mgl)
{
  const MmmGrid *grid = in->grid;
  const double s = mmm_kpi_sign (in);
  int total = mmm_kpi_grid_crossings (grid, NULL, 0);
  kpis->n_crossings = total;
  const char *none = s > 0 ? MMM_N_ ("N changes sign nowhere on the grid at Ay > 0")
                           : MMM_N_ ("N changes sign nowhere on the grid at Ay < 0");
  MmmKpiCrossing *all = total > 0 ? malloc ((size_t)total * sizeof *all) : NULL;
  int best = -1;
  if (all != NULL)
    {
      mmm_kpi_grid_crossings (grid, all, total);
      for (int i = 0; i < total; i++)
        if (s * all[i].ay_mps2 > 0 && (best < 0 || s * all[i].ay_mps2 > s * all[best].ay_mps2))
          best = i;
    }
  else if (total > 0)
    none = MMM_N_ ("out of memory for the grid's crossings");
  if (best < 0)
    {
      mmm_kpi_location_unavailable (&kpis->crossing, none);
      kpis->crossing_ay_fresh_mps2 = mmm_kpi_unavailable (none);
      free (all);
      return;
    }
  MmmKpiCrossing c = all[best];
  free (all);
  mmm_kpi_location_set (&kpis->crossing, c.delta_deg, c.beta_deg, c.ay_mps2, 0.0, mgl,
                        c.at_grid_edge);
  kpis->crossing_iso_delta = c.iso_delta;
  if (in->solver == NULL)
    {
      kpis->crossing.n_nm = kpis->crossing.cn = mmm_kpi_unavailable (mmm_kpi_no_solver);
      kpis->crossing_ay_fresh_mps2 = mmm_kpi_unavailable (mmm_kpi_no_solver);
      return;
    }
  MmmSolveGuess guess = { c.ay_mps2, 0, false };
  MmmPoint p;
  mmm_solver_solve (in->solver, c.delta_deg, c.beta_deg, &guess, &p, NULL);
  if (!mmm_point_is_valid (&p))
    {
      const char *why = MMM_N_ ("the fresh solve at the crossing failed");
      kpis->crossing.n_nm = kpis->crossing.cn = mmm_kpi_unavailable (why);
      kpis->crossing_ay_fresh_mps2 = mmm_kpi_unavailable (why);
      return;
    }
  kpis->crossing.n_nm = mmm_kpi_value (p.n_nm);
  kpis->crossing.cn = mmm_kpi_value (p.n_nm / mgl);
  kpis->crossing_ay_fresh_mps2 = mmm_kpi_value (p.ay_mps2);
}

/* Zones 4 and 5 from the solved steady-state line. */
static void
mmm_kpi_steady (const MmmKpiJob *in, MmmKpis *kpis, double mgl)
{
  const MmmSteadyStateLine *line = in->line;
  const double s = mmm_kpi_sign (in);
  const char *why = NULL;
  int best = -1;
  if (line == NULL)
    why = MMM_N_ ("the steady-state line was not solved");
  else
    {
      for (int i = 0; i < line->n_points; i++)
        if (s * line->points[i].ay_mps2 > 0
            && (best < 0 || s * line->points[i].ay_mps2 > s * line->points[best].ay_mps2))
          best = i;
      if (best < 0)
        why = s > 0 ? MMM_N_ ("the steady-state line has no point with Ay > 0")
                    : MMM_N_ ("the steady-state line has no point with Ay < 0");
    }
  if (why != NULL)
    {
      mmm_kpi_location_unavailable (&kpis->steady, why);
      MmmKpiValue u = mmm_kpi_unavailable (why);
      kpis->steady_yaw_rate_radps = kpis->steady_radius_m = kpis->steady_stability_index_per_g = u;
      MmmKpiDerivatives *d = &kpis->steady_derivatives;
      d->control_nm_per_deg = d->control_cn_per_deg = d->stability_nm_per_deg
          = d->stability_cn_per_deg = d->dn_day_iso_delta_nm_per_g = d->dcn_day_iso_delta_per_g
          = d->dn_day_iso_beta_nm_per_g = d->dcn_day_iso_beta_per_g = u;
      mmm_kpi_car_state_unavailable (&kpis->steady_state, why);
      return;
    }
  const MmmSteadyStatePoint *sp = &line->points[best];
  bool at_edge = (s > 0 ? (best == line->n_points - 1 && line->at_limit_positive)
                        : (best == 0 && line->at_limit_negative))
                 || (sp->flags & MMM_POINT_OUTSIDE_GRID);
  mmm_kpi_location_set (&kpis->steady, sp->delta_deg, sp->beta_deg, sp->ay_mps2, sp->n_residual_nm,
                        mgl, at_edge);
  kpis->steady_yaw_rate_radps = mmm_kpi_value (sp->yaw_rate_radps);
  kpis->steady_radius_m = sp->radius_available
                              ? mmm_kpi_value (sp->radius_m)
                              : mmm_kpi_unavailable (MMM_N_ ("straight running: r = 0"));
  kpis->steady_stability_index_per_g
      = sp->si_available ? mmm_kpi_value (sp->stability_index_per_g)
                         : mmm_kpi_unavailable (MMM_N_ ("the fresh solves at β ± 0.05° failed"));
  mmm_kpi_solve_derivatives (in->solver, sp->delta_deg, sp->beta_deg, sp->ay_mps2,
                             0.5 * in->grid->delta_step_deg, 0.5 * in->grid->beta_step_deg,
                             &kpis->steady_derivatives);
  mmm_kpi_car_state_set (&kpis->steady_state, in->grid, &sp->point);
}

/* Zone 7. */
static void
mmm_kpi_ride (const MmmKpiJob *in, MmmKpis *kpis)
{
  const MmmSolver *solver = in->solver;
  const char *why = NULL;
  if (solver == NULL)
    why = mmm_kpi_no_solver;
  else if (solver->model->type != MMM_VEHICLE_CAR)
    why = MMM_N_ ("roll stiffness and TLLTD are car quantities");
  if (why != NULL)
    {
      MmmKpiValue u = mmm_kpi_unavailable (why);
      kpis->roll_gradient_deg_per_g = kpis->tlltd_percent = u;
      kpis->roll_stiffness_front_nm_per_deg = kpis->roll_stiffness_rear_nm_per_deg = u;
      /* A sidecar's roll gradient is an input (MODEL.md §10). */
      if (solver != NULL && solver->model->type == MMM_VEHICLE_SIDECAR)
        kpis->roll_gradient_deg_per_g
            = mmm_kpi_value (solver->model->sidecar.params.roll_gradient_deg_per_g);
    }
  else
    {
      const MmmCarModel *car = &solver->model->car;
      kpis->roll_gradient_deg_per_g
          = mmm_kpi_value (mmm_car_model_roll_gradient (car) * MMM_GRAVITY_MPS2 / MMM_DEG);
      double gf, gr;
      mmm_car_model_transfer_gradients (car, &gf, &gr);
      kpis->tlltd_percent = gf + gr != 0
                                ? mmm_kpi_value (100 * gf / (gf + gr))
                                : mmm_kpi_unavailable (MMM_N_ ("no lateral load transfer"));
      kpis->roll_stiffness_front_nm_per_deg
          = mmm_kpi_value (car->params.roll_stiffness_front_nm_per_rad * MMM_DEG);
      kpis->roll_stiffness_rear_nm_per_deg
          = mmm_kpi_value (car->params.roll_stiffness_rear_nm_per_rad * MMM_DEG);
    }

  /* Understeer gradient: least-squares slope of δ_ss on Ay_ss within 0.3 g,
   * both turn directions, minus the kinematic l/V². */
  kpis->understeer_points = 0;
  why = NULL;
  const MmmSteadyStateLine *line = in->line;
  if (line == NULL)
    why = MMM_N_ ("the steady-state line was not solved");
  double sx = 0, sy = 0, sxx = 0, sxy = 0, sys = 0, sxys = 0;
  int n = 0;
  if (line != NULL)
    {
      for (int i = 0; i < line->n_points; i++)
        {
          const MmmSteadyStatePoint *p = &line->points[i];
          if (fabs (p->ay_mps2) > 0.3 * MMM_GRAVITY_MPS2)
            continue;
          /* One side: its own points and the trim, which counts for both. */
          if (in->understeer_one_side && i != line->trim_index
              && !(mmm_kpi_sign (in) * p->ay_mps2 > 0))
            continue;
          double x = p->ay_mps2, y = p->road_wheel_deg * MMM_DEG, ys = p->delta_deg * MMM_DEG;
          sx += x, sy += y, sxx += x * x, sxy += x * y, sys += ys, sxys += x * ys;
          n++;
        }
      kpis->understeer_points = n;
      if (n < 3)
        why = MMM_N_ ("fewer than three steady-state points with |Ay| <= 0.3 g");
    }
  double den = n * sxx - sx * sx;
  if (why == NULL && !(den > 0))
    why = MMM_N_ ("the steady-state points within 0.3 g all have the same Ay");
  if (why != NULL)
    {
      kpis->understeer_gradient_road_deg_per_g = mmm_kpi_unavailable (why);
      kpis->understeer_gradient_steer_deg_per_g = mmm_kpi_unavailable (why);
      return;
    }
  double v = in->grid->speed_mps, l = in->grid->wheelbase_m;
  double kinematic = l / (v * v);
  double slope_road = (n * sxy - sx * sy) / den;
  double slope_steer = (n * sxys - sx * sys) / den;
  double to_deg_per_g = MMM_GRAVITY_MPS2 / MMM_DEG;
  kpis->understeer_gradient_road_deg_per_g
      = mmm_kpi_value ((slope_road - kinematic) * to_deg_per_g);
  if (solver == NULL || solver->model->steer_slope == 0)
    kpis->understeer_gradient_steer_deg_per_g = mmm_kpi_unavailable (
        solver == NULL ? mmm_kpi_no_solver : MMM_N_ ("the steering map has no slope at δ = 0"));
  else
    kpis->understeer_gradient_steer_deg_per_g
        = mmm_kpi_value ((slope_steer - kinematic / solver->model->steer_slope) * to_deg_per_g);
}

MmmStatus
mmm_kpi_compute (const MmmKpiInputs *inputs, MmmKpis *kpis, MmmError *error)
{
  return mmm_kpi_compute_side (inputs, MMM_KPI_SIDE_LEFT, false, kpis, error);
}

MmmStatus
mmm_kpi_compute_side (const MmmKpiInputs *in, MmmKpiSide side, bool one_sided_understeer,
                      MmmKpis *kpis, MmmError *error)
{
  memset (kpis, 0, sizeof *kpis);
  if (in == NULL || in->grid == NULL)
    return mmm_error_set (error, MMM_ERROR_MISSING, NULL, 0, 0, NULL, "the KPIs need a grid");
  const MmmGrid *grid = in->grid;
  double mgl = grid->mass_kg * MMM_GRAVITY_MPS2 * grid->wheelbase_m;
  if (!(mgl > 0))
    return mmm_error_set (error, MMM_ERROR_RANGE, NULL, 0, 0, NULL,
                          "the grid has no mass or wheelbase for C_N");
  MmmKpiJob job = { in->grid, in->line, in->solver, side, one_sided_understeer };
  mmm_kpi_entry (&job, kpis);
  mmm_kpi_extremes (&job, kpis, mgl);
  mmm_kpi_crossing (&job, kpis, mgl);
  mmm_kpi_steady (&job, kpis, mgl);
  mmm_kpi_ride (&job, kpis);
  return MMM_OK;
}
