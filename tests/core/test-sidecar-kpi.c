/* MODEL.md §10-§11: a sidecar's KPIs for both turn directions from the same
 * KPI code as the car's, its straight-line trim (a 2-D root: Ay = N = 0) and
 * pull, the steady-state line starting at the trim and going both ways, and
 * the understeer gradient fitted per side. */
#include "mmm-test.h"
#include "mmm-test-sidecars.h"

#include "mmm-grid.h"
#include "mmm-sidecar-kpi.h"
#include "mmm-solver.h"
#include "mmm-steady-state.h"
#include "mmm-vehicle-model.h"

int
main (void)
{
  MmmTirParams *tir = malloc (3 * sizeof *tir);
  if (tir == NULL || mmm_test_sidecar_tyre ("sidecar-front-8.2-20-13.tir", &tir[0]) != 0
      || mmm_test_sidecar_tyre ("sidecar-rear-10.0-20.5-14.tir", &tir[1]) != 0
      || mmm_test_sidecar_tyre ("sidecar-side-10.0-20-13.tir", &tir[2]) != 0)
    MMM_TEST_SKIP ("the bundled sidecar tyres are not in MMM_DATADIR/tyres");
  const MmmTirParams *tyres[3] = { &tir[0], &tir[1], &tir[2] };
  MmmSetup s;
  mmm_test_sidecar (&s, tyres);
  s.simulation.delta_step_deg = 1;
  s.simulation.beta_step_deg = 0.5;
  s.simulation.tolerance_mps2 = 1e-9;
  MmmVehicleModel *model = malloc (sizeof *model);
  MmmSolver solver;
  MmmError error;
  MmmGrid *grid = NULL;
  MmmSteadyStateLine *line = NULL;
  MMM_CHECK (mmm_vehicle_model_init (model, &s, &error) == MMM_OK);
  MMM_CHECK (mmm_solver_init (&solver, model, &s.simulation, NULL, &error) == MMM_OK);
  MMM_CHECK (mmm_grid_run (&solver, &s.simulation, NULL, &grid, &error) == MMM_OK);
  MMM_CHECK_MSG (mmm_steady_state_solve (&solver, &s.simulation, NULL, &line, &error) == MMM_OK,
                 "%s", error.message);
  MmmSidecarKpis *k = malloc (sizeof *k);
  MmmKpiInputs in = { grid, line, &solver };
  MMM_CHECK (mmm_sidecar_kpi_compute (&in, k, &error) == MMM_OK);
  if (grid == NULL || line == NULL)
    return mmm_test_finish ();

  /* The trim: a fresh solve there gives Ay = N = 0, and it is not (0, 0). */
  const MmmSidecarTrim *t = &k->trim;
  MMM_CHECK_MSG (t->available, "%s", t->reason);
  double mgl = model->mass_kg * 9.80665 * model->wheelbase_m;
  MmmPoint p;
  mmm_solver_solve (&solver, t->delta_deg, t->beta_deg, NULL, &p, NULL);
  MMM_CHECK (mmm_point_is_valid (&p));
  MMM_CHECK (fabs (p.ay_mps2) <= 1e-7);
  MMM_CHECK (fabs (p.n_nm) <= 1e-6 * mgl);
  MMM_CHECK (fabs (t->delta_deg) > 1e-4 || fabs (t->beta_deg) > 1e-4);
  /* the pull is N at δ = β = 0 */
  mmm_solver_solve (&solver, 0, 0, NULL, &p, NULL);
  MMM_CHECK_CLOSE (t->pull_n_nm, p.n_nm, 1e-6, 1e-6);
  MMM_CHECK (fabs (t->pull_n_nm) > 1e-3);
  printf ("trim delta %.5f deg, beta %.5f deg, pull %.4f N·m\n", t->delta_deg, t->beta_deg,
          t->pull_n_nm);

  /* The steady-state line starts at the trim and runs both ways. */
  const MmmSteadyStatePoint *tp = &line->points[line->trim_index];
  MMM_CHECK_CLOSE (tp->delta_deg, t->delta_deg, 0, 1e-9);
  MMM_CHECK_CLOSE (tp->beta_deg, t->beta_deg, 0, 1e-5);
  MMM_CHECK (fabs (tp->ay_mps2) < 1e-5);
  MMM_CHECK (line->trim_index > 3 && line->n_points - line->trim_index > 3);
  MMM_CHECK (line->points[0].ay_mps2 < 0 && line->points[line->n_points - 1].ay_mps2 > 0);

  /* Both sides: grip of the right sign, the ratio of their sizes. */
  MMM_CHECK (k->left.limit.ay_mps2.available && k->left.limit.ay_mps2.value > 0);
  MMM_CHECK (k->right.limit.ay_mps2.available && k->right.limit.ay_mps2.value < 0);
  MMM_CHECK (k->left.steady.ay_mps2.available && k->left.steady.ay_mps2.value > 0);
  MMM_CHECK (k->right.steady.ay_mps2.available && k->right.steady.ay_mps2.value < 0);
  MMM_CHECK (k->grip_ratio_limit.available);
  MMM_CHECK_CLOSE (k->grip_ratio_limit.value,
                   k->left.limit.ay_mps2.value / -k->right.limit.ay_mps2.value, 1e-14, 0);
  MMM_CHECK_CLOSE (k->grip_ratio_steady.value,
                   k->left.steady.ay_mps2.value / -k->right.steady.ay_mps2.value, 1e-14, 0);
  /* the largest |Ay| of the grid per side */
  double best_l = 0, best_r = 0;
  for (long i = 0; i < (long)grid->n_delta * grid->n_beta; i++)
    if (mmm_point_is_valid (&grid->points[i]))
      {
        best_l = fmax (best_l, grid->points[i].ay_mps2);
        best_r = fmin (best_r, grid->points[i].ay_mps2);
      }
  MMM_CHECK (k->left.limit.ay_mps2.value == best_l);
  MMM_CHECK (k->right.limit.ay_mps2.value == best_r);
  /* tip limits: the side wheel lifts turning left, a main wheel turning right */
  MMM_CHECK (k->tip_limit_left_g.available && k->tip_limit_left_g.value > 0);
  MMM_CHECK (k->tip_limit_right_g.available && k->tip_limit_right_g.value < 0);
  MMM_CHECK (k->tip_wheel_left == MMM_SIDECAR_SIDE);
  MMM_CHECK (k->tip_wheel_right != MMM_SIDECAR_SIDE);
  MMM_CHECK (best_l <= k->tip_limit_left_mps2.value + 1e-9);

  /* Understeer gradient per side: its own points and the trim. */
  MMM_CHECK (k->left.understeer_gradient_road_deg_per_g.available);
  MMM_CHECK (k->right.understeer_gradient_road_deg_per_g.available);
  int n_left = 0, n_right = 0;
  for (int i = 0; i < line->n_points; i++)
    if (fabs (line->points[i].ay_mps2) <= 0.3 * 9.80665)
      {
        n_left += i == line->trim_index || line->points[i].ay_mps2 > 0;
        n_right += i == line->trim_index || line->points[i].ay_mps2 < 0;
      }
  MMM_CHECK (k->left.understeer_points == n_left);
  MMM_CHECK (k->right.understeer_points == n_right);
  printf ("left %.3f g (ss %.3f g, US %.3f deg/g), right %.3f g (ss %.3f g, US %.3f deg/g)\n",
          k->left.limit.ay_g.value, k->left.steady.ay_g.value,
          k->left.understeer_gradient_road_deg_per_g.value, k->right.limit.ay_g.value,
          k->right.steady.ay_g.value, k->right.understeer_gradient_road_deg_per_g.value);
  /* balance names follow the side's sign convention */
  MMM_CHECK (strcmp (mmm_kpi_balance_name (MMM_KPI_SIDE_LEFT, -10, -0.01), "understeer") == 0);
  MMM_CHECK (strcmp (mmm_kpi_balance_name (MMM_KPI_SIDE_RIGHT, 10, 0.01), "understeer") == 0);
  MMM_CHECK (strcmp (mmm_kpi_balance_name (MMM_KPI_SIDE_RIGHT, -10, -0.01), "oversteer") == 0);

  free (k);
  mmm_steady_state_line_free (line);
  mmm_grid_free (grid);
  free (model);
  free (tir);
  return mmm_test_finish ();
}
