#include "mmm-setup.h"

#include <stdlib.h>
#include <string.h>

static void
mmm_setup_init_tyre (MmmTyreSpec *tyre)
{
  memset (tyre, 0, sizeof *tyre);
  tyre->friction_scale = 1.0;
  tyre->mirror = MMM_TYRE_MIRROR_AUTO;
}

void
mmm_setup_init (MmmSetup *setup)
{
  memset (setup, 0, sizeof *setup);
  setup->vehicle_type = MMM_VEHICLE_CAR;

  MmmCarParams *car = &setup->car;
  car->steering_mode = MMM_STEERING_QUADRATIC;
  car->steer_left_c1 = 1.0;
  car->steer_right_c1 = 1.0;
  car->steering_ratio = 1.0;
  car->air_density_kg_per_m3 = 1.225;
  car->aero_balance_front = 0.5;
  mmm_setup_init_tyre (&car->tyre_front);
  mmm_setup_init_tyre (&car->tyre_rear);
  /* Springs and bars (used with roll_stiffness_from: springs): a motion ratio
     of 1 and a steel bar unless given. */
  MmmRollSprings *springs[2] = { &car->springs_front, &car->springs_rear };
  for (int axle = 0; axle < 2; axle++)
    {
      springs[axle]->spring_motion_ratio = 1.0;
      springs[axle]->arb_motion_ratio = 1.0;
      springs[axle]->arb_shear_modulus_pa = 79.3e9;
    }

  MmmSidecarParams *sc = &setup->sidecar;
  sc->handlebar_ratio = 1.0;
  sc->corner_crew_on_board = true;
  sc->passenger_shift_g = 1.0;
  sc->air_density_kg_per_m3 = 1.225;
  sc->rear_wheel_driven = true;
  mmm_setup_init_tyre (&sc->front.tyre);
  mmm_setup_init_tyre (&sc->rear.tyre);
  mmm_setup_init_tyre (&sc->side.tyre);

  /* The seed tool's default grid: 33 x 25 = 825 points at 70 km/h. */
  MmmSimulation *sim = &setup->simulation;
  sim->speed_mps = 70.0 / 3.6;
  sim->delta_min_deg = -80.0;
  sim->delta_step_deg = 5.0;
  sim->delta_max_deg = 80.0;
  sim->beta_min_deg = -6.0;
  sim->beta_step_deg = 0.5;
  sim->beta_max_deg = 6.0;
  sim->relaxation = 0.5;
  sim->tolerance_mps2 = 1e-6;
  sim->max_iterations = 200;
  sim->use_tyre_limits = false;
}

MmmStatus
mmm_setup_copy (MmmSetup *dst, const MmmSetup *src)
{
  *dst = *src;
  dst->notes = NULL;
  if (src->notes != NULL)
    {
      dst->notes = strdup (src->notes);
      if (dst->notes == NULL)
        return mmm_error_set (NULL, MMM_ERROR_NOMEM, NULL, 0, 0, NULL, "out of memory");
    }
  return MMM_OK;
}

void
mmm_setup_clear (MmmSetup *setup)
{
  free (setup->notes);
  memset (setup, 0, sizeof *setup);
}
