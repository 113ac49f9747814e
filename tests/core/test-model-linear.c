/* MODEL.md §12: a symmetric car on linear tyres against the bicycle model's
 * closed forms (Ay, N, control, stability, stability index, steady-state
 * gradient) at small angles, V = 70 km/h, tolerance 1e-10 m/s². */
#include "mmm-test.h"
#include "mmm-test-cars.h"

#include "mmm-grid.h"
#include "mmm-kpi.h"
#include "mmm-solver.h"
#include "mmm-steady-state.h"
#include "mmm-vehicle-model.h"

typedef struct
{
  double m, a, b, l, cf, cr, v, d;
} MmmBicycle;

static void
mmm_bicycle_init (MmmBicycle *bk, const MmmVehicleModel *model, const MmmSetup *setup)
{
  bk->m = model->mass_kg;
  bk->l = model->wheelbase_m;
  bk->a = model->car.a_m;
  bk->b = model->car.b_m;
  bk->cf = setup->car.tyre_front.cornering_stiffness_n_per_rad;
  bk->cr = setup->car.tyre_rear.cornering_stiffness_n_per_rad;
  bk->v = setup->simulation.speed_mps;
  bk->d = 1 + (bk->a * bk->cf - bk->b * bk->cr) / (bk->m * bk->v * bk->v);
}

/* Ay (m/s²) and N (N·m) at road-wheel δ and β (rad). */
static void
mmm_bicycle_eval (const MmmBicycle *bk, double delta, double beta, double *ay, double *n)
{
  *ay = (bk->cf * delta - (bk->cf + bk->cr) * beta) / bk->d / bk->m;
  double r = *ay / bk->v;
  *n = bk->a * bk->cf * delta - (bk->a * bk->cf - bk->b * bk->cr) * beta
       - (bk->a * bk->a * bk->cf + bk->b * bk->b * bk->cr) * r / bk->v;
}

int
main (void)
{
  MmmSetup setup;
  mmm_test_car_linear (&setup);
  MmmSimulation *sim = &setup.simulation;
  sim->tolerance_mps2 = 1e-10;
  sim->delta_min_deg = -0.1;
  sim->delta_step_deg = 0.05;
  sim->delta_max_deg = 0.1;
  sim->beta_min_deg = -0.1;
  sim->beta_step_deg = 0.05;
  sim->beta_max_deg = 0.1;

  MmmError error;
  MmmVehicleModel model;
  MMM_CHECK (mmm_vehicle_model_init (&model, &setup, &error) == MMM_OK);
  MmmSolver solver;
  MMM_CHECK (mmm_solver_init (&solver, &model, sim, NULL, &error) == MMM_OK);
  MmmBicycle bk;
  mmm_bicycle_init (&bk, &model, &setup);

  MmmGrid *grid = NULL;
  MMM_CHECK (mmm_grid_run (&solver, sim, NULL, &grid, &error) == MMM_OK);
  if (grid == NULL)
    return mmm_test_finish ();

  /* Ay and N at every point to 1e-5 of the grid's largest |Ay| and |N|. */
  double ay_max = 0, n_max = 0, ay_err = 0, n_err = 0;
  for (int j = 0; j < grid->n_delta; j++)
    for (int k = 0; k < grid->n_beta; k++)
      {
        const MmmPoint *p = mmm_grid_point (grid, j, k);
        MMM_CHECK (p->converged);
        double ay, n;
        mmm_bicycle_eval (&bk, p->delta_deg * MMM_TEST_DEG, p->beta_deg * MMM_TEST_DEG, &ay, &n);
        ay_max = fmax (ay_max, fabs (ay));
        n_max = fmax (n_max, fabs (n));
        ay_err = fmax (ay_err, fabs (p->ay_mps2 - ay));
        n_err = fmax (n_err, fabs (p->n_nm - n));
      }
  printf ("closed form: max |Ay| %.6g m/s², error %.3g (%.3g relative); max |N| %.6g N·m, "
          "error %.3g (%.3g relative)\n",
          ay_max, ay_err, ay_err / ay_max, n_max, n_err, n_err / n_max);
  MMM_CHECK (ay_err <= 1e-5 * ay_max);
  MMM_CHECK (n_err <= 1e-5 * n_max);

  /* Closed forms of the derivatives (per rad) and the stability index. */
  double iz = bk.a * bk.a * bk.cf + bk.b * bk.b * bk.cr;
  double day_dd = bk.cf / (bk.m * bk.d), day_db = -(bk.cf + bk.cr) / (bk.m * bk.d);
  double control = bk.a * bk.cf - iz / (bk.v * bk.v) * day_dd;
  double stability = -(bk.a * bk.cf - bk.b * bk.cr) - iz / (bk.v * bk.v) * day_db;
  double si = stability / day_db / (bk.m * bk.l);
  double gradient = bk.l / (bk.v * bk.v) + bk.m / bk.l * (bk.b / bk.cf - bk.a / bk.cr);
  double understeer = bk.m / bk.l * (bk.b / bk.cf - bk.a / bk.cr);

  MmmSteadyStateLine *line = NULL;
  MMM_CHECK (mmm_steady_state_solve (&solver, sim, NULL, &line, &error) == MMM_OK);
  MmmKpis kpis;
  MmmKpiInputs in = { grid, line, &solver };
  MMM_CHECK (mmm_kpi_compute (&in, &kpis, &error) == MMM_OK);

  MMM_CHECK (kpis.entry_from_grid);
  MMM_CHECK (kpis.entry.control_nm_per_deg.available);
  MMM_CHECK (kpis.entry.stability_nm_per_deg.available);
  double e_control = kpis.entry.control_nm_per_deg.value / (control * MMM_TEST_DEG) - 1;
  double e_stab = kpis.entry.stability_nm_per_deg.value / (stability * MMM_TEST_DEG) - 1;
  printf ("control %.8g N·m/deg (closed form %.8g, rel. error %.3g)\n",
          kpis.entry.control_nm_per_deg.value, control * MMM_TEST_DEG, e_control);
  printf ("stability %.8g N·m/deg (closed form %.8g, rel. error %.3g)\n",
          kpis.entry.stability_nm_per_deg.value, stability * MMM_TEST_DEG, e_stab);
  MMM_CHECK (fabs (e_control) <= 1e-5);
  MMM_CHECK (fabs (e_stab) <= 1e-5);
  MMM_CHECK (stability > 0); /* the test car is stable: restoring */
  /* Along the iso-δ line through the origin, ∂C_N/∂(Ay/g) is the stability index. */
  MMM_CHECK (kpis.entry.dcn_day_iso_delta_per_g.available);
  MMM_CHECK_CLOSE (kpis.entry.dcn_day_iso_delta_per_g.value, si, 1e-5, 0);

  if (line != NULL)
    {
      double e_si = 0;
      for (int i = 0; i < line->n_points; i++)
        {
          const MmmSteadyStatePoint *p = &line->points[i];
          MMM_CHECK (p->si_available);
          e_si = fmax (e_si, fabs (p->stability_index_per_g / si - 1));
          MMM_CHECK (fabs (p->n_residual_nm) < 1e-6);
        }
      printf ("stability index %.8g per g (closed form), %d line points, max rel. error %.3g\n", si,
              line->n_points, e_si);
      MMM_CHECK (e_si <= 1e-5);
      MMM_CHECK (line->points[0].delta_deg == sim->delta_min_deg);
      MMM_CHECK (line->points[line->n_points - 1].delta_deg == sim->delta_max_deg);
      MMM_CHECK (line->at_limit_positive && line->at_limit_negative);
      MMM_CHECK (line->points[line->trim_index].delta_deg == 0);
      MMM_CHECK (fabs (line->points[line->trim_index].beta_deg) < 1e-9);
    }
  MMM_CHECK (kpis.understeer_gradient_road_deg_per_g.available);
  double k_deg_per_g = understeer * MMM_GRAVITY_MPS2 / MMM_TEST_DEG;
  double e_us = kpis.understeer_gradient_road_deg_per_g.value / k_deg_per_g - 1;
  double e_grad = (kpis.understeer_gradient_road_deg_per_g.value / (MMM_GRAVITY_MPS2 / MMM_TEST_DEG)
                   + bk.l / (bk.v * bk.v))
                      / gradient
                  - 1;
  printf ("understeer gradient %.8g deg/g (closed form %.8g, rel. error %.3g); dδ/dAy rel. "
          "error %.3g over %d points\n",
          kpis.understeer_gradient_road_deg_per_g.value, k_deg_per_g, e_us, e_grad,
          kpis.understeer_points);
  MMM_CHECK (fabs (e_us) <= 1e-5);
  MMM_CHECK (fabs (e_grad) <= 1e-5);
  /* steer input = road wheel on this car */
  MMM_CHECK_CLOSE (kpis.understeer_gradient_steer_deg_per_g.value,
                   kpis.understeer_gradient_road_deg_per_g.value, 1e-12, 1e-12);

  mmm_steady_state_line_free (line);
  mmm_grid_free (grid);
  return mmm_test_finish ();
}
