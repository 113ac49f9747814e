/* The setup file's schema: the key table shared by the reader
 * (mmm-setup-reader.c, mmm-setup-load.c), the writer (mmm-setup-writer.c) and
 * the validator (mmm-setup-validate.c), and the look-ups on it. The keys and
 * their meaning are documented in docs/setup-format.md. */
#include "mmm-setup-schema.h"

#include <stdio.h>
#include <string.h>

#include "mmm-edit-distance.h"

#define MMM_SETUP_CAR(field) offsetof (MmmSetup, car.field)
#define MMM_SETUP_SIM(field) offsetof (MmmSetup, simulation.field)
#define MMM_SETUP_TYRE(axle, field) offsetof (MmmSetup, car.tyre_##axle.field)

static const MmmSetupEnumName mmm_setup_vehicle_types[] = {
  { "car", MMM_VEHICLE_CAR },
  { "sidecar", MMM_VEHICLE_SIDECAR },
  { NULL, 0 },
};

static const MmmSetupEnumName mmm_setup_steering_modes[] = {
  { "quadratic", MMM_STEERING_QUADRATIC },
  { "ratio_ackermann", MMM_STEERING_RATIO_ACKERMANN },
  { NULL, 0 },
};

static const MmmSetupEnumName mmm_setup_roll_sources[] = {
  { "direct", MMM_ROLL_STIFFNESS_DIRECT },
  { "springs", MMM_ROLL_STIFFNESS_SPRINGS },
  { NULL, 0 },
};

static const MmmSetupEnumName mmm_setup_tyre_models[] = {
  { "mf61", MMM_TYRE_MODEL_MF61 },
  { "linear", MMM_TYRE_MODEL_LINEAR },
  { NULL, 0 },
};

/* "always"/"never" are written rather than "on"/"off", which YAML 1.1 readers
 * (PyYAML) would take for booleans; "on"/"off" are read as aliases. */
static const MmmSetupEnumName mmm_setup_tyre_mirrors[] = {
  { "auto", MMM_TYRE_MIRROR_AUTO }, { "always", MMM_TYRE_MIRROR_ON },
  { "never", MMM_TYRE_MIRROR_OFF }, { "on", MMM_TYRE_MIRROR_ON },
  { "off", MMM_TYRE_MIRROR_OFF },   { NULL, 0 },
};

#define MMM_SETUP_MAP(key_name, in, section, ...)                                                  \
  {                                                                                                \
    .name = key_name, .parent = MMM_SETUP_SECTION_##in, .kind = MMM_SETUP_KIND_MAP,                \
    .opens = MMM_SETUP_SECTION_##section, __VA_ARGS__                                              \
  }
#define MMM_SETUP_NUMBER(key_name, in, field, ...)                                                 \
  {                                                                                                \
    .name = key_name, .parent = MMM_SETUP_SECTION_##in, .kind = MMM_SETUP_KIND_NUMBER,             \
    .offset = field, __VA_ARGS__                                                                   \
  }

#define MMM_SETUP_TYRE_ENTRIES(AXLE, axle)                                                         \
  [MMM_SETUP_KEY_TYRE_##AXLE] = MMM_SETUP_MAP (#axle, TYRES, TYRE_##AXLE, .required = true),       \
  [MMM_SETUP_KEY_TYRE_##AXLE##_MODEL] = { .name = "model",                                         \
                                          .parent = MMM_SETUP_SECTION_TYRE_##AXLE,                 \
                                          .kind = MMM_SETUP_KIND_ENUM,                             \
                                          .offset = MMM_SETUP_TYRE (axle, model),                  \
                                          .names = mmm_setup_tyre_models },                        \
  [MMM_SETUP_KEY_TYRE_##AXLE##_TIR_FILE] = { .name = "tir_file",                                   \
                                             .parent = MMM_SETUP_SECTION_TYRE_##AXLE,              \
                                             .kind = MMM_SETUP_KIND_STRING,                        \
                                             .offset = MMM_SETUP_TYRE (axle, tir_file),            \
                                             .size = sizeof ((MmmTyreSpec *)0)->tir_file },        \
  [MMM_SETUP_KEY_TYRE_##AXLE##_PRESSURE]                                                           \
      = MMM_SETUP_NUMBER ("pressure_kpa", TYRE_##AXLE, MMM_SETUP_TYRE (axle, pressure_pa),         \
                          .unit = MMM_SETUP_UNIT_KPA, .range = MMM_SETUP_RANGE_NON_NEGATIVE),      \
  [MMM_SETUP_KEY_TYRE_##AXLE##_FRICTION_SCALE]                                                     \
      = MMM_SETUP_NUMBER ("friction_scale", TYRE_##AXLE, MMM_SETUP_TYRE (axle, friction_scale),    \
                          .range = MMM_SETUP_RANGE_POSITIVE),                                      \
  [MMM_SETUP_KEY_TYRE_##AXLE##_MIRROR] = { .name = "mirror",                                       \
                                           .parent = MMM_SETUP_SECTION_TYRE_##AXLE,                \
                                           .kind = MMM_SETUP_KIND_ENUM,                            \
                                           .offset = MMM_SETUP_TYRE (axle, mirror),                \
                                           .names = mmm_setup_tyre_mirrors },                      \
  [MMM_SETUP_KEY_TYRE_##AXLE##_CORNERING_STIFFNESS]                                                \
      = MMM_SETUP_NUMBER ("cornering_stiffness_n_per_rad", TYRE_##AXLE,                            \
                          MMM_SETUP_TYRE (axle, cornering_stiffness_n_per_rad),                    \
                          .range = MMM_SETUP_RANGE_NON_NEGATIVE),                                  \
  [MMM_SETUP_KEY_TYRE_##AXLE##_CAMBER_STIFFNESS]                                                   \
      = MMM_SETUP_NUMBER ("camber_stiffness_n_per_rad", TYRE_##AXLE,                               \
                          MMM_SETUP_TYRE (axle, camber_stiffness_n_per_rad)),                      \
  [MMM_SETUP_KEY_TYRE_##AXLE##_SLIP_STIFFNESS] = MMM_SETUP_NUMBER (                                \
      "slip_stiffness_n", TYRE_##AXLE, MMM_SETUP_TYRE (axle, slip_stiffness_n),                    \
      .range = MMM_SETUP_RANGE_NON_NEGATIVE),                                                      \
  [MMM_SETUP_KEY_TYRE_##AXLE##_ROLLING_RESISTANCE]                                                 \
      = MMM_SETUP_NUMBER ("rolling_resistance_coefficient", TYRE_##AXLE,                           \
                          MMM_SETUP_TYRE (axle, rolling_resistance_coefficient),                   \
                          .range = MMM_SETUP_RANGE_NON_NEGATIVE)

/* One axle's springs, bar and tyre rate (roll_stiffness_from: springs). */
#define MMM_SETUP_SPRINGS(axle, field) offsetof (MmmSetup, car.springs_##axle.field)
#define MMM_SETUP_SPRING_ENTRIES(AXLE, axle)                                                       \
  [MMM_SETUP_KEY_SPRINGS_##AXLE] = MMM_SETUP_MAP (#axle, SPRINGS, SPRINGS_##AXLE),                 \
  [MMM_SETUP_KEY_SPRINGS_##AXLE##_RATE] = MMM_SETUP_NUMBER (                                       \
      "spring_rate_n_per_mm", SPRINGS_##AXLE, MMM_SETUP_SPRINGS (axle, spring_rate_n_per_m),       \
      .unit = MMM_SETUP_UNIT_N_PER_MM, .range = MMM_SETUP_RANGE_NON_NEGATIVE),                     \
  [MMM_SETUP_KEY_SPRINGS_##AXLE##_MOTION_RATIO] = MMM_SETUP_NUMBER (                               \
      "spring_motion_ratio", SPRINGS_##AXLE, MMM_SETUP_SPRINGS (axle, spring_motion_ratio),        \
      .range = MMM_SETUP_RANGE_POSITIVE),                                                          \
  [MMM_SETUP_KEY_SPRINGS_##AXLE##_ARB_RATE] = MMM_SETUP_NUMBER (                                   \
      "arb_rate_n_per_mm", SPRINGS_##AXLE, MMM_SETUP_SPRINGS (axle, arb_rate_n_per_m),             \
      .unit = MMM_SETUP_UNIT_N_PER_MM, .range = MMM_SETUP_RANGE_NON_NEGATIVE),                     \
  [MMM_SETUP_KEY_SPRINGS_##AXLE##_ARB_DIAMETER] = MMM_SETUP_NUMBER (                               \
      "arb_diameter_mm", SPRINGS_##AXLE, MMM_SETUP_SPRINGS (axle, arb_diameter_m),                 \
      .unit = MMM_SETUP_UNIT_MM, .range = MMM_SETUP_RANGE_NON_NEGATIVE),                           \
  [MMM_SETUP_KEY_SPRINGS_##AXLE##_ARB_INNER] = MMM_SETUP_NUMBER (                                  \
      "arb_inner_diameter_mm", SPRINGS_##AXLE, MMM_SETUP_SPRINGS (axle, arb_inner_diameter_m),     \
      .unit = MMM_SETUP_UNIT_MM, .range = MMM_SETUP_RANGE_NON_NEGATIVE),                           \
  [MMM_SETUP_KEY_SPRINGS_##AXLE##_ARB_LENGTH]                                                      \
      = MMM_SETUP_NUMBER ("arb_length_mm", SPRINGS_##AXLE, MMM_SETUP_SPRINGS (axle, arb_length_m), \
                          .unit = MMM_SETUP_UNIT_MM, .range = MMM_SETUP_RANGE_NON_NEGATIVE),       \
  [MMM_SETUP_KEY_SPRINGS_##AXLE##_ARB_SHEAR] = MMM_SETUP_NUMBER (                                  \
      "arb_shear_modulus_gpa", SPRINGS_##AXLE, MMM_SETUP_SPRINGS (axle, arb_shear_modulus_pa),     \
      .unit = MMM_SETUP_UNIT_GPA, .range = MMM_SETUP_RANGE_POSITIVE),                              \
  [MMM_SETUP_KEY_SPRINGS_##AXLE##_ARB_ARM] = MMM_SETUP_NUMBER (                                    \
      "arb_arm_length_mm", SPRINGS_##AXLE, MMM_SETUP_SPRINGS (axle, arb_arm_length_m),             \
      .unit = MMM_SETUP_UNIT_MM, .range = MMM_SETUP_RANGE_NON_NEGATIVE),                           \
  [MMM_SETUP_KEY_SPRINGS_##AXLE##_ARB_MOTION_RATIO] = MMM_SETUP_NUMBER (                           \
      "arb_motion_ratio", SPRINGS_##AXLE, MMM_SETUP_SPRINGS (axle, arb_motion_ratio),              \
      .range = MMM_SETUP_RANGE_POSITIVE),                                                          \
  [MMM_SETUP_KEY_SPRINGS_##AXLE##_TYRE_RATE]                                                       \
      = MMM_SETUP_NUMBER ("tyre_vertical_stiffness_n_per_mm", SPRINGS_##AXLE,                      \
                          MMM_SETUP_SPRINGS (axle, tyre_vertical_stiffness_n_per_m),               \
                          .unit = MMM_SETUP_UNIT_N_PER_MM, .range = MMM_SETUP_RANGE_NON_NEGATIVE)

#include "mmm-setup-sidecar-table.h"

static const MmmSetupKeyInfo mmm_setup_keys[MMM_SETUP_KEY_COUNT] = {
  [MMM_SETUP_KEY_VERSION] = { .name = "mmm_setup",
                              .parent = MMM_SETUP_SECTION_ROOT,
                              .kind = MMM_SETUP_KIND_VERSION,
                              .required = true },
  [MMM_SETUP_KEY_NAME] = { .name = "name",
                           .parent = MMM_SETUP_SECTION_ROOT,
                           .kind = MMM_SETUP_KIND_STRING,
                           .offset = offsetof (MmmSetup, name),
                           .size = sizeof ((MmmSetup *)0)->name },
  [MMM_SETUP_KEY_NOTES] = { .name = "notes",
                            .parent = MMM_SETUP_SECTION_ROOT,
                            .kind = MMM_SETUP_KIND_TEXT,
                            .offset = offsetof (MmmSetup, notes) },

  [MMM_SETUP_KEY_VEHICLE] = MMM_SETUP_MAP ("vehicle", ROOT, VEHICLE, .required = true),
  [MMM_SETUP_KEY_VEHICLE_TYPE] = { .name = "type",
                                   .parent = MMM_SETUP_SECTION_VEHICLE,
                                   .kind = MMM_SETUP_KIND_ENUM,
                                   .offset = offsetof (MmmSetup, vehicle_type),
                                   .names = mmm_setup_vehicle_types },

  [MMM_SETUP_KEY_MASS] = MMM_SETUP_MAP ("mass", VEHICLE, MASS, .required = true),
  [MMM_SETUP_KEY_MASS_KG] = MMM_SETUP_NUMBER ("mass_kg", MASS, MMM_SETUP_CAR (mass_kg),
                                              .range = MMM_SETUP_RANGE_POSITIVE, .required = true),
  [MMM_SETUP_KEY_FRONT_WEIGHT_FRACTION]
  = MMM_SETUP_NUMBER ("front_weight_fraction", MASS, MMM_SETUP_CAR (front_weight_fraction),
                      .range = MMM_SETUP_RANGE_OPEN_UNIT, .required = true),
  [MMM_SETUP_KEY_CG_HEIGHT]
  = MMM_SETUP_NUMBER ("cg_height_m", MASS, MMM_SETUP_CAR (cg_height_m),
                      .range = MMM_SETUP_RANGE_POSITIVE, .required = true),
  [MMM_SETUP_KEY_YAW_INERTIA]
  = MMM_SETUP_NUMBER ("yaw_inertia_kgm2", MASS, MMM_SETUP_CAR (yaw_inertia_kgm2),
                      .range = MMM_SETUP_RANGE_NON_NEGATIVE),

  [MMM_SETUP_KEY_GEOMETRY] = MMM_SETUP_MAP ("geometry", VEHICLE, GEOMETRY, .required = true),
  [MMM_SETUP_KEY_WHEELBASE]
  = MMM_SETUP_NUMBER ("wheelbase_m", GEOMETRY, MMM_SETUP_CAR (wheelbase_m),
                      .range = MMM_SETUP_RANGE_POSITIVE, .required = true),
  [MMM_SETUP_KEY_TRACK_FRONT]
  = MMM_SETUP_NUMBER ("track_front_m", GEOMETRY, MMM_SETUP_CAR (track_front_m),
                      .range = MMM_SETUP_RANGE_POSITIVE, .required = true),
  [MMM_SETUP_KEY_TRACK_REAR]
  = MMM_SETUP_NUMBER ("track_rear_m", GEOMETRY, MMM_SETUP_CAR (track_rear_m),
                      .range = MMM_SETUP_RANGE_POSITIVE, .required = true),

  [MMM_SETUP_KEY_SUSPENSION] = MMM_SETUP_MAP ("suspension", VEHICLE, SUSPENSION, .required = true),
  [MMM_SETUP_KEY_UNSPRUNG_MASS_FRONT]
  = MMM_SETUP_NUMBER ("unsprung_mass_front_kg", SUSPENSION, MMM_SETUP_CAR (unsprung_mass_front_kg),
                      .range = MMM_SETUP_RANGE_NON_NEGATIVE),
  [MMM_SETUP_KEY_UNSPRUNG_MASS_REAR]
  = MMM_SETUP_NUMBER ("unsprung_mass_rear_kg", SUSPENSION, MMM_SETUP_CAR (unsprung_mass_rear_kg),
                      .range = MMM_SETUP_RANGE_NON_NEGATIVE),
  [MMM_SETUP_KEY_UNSPRUNG_CG_HEIGHT_FRONT] = MMM_SETUP_NUMBER (
      "unsprung_cg_height_front_m", SUSPENSION, MMM_SETUP_CAR (unsprung_cg_height_front_m),
      .range = MMM_SETUP_RANGE_NON_NEGATIVE),
  [MMM_SETUP_KEY_UNSPRUNG_CG_HEIGHT_REAR] = MMM_SETUP_NUMBER (
      "unsprung_cg_height_rear_m", SUSPENSION, MMM_SETUP_CAR (unsprung_cg_height_rear_m),
      .range = MMM_SETUP_RANGE_NON_NEGATIVE),
  [MMM_SETUP_KEY_ROLL_CENTRE_FRONT] = MMM_SETUP_NUMBER ("roll_centre_height_front_m", SUSPENSION,
                                                        MMM_SETUP_CAR (roll_centre_height_front_m)),
  [MMM_SETUP_KEY_ROLL_CENTRE_REAR] = MMM_SETUP_NUMBER ("roll_centre_height_rear_m", SUSPENSION,
                                                       MMM_SETUP_CAR (roll_centre_height_rear_m)),
  [MMM_SETUP_KEY_ROLL_STIFFNESS_FRONT]
  = MMM_SETUP_NUMBER ("roll_stiffness_front_nm_per_deg", SUSPENSION,
                      MMM_SETUP_CAR (roll_stiffness_front_nm_per_rad),
                      .unit = MMM_SETUP_UNIT_NM_PER_DEG, .range = MMM_SETUP_RANGE_NON_NEGATIVE),
  [MMM_SETUP_KEY_ROLL_STIFFNESS_REAR] = MMM_SETUP_NUMBER (
      "roll_stiffness_rear_nm_per_deg", SUSPENSION, MMM_SETUP_CAR (roll_stiffness_rear_nm_per_rad),
      .unit = MMM_SETUP_UNIT_NM_PER_DEG, .range = MMM_SETUP_RANGE_NON_NEGATIVE),
  /* Required unless roll_stiffness_from is springs (mmm-setup-load.c). */
  [MMM_SETUP_KEY_ROLL_STIFFNESS_FROM] = { .name = "roll_stiffness_from",
                                          .parent = MMM_SETUP_SECTION_SUSPENSION,
                                          .kind = MMM_SETUP_KIND_ENUM,
                                          .offset = MMM_SETUP_CAR (roll_stiffness_from),
                                          .names = mmm_setup_roll_sources },
  [MMM_SETUP_KEY_SPRINGS] = MMM_SETUP_MAP ("springs", SUSPENSION, SPRINGS),
  MMM_SETUP_SPRING_ENTRIES (FRONT, front),
  MMM_SETUP_SPRING_ENTRIES (REAR, rear),

  [MMM_SETUP_KEY_STEERING] = MMM_SETUP_MAP ("steering", VEHICLE, STEERING),
  [MMM_SETUP_KEY_STEERING_MODE] = { .name = "mode",
                                    .parent = MMM_SETUP_SECTION_STEERING,
                                    .kind = MMM_SETUP_KIND_ENUM,
                                    .offset = MMM_SETUP_CAR (steering_mode),
                                    .names = mmm_setup_steering_modes },
  [MMM_SETUP_KEY_STEER_LEFT_C1] = MMM_SETUP_NUMBER (
      "left_c1", STEERING, MMM_SETUP_CAR (steer_left_c1), .range = MMM_SETUP_RANGE_POSITIVE),
  [MMM_SETUP_KEY_STEER_LEFT_C2]
  = MMM_SETUP_NUMBER ("left_c2_per_deg", STEERING, MMM_SETUP_CAR (steer_left_c2)),
  [MMM_SETUP_KEY_STEER_RIGHT_C1] = MMM_SETUP_NUMBER (
      "right_c1", STEERING, MMM_SETUP_CAR (steer_right_c1), .range = MMM_SETUP_RANGE_POSITIVE),
  [MMM_SETUP_KEY_STEER_RIGHT_C2]
  = MMM_SETUP_NUMBER ("right_c2_per_deg", STEERING, MMM_SETUP_CAR (steer_right_c2)),
  [MMM_SETUP_KEY_STEERING_RATIO]
  = MMM_SETUP_NUMBER ("steering_ratio", STEERING, MMM_SETUP_CAR (steering_ratio),
                      .range = MMM_SETUP_RANGE_POSITIVE),
  [MMM_SETUP_KEY_ACKERMANN_FACTOR]
  = MMM_SETUP_NUMBER ("ackermann_factor", STEERING, MMM_SETUP_CAR (ackermann_factor)),

  [MMM_SETUP_KEY_ALIGNMENT] = MMM_SETUP_MAP ("alignment", VEHICLE, ALIGNMENT),
  [MMM_SETUP_KEY_TOE_FRONT]
  = MMM_SETUP_NUMBER ("static_toe_front_deg", ALIGNMENT, MMM_SETUP_CAR (static_toe_front_rad),
                      .unit = MMM_SETUP_UNIT_DEG, .range = MMM_SETUP_RANGE_ANGLE),
  [MMM_SETUP_KEY_TOE_REAR]
  = MMM_SETUP_NUMBER ("static_toe_rear_deg", ALIGNMENT, MMM_SETUP_CAR (static_toe_rear_rad),
                      .unit = MMM_SETUP_UNIT_DEG, .range = MMM_SETUP_RANGE_ANGLE),
  [MMM_SETUP_KEY_CAMBER_FRONT]
  = MMM_SETUP_NUMBER ("static_camber_front_deg", ALIGNMENT, MMM_SETUP_CAR (static_camber_front_rad),
                      .unit = MMM_SETUP_UNIT_DEG, .range = MMM_SETUP_RANGE_ANGLE),
  [MMM_SETUP_KEY_CAMBER_REAR]
  = MMM_SETUP_NUMBER ("static_camber_rear_deg", ALIGNMENT, MMM_SETUP_CAR (static_camber_rear_rad),
                      .unit = MMM_SETUP_UNIT_DEG, .range = MMM_SETUP_RANGE_ANGLE),

  [MMM_SETUP_KEY_CAMBER_KINEMATICS] = MMM_SETUP_MAP ("camber_kinematics", VEHICLE, CAMBER),
  [MMM_SETUP_KEY_ROLL_CAMBER_FRONT_C1]
  = MMM_SETUP_NUMBER ("roll_camber_front_c1", CAMBER, MMM_SETUP_CAR (roll_camber_front_c1)),
  [MMM_SETUP_KEY_ROLL_CAMBER_FRONT_C2]
  = MMM_SETUP_NUMBER ("roll_camber_front_c2_per_deg", CAMBER, MMM_SETUP_CAR (roll_camber_front_c2)),
  [MMM_SETUP_KEY_ROLL_CAMBER_REAR_C1]
  = MMM_SETUP_NUMBER ("roll_camber_rear_c1", CAMBER, MMM_SETUP_CAR (roll_camber_rear_c1)),
  [MMM_SETUP_KEY_ROLL_CAMBER_REAR_C2]
  = MMM_SETUP_NUMBER ("roll_camber_rear_c2_per_deg", CAMBER, MMM_SETUP_CAR (roll_camber_rear_c2)),
  [MMM_SETUP_KEY_KPI_FRONT] = MMM_SETUP_NUMBER (
      "kpi_front_deg", CAMBER, MMM_SETUP_CAR (kpi_front_c0_deg), .range = MMM_SETUP_RANGE_ANGLE),
  [MMM_SETUP_KEY_KPI_FRONT_C1]
  = MMM_SETUP_NUMBER ("kpi_front_c1", CAMBER, MMM_SETUP_CAR (kpi_front_c1)),
  [MMM_SETUP_KEY_KPI_FRONT_C2]
  = MMM_SETUP_NUMBER ("kpi_front_c2_per_deg", CAMBER, MMM_SETUP_CAR (kpi_front_c2)),
  [MMM_SETUP_KEY_CASTER_FRONT]
  = MMM_SETUP_NUMBER ("caster_front_deg", CAMBER, MMM_SETUP_CAR (caster_front_c0_deg),
                      .range = MMM_SETUP_RANGE_ANGLE),
  [MMM_SETUP_KEY_CASTER_FRONT_C1]
  = MMM_SETUP_NUMBER ("caster_front_c1", CAMBER, MMM_SETUP_CAR (caster_front_c1)),

  [MMM_SETUP_KEY_AERO] = MMM_SETUP_MAP ("aero", VEHICLE, AERO),
  [MMM_SETUP_KEY_AIR_DENSITY]
  = MMM_SETUP_NUMBER ("air_density_kg_per_m3", AERO, MMM_SETUP_CAR (air_density_kg_per_m3),
                      .range = MMM_SETUP_RANGE_POSITIVE),
  [MMM_SETUP_KEY_DOWNFORCE_CLA]
  = MMM_SETUP_NUMBER ("downforce_cla_m2", AERO, MMM_SETUP_CAR (downforce_cla_m2)),
  [MMM_SETUP_KEY_AERO_BALANCE_FRONT]
  = MMM_SETUP_NUMBER ("aero_balance_front", AERO, MMM_SETUP_CAR (aero_balance_front),
                      .range = MMM_SETUP_RANGE_UNIT),
  [MMM_SETUP_KEY_DRAG_CDA] = MMM_SETUP_NUMBER ("drag_cda_m2", AERO, MMM_SETUP_CAR (drag_cda_m2),
                                               .range = MMM_SETUP_RANGE_NON_NEGATIVE),

  [MMM_SETUP_KEY_DRIVE] = MMM_SETUP_MAP ("drive", VEHICLE, DRIVE),
  [MMM_SETUP_KEY_REAR_AXLE_DRIVEN] = { .name = "rear_axle_driven",
                                       .parent = MMM_SETUP_SECTION_DRIVE,
                                       .kind = MMM_SETUP_KIND_BOOL,
                                       .offset = MMM_SETUP_CAR (rear_axle_driven) },

  [MMM_SETUP_KEY_TYRES] = MMM_SETUP_MAP ("tyres", VEHICLE, TYRES, .required = true),
  MMM_SETUP_TYRE_ENTRIES (FRONT, front),
  MMM_SETUP_TYRE_ENTRIES (REAR, rear),
  MMM_SETUP_SIDECAR_ENTRIES,

  [MMM_SETUP_KEY_SIMULATION] = MMM_SETUP_MAP ("simulation", ROOT, SIMULATION),
  [MMM_SETUP_KEY_SPEED]
  = MMM_SETUP_NUMBER ("speed_kph", SIMULATION, MMM_SETUP_SIM (speed_mps),
                      .unit = MMM_SETUP_UNIT_KPH, .range = MMM_SETUP_RANGE_POSITIVE),
  [MMM_SETUP_KEY_DELTA] = MMM_SETUP_MAP ("delta_deg", SIMULATION, DELTA, .flow = true),
  [MMM_SETUP_KEY_DELTA_MIN] = MMM_SETUP_NUMBER ("min", DELTA, MMM_SETUP_SIM (delta_min_deg)),
  [MMM_SETUP_KEY_DELTA_STEP] = MMM_SETUP_NUMBER ("step", DELTA, MMM_SETUP_SIM (delta_step_deg),
                                                 .range = MMM_SETUP_RANGE_POSITIVE),
  [MMM_SETUP_KEY_DELTA_MAX] = MMM_SETUP_NUMBER ("max", DELTA, MMM_SETUP_SIM (delta_max_deg)),
  [MMM_SETUP_KEY_BETA] = MMM_SETUP_MAP ("beta_deg", SIMULATION, BETA, .flow = true),
  [MMM_SETUP_KEY_BETA_MIN]
  = MMM_SETUP_NUMBER ("min", BETA, MMM_SETUP_SIM (beta_min_deg), .range = MMM_SETUP_RANGE_ANGLE),
  [MMM_SETUP_KEY_BETA_STEP] = MMM_SETUP_NUMBER ("step", BETA, MMM_SETUP_SIM (beta_step_deg),
                                                .range = MMM_SETUP_RANGE_POSITIVE),
  [MMM_SETUP_KEY_BETA_MAX]
  = MMM_SETUP_NUMBER ("max", BETA, MMM_SETUP_SIM (beta_max_deg), .range = MMM_SETUP_RANGE_ANGLE),
  [MMM_SETUP_KEY_RELAXATION] = MMM_SETUP_NUMBER (
      "relaxation", SIMULATION, MMM_SETUP_SIM (relaxation), .range = MMM_SETUP_RANGE_RELAXATION),
  [MMM_SETUP_KEY_TOLERANCE]
  = MMM_SETUP_NUMBER ("tolerance_mps2", SIMULATION, MMM_SETUP_SIM (tolerance_mps2),
                      .range = MMM_SETUP_RANGE_POSITIVE),
  [MMM_SETUP_KEY_MAX_ITERATIONS] = { .name = "max_iterations",
                                     .parent = MMM_SETUP_SECTION_SIMULATION,
                                     .kind = MMM_SETUP_KIND_INTEGER,
                                     .offset = MMM_SETUP_SIM (max_iterations),
                                     .range = MMM_SETUP_RANGE_ITERATIONS },
  [MMM_SETUP_KEY_TYRE_LIMITS] = { .name = "tyre_limits",
                                  .parent = MMM_SETUP_SECTION_SIMULATION,
                                  .kind = MMM_SETUP_KIND_BOOL,
                                  .offset = MMM_SETUP_SIM (use_tyre_limits) },
};

const MmmSetupKeyInfo *
mmm_setup_key_info (MmmSetupKey key)
{
  return &mmm_setup_keys[key];
}

MmmSetupKey
mmm_setup_section_key (MmmSetupSection section)
{
  for (int k = 0; k < MMM_SETUP_KEY_COUNT; k++)
    if (mmm_setup_keys[k].kind == MMM_SETUP_KIND_MAP && mmm_setup_keys[k].opens == section)
      return (MmmSetupKey)k;
  return MMM_SETUP_KEY_COUNT;
}

char *
mmm_setup_key_path (MmmSetupKey key, char *buf, size_t size)
{
  /* Sections nest at most four deep; collect the chain, then print it root first. */
  const char *names[8];
  int n = 0;
  MmmSetupKey k = key;
  while (k != MMM_SETUP_KEY_COUNT && n < 8)
    {
      names[n++] = mmm_setup_keys[k].name;
      k = mmm_setup_section_key (mmm_setup_keys[k].parent);
    }
  size_t used = 0;
  buf[0] = '\0';
  for (int i = n - 1; i >= 0 && used < size; i--)
    used += snprintf (buf + used, size - used, "%s%s", names[i], i > 0 ? "." : "");
  return buf;
}

MmmSetupKey
mmm_setup_key_find (MmmSetupSection section, const char *name)
{
  for (int k = 0; k < MMM_SETUP_KEY_COUNT; k++)
    if (mmm_setup_keys[k].parent == section && strcmp (mmm_setup_keys[k].name, name) == 0)
      return (MmmSetupKey)k;
  return MMM_SETUP_KEY_COUNT;
}

const char *
mmm_setup_key_suggest (MmmSetupSection section, const char *name, MmmSetupKey *elsewhere)
{
  *elsewhere = MMM_SETUP_KEY_COUNT;
  for (int k = 0; k < MMM_SETUP_KEY_COUNT; k++)
    if (mmm_setup_keys[k].parent != section && strcmp (mmm_setup_keys[k].name, name) == 0)
      {
        *elsewhere = (MmmSetupKey)k;
        break;
      }

  const char *best = NULL;
  size_t best_distance = (size_t)-1;
  size_t length = strlen (name);
  for (int k = 0; k < MMM_SETUP_KEY_COUNT; k++)
    {
      const char *candidate = mmm_setup_keys[k].name;
      if (mmm_setup_keys[k].parent != section)
        continue;
      /* The key without its unit ("mass" for "mass_kg") is the likeliest slip:
         the units are part of the names. */
      if (strncmp (candidate, name, length) == 0 && candidate[length] == '_')
        return candidate;
      size_t distance = mmm_edit_distance (name, candidate);
      if (distance < best_distance)
        {
          best_distance = distance;
          best = candidate;
        }
    }
  /* Beyond a third of the name, the "closest" key is a guess, not a typo. */
  size_t limit = length / 3 > 2 ? length / 3 : 2;
  return best_distance <= limit ? best : NULL;
}

double *
mmm_setup_key_number (MmmSetup *setup, MmmSetupKey key)
{
  return (double *)((char *)setup + mmm_setup_keys[key].offset);
}

const double *
mmm_setup_key_number_const (const MmmSetup *setup, MmmSetupKey key)
{
  return (const double *)((const char *)setup + mmm_setup_keys[key].offset);
}

int *
mmm_setup_key_int (MmmSetup *setup, MmmSetupKey key)
{
  return (int *)((char *)setup + mmm_setup_keys[key].offset);
}

const int *
mmm_setup_key_int_const (const MmmSetup *setup, MmmSetupKey key)
{
  return (const int *)((const char *)setup + mmm_setup_keys[key].offset);
}

bool
mmm_setup_key_is_used (const MmmSetup *setup, MmmSetupKey key)
{
  int sidecar_used = mmm_setup_sidecar_key_used (setup, key);
  if (sidecar_used >= 0)
    return sidecar_used;
  const MmmCarParams *car = &setup->car;
  bool springs = car->roll_stiffness_from == MMM_ROLL_STIFFNESS_SPRINGS;
  /* Written only when not the default (direct), as older files have no such key. */
  if (key == MMM_SETUP_KEY_ROLL_STIFFNESS_FROM
      || (key >= MMM_SETUP_KEY_SPRINGS && key <= MMM_SETUP_KEY_SPRINGS_REAR_TYRE_RATE))
    return springs;
  if (key == MMM_SETUP_KEY_ROLL_STIFFNESS_FRONT || key == MMM_SETUP_KEY_ROLL_STIFFNESS_REAR)
    return !springs;
  if (key >= MMM_SETUP_KEY_TYRE_FRONT_TIR_FILE && key <= MMM_SETUP_KEY_TYRE_REAR_ROLLING_RESISTANCE)
    {
      bool rear = key >= MMM_SETUP_KEY_TYRE_REAR;
      const MmmTyreSpec *tyre = rear ? &car->tyre_rear : &car->tyre_front;
      MmmSetupKey front_key = rear ? (MmmSetupKey)(key - MMM_SETUP_TYRE_KEY_STRIDE) : key;
      switch (front_key)
        {
        case MMM_SETUP_KEY_TYRE_FRONT_TIR_FILE:
        case MMM_SETUP_KEY_TYRE_FRONT_PRESSURE:
        case MMM_SETUP_KEY_TYRE_FRONT_FRICTION_SCALE:
        case MMM_SETUP_KEY_TYRE_FRONT_MIRROR: return tyre->model == MMM_TYRE_MODEL_MF61;
        case MMM_SETUP_KEY_TYRE_FRONT_CORNERING_STIFFNESS:
        case MMM_SETUP_KEY_TYRE_FRONT_CAMBER_STIFFNESS:
        case MMM_SETUP_KEY_TYRE_FRONT_SLIP_STIFFNESS:
        case MMM_SETUP_KEY_TYRE_FRONT_ROLLING_RESISTANCE:
          return tyre->model == MMM_TYRE_MODEL_LINEAR;
        default: return true;
        }
    }
  switch (key)
    {
    case MMM_SETUP_KEY_STEER_LEFT_C1:
    case MMM_SETUP_KEY_STEER_LEFT_C2:
    case MMM_SETUP_KEY_STEER_RIGHT_C1:
    case MMM_SETUP_KEY_STEER_RIGHT_C2: return car->steering_mode == MMM_STEERING_QUADRATIC;
    case MMM_SETUP_KEY_STEERING_RATIO:
    case MMM_SETUP_KEY_ACKERMANN_FACTOR: return car->steering_mode == MMM_STEERING_RATIO_ACKERMANN;
    default: return true;
    }
}

bool
mmm_setup_key_is_default (const MmmSetup *setup, const MmmSetup *defaults, MmmSetupKey key)
{
  const MmmSetupKeyInfo *info = &mmm_setup_keys[key];
  /* Computed from the springs, not written (mmm-roll-springs.h). */
  if ((key == MMM_SETUP_KEY_ROLL_STIFFNESS_FRONT || key == MMM_SETUP_KEY_ROLL_STIFFNESS_REAR)
      && setup->car.roll_stiffness_from == MMM_ROLL_STIFFNESS_SPRINGS)
    return true;
  /* The right wheel mirrors the left unless given (MODEL.md §4). */
  if (key == MMM_SETUP_KEY_STEER_RIGHT_C1)
    return setup->car.steer_right_c1 == setup->car.steer_left_c1;
  if (key == MMM_SETUP_KEY_STEER_RIGHT_C2)
    return setup->car.steer_right_c2 == -setup->car.steer_left_c2;
  const char *a = (const char *)setup + info->offset;
  const char *b = (const char *)defaults + info->offset;
  switch (info->kind)
    {
    case MMM_SETUP_KIND_NUMBER: return *(const double *)a == *(const double *)b;
    case MMM_SETUP_KIND_INTEGER:
    case MMM_SETUP_KIND_ENUM: return *(const int *)a == *(const int *)b;
    case MMM_SETUP_KIND_BOOL: return *(const bool *)a == *(const bool *)b;
    case MMM_SETUP_KIND_STRING: return strcmp (a, b) == 0;
    case MMM_SETUP_KIND_TEXT: return *(char *const *)a == NULL;
    case MMM_SETUP_KIND_MAP:
    case MMM_SETUP_KIND_VERSION: return false;
    }
  return false;
}

const char *
mmm_setup_enum_name (const MmmSetup *setup, MmmSetupKey key)
{
  int value = *mmm_setup_key_int_const (setup, key);
  for (const MmmSetupEnumName *n = mmm_setup_keys[key].names; n->name != NULL; n++)
    if (n->value == value)
      return n->name;
  return NULL;
}
