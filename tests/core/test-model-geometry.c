/* MODEL.md §4-§6 at hand-computed points: load and roll-moment sums, wheel
 * lift and rollover, roll and steer camber, the steering map and Ackermann. */
#include "mmm-test.h"
#include "mmm-test-cars.h"

#include "mmm-car-model.h"
#include "mmm-solver.h"
#include "mmm-vehicle-model.h"

static void
test_load_sums (const MmmCarModel *car)
{
  const MmmCarParams *p = &car->params;
  double fz0[MMM_CAR_N_WHEELS];
  double v = 25.0;
  mmm_car_model_static_loads (car, v, fz0);
  double down = 0.5 * p->air_density_kg_per_m3 * p->downforce_cla_m2 * v * v;
  double m = p->mass_kg, g = MMM_GRAVITY_MPS2;
  MMM_CHECK_CLOSE (fz0[0] + fz0[1] + fz0[2] + fz0[3], m * g + down, 1e-14, 0);
  MMM_CHECK_CLOSE (fz0[MMM_CAR_FL] + fz0[MMM_CAR_FR],
                   m * g * p->front_weight_fraction + down * p->aero_balance_front, 1e-14, 0);
  for (double ay = -12; ay <= 12; ay += 1.5)
    {
      MmmCarLoads l;
      mmm_car_model_loads (car, fz0, ay, &l);
      MMM_CHECK_CLOSE (l.fz_n[0] + l.fz_n[1] + l.fz_n[2] + l.fz_n[3], m * g + down, 1e-13, 0);
      double phi = l.roll_rad;
      double moment = l.transfer_front_n * p->track_front_m + l.transfer_rear_n * p->track_rear_m;
      /* the roll moment, with the sprung CG's lateral shift */
      double expect = m * ay * p->cg_height_m + car->sprung_mass_kg * g * car->h2_m * phi;
      MMM_CHECK (!l.rollover);
      MMM_CHECK_CLOSE (moment, expect, 1e-12, 1e-9);
      MMM_CHECK_CLOSE (phi,
                       car->sprung_mass_kg * ay * car->h2_m
                           / (car->roll_stiffness_nm_per_rad - car->sprung_mass_kg * g * car->h2_m),
                       1e-14, 1e-16);
      /* a left turn moves load to the right */
      if (ay > 0)
        MMM_CHECK (l.fz_n[MMM_CAR_FR] > l.fz_n[MMM_CAR_FL] && phi > 0);
    }
}

/* A tall car on a soft front: the front inside wheel lifts first, then the
 * rear one, and the moment moves to the rear meanwhile. */
static void
test_lift (void)
{
  MmmSetup setup;
  mmm_test_car_linear (&setup);
  MmmCarParams *p = &setup.car;
  p->cg_height_m = 0.6;
  p->roll_stiffness_front_nm_per_rad = 1500 / MMM_TEST_DEG;
  p->roll_stiffness_rear_nm_per_rad = 200 / MMM_TEST_DEG;
  MmmCarModel car;
  MMM_CHECK (mmm_car_model_init (&car, p, NULL) == MMM_OK);
  double fz0[MMM_CAR_N_WHEELS];
  mmm_car_model_static_loads (&car, 0, fz0);
  double gf, gr;
  mmm_car_model_transfer_gradients (&car, &gf, &gr);
  double ay_lift_front = fz0[MMM_CAR_FL] / gf;
  MMM_CHECK (ay_lift_front < fz0[MMM_CAR_RL] / gr);
  double m = p->mass_kg, g = MMM_GRAVITY_MPS2;

  MmmCarLoads l;
  mmm_car_model_loads (&car, fz0, 0.99 * ay_lift_front, &l);
  MMM_CHECK (!l.lifted[MMM_CAR_FL] && l.fz_n[MMM_CAR_FL] > 0);

  /* beyond the front lift, below rollover */
  double moment_cap = fz0[MMM_CAR_FL] * p->track_front_m + fz0[MMM_CAR_RL] * p->track_rear_m;
  double ay = 1.05 * ay_lift_front;
  mmm_car_model_loads (&car, fz0, ay, &l);
  MMM_CHECK (l.lifted[MMM_CAR_FL] && l.fz_n[MMM_CAR_FL] == 0);
  MMM_CHECK (!l.lifted[MMM_CAR_FR] && !l.lifted[MMM_CAR_RL] && !l.rollover);
  MMM_CHECK_CLOSE (l.fz_n[0] + l.fz_n[1] + l.fz_n[2] + l.fz_n[3], m * g, 1e-13, 0);
  double moment = l.transfer_front_n * p->track_front_m + l.transfer_rear_n * p->track_rear_m;
  double expect = m * ay * p->cg_height_m + car.sprung_mass_kg * g * car.h2_m * l.roll_rad;
  MMM_CHECK (expect < moment_cap);
  MMM_CHECK_CLOSE (moment, expect, 1e-12, 1e-9);
  MMM_CHECK_CLOSE (l.transfer_front_n, fz0[MMM_CAR_FL], 1e-14, 0);

  /* right turn: mirror image */
  MmmCarLoads r;
  mmm_car_model_loads (&car, fz0, -ay, &r);
  MMM_CHECK (r.lifted[MMM_CAR_FR] && !r.lifted[MMM_CAR_FL] && !r.rollover);
  MMM_CHECK_CLOSE (r.fz_n[MMM_CAR_RL], l.fz_n[MMM_CAR_RR], 1e-14, 0);

  /* both inside wheels would lift: rollover */
  double ay_roll = 3 * ay;
  double phi_roll = mmm_car_model_roll_gradient (&car) * ay_roll;
  MMM_CHECK (m * ay_roll * p->cg_height_m + car.sprung_mass_kg * g * car.h2_m * phi_roll
             > moment_cap);
  mmm_car_model_loads (&car, fz0, ay_roll, &l);
  MMM_CHECK (l.rollover && l.lifted[MMM_CAR_FL] && l.lifted[MMM_CAR_RL]);
  MMM_CHECK_CLOSE (l.fz_n[0] + l.fz_n[1] + l.fz_n[2] + l.fz_n[3], m * g, 1e-13, 0);

  /* the solver flags them: impose the Ay without iterating */
  MmmVehicleModel model;
  MmmSolver solver;
  setup.simulation.speed_mps = 15;
  MMM_CHECK (mmm_vehicle_model_init (&model, &setup, NULL) == MMM_OK);
  MMM_CHECK (mmm_solver_init (&solver, &model, &setup.simulation, NULL, NULL) == MMM_OK);
  MmmPoint pt;
  mmm_solver_evaluate (&solver, 10, 0, ay, &pt, NULL);
  MMM_CHECK ((pt.flags & MMM_POINT_WHEEL_LIFTED) && !(pt.flags & MMM_POINT_ROLLOVER));
  MMM_CHECK (pt.wheels[MMM_CAR_FL].lifted && pt.wheels[MMM_CAR_FL].fz_n == 0);
  MMM_CHECK (pt.wheels[MMM_CAR_FL].fy_n == 0); /* no load, no force */
  mmm_solver_evaluate (&solver, 10, 0, ay_roll, &pt, NULL);
  MMM_CHECK (pt.flags & MMM_POINT_ROLLOVER);
  MMM_CHECK (!mmm_point_is_valid (&pt));
}

static void
test_camber (void)
{
  /* roll camber: left c1 φ + c2 φ², right mirrored */
  MMM_CHECK_CLOSE (mmm_car_roll_camber_deg (-0.8, 0.05, 1.5, false), -1.0875, 1e-14, 0);
  MMM_CHECK_CLOSE (mmm_car_roll_camber_deg (-0.8, 0.05, 1.5, true), 1.3125, 1e-14, 0);
  /* a wheel fixed to the body (c1 = -1): positive roll tips the left top in */
  MMM_CHECK (mmm_car_roll_camber_deg (-1, 0, 2, false) == -2);
  /* steer camber, values computed by hand from MODEL.md §6 */
  MMM_CHECK_CLOSE (mmm_car_steer_camber_deg (6, 5, 20), -1.345129729253, 0, 1e-10);
  MMM_CHECK_CLOSE (mmm_car_steer_camber_deg (6, 5, -20), 2.071238381586, 0, 1e-10);
  MMM_CHECK_CLOSE (mmm_car_steer_camber_deg (10, 0, 15), 0.344064194788, 0, 1e-10);
  MMM_CHECK_CLOSE (mmm_car_steer_camber_deg (0, 7, -10), 1.212606118557, 0, 1e-10);
  MMM_CHECK (fabs (mmm_car_steer_camber_deg (8, 6, 0)) < 1e-12);

  /* the car puts it together: left δ_ti = -δ_L, right +δ_R, KPI/caster mirrored */
  MmmSetup setup;
  mmm_test_car_linear (&setup);
  MmmCarParams *p = &setup.car;
  p->static_camber_front_rad = -1.5 * MMM_TEST_DEG;
  p->static_camber_rear_rad = -1.0 * MMM_TEST_DEG;
  p->roll_camber_front_c1 = -0.8;
  p->roll_camber_front_c2 = 0.05;
  p->roll_camber_rear_c1 = -0.6;
  p->kpi_front_c0_deg = 6;
  p->kpi_front_c1 = 0.5;
  p->kpi_front_c2 = 0.1;
  p->caster_front_c0_deg = 5;
  p->caster_front_c1 = 0.2;
  MmmCarModel car;
  MMM_CHECK (mmm_car_model_init (&car, p, NULL) == MMM_OK);
  double g[MMM_CAR_N_WHEELS];
  double phi = 1.5;
  mmm_car_model_camber (&car, phi * MMM_TEST_DEG, 20 * MMM_TEST_DEG, 18 * MMM_TEST_DEG, g);
  double kl = 6 + 0.5 * phi + 0.1 * phi * phi, kr = 6 - 0.5 * phi + 0.1 * phi * phi;
  double cl = 5 + 0.2 * phi, cr = 5 - 0.2 * phi;
  MMM_CHECK_CLOSE (g[MMM_CAR_FL] / MMM_TEST_DEG,
                   -1.5 - 1.0875 + mmm_car_steer_camber_deg (kl, cl, -20), 1e-13, 0);
  MMM_CHECK_CLOSE (g[MMM_CAR_FR] / MMM_TEST_DEG,
                   -1.5 + 1.3125 + mmm_car_steer_camber_deg (kr, cr, 18), 1e-13, 0);
  MMM_CHECK_CLOSE (g[MMM_CAR_RL] / MMM_TEST_DEG, -1.0 - 0.9, 1e-13, 0);
  MMM_CHECK_CLOSE (g[MMM_CAR_RR] / MMM_TEST_DEG, -1.0 + 0.9, 1e-13, 0);
}

static void
test_steering (void)
{
  MmmSetup setup;
  mmm_test_car_linear (&setup);
  MmmCarParams *p = &setup.car;
  p->steer_left_c1 = 0.22;
  p->steer_left_c2 = 0.0004;
  p->steer_right_c1 = 0.22;
  p->steer_right_c2 = -0.0004;
  MmmCarModel car;
  MMM_CHECK (mmm_car_model_init (&car, p, NULL) == MMM_OK);
  double l, r;
  mmm_car_model_steer (&car, 50, &l, &r);
  MMM_CHECK_CLOSE (l / MMM_TEST_DEG, 0.22 * 50 + 0.0004 * 2500, 1e-14, 0);
  MMM_CHECK_CLOSE (r / MMM_TEST_DEG, 0.22 * 50 - 0.0004 * 2500, 1e-14, 0);
  MMM_CHECK (l > r); /* pro-Ackermann: the inside (left) wheel turns more */
  mmm_car_model_steer (&car, -50, &l, &r);
  MMM_CHECK (-r > -l);

  /* toe-in points the left wheel right */
  p->static_toe_front_rad = 0.2 * MMM_TEST_DEG;
  p->static_toe_rear_rad = 0.3 * MMM_TEST_DEG;
  setup.simulation.speed_mps = 20;
  MmmVehicleModel model;
  MMM_CHECK (mmm_vehicle_model_init (&model, &setup, NULL) == MMM_OK);
  MmmVehicleSteer st;
  mmm_vehicle_model_steer (&model, 0, &st);
  MMM_CHECK_CLOSE (st.delta_rad[MMM_CAR_FL], -0.2 * MMM_TEST_DEG, 1e-14, 0);
  MMM_CHECK_CLOSE (st.delta_rad[MMM_CAR_FR], 0.2 * MMM_TEST_DEG, 1e-14, 0);
  MMM_CHECK_CLOSE (st.delta_rad[MMM_CAR_RL], -0.3 * MMM_TEST_DEG, 1e-14, 0);
  MMM_CHECK_CLOSE (st.delta_rad[MMM_CAR_RR], 0.3 * MMM_TEST_DEG, 1e-14, 0);

  /* ratio + Ackermann: ε = 1 gives cot δ_o - cot δ_i = t/l to second order,
   * the error falling as θ² */
  p->steering_mode = MMM_STEERING_RATIO_ACKERMANN;
  p->steering_ratio = 0.25;
  p->ackermann_factor = 1.0;
  MMM_CHECK (mmm_car_model_init (&car, p, NULL) == MMM_OK);
  double t_over_l = p->track_front_m / p->wheelbase_m, err_prev = 0;
  for (int i = 0; i < 3; i++)
    {
      double hw = 8.0 / (1 << i); /* handwheel deg: road wheel 2°, 1°, 0.5° */
      mmm_car_model_steer (&car, hw, &l, &r);
      MMM_CHECK_CLOSE (0.5 * (l + r), 0.25 * hw * MMM_TEST_DEG, 1e-14, 0);
      double err = fabs (1 / tan (r) - 1 / tan (l) - t_over_l);
      MMM_CHECK_MSG (err < 1e-3 * t_over_l, "error %g at %g deg", err, hw);
      if (i > 0)
        MMM_CHECK_MSG (err < 0.3 * err_prev, "error %g does not fall as θ² (was %g)", err,
                       err_prev);
      err_prev = err;
    }
  p->ackermann_factor = 0.0;
  MMM_CHECK (mmm_car_model_init (&car, p, NULL) == MMM_OK);
  mmm_car_model_steer (&car, 40, &l, &r);
  MMM_CHECK (l == r);
}

static void
test_invalid (void)
{
  MmmSetup setup;
  mmm_test_car_linear (&setup);
  MmmCarModel car;
  MmmError error;
  setup.car.roll_stiffness_front_nm_per_rad = 1;
  setup.car.roll_stiffness_rear_nm_per_rad = 1;
  MMM_CHECK (mmm_car_model_init (&car, &setup.car, &error) == MMM_ERROR_RANGE);
  MMM_CHECK (strcmp (error.field, "roll_stiffness") == 0);
  mmm_test_car_linear (&setup);
  setup.car.tyre_rear.cornering_stiffness_n_per_rad = 0;
  MmmVehicleModel model;
  MMM_CHECK (mmm_vehicle_model_init (&model, &setup, &error) == MMM_ERROR_RANGE);
  MMM_CHECK (strcmp (error.field, "tyre_rear") == 0);
}

int
main (void)
{
  MmmSetup setup;
  mmm_test_car_linear (&setup);
  setup.car.downforce_cla_m2 = 3.0;
  setup.car.aero_balance_front = 0.42;
  setup.car.air_density_kg_per_m3 = 1.2;
  MmmCarModel car;
  MMM_CHECK (mmm_car_model_init (&car, &setup.car, NULL) == MMM_OK);
  test_load_sums (&car);
  test_lift ();
  test_camber ();
  test_steering ();
  test_invalid ();
  return mmm_test_finish ();
}
