/* MODEL.md §12: a symmetric car with one MF6.1 file on every corner,
 * mirrored by side, is point-antisymmetric: (δ, β) -> (-δ, -β) gives
 * (Ay, N) -> (-Ay, -N), and each wheel's state moves to its mirror wheel.
 * Also the load sums at every point of a full MF6.1 grid. */
#include "mmm-test.h"
#include "mmm-test-cars.h"

#include "mmm-grid.h"
#include "mmm-solver.h"
#include "mmm-vehicle-model.h"

static const int mmm_mirror_wheel[4] = { 1, 0, 3, 2 };

int
main (void)
{
  MmmTirParams *tir = malloc (sizeof *tir);
  char path[4096];
  if (tir == NULL || mmm_test_load_tyre (tir, path, sizeof path) != 0)
    MMM_TEST_SKIP ("no MF6.1 tyre (MMM_DATADIR/tyres/fsae-10in-slick.tir or "
                   "MMM_TIR_REFERENCE_DIR/FSAE_Defaults.tir)");
  printf ("tyre: %s\n", path);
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
  MMM_CHECK (mmm_vehicle_model_init (model, &setup, &error) == MMM_OK);
  MMM_CHECK (mmm_solver_init (&solver, model, sim, NULL, &error) == MMM_OK);
  /* the right wheels use the file mirrored (FSAE_Defaults is a LEFT tyre) */
  MMM_CHECK (model->wheels[0].tyre.options.mirror != model->wheels[1].tyre.options.mirror);
  MmmGrid *grid = NULL;
  MMM_CHECK (mmm_grid_run (&solver, sim, NULL, &grid, &error) == MMM_OK);
  if (grid == NULL)
    return mmm_test_finish ();

  const MmmCarParams *c = &setup.car;
  double down
      = 0.5 * c->air_density_kg_per_m3 * c->downforce_cla_m2 * sim->speed_mps * sim->speed_mps;
  double weight = c->mass_kg * MMM_GRAVITY_MPS2;
  double ay_err = 0, n_err = 0, n_max = 0;
  int valid = 0;
  for (int j = 0; j < grid->n_delta; j++)
    for (int k = 0; k < grid->n_beta; k++)
      {
        const MmmPoint *p = mmm_grid_point (grid, j, k);
        const MmmPoint *q = mmm_grid_point (grid, grid->n_delta - 1 - j, grid->n_beta - 1 - k);
        MMM_CHECK (p->delta_deg == -q->delta_deg && p->beta_deg == -q->beta_deg);
        MMM_CHECK_MSG (p->converged, "(%g, %g) did not converge", p->delta_deg, p->beta_deg);
        if (!mmm_point_is_valid (p))
          continue;
        valid++;
        double fz = 0;
        for (int i = 0; i < 4; i++)
          fz += p->wheels[i].fz_n;
        MMM_CHECK_CLOSE (fz, weight + down, 1e-12, 0);
        ay_err = fmax (ay_err, fabs (p->ay_mps2 + q->ay_mps2));
        n_err = fmax (n_err, fabs (p->n_nm + q->n_nm));
        n_max = fmax (n_max, fabs (p->n_nm));
        for (int i = 0; i < 4; i++)
          {
            const MmmWheelResult *a = &p->wheels[i], *b = &q->wheels[mmm_mirror_wheel[i]];
            MMM_CHECK_CLOSE (a->fz_n, b->fz_n, 1e-6, 1e-6);
            MMM_CHECK_CLOSE (a->sa_deg, -b->sa_deg, 1e-6, 1e-9);
            MMM_CHECK_CLOSE (a->ia_deg, b->ia_deg, 1e-6, 1e-9);
            MMM_CHECK_CLOSE (a->fy_n, -b->fy_n, 1e-6, 1e-6);
            MMM_CHECK_CLOSE (a->mz_nm, -b->mz_nm, 1e-6, 1e-6);
          }
      }
  printf ("%d valid points; antisymmetry: |Ay + Ay'| <= %.3g m/s², |N + N'| <= %.3g N·m "
          "(max |N| %.1f)\n",
          valid, ay_err, n_err, n_max);
  MMM_CHECK (valid > grid->n_delta * grid->n_beta / 2);
  /* the two points converge independently, each to within the tolerance */
  MMM_CHECK (ay_err <= 4 * sim->tolerance_mps2);
  MMM_CHECK (n_err <= 1e-6 * n_max);
  mmm_grid_free (grid);

  /* Give the fit some conicity and ply-steer (the file has none): mirrored by
   * side the car stays antisymmetric; forcing mirroring off puts the LEFT fit
   * on the right wheels as well and breaks it. */
  for (int mirror_off = 0; mirror_off < 2; mirror_off++)
    {
      mmm_test_car_mf61 (&setup, tir);
      setup.car.tyre_front.tir.PHY1 = setup.car.tyre_rear.tir.PHY1 = 0.003;
      setup.car.tyre_front.tir.PVY1 = setup.car.tyre_rear.tir.PVY1 = 0.03;
      if (mirror_off)
        setup.car.tyre_front.mirror = setup.car.tyre_rear.mirror = MMM_TYRE_MIRROR_OFF;
      MMM_CHECK (mmm_vehicle_model_init (model, &setup, &error) == MMM_OK);
      MMM_CHECK (mmm_solver_init (&solver, model, sim, NULL, &error) == MMM_OK);
      MmmPoint a, b;
      mmm_solver_solve (&solver, 20, -2, NULL, &a, NULL);
      mmm_solver_solve (&solver, -20, 2, NULL, &b, NULL);
      MMM_CHECK (a.converged && b.converged);
      double asym = fabs (a.ay_mps2 + b.ay_mps2);
      if (mirror_off)
        MMM_CHECK_MSG (asym > 1e3 * sim->tolerance_mps2, "unmirrored tyres stay symmetric: %g",
                       asym);
      else
        MMM_CHECK_MSG (asym <= 4 * sim->tolerance_mps2, "mirrored tyres asymmetric: %g", asym);
    }

  free (model);
  free (tir);
  return mmm_test_finish ();
}
