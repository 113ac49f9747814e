/* MODEL.md §8, drive on the car's rear axle:
 * - linear tyres: each tyre's Fy is unchanged by drive, and N and Ay change by
 *   exactly the wheels' longitudinal forces (N by Σ x_i Fx_i sin δ_i −
 *   y_i Fx_i cos δ_i, i.e. −y_i F_x,i on the unsteered rear); on the straight
 *   of a symmetric car that is zero; the driven wheels' κ = T / C_κ, equal;
 * - MF6.1: Σ F_x,i − D + m Ay tan β = 0 at every valid point of a grid, the
 *   driven wheels' slip has the drive's sign, combined slip lowers their Fy;
 * - drive off reproduces free rolling bit for bit, whatever drag and rolling
 *   resistance the setup holds;
 * - a symmetric driven car is still point-antisymmetric;
 * - a driven wheel without load: the point is flagged and not valid. */
#include "mmm-test.h"
#include "mmm-test-cars.h"

#include "mmm-drive.h"
#include "mmm-grid.h"
#include "mmm-solver.h"
#include "mmm-vehicle-model.h"

static const int mmm_mirror_wheel[4] = { 1, 0, 3, 2 };

/* Σ F_x,i − D + m Ay tan β from a point's own wheel results. */
static double
mmm_test_balance (const MmmPoint *p, double mass, double drag)
{
  double sum = 0;
  for (int i = 0; i < p->n_wheels; i++)
    {
      double d = p->wheels[i].delta_deg * MMM_TEST_DEG;
      sum += p->wheels[i].fx_n * cos (d) - p->wheels[i].fy_n * sin (d);
    }
  return sum - drag + mass * p->ay_mps2 * tan (p->beta_deg * MMM_TEST_DEG);
}

static void
mmm_test_linear (void)
{
  MmmSetup off, on;
  mmm_test_car_linear (&off);
  off.car.steer_left_c2 = 0.004; /* Ackermann: the front wheels' angles differ */
  off.car.steer_right_c2 = -0.004;
  off.car.static_toe_rear_rad = 0.2 * MMM_TEST_DEG;
  on = off;
  on.car.rear_axle_driven = true;
  on.car.drag_cda_m2 = 1.2;
  on.car.tyre_front.rolling_resistance_coefficient = 0.015;
  on.car.tyre_rear.rolling_resistance_coefficient = 0.02;
  on.car.tyre_rear.slip_stiffness_n = 2e5; /* per axle: 1e5 per wheel */
  MmmVehicleModel m_off, m_on;
  MmmSolver s_off, s_on;
  MmmError error;
  MMM_CHECK (mmm_vehicle_model_init (&m_off, &off, &error) == MMM_OK);
  MMM_CHECK (mmm_vehicle_model_init (&m_on, &on, &error) == MMM_OK);
  MMM_CHECK (mmm_solver_init (&s_off, &m_off, &off.simulation, NULL, &error) == MMM_OK);
  MMM_CHECK (mmm_solver_init (&s_on, &m_on, &on.simulation, NULL, &error) == MMM_OK);
  double v = on.simulation.speed_mps;
  double drag = 0.5 * 1.225 * 1.2 * v * v;
  MMM_CHECK_CLOSE (s_on.terms.drag_n, drag, 1e-15, 0);
  MMM_CHECK (s_off.terms.drag_n == 0);
  MMM_CHECK (!m_off.wheels[2].driven && m_on.wheels[2].driven && m_on.wheels[3].driven
             && !m_on.wheels[0].driven && !m_on.wheels[1].driven);

  const double deltas[] = { 0, 3, -5, 12 }, betas[] = { 0, -2, 1.5 }, ays[] = { 0, 4, -7 };
  int cases = 0;
  for (size_t a = 0; a < 4; a++)
    for (size_t b = 0; b < 3; b++)
      for (size_t c = 0; c < 3; c++)
        {
          MmmPoint p0, p1;
          mmm_solver_evaluate (&s_off, deltas[a], betas[b], ays[c], &p0, NULL);
          mmm_solver_evaluate (&s_on, deltas[a], betas[b], ays[c], &p1, NULL);
          double dn = 0, dfy = 0;
          for (int i = 0; i < 4; i++)
            {
              const MmmWheelResult *w = &p1.wheels[i];
              MMM_CHECK (p0.wheels[i].fy_n == w->fy_n && p0.wheels[i].fx_n == 0);
              double d = w->delta_deg * MMM_TEST_DEG;
              dn += m_on.car.x_m[i] * w->fx_n * sin (d) - m_on.car.y_m[i] * w->fx_n * cos (d);
              dfy += w->fx_n * sin (d);
              if (i < 2)
                {
                  /* front: rolling resistance only, rearward */
                  MMM_CHECK (w->kappa == 0);
                  MMM_CHECK_CLOSE (w->fx_n, -0.015 * w->fz_n, 1e-12, 1e-12);
                }
            }
          MMM_CHECK_CLOSE (p1.n_nm - p0.n_nm, dn, 1e-9, 1e-9);
          MMM_CHECK_CLOSE (p1.ay_mps2 + p1.ay_residual_mps2 - (p0.ay_mps2 + p0.ay_residual_mps2),
                           dfy / on.car.mass_kg, 1e-9, 1e-12);
          /* open differential: the same tyre Fx = C_κ κ on both driven wheels */
          const MmmWheelResult *rl = &p1.wheels[2], *rr = &p1.wheels[3];
          MMM_CHECK_CLOSE (rl->fx_n + 0.02 * rl->fz_n, 1e5 * rl->kappa, 1e-9, 1e-9);
          MMM_CHECK_CLOSE (rr->fx_n + 0.02 * rr->fz_n, 1e5 * rr->kappa, 1e-9, 1e-9);
          MMM_CHECK_CLOSE (rl->kappa, rr->kappa, 1e-9, 1e-15);
          MMM_CHECK (rl->kappa > 0);
          double tol = MMM_DRIVE_TOLERANCE * on.car.mass_kg * MMM_GRAVITY_MPS2;
          MMM_CHECK (fabs (mmm_test_balance (&p1, on.car.mass_kg, drag)) <= 2 * tol);
          MMM_CHECK (!(p1.flags & MMM_POINT_NO_DRIVE));
          if (deltas[a] == 0 && betas[b] == 0 && ays[c] == 0)
            /* straight, symmetric: the drive adds no yaw moment */
            MMM_CHECK_CLOSE (p1.n_nm, p0.n_nm, 0, 1e-9);
          cases++;
        }
  printf ("linear: %d evaluations, Fy unchanged, N and Ay change by the Fx terms\n", cases);

  /* A driven wheel that carries nothing: flagged and not valid. */
  MmmPoint lifted;
  mmm_solver_evaluate (&s_on, 0, 0, 30, &lifted, NULL);
  MMM_CHECK (lifted.wheels[2].lifted);
  MMM_CHECK (lifted.flags & MMM_POINT_NO_DRIVE);
  lifted.converged = true;
  MMM_CHECK (!mmm_point_is_valid (&lifted));

  /* A driven linear tyre needs slip stiffness. */
  on.car.tyre_rear.slip_stiffness_n = 0;
  MMM_CHECK (mmm_vehicle_model_init (&m_on, &on, &error) == MMM_ERROR_RANGE);
  MMM_CHECK (strcmp (error.field, "tyre_rear") == 0);
}

static bool
mmm_test_grids_equal (const MmmGrid *a, const MmmGrid *b)
{
  return a->n_delta == b->n_delta && a->n_beta == b->n_beta
         && a->total_iterations == b->total_iterations
         && memcmp (a->points, b->points, (size_t)a->n_delta * a->n_beta * sizeof *a->points) == 0;
}

static void
mmm_test_mf61 (const MmmTirParams *tir)
{
  MmmSetup setup;
  mmm_test_car_mf61 (&setup, tir);
  MmmSimulation *sim = &setup.simulation;
  sim->tolerance_mps2 = 1e-9;
  sim->delta_min_deg = -80;
  sim->delta_step_deg = 10;
  sim->delta_max_deg = 80;
  sim->beta_min_deg = -6;
  sim->beta_step_deg = 1;
  sim->beta_max_deg = 6;
  MmmVehicleModel *model = malloc (sizeof *model);
  MmmSolver solver;
  MmmError error;

  /* Drive off: drag and rolling resistance in the setup change nothing. */
  MMM_CHECK (mmm_vehicle_model_init (model, &setup, &error) == MMM_OK);
  MMM_CHECK (mmm_solver_init (&solver, model, sim, NULL, &error) == MMM_OK);
  MmmGrid *free_rolling = NULL, *ignored = NULL;
  MMM_CHECK (mmm_grid_run (&solver, sim, NULL, &free_rolling, &error) == MMM_OK);
  setup.car.drag_cda_m2 = 1.4;
  setup.car.tyre_front.rolling_resistance_coefficient = 0.02;
  MMM_CHECK (mmm_vehicle_model_init (model, &setup, &error) == MMM_OK);
  MMM_CHECK (mmm_solver_init (&solver, model, sim, NULL, &error) == MMM_OK);
  MMM_CHECK (mmm_grid_run (&solver, sim, NULL, &ignored, &error) == MMM_OK);
  MMM_CHECK (free_rolling != NULL && ignored != NULL
             && mmm_test_grids_equal (free_rolling, ignored));
  mmm_grid_free (ignored);

  /* Drive on. */
  setup.car.rear_axle_driven = true;
  MMM_CHECK (mmm_vehicle_model_init (model, &setup, &error) == MMM_OK);
  MMM_CHECK (mmm_solver_init (&solver, model, sim, NULL, &error) == MMM_OK);
  double drag = solver.terms.drag_n, mass = setup.car.mass_kg;
  MMM_CHECK_CLOSE (drag, 0.5 * 1.225 * 1.4 * sim->speed_mps * sim->speed_mps, 1e-15, 0);
  MmmGrid *grid = NULL;
  MMM_CHECK (mmm_grid_run (&solver, sim, NULL, &grid, &error) == MMM_OK);
  if (grid == NULL || free_rolling == NULL)
    {
      mmm_grid_free (grid);
      mmm_grid_free (free_rolling);
      free (model);
      return;
    }
  double tol = MMM_DRIVE_TOLERANCE * mass * MMM_GRAVITY_MPS2;
  double worst = 0, ay_err = 0, n_err = 0, n_max = 0;
  int valid = 0, lower_fy = 0, no_drive = 0;
  for (int j = 0; j < grid->n_delta; j++)
    for (int k = 0; k < grid->n_beta; k++)
      {
        const MmmPoint *p = mmm_grid_point (grid, j, k);
        const MmmPoint *q = mmm_grid_point (grid, grid->n_delta - 1 - j, grid->n_beta - 1 - k);
        no_drive += (p->flags & MMM_POINT_NO_DRIVE) != 0;
        if (!mmm_point_is_valid (p))
          continue;
        valid++;
        double balance = mmm_test_balance (p, mass, drag);
        worst = fmax (worst, fabs (balance));
        MMM_CHECK_MSG (fabs (balance) <= 2 * tol, "(%g, %g): Σ F_x − D + m Ay tan β = %g N",
                       p->delta_deg, p->beta_deg, balance);
        /* the drive force has the sign of what it must overcome */
        double required = drag - mass * p->ay_mps2 * tan (p->beta_deg * MMM_TEST_DEG);
        MMM_CHECK (p->wheels[0].kappa == 0 && p->wheels[1].kappa == 0);
        if (fabs (required) > 50)
          MMM_CHECK ((p->wheels[2].kappa > 0) == (required > 0)
                     && (p->wheels[3].kappa > 0) == (required > 0));
        /* combined slip at the same imposed Ay: the driven tyres lose Fy
         * once they carry a real slip angle */
        if (required > 300)
          {
            MmmPoint f;
            MmmSolver s_free = solver;
            MmmVehicleModel m_free = *model;
            m_free.drive = false;
            s_free.model = &m_free;
            s_free.terms.drag_n = 0;
            mmm_solver_evaluate (&s_free, p->delta_deg, p->beta_deg, p->ay_mps2, &f, NULL);
            for (int i = 2; i < 4; i++)
              /* (below a couple of degrees camber thrust and the κ-induced
               * side force SVyk dominate and |Fy| may grow a little) */
              if (p->wheels[i].fz_n > 0 && fabs (p->wheels[i].sa_deg) > 2)
                {
                  MMM_CHECK_MSG (fabs (p->wheels[i].fy_n) < fabs (f.wheels[i].fy_n),
                                 "(%g, %g) wheel %d: Fy %g driven (κ %g, SA %g, Fz %g), %g free",
                                 p->delta_deg, p->beta_deg, i, p->wheels[i].fy_n,
                                 p->wheels[i].kappa, p->wheels[i].sa_deg, p->wheels[i].fz_n,
                                 f.wheels[i].fy_n);
                  MMM_CHECK (p->wheels[i].fy_n == p->wheels[i].fy_n);
                  lower_fy++;
                }
            MMM_CHECK (p->wheels[0].fy_n == f.wheels[0].fy_n); /* the same state in front */
          }
        if (!mmm_point_is_valid (q))
          continue;
        ay_err = fmax (ay_err, fabs (p->ay_mps2 + q->ay_mps2));
        n_err = fmax (n_err, fabs (p->n_nm + q->n_nm));
        n_max = fmax (n_max, fabs (p->n_nm));
        for (int i = 0; i < 4; i++)
          {
            const MmmWheelResult *a = &p->wheels[i], *b = &q->wheels[mmm_mirror_wheel[i]];
            MMM_CHECK_CLOSE (a->fx_n, b->fx_n, 1e-6, 1e-6);
            MMM_CHECK_CLOSE (a->kappa, b->kappa, 1e-6, 1e-9);
            MMM_CHECK_CLOSE (a->fy_n, -b->fy_n, 1e-6, 1e-6);
          }
      }
  printf ("MF6.1 driven: %d valid points (%d cannot hold the speed), |balance| <= %.3g N; "
          "antisymmetry |Ay + Ay'| <= %.3g, |N + N'| <= %.3g (max |N| %.1f); "
          "%d driven tyres with less Fy\n",
          valid, no_drive, worst, ay_err, n_err, n_max, lower_fy);
  MMM_CHECK (valid > grid->n_delta * grid->n_beta / 2);
  MMM_CHECK (lower_fy > 0);
  MMM_CHECK (ay_err <= 4 * sim->tolerance_mps2);
  MMM_CHECK (n_err <= 1e-6 * n_max);
  /* on the straight the symmetric car still has no yaw moment */
  MmmPoint straight;
  mmm_solver_solve (&solver, 0, 0, NULL, &straight, NULL);
  MMM_CHECK (straight.converged && fabs (straight.n_nm) <= 1e-9 && fabs (straight.ay_mps2) <= 1e-9);
  MMM_CHECK (straight.wheels[2].kappa > 0 && straight.wheels[2].kappa == straight.wheels[3].kappa);
  mmm_grid_free (grid);
  mmm_grid_free (free_rolling);
  free (model);
}

int
main (void)
{
  mmm_test_linear ();
  MmmTirParams *tir = malloc (sizeof *tir);
  char path[4096];
  if (tir != NULL && mmm_test_load_tyre (tir, path, sizeof path) == 0)
    mmm_test_mf61 (tir);
  else
    printf ("no MF6.1 tyre: the linear part only\n");
  free (tir);
  return mmm_test_finish ();
}
