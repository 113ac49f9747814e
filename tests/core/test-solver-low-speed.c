/* MODEL.md §9 at low speed: every point the solver calls converged must be a
 * true fixed point with every wheel rolling forwards. Big steer and body slip
 * at 2-8 m/s make large yaw rates (r = Ay / (V cos β)), where an inside wheel
 * can roll backwards and h(Ay) = Ay_calc - Ay has roots that are not
 * solutions. Each converged point is re-evaluated from scratch at its Ay, and
 * the wheel speeds are recomputed here from the geometry (not from the
 * solver's own flags). Understeering and oversteering cars, linear and MF6.1
 * tyres, both root finders, and the MF6.1 car driven. */
#include "mmm-test.h"
#include "mmm-test-cars.h"

#include "mmm-grid.h"
#include "mmm-solver.h"
#include "mmm-vehicle-model.h"

typedef struct
{
  long points, converged, bracketed, failures, missed;
} MmmLowSpeedCount;

/* Checks one converged point against a fresh evaluation and the geometry. */
static void
mmm_test_check_point (const MmmSolver *solver, const MmmVehicleModel *model, const MmmPoint *p,
                      const char *label, double speed, MmmLowSpeedCount *count)
{
  count->points++;
  if (!p->converged)
    return;
  count->converged++;
  if (p->flags & MMM_POINT_BRACKETED)
    count->bracketed++;
  MmmPoint fresh;
  mmm_solver_evaluate (solver, p->delta_deg, p->beta_deg, p->ay_mps2, &fresh, NULL);
  bool bad = false;
  bad |= !(fabs (fresh.ay_residual_mps2) <= solver->tolerance_mps2);
  bad |= fresh.ay_residual_mps2 != p->ay_residual_mps2 || fresh.n_nm != p->n_nm;
  bad |= (fresh.flags & MMM_POINT_WHEEL_BACKWARDS) != 0 || (p->flags & MMM_POINT_WHEEL_BACKWARDS);
  double beta = p->beta_deg * MMM_TEST_DEG;
  double u = speed * cos (beta), v = speed * sin (beta);
  double r = p->ay_mps2 / u;
  bad |= fabs (r - p->yaw_rate_radps) > 1e-12 * fmax (1, fabs (r));
  for (int i = 0; i < model->n_wheels; i++)
    {
      const MmmWheelResult *w = &p->wheels[i];
      double vx = u - r * model->car.y_m[i], vy = v + r * model->car.x_m[i];
      double d = w->delta_deg * MMM_TEST_DEG;
      double vcx = vx * cos (d) + vy * sin (d);
      bad |= !(vcx > 0);
      bad |= !(fabs (w->sa_deg) < 90);
      bad |= w->fz_n != fresh.wheels[i].fz_n || w->fy_n != fresh.wheels[i].fy_n;
    }
  if (bad)
    {
      count->failures++;
      if (count->failures <= 10)
        fprintf (stderr,
                 "%s V %.1f m/s δ %g β %g: Ay %.9g, residual %.3g (fresh %.3g), flags 0x%x, "
                 "SA %.1f %.1f %.1f %.1f\n",
                 label, speed, p->delta_deg, p->beta_deg, p->ay_mps2, p->ay_residual_mps2,
                 fresh.ay_residual_mps2, p->flags, p->wheels[0].sa_deg, p->wheels[1].sa_deg,
                 p->wheels[2].sa_deg, p->wheels[3].sa_deg);
    }
  MMM_CHECK (!bad);
}

/* For a point the solver gave up on: is there a fixed point with every wheel
 * rolling forwards after all? A dense scan of h over the Ay at which every
 * wheel rolls forwards (from the geometry), bisecting each sign change and
 * keeping it only if h really vanishes there (not a jump at a wheel lift). */
static bool
mmm_test_has_forward_root (const MmmSolver *solver, const MmmVehicleModel *model, double delta_deg,
                           double beta_deg, double *root_ay)
{
  MmmVehicleSteer steer;
  mmm_vehicle_model_steer (model, delta_deg, &steer);
  double beta = beta_deg * MMM_TEST_DEG, speed = solver->speed_mps;
  double u = speed * cos (beta), v = speed * sin (beta);
  double lo = -solver->ay_bound_mps2, hi = solver->ay_bound_mps2;
  for (int i = 0; i < model->n_wheels; i++)
    {
      /* V_cx = c0 + c1 Ay */
      double c = cos (steer.delta_rad[i]), s = sin (steer.delta_rad[i]);
      double c0 = u * c + v * s, c1 = (model->car.x_m[i] * s - model->car.y_m[i] * c) / u;
      if (c1 > 0)
        lo = fmax (lo, -c0 / c1);
      else if (c1 < 0)
        hi = fmin (hi, -c0 / c1);
    }
  const int n = 4000;
  MmmPoint p;
  double prev_ay = NAN, prev_h = NAN;
  for (int i = 1; i < n; i++)
    {
      double ay = lo + (hi - lo) * i / n;
      mmm_solver_evaluate (solver, delta_deg, beta_deg, ay, &p, NULL);
      double h = p.ay_residual_mps2;
      if (i > 1 && ((h > 0 && prev_h < 0) || (h < 0 && prev_h > 0)))
        {
          double a = prev_ay, b = ay, ha = prev_h;
          for (int it = 0; it < 60; it++)
            {
              double m = 0.5 * (a + b);
              mmm_solver_evaluate (solver, delta_deg, beta_deg, m, &p, NULL);
              if ((p.ay_residual_mps2 > 0) == (ha > 0))
                a = m, ha = p.ay_residual_mps2;
              else
                b = m;
            }
          mmm_solver_evaluate (solver, delta_deg, beta_deg, a, &p, NULL);
          if (fabs (p.ay_residual_mps2) < 1e-4 && !(p.flags & MMM_POINT_WHEEL_BACKWARDS))
            {
              *root_ay = a;
              return true;
            }
        }
      prev_ay = ay;
      prev_h = h;
    }
  return false;
}

/* Sweeps speeds and a big (δ, β) grid with both root finders, on the grid
 * run (warm starts along each line) and on cold single solves. */
static void
mmm_test_sweep (const MmmSetup *setup_in, const char *label, double delta_max, bool check_missed,
                double speed_step)
{
  MmmSetup setup = *setup_in;
  setup.notes = NULL;
  MmmSimulation *sim = &setup.simulation;
  sim->delta_min_deg = -delta_max;
  sim->delta_step_deg = delta_max / 8;
  sim->delta_max_deg = delta_max;
  sim->beta_min_deg = -20;
  sim->beta_step_deg = 2.5;
  sim->beta_max_deg = 20;
  sim->tolerance_mps2 = 1e-6;
  MmmVehicleModel model;
  MmmError error;
  MMM_CHECK (mmm_vehicle_model_init (&model, &setup, &error) == MMM_OK);
  MmmLowSpeedCount count = { 0 };
  for (double speed = 2; speed <= 8.01; speed += speed_step)
    for (int rf = 0; rf < 2; rf++)
      {
        sim->speed_mps = speed;
        MmmSolverOptions opt = { rf ? MMM_ROOT_FINDER_RELAXED : MMM_ROOT_FINDER_SECANT, false };
        MmmSolver solver;
        MMM_CHECK (mmm_solver_init (&solver, &model, sim, &opt, &error) == MMM_OK);
        MmmGrid *grid = NULL;
        MMM_CHECK (mmm_grid_run (&solver, sim, NULL, &grid, &error) == MMM_OK);
        if (grid == NULL)
          continue;
        for (long i = 0; i < (long)grid->n_delta * grid->n_beta; i++)
          {
            const MmmPoint *p = &grid->points[i];
            mmm_test_check_point (&solver, &model, p, label, speed, &count);
            double root;
            if (!p->converged && check_missed
                && mmm_test_has_forward_root (&solver, &model, p->delta_deg, p->beta_deg, &root))
              {
                count.missed++;
                MMM_CHECK_MSG (false, "%s V %.1f δ %g β %g: not converged, but Ay %.6f is a root",
                               label, speed, p->delta_deg, p->beta_deg, root);
              }
          }
        /* cold starts and starts from far-off guesses */
        for (int j = 0; j < grid->n_delta; j += 2)
          for (int k = 0; k < grid->n_beta; k += 2)
            for (int g = 0; g < 3; g++)
              {
                MmmSolveGuess guess = { g == 0 ? 0.0 : (g == 1 ? 19.4 : -19.4), -0.5, g == 2 };
                MmmPoint p;
                mmm_solver_solve (&solver, grid->delta_deg[j], grid->beta_deg[k], &guess, &p, NULL);
                mmm_test_check_point (&solver, &model, &p, label, speed, &count);
              }
        mmm_grid_free (grid);
      }
  printf ("%s: %ld points, %ld converged (%ld bracketed), %ld bad, %ld missed roots\n", label,
          count.points, count.converged, count.bracketed, count.failures, count.missed);
  MMM_CHECK (count.converged > count.points / 4);
}

int
main (void)
{
  MmmSetup setup;
  mmm_test_car_linear (&setup);
  mmm_test_sweep (&setup, "linear understeer", 30, true, 1.5);
  setup.car.tyre_front.cornering_stiffness_n_per_rad = 60000;
  setup.car.tyre_rear.cornering_stiffness_n_per_rad = 40000;
  mmm_test_sweep (&setup, "linear oversteer", 30, true, 1.5);

  MmmTirParams *tir = malloc (sizeof *tir);
  char path[4096];
  if (tir == NULL || mmm_test_load_tyre (tir, path, sizeof path) != 0)
    {
      free (tir);
      printf ("no MF6.1 file: linear cars only\n");
      return mmm_test_finish ();
    }
  mmm_test_car_mf61 (&setup, tir);
  /* more front grip than rear: oversteering at the limit; and the reverse */
  setup.car.tyre_front.friction_scale = 0.5;
  setup.car.tyre_rear.friction_scale = 0.75;
  mmm_test_sweep (&setup, "MF6.1 understeer", 120, true, 1.5);
  setup.car.tyre_front.friction_scale = 0.75;
  setup.car.tyre_rear.friction_scale = 0.5;
  mmm_test_sweep (&setup, "MF6.1 oversteer", 120, true, 1.5);
  /* with drive (MODEL.md §8) the driven wheels' slip is solved inside every
   * evaluation: the same rules hold */
  setup.car.rear_axle_driven = true;
  setup.car.drag_cda_m2 = 1.4;
  mmm_test_sweep (&setup, "MF6.1 oversteer, driven", 120, false, 3);
  free (tir);
  return mmm_test_finish ();
}
