/* Cars built in C for the core tests (no setup files). */
#pragma once

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mmm-setup.h"
#include "mmm-tir.h"

#define MMM_TEST_DEG (M_PI / 180.0)

/* A plain FSAE-like car: symmetric, parallel steer with ratio 1 (road-wheel =
 * steer input), no toe, camber, aero; linear tyres C_f = 40 kN/rad and
 * C_r = 60 kN/rad per axle (an understeering car). */
static inline void
mmm_test_car_linear (MmmSetup *setup)
{
  mmm_setup_init (setup);
  MmmCarParams *c = &setup->car;
  c->mass_kg = 280;
  c->front_weight_fraction = 0.47;
  c->cg_height_m = 0.30;
  c->wheelbase_m = 1.55;
  c->track_front_m = 1.22;
  c->track_rear_m = 1.18;
  c->unsprung_mass_front_kg = 16;
  c->unsprung_mass_rear_kg = 16;
  c->unsprung_cg_height_front_m = 0.23;
  c->unsprung_cg_height_rear_m = 0.23;
  c->roll_centre_height_front_m = 0.03;
  c->roll_centre_height_rear_m = 0.05;
  c->roll_stiffness_front_nm_per_rad = 400 / MMM_TEST_DEG;
  c->roll_stiffness_rear_nm_per_rad = 350 / MMM_TEST_DEG;
  c->steer_left_c1 = 1.0;
  c->steer_right_c1 = 1.0;
  c->tyre_front.model = MMM_TYRE_MODEL_LINEAR;
  c->tyre_front.cornering_stiffness_n_per_rad = 40000;
  c->tyre_rear.model = MMM_TYRE_MODEL_LINEAR;
  c->tyre_rear.cornering_stiffness_n_per_rad = 60000;
  setup->simulation.speed_mps = 70 / 3.6;
}

/* Finds an MF6.1 file for the tests: the bundled FSAE tyre, else the shared
 * reference tyre. Returns 0 and fills params, or -1 (the caller skips). */
static inline int
mmm_test_load_tyre (MmmTirParams *params, char *path, size_t size)
{
  const char *datadir = getenv ("MMM_DATADIR");
  const char *refdir = getenv ("MMM_TIR_REFERENCE_DIR");
  MmmError error;
  if (datadir != NULL)
    {
      snprintf (path, size, "%s/tyres/fsae-10in-slick.tir", datadir);
      if (mmm_tir_load_file (path, params, &error) == MMM_OK)
        return 0;
    }
  if (refdir != NULL)
    {
      snprintf (path, size, "%s/FSAE_Defaults.tir", refdir);
      if (mmm_tir_load_file (path, params, &error) == MMM_OK)
        return 0;
    }
  return -1;
}

/* The linear car with one MF6.1 file on every corner, static camber and
 * toe, roll and steer camber and some aero: a full symmetric car. */
static inline void
mmm_test_car_mf61 (MmmSetup *setup, const MmmTirParams *tir)
{
  mmm_test_car_linear (setup);
  MmmCarParams *c = &setup->car;
  c->tyre_front.model = MMM_TYRE_MODEL_MF61;
  c->tyre_front.tir = *tir;
  c->tyre_front.friction_scale = 0.65;
  c->tyre_rear = c->tyre_front;
  c->steering_mode = MMM_STEERING_QUADRATIC;
  c->steer_left_c1 = 0.22;
  c->steer_left_c2 = 0.0004;
  c->steer_right_c1 = 0.22;
  c->steer_right_c2 = -0.0004;
  c->static_toe_front_rad = -0.2 * MMM_TEST_DEG;
  c->static_toe_rear_rad = 0.3 * MMM_TEST_DEG;
  c->static_camber_front_rad = -1.5 * MMM_TEST_DEG;
  c->static_camber_rear_rad = -1.0 * MMM_TEST_DEG;
  c->roll_camber_front_c1 = -0.7;
  c->roll_camber_front_c2 = 0.02;
  c->roll_camber_rear_c1 = -0.6;
  c->kpi_front_c0_deg = 6;
  c->kpi_front_c1 = 0.1;
  c->caster_front_c0_deg = 5;
  c->caster_front_c1 = 0.05;
  c->downforce_cla_m2 = 2.5;
  c->aero_balance_front = 0.45;
}
