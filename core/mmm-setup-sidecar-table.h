/* The sidecar's entries of the key table (included once, by mmm-setup-yaml.c,
 * inside the table's initializer, after its MMM_SETUP_MAP / MMM_SETUP_NUMBER
 * helpers and its tyre enum names). Documented in docs/setup-format.md. */
#pragma once

static const MmmSetupEnumName mmm_setup_sidecar_mass_inputs[] = {
  { "cg", MMM_SIDECAR_MASS_CG },
  { "corner_weights", MMM_SIDECAR_MASS_CORNER_WEIGHTS },
  { NULL, 0 },
};

#define MMM_SETUP_SC(field) offsetof (MmmSetup, sidecar.field)
#define MMM_SETUP_SC_TYRE(wheel, field) offsetof (MmmSetup, sidecar.wheel.tyre.field)
#define MMM_SETUP_SC_BOOL(key_name, in, field)                                                     \
  {                                                                                                \
    .name = key_name, .parent = MMM_SETUP_SECTION_##in, .kind = MMM_SETUP_KIND_BOOL,               \
    .offset = MMM_SETUP_SC (field)                                                                 \
  }

#define MMM_SETUP_SC_WHEEL_ENTRIES(W, wheel)                                                       \
  [MMM_SETUP_KEY_SC_WHEEL_##W]                                                                     \
      = MMM_SETUP_MAP (#wheel, SC_WHEELS, SC_WHEEL_##W, .required = true),                         \
      [MMM_SETUP_KEY_SC_##W##_X]                                                                   \
      = MMM_SETUP_NUMBER ("x_m", SC_WHEEL_##W, MMM_SETUP_SC (wheel.x_m), .required = true),        \
      [MMM_SETUP_KEY_SC_##W##_Y]                                                                   \
      = MMM_SETUP_NUMBER ("y_m", SC_WHEEL_##W, MMM_SETUP_SC (wheel.y_m), .required = true),        \
      [MMM_SETUP_KEY_SC_##W##_TOE]                                                                 \
      = MMM_SETUP_NUMBER ("static_toe_deg", SC_WHEEL_##W, MMM_SETUP_SC (wheel.static_toe_rad),     \
                          .unit = MMM_SETUP_UNIT_DEG, .range = MMM_SETUP_RANGE_ANGLE),             \
      [MMM_SETUP_KEY_SC_##W##_CAMBER] = MMM_SETUP_NUMBER (                                         \
          "static_camber_deg", SC_WHEEL_##W, MMM_SETUP_SC (wheel.static_camber_rad),               \
          .unit = MMM_SETUP_UNIT_DEG, .range = MMM_SETUP_RANGE_ANGLE),                             \
      [MMM_SETUP_KEY_SC_##W##_ROLL_CAMBER_C1]                                                      \
      = MMM_SETUP_NUMBER ("roll_camber_c1", SC_WHEEL_##W, MMM_SETUP_SC (wheel.roll_camber_c1)),    \
      [MMM_SETUP_KEY_SC_##W##_ROLL_CAMBER_C2] = MMM_SETUP_NUMBER (                                 \
          "roll_camber_c2_per_deg", SC_WHEEL_##W, MMM_SETUP_SC (wheel.roll_camber_c2)),            \
      [MMM_SETUP_KEY_SC_TYRE_##W]                                                                  \
      = MMM_SETUP_MAP ("tyre", SC_WHEEL_##W, SC_TYRE_##W, .required = true),                       \
      [MMM_SETUP_KEY_SC_TYRE_##W##_MODEL] = { .name = "model",                                     \
                                              .parent = MMM_SETUP_SECTION_SC_TYRE_##W,             \
                                              .kind = MMM_SETUP_KIND_ENUM,                         \
                                              .offset = MMM_SETUP_SC_TYRE (wheel, model),          \
                                              .names = mmm_setup_tyre_models },                    \
      [MMM_SETUP_KEY_SC_TYRE_##W##_TIR_FILE] = { .name = "tir_file",                               \
                                                 .parent = MMM_SETUP_SECTION_SC_TYRE_##W,          \
                                                 .kind = MMM_SETUP_KIND_STRING,                    \
                                                 .offset = MMM_SETUP_SC_TYRE (wheel, tir_file),    \
                                                 .size = sizeof ((MmmTyreSpec *)0)->tir_file },    \
      [MMM_SETUP_KEY_SC_TYRE_##W##_PRESSURE]                                                       \
      = MMM_SETUP_NUMBER ("pressure_kpa", SC_TYRE_##W, MMM_SETUP_SC_TYRE (wheel, pressure_pa),     \
                          .unit = MMM_SETUP_UNIT_KPA, .range = MMM_SETUP_RANGE_NON_NEGATIVE),      \
      [MMM_SETUP_KEY_SC_TYRE_##W##_FRICTION_SCALE] = MMM_SETUP_NUMBER (                            \
          "friction_scale", SC_TYRE_##W, MMM_SETUP_SC_TYRE (wheel, friction_scale),                \
          .range = MMM_SETUP_RANGE_POSITIVE),                                                      \
      [MMM_SETUP_KEY_SC_TYRE_##W##_MIRROR] = { .name = "mirror",                                   \
                                               .parent = MMM_SETUP_SECTION_SC_TYRE_##W,            \
                                               .kind = MMM_SETUP_KIND_ENUM,                        \
                                               .offset = MMM_SETUP_SC_TYRE (wheel, mirror),        \
                                               .names = mmm_setup_tyre_mirrors },                  \
      [MMM_SETUP_KEY_SC_TYRE_##W##_CORNERING_STIFFNESS]                                            \
      = MMM_SETUP_NUMBER ("cornering_stiffness_n_per_rad", SC_TYRE_##W,                            \
                          MMM_SETUP_SC_TYRE (wheel, cornering_stiffness_n_per_rad),                \
                          .range = MMM_SETUP_RANGE_NON_NEGATIVE),                                  \
      [MMM_SETUP_KEY_SC_TYRE_##W##_CAMBER_STIFFNESS]                                               \
      = MMM_SETUP_NUMBER ("camber_stiffness_n_per_rad", SC_TYRE_##W,                               \
                          MMM_SETUP_SC_TYRE (wheel, camber_stiffness_n_per_rad)),                  \
      [MMM_SETUP_KEY_SC_TYRE_##W##_SLIP_STIFFNESS] = MMM_SETUP_NUMBER (                            \
          "slip_stiffness_n", SC_TYRE_##W, MMM_SETUP_SC_TYRE (wheel, slip_stiffness_n),            \
          .range = MMM_SETUP_RANGE_NON_NEGATIVE),                                                  \
      [MMM_SETUP_KEY_SC_TYRE_##W##_ROLLING_RESISTANCE]                                             \
      = MMM_SETUP_NUMBER ("rolling_resistance_coefficient", SC_TYRE_##W,                           \
                          MMM_SETUP_SC_TYRE (wheel, rolling_resistance_coefficient),               \
                          .range = MMM_SETUP_RANGE_NON_NEGATIVE)

#define MMM_SETUP_SC_POSITION_ENTRIES(P, name_, where, req)                                        \
  [MMM_SETUP_KEY_SC_PASSENGER_##P]                                                                 \
      = MMM_SETUP_MAP (name_, SC_PASSENGER, SC_PASSENGER_##P, .flow = true, .required = req),      \
      [MMM_SETUP_KEY_SC_PASSENGER_##P##_Y] = MMM_SETUP_NUMBER (                                    \
          "y_m", SC_PASSENGER_##P, MMM_SETUP_SC (passenger_##where##_y_m), .required = true),      \
      [MMM_SETUP_KEY_SC_PASSENGER_##P##_Z]                                                         \
      = MMM_SETUP_NUMBER ("z_m", SC_PASSENGER_##P, MMM_SETUP_SC (passenger_##where##_z_m),         \
                          .range = MMM_SETUP_RANGE_NON_NEGATIVE, .required = true)

/* Required keys are required of a sidecar only (mmm_setup_key_applies). */
#define MMM_SETUP_SIDECAR_ENTRIES                                                                  \
  [MMM_SETUP_KEY_SC_WHEELS] = MMM_SETUP_MAP ("wheels", VEHICLE, SC_WHEELS, .required = true),      \
  MMM_SETUP_SC_WHEEL_ENTRIES (FRONT, front), MMM_SETUP_SC_WHEEL_ENTRIES (REAR, rear),              \
  MMM_SETUP_SC_WHEEL_ENTRIES (SIDE, side),                                                         \
  [MMM_SETUP_KEY_SC_MASSES] = MMM_SETUP_MAP ("masses", VEHICLE, SC_MASSES, .required = true),      \
  [MMM_SETUP_KEY_SC_MASS_INPUT] = { .name = "input",                                               \
                                    .parent = MMM_SETUP_SECTION_SC_MASSES,                         \
                                    .kind = MMM_SETUP_KIND_ENUM,                                   \
                                    .offset = MMM_SETUP_SC (mass_input),                           \
                                    .names = mmm_setup_sidecar_mass_inputs },                      \
  [MMM_SETUP_KEY_SC_VEHICLE_MASS]                                                                  \
      = MMM_SETUP_NUMBER ("vehicle_mass_kg", SC_MASSES, MMM_SETUP_SC (vehicle_mass_kg),            \
                          .range = MMM_SETUP_RANGE_NON_NEGATIVE),                                  \
  [MMM_SETUP_KEY_SC_VEHICLE_CG_X]                                                                  \
      = MMM_SETUP_NUMBER ("vehicle_cg_x_m", SC_MASSES, MMM_SETUP_SC (vehicle_cg_x_m)),             \
  [MMM_SETUP_KEY_SC_VEHICLE_CG_Y]                                                                  \
      = MMM_SETUP_NUMBER ("vehicle_cg_y_m", SC_MASSES, MMM_SETUP_SC (vehicle_cg_y_m)),             \
  [MMM_SETUP_KEY_SC_VEHICLE_CG_HEIGHT]                                                             \
      = MMM_SETUP_NUMBER ("vehicle_cg_height_m", SC_MASSES, MMM_SETUP_SC (vehicle_cg_height_m),    \
                          .range = MMM_SETUP_RANGE_POSITIVE, .required = true),                    \
  [MMM_SETUP_KEY_SC_YAW_INERTIA]                                                                   \
      = MMM_SETUP_NUMBER ("yaw_inertia_kgm2", SC_MASSES, MMM_SETUP_SC (yaw_inertia_kgm2),          \
                          .range = MMM_SETUP_RANGE_NON_NEGATIVE),                                  \
  [MMM_SETUP_KEY_SC_CORNER_WEIGHTS]                                                                \
      = MMM_SETUP_MAP ("corner_weights", SC_MASSES, SC_CORNER_WEIGHTS),                            \
  [MMM_SETUP_KEY_SC_CORNER_FRONT]                                                                  \
      = MMM_SETUP_NUMBER ("front_kg", SC_CORNER_WEIGHTS, MMM_SETUP_SC (corner_front_kg),           \
                          .range = MMM_SETUP_RANGE_NON_NEGATIVE, .required = true),                \
  [MMM_SETUP_KEY_SC_CORNER_REAR]                                                                   \
      = MMM_SETUP_NUMBER ("rear_kg", SC_CORNER_WEIGHTS, MMM_SETUP_SC (corner_rear_kg),             \
                          .range = MMM_SETUP_RANGE_NON_NEGATIVE, .required = true),                \
  [MMM_SETUP_KEY_SC_CORNER_SIDE]                                                                   \
      = MMM_SETUP_NUMBER ("side_kg", SC_CORNER_WEIGHTS, MMM_SETUP_SC (corner_side_kg),             \
                          .range = MMM_SETUP_RANGE_NON_NEGATIVE, .required = true),                \
  [MMM_SETUP_KEY_SC_CREW_ON_BOARD]                                                                 \
      = MMM_SETUP_SC_BOOL ("crew_on_board", SC_CORNER_WEIGHTS, corner_crew_on_board),              \
  [MMM_SETUP_KEY_SC_DRIVER_MASS]                                                                   \
      = MMM_SETUP_NUMBER ("driver_mass_kg", SC_CORNER_WEIGHTS, MMM_SETUP_SC (driver_mass_kg),      \
                          .range = MMM_SETUP_RANGE_NON_NEGATIVE),                                  \
  [MMM_SETUP_KEY_SC_DRIVER_X]                                                                      \
      = MMM_SETUP_NUMBER ("driver_x_m", SC_CORNER_WEIGHTS, MMM_SETUP_SC (driver_x_m)),             \
  [MMM_SETUP_KEY_SC_DRIVER_Y]                                                                      \
      = MMM_SETUP_NUMBER ("driver_y_m", SC_CORNER_WEIGHTS, MMM_SETUP_SC (driver_y_m)),             \
  [MMM_SETUP_KEY_SC_PASSENGER]                                                                     \
      = MMM_SETUP_MAP ("passenger", SC_MASSES, SC_PASSENGER, .required = true),                    \
  [MMM_SETUP_KEY_SC_PASSENGER_MASS]                                                                \
      = MMM_SETUP_NUMBER ("mass_kg", SC_PASSENGER, MMM_SETUP_SC (passenger_mass_kg),               \
                          .range = MMM_SETUP_RANGE_NON_NEGATIVE, .required = true),                \
  [MMM_SETUP_KEY_SC_PASSENGER_X]                                                                   \
      = MMM_SETUP_NUMBER ("x_m", SC_PASSENGER, MMM_SETUP_SC (passenger_x_m), .required = true),    \
  MMM_SETUP_SC_POSITION_ENTRIES (REST, "rest", rest, true),                                        \
  MMM_SETUP_SC_POSITION_ENTRIES (LEFT, "left_turn", left, false),                                  \
  MMM_SETUP_SC_POSITION_ENTRIES (RIGHT, "right_turn", right, false),                               \
  [MMM_SETUP_KEY_SC_PASSENGER_SHIFT]                                                               \
      = MMM_SETUP_NUMBER ("ay_shift_g", SC_PASSENGER, MMM_SETUP_SC (passenger_shift_g),            \
                          .range = MMM_SETUP_RANGE_NON_NEGATIVE),                                  \
  [MMM_SETUP_KEY_SC_PASSENGER_FIXED] = MMM_SETUP_SC_BOOL ("fixed", SC_PASSENGER, passenger_fixed), \
  [MMM_SETUP_KEY_SC_CHASSIS] = MMM_SETUP_MAP ("chassis", VEHICLE, SC_CHASSIS),                     \
  [MMM_SETUP_KEY_SC_HANDLEBAR_RATIO]                                                               \
      = MMM_SETUP_NUMBER ("handlebar_ratio", SC_CHASSIS, MMM_SETUP_SC (handlebar_ratio),           \
                          .range = MMM_SETUP_RANGE_POSITIVE),                                      \
  [MMM_SETUP_KEY_SC_ROLL_GRADIENT] = MMM_SETUP_NUMBER ("roll_gradient_deg_per_g", SC_CHASSIS,      \
                                                       MMM_SETUP_SC (roll_gradient_deg_per_g)),    \
  [MMM_SETUP_KEY_SC_AERO] = MMM_SETUP_MAP ("aerodynamics", VEHICLE, SC_AERO),                      \
  [MMM_SETUP_KEY_SC_AIR_DENSITY]                                                                   \
      = MMM_SETUP_NUMBER ("air_density_kg_per_m3", SC_AERO, MMM_SETUP_SC (air_density_kg_per_m3),  \
                          .range = MMM_SETUP_RANGE_POSITIVE),                                      \
  [MMM_SETUP_KEY_SC_DOWNFORCE_CLA]                                                                 \
      = MMM_SETUP_NUMBER ("downforce_cla_m2", SC_AERO, MMM_SETUP_SC (downforce_cla_m2)),           \
  [MMM_SETUP_KEY_SC_DRAG_CDA] = MMM_SETUP_NUMBER (                                                 \
      "drag_cda_m2", SC_AERO, MMM_SETUP_SC (drag_cda_m2), .range = MMM_SETUP_RANGE_NON_NEGATIVE),  \
  [MMM_SETUP_KEY_SC_CP_X]                                                                          \
      = MMM_SETUP_NUMBER ("centre_of_pressure_x_m", SC_AERO, MMM_SETUP_SC (cp_x_m)),               \
  [MMM_SETUP_KEY_SC_CP_Y]                                                                          \
      = MMM_SETUP_NUMBER ("centre_of_pressure_y_m", SC_AERO, MMM_SETUP_SC (cp_y_m)),               \
  [MMM_SETUP_KEY_SC_DRIVE] = MMM_SETUP_MAP ("drivetrain", VEHICLE, SC_DRIVE),                      \
  [MMM_SETUP_KEY_SC_REAR_DRIVEN]                                                                   \
      = MMM_SETUP_SC_BOOL ("rear_wheel_driven", SC_DRIVE, rear_wheel_driven)
