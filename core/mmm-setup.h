/* A setup: the vehicle, its tyres and the simulation settings of one run, in SI
 * units (the YAML file and the UI use degrees, km/h, kPa, N·m/deg: they convert
 * at their edge). See ../shared/MODEL.md for every symbol.
 *
 * A setup is a plain value: copy it with mmm_setup_copy (the notes string is
 * owned), free with mmm_setup_clear. Tyre files are already read into
 * MmmTyreSpec.tir by the setup reader, so the numerics never touch a file. */
#pragma once

#include <stdbool.h>

#include "mmm-error.h"
#include "mmm-tir.h"

typedef enum {
  MMM_VEHICLE_CAR = 0, /* four wheels, MODEL.md §3-§8 */
  MMM_VEHICLE_SIDECAR, /* three wheels, MODEL.md §10 (its parameters arrive with that issue) */
} MmmVehicleType;

typedef enum {
  MMM_TYRE_MODEL_MF61 = 0, /* Magic Formula 6.1 from a .tir file */
  MMM_TYRE_MODEL_LINEAR,   /* MODEL.md §7: Fy = -C α - Cγ γ, Fx = Cκ κ, Mz = 0 */
} MmmTyreModelKind;

typedef enum {
  MMM_TYRE_MIRROR_AUTO = 0, /* mirror when the wheel's side differs from the file's TYRESIDE */
  MMM_TYRE_MIRROR_ON,
  MMM_TYRE_MIRROR_OFF,
} MmmTyreMirror;

/* The tyres of one axle (car) or one wheel (sidecar). */
typedef struct {
  MmmTyreModelKind model;
  char tir_file[1024];  /* as written in the setup (relative to the setup file), "" for linear */
  MmmTirParams tir;     /* the file's contents (MF61 only), read by the setup reader */
  double pressure_pa;   /* inflation pressure; <= 0 means the file's INFLPRES */
  double friction_scale; /* multiplies LMUX and LMUY (rig-to-track), default 1 */
  MmmTyreMirror mirror;

  /* Linear model only. Per axle on a car (split equally between its two wheels),
   * per wheel on a sidecar. */
  double cornering_stiffness_n_per_rad;  /* C > 0 */
  double camber_stiffness_n_per_rad;     /* C_gamma, 0 if none */
  double slip_stiffness_n;               /* C_kappa */
  double rolling_resistance_coefficient; /* c_rr, rolling resistance = c_rr Fz per wheel */
} MmmTyreSpec;

typedef enum {
  MMM_STEERING_QUADRATIC = 0, /* MODEL.md §4 fitted polynomial per wheel */
  MMM_STEERING_RATIO_ACKERMANN, /* steering ratio tau and Ackermann factor epsilon */
} MmmSteeringMode;

/* The four-wheel car, MODEL.md §4-§8. */
typedef struct {
  /* Mass and CG */
  double mass_kg;                 /* m, total with driver */
  double front_weight_fraction;   /* w_f in (0, 1) */
  double cg_height_m;             /* h */
  double yaw_inertia_kgm2;        /* I_zz, 0 when not given */

  /* Geometry */
  double wheelbase_m;             /* l */
  double track_front_m;           /* t_f */
  double track_rear_m;            /* t_r */

  /* Suspension and roll */
  double unsprung_mass_front_kg;  /* m_uf, axle total */
  double unsprung_mass_rear_kg;   /* m_ur */
  double unsprung_cg_height_front_m; /* z_uf */
  double unsprung_cg_height_rear_m;  /* z_ur */
  double roll_centre_height_front_m; /* z_rf */
  double roll_centre_height_rear_m;  /* z_rr */
  double roll_stiffness_front_nm_per_rad; /* K_phi_f (the YAML gives N·m/deg) */
  double roll_stiffness_rear_nm_per_rad;  /* K_phi_r */

  /* Steering, MODEL.md §4 (degrees in, degrees out for the quadratic). */
  MmmSteeringMode steering_mode;
  double steer_left_c1;           /* delta_L = c1 δ + c2 δ², deg/deg */
  double steer_left_c2;           /* 1/deg; > 0 pro-Ackermann */
  double steer_right_c1;          /* delta_R = c1 δ + c2 δ² (default: c1 = left c1, c2 = -left c2) */
  double steer_right_c2;
  double steering_ratio;          /* tau, road wheel per handwheel (RATIO_ACKERMANN) */
  double ackermann_factor;        /* epsilon: 1 kinematic, 0 parallel, < 0 anti */

  /* Alignment, per wheel; toe-in positive (MODEL.md §3), camber negative = top in (§6). */
  double static_toe_front_rad;
  double static_toe_rear_rad;
  double static_camber_front_rad;
  double static_camber_rear_rad;

  /* Camber kinematics (MODEL.md §6), left wheel, mirrored for the right. */
  double roll_camber_front_c1;    /* Δγ_L = c1 φ + c2 φ², deg/deg */
  double roll_camber_front_c2;    /* 1/deg */
  double roll_camber_rear_c1;
  double roll_camber_rear_c2;
  double kpi_front_c0_deg;        /* KPI(φ) = c0 + c1 φ + c2 φ² (φ in deg) */
  double kpi_front_c1;
  double kpi_front_c2;
  double caster_front_c0_deg;     /* caster(φ) = c0 + c1 φ */
  double caster_front_c1;

  /* Aero (constant coefficients) */
  double air_density_kg_per_m3;   /* rho */
  double downforce_cla_m2;        /* ClA, positive = downforce */
  double aero_balance_front;      /* a_f, front share of downforce in [0, 1] */
  double drag_cda_m2;             /* CdA, used with drive (MODEL.md §8) */

  /* Drive (MODEL.md §8): false = free rolling (default, as the seed tool). */
  bool rear_axle_driven;

  MmmTyreSpec tyre_front;
  MmmTyreSpec tyre_rear;
} MmmCarParams;

/* Simulation settings of one run at constant speed. */
typedef struct {
  double speed_mps;               /* V > 0 (the YAML gives km/h) */
  double delta_min_deg;           /* steer input grid (handwheel / handlebar), deg */
  double delta_step_deg;          /* > 0 */
  double delta_max_deg;
  double beta_min_deg;            /* body slip grid, deg */
  double beta_step_deg;           /* > 0 */
  double beta_max_deg;
  double relaxation;              /* p_r in (0, 1] */
  double tolerance_mps2;          /* |Ay_calc - Ay| at convergence, default 1e-6 */
  int max_iterations;             /* per point, default 200 */
  bool use_tyre_limits;           /* clamp tyre inputs to the .tir ranges (default off) */
} MmmSimulation;

typedef struct {
  char name[256];                 /* shown in titles; defaults to the file's base name */
  char *notes;                    /* free text, owned, may be NULL */
  char path[1024];                /* file it was read from, "" if none */
  MmmVehicleType vehicle_type;
  MmmCarParams car;
  MmmSimulation simulation;
} MmmSetup;

/* Fills *setup with mmm's defaults (the bundled FSAE car's simulation grid,
 * no tyres). */
void mmm_setup_init (MmmSetup *setup);

/* Deep copy (dst must not hold owned data; it is overwritten). */
MmmStatus mmm_setup_copy (MmmSetup *dst, const MmmSetup *src);

/* Frees owned data and zeroes *setup. */
void mmm_setup_clear (MmmSetup *setup);
