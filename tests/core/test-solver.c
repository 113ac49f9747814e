/* MODEL.md §9: the seed tool's 0.005 m/s² tolerance stays selectable, the
 * bracketing fallback finds the fixed point where the relaxed iteration
 * cannot (low speed, understeering car), cancellation through the progress
 * callback, and runs are deterministic. */
#include "mmm-test.h"
#include "mmm-test-cars.h"

#include "mmm-grid.h"
#include "mmm-solver.h"
#include "mmm-vehicle-model.h"

static bool
mmm_test_cancel_cb (double fraction, void *user_data)
{
  int *calls = user_data;
  (*calls)++;
  return *calls < 3;
}

int
main (void)
{
  MmmSetup setup;
  mmm_test_car_linear (&setup);
  MmmSimulation *sim = &setup.simulation;
  /* linear tyres have no friction limit: keep to angles a car can hold */
  sim->delta_min_deg = -2;
  sim->delta_step_deg = 0.5;
  sim->delta_max_deg = 2;
  sim->beta_min_deg = -1;
  sim->beta_step_deg = 0.25;
  sim->beta_max_deg = 1;
  MmmVehicleModel model;
  MmmSolver solver;
  MmmError error;
  MMM_CHECK (mmm_vehicle_model_init (&model, &setup, &error) == MMM_OK);

  /* Both tolerances, both root finders. */
  const double tols[2] = { 0.005, 1e-6 };
  for (int t = 0; t < 2; t++)
    for (int rf = 0; rf < 2; rf++)
      {
        sim->tolerance_mps2 = tols[t];
        MmmSolverOptions opt = { rf ? MMM_ROOT_FINDER_RELAXED : MMM_ROOT_FINDER_SECANT, false };
        MMM_CHECK (mmm_solver_init (&solver, &model, sim, &opt, &error) == MMM_OK);
        MmmGrid *grid = NULL;
        MMM_CHECK (mmm_grid_run (&solver, sim, NULL, &grid, &error) == MMM_OK);
        if (grid == NULL)
          continue;
        for (long i = 0; i < (long)grid->n_delta * grid->n_beta; i++)
          {
            const MmmPoint *p = &grid->points[i];
            MMM_CHECK (p->converged);
            MMM_CHECK (fabs (p->ay_residual_mps2) <= tols[t]);
            MMM_CHECK (p->iterations >= 1 && p->iterations <= sim->max_iterations + 200);
          }
        printf ("tolerance %g, %s: %.2f iterations per point\n", tols[t], rf ? "relaxed" : "secant",
                (double)grid->total_iterations / (grid->n_delta * grid->n_beta));
        mmm_grid_free (grid);
      }

  /* Low speed, understeering car: g' = dAy_calc/dAy = (bC_r - aC_f)/(m V²) > 1,
   * so the relaxed iteration has no convergent p_r; the bracket finds the
   * root, which the linear bicycle gives with D < 0. */
  sim->speed_mps = 3.0;
  sim->tolerance_mps2 = 1e-8;
  double a = model.car.a_m, b = model.car.b_m, m = model.mass_kg;
  double cf = 40000, cr = 60000;
  double d = 1 + (a * cf - b * cr) / (m * sim->speed_mps * sim->speed_mps);
  MMM_CHECK (d < 0);
  double delta = 0.5;
  double ay_bicycle = cf * delta * MMM_TEST_DEG / d / m;
  MmmPoint p;
  MmmSolverOptions relaxed_only = { MMM_ROOT_FINDER_RELAXED, true };
  MMM_CHECK (mmm_solver_init (&solver, &model, sim, &relaxed_only, &error) == MMM_OK);
  mmm_solver_solve (&solver, delta, 0, NULL, &p, NULL);
  MMM_CHECK (!p.converged && (p.flags & MMM_POINT_NOT_CONVERGED));
  MmmSolverOptions relaxed = { MMM_ROOT_FINDER_RELAXED, false };
  MMM_CHECK (mmm_solver_init (&solver, &model, sim, &relaxed, &error) == MMM_OK);
  mmm_solver_solve (&solver, delta, 0, NULL, &p, NULL);
  MMM_CHECK (p.converged && (p.flags & MMM_POINT_BRACKETED));
  MMM_CHECK (fabs (p.ay_residual_mps2) <= sim->tolerance_mps2);
  MMM_CHECK_CLOSE (p.ay_mps2, ay_bicycle, 2e-2, 0);
  for (int i = 0; i < 4; i++)
    MMM_CHECK (p.wheels[i].sa_deg > -90 && p.wheels[i].sa_deg < 90);
  printf ("low speed: Ay %.6f m/s² (bicycle %.6f), %d iterations\n", p.ay_mps2, ay_bicycle,
          p.iterations);
  MmmPoint q;
  MMM_CHECK (mmm_solver_init (&solver, &model, sim, NULL, &error) == MMM_OK);
  mmm_solver_solve (&solver, delta, 0, NULL, &q, NULL);
  MMM_CHECK (q.converged);
  MMM_CHECK_CLOSE (q.ay_mps2, p.ay_mps2, 0, 1e-7); /* the same fixed point */
  for (int i = 0; i < 4; i++)
    MMM_CHECK (q.wheels[i].sa_deg > -90 && q.wheels[i].sa_deg < 90);

  /* Cancellation: the third progress report asks to stop. */
  sim->speed_mps = 20;
  sim->tolerance_mps2 = 1e-6;
  MMM_CHECK (mmm_solver_init (&solver, &model, sim, NULL, &error) == MMM_OK);
  int calls = 0;
  MmmRunOptions ro = { mmm_test_cancel_cb, &calls };
  MmmGrid *grid = (MmmGrid *)&calls; /* must be reset */
  MMM_CHECK (mmm_grid_run (&solver, sim, &ro, &grid, &error) == MMM_ERROR_CANCELLED);
  MMM_CHECK (error.status == MMM_ERROR_CANCELLED);
  MMM_CHECK (grid == NULL);
  MMM_CHECK (calls == 3);

  /* Deterministic: two runs agree bit for bit. */
  MmmGrid *g1 = NULL, *g2 = NULL;
  MMM_CHECK (mmm_grid_run (&solver, sim, NULL, &g1, &error) == MMM_OK);
  MMM_CHECK (mmm_grid_run (&solver, sim, NULL, &g2, &error) == MMM_OK);
  if (g1 != NULL && g2 != NULL)
    for (long i = 0; i < (long)g1->n_delta * g1->n_beta; i++)
      MMM_CHECK (g1->points[i].ay_mps2 == g2->points[i].ay_mps2
                 && g1->points[i].n_nm == g2->points[i].n_nm);
  mmm_grid_free (g1);
  mmm_grid_free (g2);

  /* Bad settings are reported with the field. */
  sim->relaxation = 0;
  MMM_CHECK (mmm_solver_init (&solver, &model, sim, NULL, &error) == MMM_ERROR_RANGE);
  MMM_CHECK (strcmp (error.field, "relaxation") == 0);
  return mmm_test_finish ();
}
