/* MODEL.md §10: the sidecar's statically determinate loads. Load sums and
 * moment balance at every point of a grid, the CG from corner weights and
 * the tip-over Ay against hand calculations, and the passenger's movement
 * moving the tip limits and the grip in the expected direction. */
#include "mmm-test.h"
#include "mmm-test-sidecars.h"

#include "mmm-grid.h"
#include "mmm-sidecar-kpi.h"
#include "mmm-sidecar-model.h"
#include "mmm-solver.h"
#include "mmm-vehicle-model.h"

#define G 9.80665

/* A plain triangle for hand calculations: rear (0, 0), front (2, 0), side
 * (1, 1); linear tyres, no aero, a fixed massless passenger. */
static void
mmm_test_triangle (MmmSetup *s)
{
  mmm_test_sidecar (s, NULL);
  MmmSidecarParams *p = &s->sidecar;
  p->front.x_m = 2, p->front.y_m = 0;
  p->rear.x_m = 0, p->rear.y_m = 0;
  p->side.x_m = 1, p->side.y_m = 1;
  p->vehicle_mass_kg = 400;
  p->vehicle_cg_x_m = 0.75, p->vehicle_cg_y_m = 0.25, p->vehicle_cg_height_m = 0.3;
  p->passenger_mass_kg = 0;
  p->passenger_x_m = 0.75;
  p->passenger_rest_y_m = p->passenger_left_y_m = p->passenger_right_y_m = 0.25;
  p->passenger_fixed = true;
  p->downforce_cla_m2 = 0;
  p->drag_cda_m2 = 0;
  p->roll_gradient_deg_per_g = 0;
}

static void
mmm_test_corner_weights (void)
{
  /* 100 / 200 / 100 kg under front (2, 0), rear (0, 0), side (1, 1) */
  const double x[3] = { 2, 0, 1 }, y[3] = { 0, 0, 1 }, kg[3] = { 100, 200, 100 };
  double m, xc, yc;
  MmmError error;
  MMM_CHECK (mmm_sidecar_cg_from_corner_weights (x, y, kg, &m, &xc, &yc, &error) == MMM_OK);
  MMM_CHECK_CLOSE (m, 400, 1e-15, 0);
  MMM_CHECK_CLOSE (xc, 0.75, 1e-15, 0);
  MMM_CHECK_CLOSE (yc, 0.25, 1e-15, 0);
  const double bad[3] = { 100, -1, 100 };
  MMM_CHECK (mmm_sidecar_cg_from_corner_weights (x, y, bad, &m, &xc, &yc, &error)
             == MMM_ERROR_RANGE);
  MMM_CHECK (strstr (error.field, "rear_kg") != NULL);

  /* Through the model, crew on board: a 50 kg passenger at rest at
   * (0.5, 0.5) comes out of the weighed 400 kg: m_v = 350 kg at
   * x = (400 0.75 - 50 0.5) / 350, y = (400 0.25 - 50 0.5) / 350. */
  MmmSetup s;
  mmm_test_triangle (&s);
  MmmSidecarParams *p = &s.sidecar;
  p->mass_input = MMM_SIDECAR_MASS_CORNER_WEIGHTS;
  p->corner_front_kg = 100, p->corner_rear_kg = 200, p->corner_side_kg = 100;
  p->corner_crew_on_board = true;
  p->passenger_mass_kg = 50, p->passenger_x_m = 0.5, p->passenger_rest_y_m = 0.5;
  p->passenger_left_y_m = p->passenger_right_y_m = 0.5;
  MmmSidecarModel sc;
  MMM_CHECK (mmm_sidecar_model_init (&sc, p, &error) == MMM_OK);
  MMM_CHECK_CLOSE (sc.vehicle_mass_kg, 350, 1e-15, 0);
  MMM_CHECK_CLOSE (sc.vehicle_x_m, (300 - 25) / 350.0, 1e-14, 0);
  MMM_CHECK_CLOSE (sc.vehicle_y_m, (100 - 25) / 350.0, 1e-14, 0);
  /* the static CG is the weighed one, and the static loads are the weights */
  MMM_CHECK_CLOSE (sc.static_cg_x_m, 0.75, 1e-14, 0);
  MMM_CHECK_CLOSE (sc.static_cg_y_m, 0.25, 1e-14, 0);
  MmmSidecarLoads loads;
  mmm_sidecar_model_loads (&sc, 0, 0, &loads);
  MMM_CHECK_CLOSE (loads.fz_n[MMM_SIDECAR_FRONT], 100 * G, 1e-12, 0);
  MMM_CHECK_CLOSE (loads.fz_n[MMM_SIDECAR_REAR], 200 * G, 1e-12, 0);
  MMM_CHECK_CLOSE (loads.fz_n[MMM_SIDECAR_SIDE], 100 * G, 1e-12, 0);

  /* Without the crew: the driver (80 kg at (1, 0.1)) is added. */
  p->corner_crew_on_board = false;
  p->driver_mass_kg = 80, p->driver_x_m = 1, p->driver_y_m = 0.1;
  MMM_CHECK (mmm_sidecar_model_init (&sc, p, &error) == MMM_OK);
  MMM_CHECK_CLOSE (sc.vehicle_mass_kg, 480, 1e-15, 0);
  MMM_CHECK_CLOSE (sc.vehicle_x_m, (300 + 80) / 480.0, 1e-14, 0);
  MMM_CHECK_CLOSE (sc.vehicle_y_m, (100 + 8) / 480.0, 1e-14, 0);
}

static void
mmm_test_tip_over (void)
{
  MmmSetup s;
  mmm_test_triangle (&s);
  MmmSidecarModel sc;
  MmmError error;
  MMM_CHECK (mmm_sidecar_model_init (&sc, &s.sidecar, &error) == MMM_OK);
  /* Left turns unload the side wheel, the only one off the front-rear line:
   * Fz_side * 1 m = m (g y_cg - Ay h), zero at Ay = g y_cg / h. */
  double ay;
  int wheel;
  MMM_CHECK (mmm_sidecar_model_tip_limit (&sc, 0, 1, &ay, &wheel));
  MMM_CHECK_CLOSE (ay, G * 0.25 / 0.3, 1e-9, 0);
  MMM_CHECK (wheel == MMM_SIDECAR_SIDE);
  /* Right turns tip about the rear-side edge (y = x): the front lifts when
   * m |Ay| h / sqrt 2 = m g d_cg, d_cg = |x_cg - y_cg| / sqrt 2, i.e. at
   * Ay = -g |x_cg - y_cg| / h (the front-side edge would need twice that). */
  MMM_CHECK (mmm_sidecar_model_tip_limit (&sc, 0, -1, &ay, &wheel));
  MMM_CHECK_CLOSE (ay, -G * 0.5 / 0.3, 1e-9, 0);
  MMM_CHECK (wheel == MMM_SIDECAR_FRONT);
  /* just beyond the limit the point is a tip-over: flagged and invalid */
  MmmSidecarLoads loads;
  mmm_sidecar_model_loads (&sc, 0, G * 0.25 / 0.3 * 1.001, &loads);
  MMM_CHECK (loads.tipped && loads.lifted[MMM_SIDECAR_SIDE] && loads.fz_n[MMM_SIDECAR_SIDE] == 0);
  MmmVehicleModel *model = malloc (sizeof *model);
  MmmSolver solver;
  MMM_CHECK (mmm_vehicle_model_init (model, &s, &error) == MMM_OK);
  MMM_CHECK (mmm_solver_init (&solver, model, &s.simulation, NULL, &error) == MMM_OK);
  MmmPoint point;
  mmm_solver_evaluate (&solver, 10, -3, G * 0.25 / 0.3 * 1.001, &point, NULL);
  MMM_CHECK (point.flags & MMM_POINT_ROLLOVER);
  MMM_CHECK (point.flags & MMM_POINT_WHEEL_LIFTED);
  point.converged = true;
  MMM_CHECK (!mmm_point_is_valid (&point));
  free (model);
}

/* Σ Fz = m g + F_down; Σ Fz (y_i - y_cg) = -m Ay h + F_down (y_cp - y_cg);
 * Σ Fz (x_i - x_cg) = F_down (x_cp - x_cg), at every point not tipped over. */
static void
mmm_test_load_balance (const MmmTirParams *tyres[3])
{
  MmmSetup s;
  mmm_test_sidecar (&s, tyres);
  s.simulation.delta_step_deg = 2;
  s.simulation.beta_step_deg = 0.5;
  MmmVehicleModel *model = malloc (sizeof *model);
  MmmSolver solver;
  MmmError error;
  MmmGrid *grid = NULL;
  MMM_CHECK (mmm_vehicle_model_init (model, &s, &error) == MMM_OK);
  MMM_CHECK (mmm_solver_init (&solver, model, &s.simulation, NULL, &error) == MMM_OK);
  MMM_CHECK (mmm_grid_run (&solver, &s.simulation, NULL, &grid, &error) == MMM_OK);
  if (grid == NULL)
    return;
  const MmmSidecarModel *sc = &model->sidecar;
  const MmmSidecarParams *p = &s.sidecar;
  double down = solver.terms.downforce_n, m = sc->mass_kg;
  double err_sum = 0, err_y = 0, err_x = 0;
  int checked = 0, tipped = 0;
  for (long i = 0; i < (long)grid->n_delta * grid->n_beta; i++)
    {
      const MmmPoint *pt = &grid->points[i];
      if (!pt->converged)
        continue;
      if (pt->flags & MMM_POINT_ROLLOVER)
        {
          tipped++;
          continue;
        }
      MmmSidecarMasses ms;
      mmm_sidecar_model_masses (sc, pt->ay_mps2, &ms);
      double sum = 0, my = 0, mx = 0;
      for (int w = 0; w < 3; w++)
        {
          double fz = pt->wheels[w].fz_n;
          sum += fz;
          my += fz * (sc->wheel_y_m[w] - ms.cg_y_m);
          mx += fz * (sc->wheel_x_m[w] - ms.cg_x_m);
        }
      err_sum = fmax (err_sum, fabs (sum - (m * G + down)));
      err_y = fmax (err_y,
                    fabs (my - (-m * pt->ay_mps2 * ms.cg_h_m + down * (p->cp_y_m - ms.cg_y_m))));
      err_x = fmax (err_x, fabs (mx - down * (p->cp_x_m - ms.cg_x_m)));
      checked++;
    }
  printf ("load balance: %d points (%d tipped over), errors %.3g N, %.3g N·m, %.3g N·m\n", checked,
          tipped, err_sum, err_y, err_x);
  MMM_CHECK (checked > 100);
  MMM_CHECK (tipped > 0);
  MMM_CHECK (err_sum <= 1e-9 * m * G);
  MMM_CHECK (err_y <= 1e-9 * m * G);
  MMM_CHECK (err_x <= 1e-9 * m * G);
  mmm_grid_free (grid);
  free (model);
}

/* The largest |Ay| (sign s) of the valid grid points. */
static double
mmm_test_grip (const MmmSetup *s, double sign, double *tip)
{
  MmmVehicleModel *model = malloc (sizeof *model);
  MmmSolver solver;
  MmmError error;
  MmmGrid *grid = NULL;
  double best = 0;
  MMM_CHECK (mmm_vehicle_model_init (model, s, &error) == MMM_OK);
  MMM_CHECK (mmm_solver_init (&solver, model, &s->simulation, NULL, &error) == MMM_OK);
  MMM_CHECK (mmm_grid_run (&solver, &s->simulation, NULL, &grid, &error) == MMM_OK);
  int wheel;
  *tip = 0;
  MMM_CHECK (mmm_sidecar_model_tip_limit (&model->sidecar, solver.terms.downforce_n,
                                          sign > 0 ? 1 : -1, tip, &wheel));
  for (long i = 0; grid != NULL && i < (long)grid->n_delta * grid->n_beta; i++)
    if (mmm_point_is_valid (&grid->points[i]))
      best = fmax (best, sign * grid->points[i].ay_mps2);
  mmm_grid_free (grid);
  free (model);
  return best;
}

/* Hanging out towards the inside of each turn keeps the inside wheels down:
 * with the passenger moving, both tip limits are further out and the grip
 * in the tip-limited direction is higher than with the passenger fixed at
 * rest. */
static void
mmm_test_passenger (const MmmTirParams *tyres[3])
{
  MmmSetup moving, fixed;
  mmm_test_sidecar (&moving, tyres);
  moving.simulation.delta_step_deg = 1;
  moving.simulation.beta_step_deg = 0.5;
  fixed = moving;
  fixed.sidecar.passenger_fixed = true;
  double tip_ml, tip_mr, tip_fl, tip_fr;
  double grip_ml = mmm_test_grip (&moving, 1, &tip_ml);
  double grip_mr = mmm_test_grip (&moving, -1, &tip_mr);
  double grip_fl = mmm_test_grip (&fixed, 1, &tip_fl);
  double grip_fr = mmm_test_grip (&fixed, -1, &tip_fr);
  printf ("passenger moving: left %.3f g (tip %.3f g), right %.3f g (tip %.3f g)\n", grip_ml / G,
          tip_ml / G, grip_mr / G, tip_mr / G);
  printf ("passenger fixed:  left %.3f g (tip %.3f g), right %.3f g (tip %.3f g)\n", grip_fl / G,
          tip_fl / G, grip_fr / G, tip_fr / G);
  MMM_CHECK (tip_ml > tip_fl + 0.05 * G);
  MMM_CHECK (tip_mr < tip_fr - 0.05 * G);
  /* fixed, the left turns tip over first: that limit moves with the passenger */
  MMM_CHECK (grip_fl <= tip_fl * (1 + 1e-9));
  MMM_CHECK (grip_ml > grip_fl + 0.02 * G);
  /* a fixed passenger sits further out in right turns (y 0.55 vs -0.1):
   * the sidecar tips or saturates no earlier than a moving one */
  MMM_CHECK (grip_mr >= grip_fr - 1e-6);
}

int
main (void)
{
  mmm_test_corner_weights ();
  mmm_test_tip_over ();
  MmmTirParams *tir = malloc (3 * sizeof *tir);
  if (tir == NULL || mmm_test_sidecar_tyre ("sidecar-front-8.2-20-13.tir", &tir[0]) != 0
      || mmm_test_sidecar_tyre ("sidecar-rear-10.0-20.5-14.tir", &tir[1]) != 0
      || mmm_test_sidecar_tyre ("sidecar-side-10.0-20-13.tir", &tir[2]) != 0)
    {
      printf ("the bundled sidecar tyres are not in MMM_DATADIR/tyres: grid checks skipped\n");
      free (tir);
      return mmm_test_finish ();
    }
  const MmmTirParams *tyres[3] = { &tir[0], &tir[1], &tir[2] };
  mmm_test_load_balance (tyres);
  mmm_test_passenger (tyres);
  free (tir);
  return mmm_test_finish ();
}
