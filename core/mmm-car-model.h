/* The four-wheel car's layout (MODEL.md §4-§6): steering map, camber and
 * vertical loads. Pure functions of the car's constants, no tyres.
 *
 * Wheels are numbered MMM_CAR_FL, FR, RL, RR. Angles are radians unless the
 * name says deg; the §4/§6 polynomials are in degrees, as the setup gives them. */
#pragma once

#include <stdbool.h>

#include "mmm-error.h"
#include "mmm-setup.h"

#define MMM_GRAVITY_MPS2 9.80665

enum
{
  MMM_CAR_FL = 0,
  MMM_CAR_FR,
  MMM_CAR_RL,
  MMM_CAR_RR,
  MMM_CAR_N_WHEELS
};

/* Constants derived once from MmmCarParams (MODEL.md §5). */
typedef struct
{
  MmmCarParams params;              /* copy of the setup's car (tyre data included) */
  double a_m;                       /* CG to front axle, l (1 - w_f) */
  double b_m;                       /* CG to rear axle, l w_f */
  double sprung_mass_kg;            /* m_s */
  double a_s_m, b_s_m;              /* sprung CG to front / rear axle */
  double h_s_m;                     /* sprung CG height */
  double roll_axis_height_m;        /* z_ra under the sprung CG */
  double h2_m;                      /* h_s - z_ra */
  double roll_stiffness_nm_per_rad; /* K_phi = K_phi_f + K_phi_r */
  double x_m[MMM_CAR_N_WHEELS];     /* contact patches relative to the CG, x forward */
  double y_m[MMM_CAR_N_WHEELS];     /* y left */
  bool steer_camber_rolls;          /* KPI or caster vary with roll */
} MmmCarModel;

/* Vertical loads at one lateral acceleration. */
typedef struct
{
  double fz_n[MMM_CAR_N_WHEELS];
  bool lifted[MMM_CAR_N_WHEELS];
  bool rollover;           /* both inside wheels lifted: the point is invalid */
  double roll_rad;         /* φ, positive lifts the left side */
  double transfer_front_n; /* ΔF_f after lift redistribution, positive to the right wheels */
  double transfer_rear_n;
} MmmCarLoads;

/* Validates the car and fills *car. Errors name the setup field. */
MmmStatus mmm_car_model_init (MmmCarModel *car, const MmmCarParams *params, MmmError *error);

/* Static plus aerodynamic load of each wheel at speed_mps (N). */
void mmm_car_model_static_loads (const MmmCarModel *car, double speed_mps,
                                 double fz_static_n[MMM_CAR_N_WHEELS]);

/* §5: loads at lateral acceleration ay_mps2 on top of fz_static_n, with wheel
 * lift moving the roll moment to the other axle. */
void mmm_car_model_loads (const MmmCarModel *car, const double fz_static_n[MMM_CAR_N_WHEELS],
                          double ay_mps2, MmmCarLoads *loads);

/* Roll angle per lateral acceleration, rad per m/s². */
double mmm_car_model_roll_gradient (const MmmCarModel *car);

/* Lateral load transfer per m/s² of each axle without lift (N per m/s²). */
void mmm_car_model_transfer_gradients (const MmmCarModel *car, double *front_n_per_mps2,
                                       double *rear_n_per_mps2);

/* §4: road-wheel angles of the front wheels for steer input delta_deg,
 * static toe excluded (rad, positive left). */
void mmm_car_model_steer (const MmmCarModel *car, double delta_deg, double *left_rad,
                          double *right_rad);

/* Slope of the mean front road-wheel angle against the steer input at 0 (-). */
double mmm_car_model_steer_slope (const MmmCarModel *car);

/* §6 roll camber of a wheel (deg) at roll phi_deg from the left wheel's
 * quadratic c1 φ + c2 φ²; the right wheel mirrors it. */
double mmm_car_roll_camber_deg (double c1, double c2, double phi_deg, bool right);

/* §6 steer camber (deg) from KPI and caster (deg) and the steering angle
 * measured as toe-in, delta_ti_deg (the seed tool's approximation, as written). */
double mmm_car_steer_camber_deg (double kpi_deg, double caster_deg, double delta_ti_deg);

/* §6: vehicle camber γ_v of every wheel (rad, negative = top in) at roll
 * roll_rad with the front road-wheel angles (toe excluded) of the steering map. */
/* The two parts of it: static plus roll camber of every wheel, and the front
 * wheels' steer camber (the solver caches the latter when it does not roll). */
void mmm_car_model_roll_camber (const MmmCarModel *car, double roll_rad,
                                double gamma_v_rad[MMM_CAR_N_WHEELS]);
void mmm_car_model_steer_camber (const MmmCarModel *car, double roll_rad, double road_left_rad,
                                 double road_right_rad, double *left_rad, double *right_rad);

void mmm_car_model_camber (const MmmCarModel *car, double roll_rad, double road_left_rad,
                           double road_right_rad, double gamma_v_rad[MMM_CAR_N_WHEELS]);
