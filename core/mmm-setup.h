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

typedef enum
{
  MMM_VEHICLE_CAR = 0, /* four wheels, MODEL.md §3-§8 */
  MMM_VEHICLE_SIDECAR, /* three wheels, MODEL.md §10: MmmSidecarParams */
} MmmVehicleType;

typedef enum
{
  MMM_TYRE_MODEL_MF61 = 0, /* Magic Formula 6.1 from a .tir file */
  MMM_TYRE_MODEL_LINEAR,   /* MODEL.md §7: Fy = -C α - Cγ γ, Fx = Cκ κ, Mz = 0 */
} MmmTyreModelKind;

typedef enum
{
  MMM_TYRE_MIRROR_AUTO = 0, /* mirror when the wheel's side differs from the file's TYRESIDE */
  MMM_TYRE_MIRROR_ON,
  MMM_TYRE_MIRROR_OFF,
} MmmTyreMirror;

/* The tyres of one axle (car) or one wheel (sidecar). */
typedef struct
{
  MmmTyreModelKind model;
  char tir_file[1024];   /* as written in the setup (relative to the setup file), "" for linear */
  MmmTirParams tir;      /* the file's contents (MF61 only), read by the setup reader */
  double pressure_pa;    /* inflation pressure; <= 0 means the file's INFLPRES */
  double friction_scale; /* multiplies LMUX and LMUY (rig-to-track), default 1 */
  MmmTyreMirror mirror;

  /* Linear model only. Per axle on a car (split equally between its two wheels),
   * per wheel on a sidecar. */
  double cornering_stiffness_n_per_rad;  /* C > 0 */
  double camber_stiffness_n_per_rad;     /* C_gamma, 0 if none */
  double slip_stiffness_n;               /* C_kappa */
  double rolling_resistance_coefficient; /* c_rr, rolling resistance = c_rr Fz per wheel */
} MmmTyreSpec;

typedef enum
{
  MMM_STEERING_QUADRATIC = 0,   /* MODEL.md §4 fitted polynomial per wheel */
  MMM_STEERING_RATIO_ACKERMANN, /* steering ratio tau and Ackermann factor epsilon */
} MmmSteeringMode;

/* Where a car's roll stiffness K_phi comes from (docs/setup-format.md). */
typedef enum
{
  MMM_ROLL_STIFFNESS_DIRECT = 0, /* roll_stiffness_*_nm_per_deg as given */
  MMM_ROLL_STIFFNESS_SPRINGS,    /* from each axle's MmmRollSprings (mmm-roll-springs.h) */
} MmmRollStiffnessSource;

/* One axle's springs, anti-roll bar and tyres, SI (the YAML gives N/mm, mm,
 * GPa). Per corner unless said otherwise. */
typedef struct
{
  double spring_rate_n_per_m;  /* k_s of one corner's spring */
  double spring_motion_ratio;  /* MR_s: spring travel per wheel travel, default 1 */
  double arb_rate_n_per_m;     /* k_bar at each drop link, links moving equal and opposite
                                  (roll); 0 = no bar, or its geometry below */
  double arb_diameter_m;       /* > 0: k_bar from the bar's geometry instead */
  double arb_inner_diameter_m; /* bore of a tubular bar, 0 = solid */
  double arb_length_m;         /* torsion length between the arms */
  double arb_shear_modulus_pa; /* G, default 79.3 GPa (steel) */
  double arb_arm_length_m;     /* lever from the bar's axis to the link: the blade or
                                  arm position in use */
  double arb_motion_ratio;     /* MR_bar: link travel per wheel travel, default 1 */
  double tyre_vertical_stiffness_n_per_m; /* k_t of one tyre, in series; 0 = rigid */
} MmmRollSprings;

/* The four-wheel car, MODEL.md §4-§8. */
typedef struct
{
  /* Mass and CG */
  double mass_kg;               /* m, total with driver */
  double front_weight_fraction; /* w_f in (0, 1) */
  double cg_height_m;           /* h */
  double yaw_inertia_kgm2;      /* I_zz, 0 when not given */

  /* Geometry */
  double wheelbase_m;   /* l */
  double track_front_m; /* t_f */
  double track_rear_m;  /* t_r */

  /* Suspension and roll */
  double unsprung_mass_front_kg;          /* m_uf, axle total */
  double unsprung_mass_rear_kg;           /* m_ur */
  double unsprung_cg_height_front_m;      /* z_uf */
  double unsprung_cg_height_rear_m;       /* z_ur */
  double roll_centre_height_front_m;      /* z_rf */
  double roll_centre_height_rear_m;       /* z_rr */
  double roll_stiffness_front_nm_per_rad; /* K_phi_f (the YAML gives N·m/deg) */
  double roll_stiffness_rear_nm_per_rad;  /* K_phi_r */
  /* SPRINGS: the two K_phi above are computed from these on load and when a
   * study sets a spring value (mmm_roll_springs_update). */
  MmmRollStiffnessSource roll_stiffness_from;
  MmmRollSprings springs_front;
  MmmRollSprings springs_rear;

  /* Steering, MODEL.md §4 (degrees in, degrees out for the quadratic). */
  MmmSteeringMode steering_mode;
  double steer_left_c1;  /* delta_L = c1 δ + c2 δ², deg/deg */
  double steer_left_c2;  /* 1/deg; > 0 pro-Ackermann */
  double steer_right_c1; /* delta_R = c1 δ + c2 δ² (default: c1 = left c1, c2 = -left c2) */
  double steer_right_c2;
  double steering_ratio;   /* tau, road wheel per handwheel (RATIO_ACKERMANN) */
  double ackermann_factor; /* epsilon: 1 kinematic, 0 parallel, < 0 anti */

  /* Alignment, per wheel; toe-in positive (MODEL.md §3), camber negative = top in (§6). */
  double static_toe_front_rad;
  double static_toe_rear_rad;
  double static_camber_front_rad;
  double static_camber_rear_rad;

  /* Camber kinematics (MODEL.md §6), left wheel, mirrored for the right. */
  double roll_camber_front_c1; /* Δγ_L = c1 φ + c2 φ², deg/deg */
  double roll_camber_front_c2; /* 1/deg */
  double roll_camber_rear_c1;
  double roll_camber_rear_c2;
  double kpi_front_c0_deg; /* KPI(φ) = c0 + c1 φ + c2 φ² (φ in deg) */
  double kpi_front_c1;
  double kpi_front_c2;
  double caster_front_c0_deg; /* caster(φ) = c0 + c1 φ */
  double caster_front_c1;

  /* Aero (constant coefficients) */
  double air_density_kg_per_m3; /* rho */
  double downforce_cla_m2;      /* ClA, positive = downforce */
  double aero_balance_front;    /* a_f, front share of downforce in [0, 1] */
  double drag_cda_m2;           /* CdA, used with drive (MODEL.md §8) */

  /* Drive (MODEL.md §8): false = free rolling (default, as the seed tool). */
  bool rear_axle_driven;

  MmmTyreSpec tyre_front;
  MmmTyreSpec tyre_rear;
} MmmCarParams;

/* One wheel of the sidecar (MODEL.md §10). Positions are in the chassis
 * frame: a fixed frame of the user's choice on the ground plane (x forward,
 * y left, z up; the bundled setup puts its origin at the rear contact patch). */
typedef struct
{
  double x_m;               /* contact patch, forward */
  double y_m;               /* contact patch, left */
  double static_toe_rad;    /* toe-in positive (MODEL.md §3; YAML: deg) */
  double static_camber_rad; /* vehicle camber, negative = top toward the CG's centreline */
  double roll_camber_c1;    /* Δγ_v = c1 φ + c2 φ² of this wheel, deg per deg of roll; */
  double roll_camber_c2;    /* 1/deg; not mirrored (a wheel rigid with the body: c1 = -1
                               on the left of the CG, +1 on the right) */
  MmmTyreSpec tyre;         /* linear stiffnesses per wheel */
} MmmSidecarWheel;

/* How the sidecar's own mass and CG are given. */
typedef enum
{
  MMM_SIDECAR_MASS_CG = 0,         /* vehicle_mass_kg at (vehicle_cg_x_m, vehicle_cg_y_m) */
  MMM_SIDECAR_MASS_CORNER_WEIGHTS, /* from the front, rear and side scale readings */
} MmmSidecarMassInput;

/* The racing sidecar, MODEL.md §10: three wheels (front steered through the
 * handlebar, rear driven, side wheel rigid), the vehicle with its driver and a
 * passenger who moves with lateral acceleration. The GUI panel edits this
 * struct; mmm_sidecar_model_init (mmm-sidecar-model.h) checks it. */
typedef struct
{
  MmmSidecarWheel front;  /* steered: road-wheel angle = handlebar_ratio x input */
  MmmSidecarWheel rear;   /* driven when rear_wheel_driven */
  MmmSidecarWheel side;   /* either side of the vehicle */
  double handlebar_ratio; /* road-wheel deg per handlebar deg, > 0, default 1 */

  /* The vehicle with the driver (m_v at x_v, y_v, h_v), chassis frame. */
  MmmSidecarMassInput mass_input;
  double vehicle_mass_kg;     /* MASS_CG: m_v, with the driver */
  double vehicle_cg_x_m;      /* MASS_CG: x_v */
  double vehicle_cg_y_m;      /* MASS_CG: y_v */
  double vehicle_cg_height_m; /* h_v, with the driver (both inputs) */
  /* MASS_CORNER_WEIGHTS: scale readings under each wheel (kg). With the crew on
   * board (driver, and the passenger at rest) the passenger is taken out to
   * get m_v; without it the driver (below) is added. mmm_sidecar_cg_from_corner_weights. */
  double corner_front_kg;
  double corner_rear_kg;
  double corner_side_kg;
  bool corner_crew_on_board; /* default true */
  double driver_mass_kg;     /* crew not on board: the driver added to the weighed mass */
  double driver_x_m;
  double driver_y_m;
  double yaw_inertia_kgm2; /* I_zz of the whole, 0 when not given */

  /* The passenger, a point mass at x_p whose (y, z) move from rest towards the
   * left-turn (Ay > 0) or right-turn position, fully there at |Ay| >= shift. */
  double passenger_mass_kg; /* m_p >= 0 */
  double passenger_x_m;
  double passenger_rest_y_m, passenger_rest_z_m;
  double passenger_left_y_m, passenger_left_z_m;
  double passenger_right_y_m, passenger_right_z_m;
  double passenger_shift_g; /* Ay_shift in g, > 0 */
  bool passenger_fixed;     /* true: stays at rest */

  double roll_gradient_deg_per_g; /* body roll per g (positive lifts the left side), default 0 */

  /* Aero and drive (MODEL.md §8), centre of pressure in the chassis frame. */
  double air_density_kg_per_m3; /* rho, default 1.225 */
  double downforce_cla_m2;      /* ClA, positive = downforce */
  double drag_cda_m2;           /* CdA */
  double cp_x_m;                /* centre of pressure of downforce and drag */
  double cp_y_m;
  bool rear_wheel_driven; /* default true; false = free rolling (tests) */
} MmmSidecarParams;

/* Simulation settings of one run at constant speed. */
typedef struct
{
  double speed_mps;      /* V > 0 (the YAML gives km/h) */
  double delta_min_deg;  /* steer input grid (handwheel / handlebar), deg */
  double delta_step_deg; /* > 0 */
  double delta_max_deg;
  double beta_min_deg;  /* body slip grid, deg */
  double beta_step_deg; /* > 0 */
  double beta_max_deg;
  double relaxation;     /* p_r in (0, 1] */
  double tolerance_mps2; /* |Ay_calc - Ay| at convergence, default 1e-6 */
  int max_iterations;    /* per point, default 200 */
  bool use_tyre_limits;  /* clamp tyre inputs to the .tir ranges (default off) */
  /* "auto" in the YAML (mmm-auto-range.h): the δ or β range, or p_r, is chosen
   * by a coarse pre-scan before the run; the values above are then replaced. */
  bool delta_auto;
  bool beta_auto;
  bool relaxation_auto;
} MmmSimulation;

typedef struct
{
  char name[256];  /* shown in titles; defaults to the file's base name */
  char *notes;     /* free text, owned, may be NULL */
  char path[1024]; /* file it was read from, "" if none */
  MmmVehicleType vehicle_type;
  MmmCarParams car;         /* vehicle_type CAR */
  MmmSidecarParams sidecar; /* vehicle_type SIDECAR */
  MmmSimulation simulation;
} MmmSetup;

/* Fills *setup with mmm's defaults (the bundled FSAE car's simulation grid,
 * no tyres). */
void mmm_setup_init (MmmSetup *setup);

/* Deep copy (dst must not hold owned data; it is overwritten). */
MmmStatus mmm_setup_copy (MmmSetup *dst, const MmmSetup *src);

/* Frees owned data and zeroes *setup. */
void mmm_setup_clear (MmmSetup *setup);
