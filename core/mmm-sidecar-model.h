/* The racing sidecar's layout (MODEL.md §10): three wheels, a moving
 * passenger and statically determinate vertical loads. Pure functions of the
 * sidecar's constants, no tyres; the vehicle model (mmm-vehicle-model.h) puts
 * it behind the same switch as the four-wheel car.
 *
 * Wheels are numbered MMM_SIDECAR_FRONT, REAR, SIDE. Positions are in the
 * chassis frame of MmmSidecarParams unless a name says "relative to the CG".
 * Errors name the setup file's dotted key ("vehicle.wheels.side.y_m"), so the
 * setup validator can point at its line. */
#pragma once

#include <stdbool.h>

#include "mmm-error.h"
#include "mmm-setup.h"

enum
{
  MMM_SIDECAR_FRONT = 0,
  MMM_SIDECAR_REAR,
  MMM_SIDECAR_SIDE,
  MMM_SIDECAR_N_WHEELS
};

/* How far (m) a passenger position may lie beyond the wheels' lateral extent
 * (or their longitudinal one): hanging out, not flying alongside. */
#define MMM_SIDECAR_PASSENGER_MARGIN_M 0.5

/* Below this distance (m) of one wheel from the line through the other two,
 * the loads are not determinate: "all three wheels in a line". */
#define MMM_SIDECAR_MIN_TRIANGLE_HEIGHT_M 0.05

/* Constants derived once from MmmSidecarParams. */
typedef struct
{
  MmmSidecarParams params;                /* copy (tyre data included) */
  double wheel_x_m[MMM_SIDECAR_N_WHEELS]; /* contact patches, chassis frame */
  double wheel_y_m[MMM_SIDECAR_N_WHEELS];
  double vehicle_mass_kg; /* m_v with the driver (resolved from corner weights) */
  double vehicle_x_m, vehicle_y_m, vehicle_h_m;
  double mass_kg;                                     /* m = m_v + m_p */
  double static_cg_x_m, static_cg_y_m, static_cg_h_m; /* passenger at rest */
  bool left[MMM_SIDECAR_N_WHEELS]; /* y_i >= y_cg at the static CG, decided once */
  double load_inverse[3][3];       /* inverse of the 3x3 load equations' matrix */
  double wheelbase_m;              /* |x_front - x_rear|, the length in C_N */
} MmmSidecarModel;

/* The masses at one lateral acceleration (chassis frame). */
typedef struct
{
  double passenger_y_m, passenger_z_m;
  double cg_x_m, cg_y_m, cg_h_m;
} MmmSidecarMasses;

/* Vertical loads at one lateral acceleration. */
typedef struct
{
  MmmSidecarMasses masses;
  double x_m[MMM_SIDECAR_N_WHEELS]; /* contact patches relative to the CG */
  double y_m[MMM_SIDECAR_N_WHEELS];
  double fz_n[MMM_SIDECAR_N_WHEELS];     /* >= 0 (a lifted wheel carries 0) */
  double fz_raw_n[MMM_SIDECAR_N_WHEELS]; /* the determinate solution, may be < 0 */
  bool lifted[MMM_SIDECAR_N_WHEELS];
  bool tipped; /* a wheel lifted: tip-over, the point is invalid */
} MmmSidecarLoads;

/* Validates the sidecar (positive masses, wheels not in a line, the static CG
 * inside the wheel triangle, passenger positions within the vehicle) and fills
 * *sc. */
MmmStatus mmm_sidecar_model_init (MmmSidecarModel *sc, const MmmSidecarParams *params,
                                  MmmError *error);

/* CG from three corner weights (kg) under wheels at (x_m[i], y_m[i]): the
 * weighed mass *mass_kg = Σ kg and its CG (*x_cg_m, *y_cg_m) in the same frame.
 * Fails (naming the key of the wheel) on a negative reading or a zero total. */
MmmStatus mmm_sidecar_cg_from_corner_weights (const double x_m[MMM_SIDECAR_N_WHEELS],
                                              const double y_m[MMM_SIDECAR_N_WHEELS],
                                              const double kg[MMM_SIDECAR_N_WHEELS],
                                              double *mass_kg, double *x_cg_m, double *y_cg_m,
                                              MmmError *error);

/* The passenger's position and the CG at ay_mps2 (m/s², > 0 left turns). */
void mmm_sidecar_model_masses (const MmmSidecarModel *sc, double ay_mps2, MmmSidecarMasses *m);

/* Aerodynamic downforce and drag (N) at speed_mps. */
double mmm_sidecar_model_downforce (const MmmSidecarModel *sc, double speed_mps);
double mmm_sidecar_model_drag (const MmmSidecarModel *sc, double speed_mps);

/* §10 loads: Σ Fz = m g + F_down, Σ Fz (y_i - y_cg) = -m Ay h_cg + F_down (y_cp - y_cg),
 * Σ Fz (x_i - x_cg) = F_down (x_cp - x_cg). */
void mmm_sidecar_model_loads (const MmmSidecarModel *sc, double downforce_n, double ay_mps2,
                              MmmSidecarLoads *loads);

/* Roll angle (rad, positive lifts the left side) at ay_mps2. */
double mmm_sidecar_model_roll (const MmmSidecarModel *sc, double ay_mps2);

/* Vehicle camber γ_v of every wheel (rad) at roll roll_rad: static + roll camber. */
void mmm_sidecar_model_camber (const MmmSidecarModel *sc, double roll_rad,
                               double gamma_v_rad[MMM_SIDECAR_N_WHEELS]);

/* The tip limit on one side: the smallest |Ay| (m/s²) in the direction of
 * sign (+1 left turns, -1 right turns) at which a wheel's load reaches zero,
 * returned signed in *ay_mps2 with that wheel in *wheel. The loads do not
 * depend on δ or β, so this is a property of the load model alone. False when
 * no wheel lifts within 5 g. */
bool mmm_sidecar_model_tip_limit (const MmmSidecarModel *sc, double downforce_n, int sign,
                                  double *ay_mps2, int *wheel);

/* "front", "rear", "side". */
const char *mmm_sidecar_wheel_name (int wheel);
