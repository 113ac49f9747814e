/* Sidecars built in C for the core tests (MODEL.md §10), no setup files. */
#pragma once

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mmm-setup.h"
#include "mmm-tir.h"

#define MMM_TEST_SC_DEG (M_PI / 180.0)

/* Reads data/tyres/<name> (MMM_DATADIR) into *tir; -1 when it is not there. */
static inline int
mmm_test_sidecar_tyre (const char *name, MmmTirParams *tir)
{
  const char *datadir = getenv ("MMM_DATADIR");
  if (datadir == NULL)
    return -1;
  char path[4096];
  snprintf (path, sizeof path, "%s/tyres/%s", datadir, name);
  MmmError error;
  return mmm_tir_load_file (path, tir, &error) == MMM_OK ? 0 : -1;
}

static inline void
mmm_test_sidecar_mf61 (MmmTyreSpec *spec, const MmmTirParams *tir)
{
  spec->model = MMM_TYRE_MODEL_MF61;
  spec->tir = *tir;
  spec->friction_scale = 1.0;
  spec->mirror = MMM_TYRE_MIRROR_AUTO;
}

/* Like the bundled sidecar (data/setups/sidecar.yaml), side wheel on the
 * left, CG given directly, with roll and roll camber so that every term of
 * §10 is exercised. tyres: front, rear, side files (NULL: linear tyres). */
static inline void
mmm_test_sidecar (MmmSetup *setup, const MmmTirParams *tyres[3])
{
  mmm_setup_init (setup);
  setup->vehicle_type = MMM_VEHICLE_SIDECAR;
  MmmSidecarParams *p = &setup->sidecar;
  p->front.x_m = 2.175;
  p->front.y_m = 0.045;
  p->rear.x_m = 0;
  p->rear.y_m = 0;
  p->side.x_m = 1.15;
  p->side.y_m = 1.15;
  p->side.static_toe_rad = 0.1146 * MMM_TEST_SC_DEG;
  p->side.static_camber_rad = -1.5 * MMM_TEST_SC_DEG;
  p->front.roll_camber_c1 = -0.8;
  p->rear.roll_camber_c1 = -0.9;
  p->rear.roll_camber_c2 = 0.01;
  p->side.roll_camber_c1 = -0.5;
  p->roll_gradient_deg_per_g = 0.8;
  p->mass_input = MMM_SIDECAR_MASS_CG;
  p->vehicle_mass_kg = 377;
  p->vehicle_cg_x_m = 0.94;
  p->vehicle_cg_y_m = 0.25;
  p->vehicle_cg_height_m = 0.30;
  p->passenger_mass_kg = 65;
  p->passenger_x_m = 0.6;
  p->passenger_rest_y_m = 0.55;
  p->passenger_rest_z_m = 0.30;
  p->passenger_left_y_m = 1.0;
  p->passenger_left_z_m = 0.25;
  p->passenger_right_y_m = -0.1;
  p->passenger_right_z_m = 0.45;
  p->passenger_shift_g = 0.5;
  p->downforce_cla_m2 = 0.3;
  p->drag_cda_m2 = 0.55;
  p->cp_x_m = 1.0;
  p->cp_y_m = 0.4;
  MmmSidecarWheel *w[3] = { &p->front, &p->rear, &p->side };
  static const double c[3] = { 30000, 50000, 30000 };
  for (int i = 0; i < 3; i++)
    if (tyres != NULL && tyres[i] != NULL)
      mmm_test_sidecar_mf61 (&w[i]->tyre, tyres[i]);
    else
      {
        w[i]->tyre.model = MMM_TYRE_MODEL_LINEAR;
        w[i]->tyre.cornering_stiffness_n_per_rad = c[i];
        w[i]->tyre.rolling_resistance_coefficient = 0.015;
        w[i]->tyre.slip_stiffness_n = 60000;
      }
  MmmSimulation *sim = &setup->simulation;
  sim->speed_mps = 95 / 3.6;
  sim->delta_min_deg = -20;
  sim->delta_step_deg = 4;
  sim->delta_max_deg = 20;
  sim->beta_min_deg = -6;
  sim->beta_step_deg = 1;
  sim->beta_max_deg = 6;
}

/* The same sidecar reflected in the x-z plane: every y negated, the
 * passenger's left- and right-turn positions swapped, roll camber's odd term
 * negated (roll changes sign with Ay). Tyres keep mirror AUTO, so each is
 * mirrored by its new side. */
static inline void
mmm_test_sidecar_mirror (MmmSetup *setup)
{
  MmmSidecarParams *p = &setup->sidecar;
  MmmSidecarWheel *w[3] = { &p->front, &p->rear, &p->side };
  for (int i = 0; i < 3; i++)
    {
      w[i]->y_m = -w[i]->y_m;
      w[i]->roll_camber_c1 = -w[i]->roll_camber_c1;
    }
  p->vehicle_cg_y_m = -p->vehicle_cg_y_m;
  p->driver_y_m = -p->driver_y_m;
  p->cp_y_m = -p->cp_y_m;
  p->passenger_rest_y_m = -p->passenger_rest_y_m;
  double ly = p->passenger_left_y_m, lz = p->passenger_left_z_m;
  p->passenger_left_y_m = -p->passenger_right_y_m;
  p->passenger_left_z_m = p->passenger_right_z_m;
  p->passenger_right_y_m = -ly;
  p->passenger_right_z_m = lz;
}
