/* MODEL.md §10, §12: a sidecar is not left/right symmetric, but its mirror
 * image (side wheel on the other side, every lateral position negated, the
 * passenger's turn positions swapped, tyres mirrored by side) must give the
 * mirrored diagram: (δ, β) -> (-δ, -β) maps (Ay, N) -> (-Ay, -N). A
 * symmetric three-wheeler (one front wheel on the centreline, rear and side
 * wheel as a pair) degenerates to a symmetric diagram; the sidecar itself
 * fails that antisymmetry check. The full grid, never mirrored, is solved
 * for each. */
#include "mmm-test.h"
#include "mmm-test-sidecars.h"

#include "mmm-grid.h"
#include "mmm-solver.h"
#include "mmm-vehicle-model.h"

static MmmGrid *
mmm_test_sc_grid (MmmSetup *setup, MmmVehicleModel *model)
{
  MmmSolver solver;
  MmmError error;
  MmmGrid *grid = NULL;
  setup->simulation.tolerance_mps2 = 1e-10;
  MMM_CHECK_MSG (mmm_vehicle_model_init (model, setup, &error) == MMM_OK, "%s: %s", error.field,
                 error.message);
  MMM_CHECK (mmm_solver_init (&solver, model, &setup->simulation, NULL, &error) == MMM_OK);
  MMM_CHECK (mmm_grid_run (&solver, &setup->simulation, NULL, &grid, &error) == MMM_OK);
  return grid;
}

/* Largest |a(δ, β) + b(-δ, -β)| over points valid in both, for Ay and N, and
 * how many points were compared; the scales are the largest |Ay| and |N|. */
static int
mmm_test_sc_antisymmetry (const MmmGrid *a, const MmmGrid *b, double *ay_err, double *n_err,
                          double *ay_scale, double *n_scale)
{
  *ay_err = *n_err = *ay_scale = *n_scale = 0;
  int compared = 0;
  for (int j = 0; j < a->n_delta; j++)
    for (int k = 0; k < a->n_beta; k++)
      {
        const MmmPoint *p = mmm_grid_point (a, j, k);
        const MmmPoint *q = mmm_grid_point (b, b->n_delta - 1 - j, b->n_beta - 1 - k);
        if (p->delta_deg != -q->delta_deg || p->beta_deg != -q->beta_deg)
          return -1;
        if ((p->flags & MMM_POINT_ROLLOVER) != (q->flags & MMM_POINT_ROLLOVER))
          {
            /* a tip-over on one side only is an asymmetry too */
            *ay_err = INFINITY;
            continue;
          }
        if (!mmm_point_is_valid (p) || !mmm_point_is_valid (q))
          continue;
        compared++;
        *ay_err = fmax (*ay_err, fabs (p->ay_mps2 + q->ay_mps2));
        *n_err = fmax (*n_err, fabs (p->n_nm + q->n_nm));
        *ay_scale = fmax (*ay_scale, fabs (p->ay_mps2));
        *n_scale = fmax (*n_scale, fabs (p->n_nm));
      }
  return compared;
}

int
main (void)
{
  MmmTirParams *tir = malloc (3 * sizeof *tir);
  if (tir == NULL || mmm_test_sidecar_tyre ("sidecar-front-8.2-20-13.tir", &tir[0]) != 0
      || mmm_test_sidecar_tyre ("sidecar-rear-10.0-20.5-14.tir", &tir[1]) != 0
      || mmm_test_sidecar_tyre ("sidecar-side-10.0-20-13.tir", &tir[2]) != 0)
    MMM_TEST_SKIP ("the bundled sidecar tyres are not in MMM_DATADIR/tyres");
  const MmmTirParams *tyres[3] = { &tir[0], &tir[1], &tir[2] };
  MmmSetup *setups = malloc (3 * sizeof *setups);
  MmmVehicleModel *models = malloc (3 * sizeof *models);

  /* 1. The sidecar and its mirror image. */
  mmm_test_sidecar (&setups[0], tyres);
  mmm_test_sidecar (&setups[1], tyres);
  mmm_test_sidecar_mirror (&setups[1]);
  MmmGrid *g0 = mmm_test_sc_grid (&setups[0], &models[0]);
  MmmGrid *g1 = mmm_test_sc_grid (&setups[1], &models[1]);
  /* every wheel changed side, so every tyre's mirroring flipped */
  for (int i = 0; i < 3; i++)
    {
      MMM_CHECK (models[0].wheels[i].left != models[1].wheels[i].left);
      MMM_CHECK (models[0].wheels[i].tyre.options.mirror
                 != models[1].wheels[i].tyre.options.mirror);
    }
  double ay_err, n_err, ay_scale, n_scale;
  int compared = mmm_test_sc_antisymmetry (g0, g1, &ay_err, &n_err, &ay_scale, &n_scale);
  printf ("mirror image: %d points, |dAy| %.3g of %.3g, |dN| %.3g of %.3g\n", compared, ay_err,
          ay_scale, n_err, n_scale);
  MMM_CHECK (compared > g0->n_delta * g0->n_beta / 2);
  MMM_CHECK (ay_err <= 1e-8 * ay_scale + 1e-9);
  MMM_CHECK (n_err <= 1e-8 * n_scale + 1e-7);
  /* and per wheel: the same wheel carries the same load, opposite forces */
  for (int j = 0; j < g0->n_delta; j++)
    for (int k = 0; k < g0->n_beta; k++)
      {
        const MmmPoint *p = mmm_grid_point (g0, j, k);
        const MmmPoint *q = mmm_grid_point (g1, g1->n_delta - 1 - j, g1->n_beta - 1 - k);
        if (!mmm_point_is_valid (p) || !mmm_point_is_valid (q))
          continue;
        for (int i = 0; i < 3; i++)
          {
            MMM_CHECK_CLOSE (q->wheels[i].fz_n, p->wheels[i].fz_n, 1e-9, 1e-6);
            MMM_CHECK_CLOSE (q->wheels[i].fy_n, -p->wheels[i].fy_n, 1e-8, 1e-6);
            MMM_CHECK_CLOSE (q->wheels[i].ia_deg, p->wheels[i].ia_deg, 1e-9, 1e-9);
          }
      }

  /* 2. The sidecar itself fails the car's antisymmetry check (§12). */
  compared = mmm_test_sc_antisymmetry (g0, g0, &ay_err, &n_err, &ay_scale, &n_scale);
  printf ("sidecar against itself: |dAy| %.3g, |dN| %.3g\n", ay_err, n_err);
  MMM_CHECK (ay_err > 0.05 * ay_scale);
  MMM_CHECK (n_err > 0.05 * n_scale);

  /* 3. A symmetric three-wheeler: front wheel on the centreline, rear and
   * side wheel 1.2 m apart at the back, one MF6.1 file on both (mirrored by
   * side; the centreline front wheel is linear, as a real tyre's conicity
   * would make it asymmetric), CG and passenger on the centreline, no drive
   * (the single driven wheel would sit off the centreline). */
  MmmSetup *s = &setups[2];
  mmm_test_sidecar (s, tyres);
  MmmSidecarParams *p = &s->sidecar;
  p->front.x_m = 2.0, p->front.y_m = 0;
  p->rear.x_m = 0, p->rear.y_m = -0.6;
  p->side.x_m = 0, p->side.y_m = 0.6;
  p->rear.tyre = p->side.tyre;
  p->front.tyre.model = MMM_TYRE_MODEL_LINEAR;
  p->front.tyre.cornering_stiffness_n_per_rad = 30000;
  p->rear.static_toe_rad = p->side.static_toe_rad;
  p->rear.static_camber_rad = p->side.static_camber_rad;
  p->front.roll_camber_c1 = 0;
  p->rear.roll_camber_c1 = 0.5, p->side.roll_camber_c1 = -0.5; /* odd in y */
  p->rear.roll_camber_c2 = p->side.roll_camber_c2 = 0.01;
  p->vehicle_cg_x_m = 0.9, p->vehicle_cg_y_m = 0;
  p->passenger_x_m = 0.9;
  p->passenger_rest_y_m = 0;
  p->passenger_left_y_m = 0.3, p->passenger_right_y_m = -0.3;
  p->passenger_left_z_m = p->passenger_right_z_m = 0.35;
  p->cp_y_m = 0;
  p->rear_wheel_driven = false;
  MmmGrid *g2 = mmm_test_sc_grid (s, &models[2]);
  compared = mmm_test_sc_antisymmetry (g2, g2, &ay_err, &n_err, &ay_scale, &n_scale);
  printf ("symmetric three-wheeler: %d points, |dAy| %.3g of %.3g, |dN| %.3g of %.3g\n", compared,
          ay_err, ay_scale, n_err, n_scale);
  MMM_CHECK (compared > g2->n_delta * g2->n_beta / 2);
  MMM_CHECK (ay_err <= 1e-8 * ay_scale + 1e-9);
  MMM_CHECK (n_err <= 1e-8 * n_scale + 1e-7);

  mmm_grid_free (g0);
  mmm_grid_free (g1);
  mmm_grid_free (g2);
  free (models);
  free (setups);
  free (tir);
  return mmm_test_finish ();
}
