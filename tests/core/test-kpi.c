/* MODEL.md §11: KPI extraction on synthetic grids with known N = 0
 * crossings, unavailable KPIs with reasons, and the solved steady-state line
 * against the grid's N = 0 crossings. */
#include "mmm-test.h"
#include "mmm-test-cars.h"

#include "mmm-grid.h"
#include "mmm-kpi.h"
#include "mmm-steady-state.h"
#include "mmm-vehicle-model.h"

/* N = 10 δ - 20 β + 3 (N·m), Ay = 0.5 δ - β (m/s²) on δ, β in -2..2 step 1. */
static MmmGrid *
mmm_test_synthetic_grid (void)
{
  MmmGrid *g = mmm_grid_new (5, 5);
  g->delta_step_deg = g->beta_step_deg = 1;
  g->n_wheels = 4;
  g->mass_kg = 200;
  g->wheelbase_m = 1.5;
  g->speed_mps = 20;
  for (int j = 0; j < 5; j++)
    g->delta_deg[j] = j - 2;
  for (int k = 0; k < 5; k++)
    g->beta_deg[k] = k - 2;
  for (int j = 0; j < 5; j++)
    for (int k = 0; k < 5; k++)
      {
        MmmPoint *p = &g->points[j * 5 + k];
        p->delta_deg = g->delta_deg[j];
        p->beta_deg = g->beta_deg[k];
        p->n_nm = 10 * p->delta_deg - 20 * p->beta_deg + 3;
        p->ay_mps2 = 0.5 * p->delta_deg - p->beta_deg;
        p->ay_g = p->ay_mps2 / MMM_GRAVITY_MPS2;
        p->converged = true;
        p->n_wheels = 4;
      }
  return g;
}

static void
test_synthetic (void)
{
  MmmGrid *g = mmm_test_synthetic_grid ();
  MmmKpis k;
  MmmKpiInputs in = { g, NULL, NULL };
  MMM_CHECK (mmm_kpi_compute (&in, &k, NULL) == MMM_OK);
  const double mgl = 200 * MMM_GRAVITY_MPS2 * 1.5;

  /* corner entry from the grid: the exact slopes */
  MMM_CHECK (k.entry_from_grid);
  MMM_CHECK_CLOSE (k.entry.control_nm_per_deg.value, 10, 1e-12, 0);
  MMM_CHECK_CLOSE (k.entry.stability_nm_per_deg.value, -20, 1e-12, 0);
  MMM_CHECK_CLOSE (k.entry.control_cn_per_deg.value, 10 / mgl, 1e-12, 0);
  MMM_CHECK_CLOSE (k.entry.dn_day_iso_delta_nm_per_g.value, 20 * MMM_GRAVITY_MPS2, 1e-12, 0);
  MMM_CHECK_CLOSE (k.entry.dn_day_iso_beta_nm_per_g.value, 20 * MMM_GRAVITY_MPS2, 1e-12, 0);

  /* limit: Ay largest at δ = 2, β = -2 (a corner of the grid) */
  MMM_CHECK (k.limit.ay_mps2.available && k.limit.ay_mps2.value == 3);
  MMM_CHECK (k.limit.delta_deg.value == 2 && k.limit.beta_deg.value == -2);
  MMM_CHECK (k.limit.n_nm.value == 63 && k.limit.at_grid_edge);
  /* one-sided differences at the corner are still exact for a plane */
  MMM_CHECK_CLOSE (k.limit_derivatives.control_nm_per_deg.value, 10, 1e-12, 0);
  MMM_CHECK (k.limit_state.available);

  /* crossings: along iso-δ N = 0 at β = (10 δ + 3)/20, inside -2..2 for
   * every δ: 5 of them; along iso-β at δ = (20 β - 3)/10 for β = 0, 1 (and
   * β = -1 gives δ = -2.3, outside): 2, plus β = 2 gives 3.7, outside. */
  MmmKpiCrossing c[16];
  int n = mmm_kpi_grid_crossings (g, c, 16);
  MMM_CHECK (n == 7);
  for (int i = 0; i < n && i < 16; i++)
    {
      if (c[i].iso_delta)
        MMM_CHECK_CLOSE (c[i].beta_deg, (10 * c[i].delta_deg + 3) / 20, 1e-12, 1e-12);
      else
        MMM_CHECK_CLOSE (c[i].delta_deg, (20 * c[i].beta_deg - 3) / 10, 1e-12, 1e-12);
    }
  /* best crossing (largest Ay): δ = 2 iso-δ line, β = 1.15, Ay = 1 - 1.15 < 0 ...
   * Ay on the N = 0 line is 0.5 δ - (10 δ + 3)/20 = -0.15 everywhere: no
   * crossing at Ay > 0 */
  MMM_CHECK (!k.crossing.ay_mps2.available && k.crossing.ay_mps2.reason != NULL);
  MMM_CHECK (k.n_crossings == 7);

  /* yaw moment extremes, and I_zz missing */
  MMM_CHECK (k.yaw_max.n_nm.value == 63 && k.yaw_min.n_nm.value == -57);
  MMM_CHECK (!k.yaw_max_accel_radps2.available && k.yaw_max_accel_radps2.reason != NULL);
  /* without a line and a solver: unavailable with reasons */
  MMM_CHECK (!k.steady.ay_mps2.available && k.steady.ay_mps2.reason != NULL);
  MMM_CHECK (!k.steady_state.available && k.steady_state.reason != NULL);
  MMM_CHECK (!k.roll_gradient_deg_per_g.available && k.roll_gradient_deg_per_g.reason != NULL);
  MMM_CHECK (!k.understeer_gradient_road_deg_per_g.available);

  /* shift N so the N = 0 line has Ay > 0 and check the best crossing */
  for (int i = 0; i < 25; i++)
    g->points[i].n_nm = 10 * g->points[i].delta_deg - 20 * g->points[i].beta_deg - 8;
  g->yaw_inertia_kgm2 = 50;
  MMM_CHECK (mmm_kpi_compute (&in, &k, NULL) == MMM_OK);
  /* on N = 0: β = (δ - 0.8)/2, Ay = 0.5 δ - β = 0.4 for all δ; the crossings
   * give it exactly (N and Ay are planes) */
  MMM_CHECK (k.crossing.ay_mps2.available);
  MMM_CHECK_CLOSE (k.crossing.ay_mps2.value, 0.4, 1e-12, 0);
  MMM_CHECK (!k.crossing.n_nm.available); /* no solver for the fresh solve */
  MMM_CHECK (k.yaw_max_accel_radps2.available);
  MMM_CHECK_CLOSE (k.yaw_max_accel_radps2.value, 52.0 / 50, 1e-12, 0);

  /* invalid points: a not-converged centre is skipped by differences */
  g->points[2 * 5 + 2].converged = false;
  g->points[3 * 5 + 2].flags |= MMM_POINT_ROLLOVER;
  MmmKpiDerivatives d;
  mmm_kpi_grid_derivatives (g, 1, 2, &d);
  /* (2,2) is invalid: one-sided from (0,2), still exact on a plane */
  MMM_CHECK (d.control_nm_per_deg.available && d.control_nm_per_deg.value == 10);
  mmm_kpi_grid_derivatives (g, 4, 2, &d);
  MMM_CHECK (!d.control_nm_per_deg.available && d.stability_nm_per_deg.available);
  MMM_CHECK (mmm_kpi_compute (&in, &k, NULL) == MMM_OK);
  MMM_CHECK (!k.entry.control_nm_per_deg.available || !k.entry_from_grid);
  MMM_CHECK (!k.entry.control_nm_per_deg.available && k.entry.control_nm_per_deg.reason != NULL);

  /* nothing valid */
  for (int i = 0; i < 25; i++)
    g->points[i].converged = false;
  MMM_CHECK (mmm_kpi_compute (&in, &k, NULL) == MMM_OK);
  MMM_CHECK (!k.limit.ay_mps2.available && !k.yaw_max.n_nm.available);
  MMM_CHECK (!k.limit_state.available && k.limit_state.reason != NULL);
  mmm_grid_free (g);

  /* understeer gradient needs three points within 0.3 g */
  MmmGrid *g2 = mmm_test_synthetic_grid ();
  MmmSteadyStatePoint pts[2];
  memset (pts, 0, sizeof pts);
  pts[1].ay_mps2 = 1;
  MmmSteadyStateLine line = { 0 };
  line.n_points = 2;
  line.points = pts;
  line.end_reason_positive = line.end_reason_negative = "test";
  MmmKpiInputs in2 = { g2, &line, NULL };
  MMM_CHECK (mmm_kpi_compute (&in2, &k, NULL) == MMM_OK);
  MMM_CHECK (!k.understeer_gradient_road_deg_per_g.available && k.understeer_points == 2);
  MMM_CHECK (k.steady.ay_mps2.available && k.steady.ay_mps2.value == 1);
  mmm_grid_free (g2);
}

/* The steady-state line against the grid: on each iso-δ line, the grid's
 * N = 0 crossing within one β step of the line brackets the line's β. */
static void
test_line_vs_grid (void)
{
  MmmSetup setup;
  MmmTirParams *tir = malloc (sizeof *tir);
  char path[4096];
  bool mf61 = mmm_test_load_tyre (tir, path, sizeof path) == 0;
  if (mf61)
    mmm_test_car_mf61 (&setup, tir);
  else
    {
      printf ("no MF6.1 tyre: the line-vs-grid check runs on linear tyres\n");
      mmm_test_car_linear (&setup);
    }
  MmmSimulation *sim = &setup.simulation;
  if (!mf61)
    sim->delta_min_deg = -4, sim->delta_step_deg = 1, sim->delta_max_deg = 4;
  MmmVehicleModel *model = malloc (sizeof *model);
  MmmSolver solver;
  MmmError error;
  MMM_CHECK (mmm_vehicle_model_init (model, &setup, &error) == MMM_OK);
  MMM_CHECK (mmm_solver_init (&solver, model, sim, NULL, &error) == MMM_OK);
  MmmGrid *grid = NULL;
  MmmSteadyStateLine *line = NULL;
  MMM_CHECK (mmm_grid_run (&solver, sim, NULL, &grid, &error) == MMM_OK);
  MMM_CHECK (mmm_steady_state_solve (&solver, sim, NULL, &line, &error) == MMM_OK);
  if (grid == NULL || line == NULL)
    return;
  int checked = 0;
  for (int j = 0; j < grid->n_delta; j++)
    {
      const MmmSteadyStatePoint *sp = NULL;
      for (int i = 0; i < line->n_points; i++)
        if (fabs (line->points[i].delta_deg - grid->delta_deg[j]) < 1e-9)
          sp = &line->points[i];
      if (sp == NULL || (sp->flags & MMM_POINT_OUTSIDE_GRID))
        continue;
      bool near = false, bracketed = false;
      for (int k = 0; k + 1 < grid->n_beta; k++)
        {
          const MmmPoint *a = mmm_grid_point (grid, j, k), *b = mmm_grid_point (grid, j, k + 1);
          if (!mmm_point_is_valid (a) || !mmm_point_is_valid (b) || (a->n_nm > 0) == (b->n_nm > 0))
            continue;
          if (b->beta_deg < sp->beta_deg - grid->beta_step_deg
              || a->beta_deg > sp->beta_deg + grid->beta_step_deg)
            continue;
          near = true;
          if (a->beta_deg <= sp->beta_deg && sp->beta_deg <= b->beta_deg)
            bracketed = true;
        }
      MMM_CHECK_MSG (near && bracketed, "δ = %g: line β %g not bracketed by the grid",
                     grid->delta_deg[j], sp->beta_deg);
      checked++;
    }
  printf ("line vs grid: %d iso-δ lines checked, line of %d points, ends: %s / %s\n", checked,
          line->n_points, line->end_reason_negative, line->end_reason_positive);
  MMM_CHECK (checked >= 5);

  /* Full KPIs on the solved car: everything of zones 1-7 is available but
   * the yaw acceleration when I_zz is missing */
  MmmKpis k;
  MmmKpiInputs in = { grid, line, &solver };
  MMM_CHECK (mmm_kpi_compute (&in, &k, &error) == MMM_OK);
  MMM_CHECK (k.entry.control_nm_per_deg.available && k.entry.stability_nm_per_deg.available);
  MMM_CHECK (k.limit.ay_g.available && k.steady.ay_g.available && k.steady_state.available);
  MMM_CHECK (k.steady_stability_index_per_g.available);
  MMM_CHECK (k.roll_gradient_deg_per_g.available && k.tlltd_percent.available);
  MMM_CHECK (k.understeer_gradient_road_deg_per_g.available);
  MMM_CHECK (k.steady.ay_mps2.value <= k.limit.ay_mps2.value + 0.05 * k.limit.ay_mps2.value);
  MMM_CHECK (fabs (k.steady.n_nm.value) < 1e-3);
  mmm_steady_state_line_free (line);
  mmm_grid_free (grid);
  free (model);
  free (tir);
}

int
main (void)
{
  test_synthetic ();
  test_line_vs_grid ();
  return mmm_test_finish ();
}
