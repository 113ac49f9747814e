/* The sidecar's part of the setup file's schema (MODEL.md §10, format in
 * docs/setup-format.md), private to core/: its sections and keys, spliced
 * into the MmmSetupSection and MmmSetupKey enums of mmm-setup-schema.h, and
 * the checks that depend on the vehicle type.
 *
 * The sidecar's sections sit under `vehicle:` beside the car's, with names of
 * their own (wheels, masses, chassis, aerodynamics, drivetrain), so that a key
 * is found by its section and name alone whatever the vehicle type. */
#pragma once

/* Sections, in file order. */
#define MMM_SETUP_SIDECAR_SECTIONS                                                                 \
  MMM_SETUP_SECTION_SC_WHEELS, MMM_SETUP_SECTION_SC_WHEEL_FRONT, MMM_SETUP_SECTION_SC_TYRE_FRONT,  \
      MMM_SETUP_SECTION_SC_WHEEL_REAR, MMM_SETUP_SECTION_SC_TYRE_REAR,                             \
      MMM_SETUP_SECTION_SC_WHEEL_SIDE, MMM_SETUP_SECTION_SC_TYRE_SIDE,                             \
      MMM_SETUP_SECTION_SC_MASSES, MMM_SETUP_SECTION_SC_CORNER_WEIGHTS,                            \
      MMM_SETUP_SECTION_SC_PASSENGER, MMM_SETUP_SECTION_SC_PASSENGER_REST,                         \
      MMM_SETUP_SECTION_SC_PASSENGER_LEFT, MMM_SETUP_SECTION_SC_PASSENGER_RIGHT,                   \
      MMM_SETUP_SECTION_SC_CHASSIS, MMM_SETUP_SECTION_SC_AERO, MMM_SETUP_SECTION_SC_DRIVE

/* One wheel's keys; the rear's and the side's follow the front's at
 * MMM_SETUP_SC_WHEEL_KEY_STRIDE. */
#define MMM_SETUP_SC_WHEEL_KEYS(W)                                                                 \
  MMM_SETUP_KEY_SC_WHEEL_##W, MMM_SETUP_KEY_SC_##W##_X, MMM_SETUP_KEY_SC_##W##_Y,                  \
      MMM_SETUP_KEY_SC_##W##_TOE, MMM_SETUP_KEY_SC_##W##_CAMBER,                                   \
      MMM_SETUP_KEY_SC_##W##_ROLL_CAMBER_C1, MMM_SETUP_KEY_SC_##W##_ROLL_CAMBER_C2,                \
      MMM_SETUP_KEY_SC_TYRE_##W, MMM_SETUP_KEY_SC_TYRE_##W##_MODEL,                                \
      MMM_SETUP_KEY_SC_TYRE_##W##_TIR_FILE, MMM_SETUP_KEY_SC_TYRE_##W##_PRESSURE,                  \
      MMM_SETUP_KEY_SC_TYRE_##W##_FRICTION_SCALE, MMM_SETUP_KEY_SC_TYRE_##W##_MIRROR,              \
      MMM_SETUP_KEY_SC_TYRE_##W##_CORNERING_STIFFNESS,                                             \
      MMM_SETUP_KEY_SC_TYRE_##W##_CAMBER_STIFFNESS, MMM_SETUP_KEY_SC_TYRE_##W##_SLIP_STIFFNESS,    \
      MMM_SETUP_KEY_SC_TYRE_##W##_ROLLING_RESISTANCE

/* Keys, in file order. */
#define MMM_SETUP_SIDECAR_KEYS                                                                     \
  MMM_SETUP_KEY_SC_WHEELS, MMM_SETUP_SC_WHEEL_KEYS (FRONT), MMM_SETUP_SC_WHEEL_KEYS (REAR),        \
      MMM_SETUP_SC_WHEEL_KEYS (SIDE), MMM_SETUP_KEY_SC_MASSES, MMM_SETUP_KEY_SC_MASS_INPUT,        \
      MMM_SETUP_KEY_SC_VEHICLE_MASS, MMM_SETUP_KEY_SC_VEHICLE_CG_X, MMM_SETUP_KEY_SC_VEHICLE_CG_Y, \
      MMM_SETUP_KEY_SC_VEHICLE_CG_HEIGHT, MMM_SETUP_KEY_SC_YAW_INERTIA,                            \
      MMM_SETUP_KEY_SC_CORNER_WEIGHTS, MMM_SETUP_KEY_SC_CORNER_FRONT,                              \
      MMM_SETUP_KEY_SC_CORNER_REAR, MMM_SETUP_KEY_SC_CORNER_SIDE, MMM_SETUP_KEY_SC_CREW_ON_BOARD,  \
      MMM_SETUP_KEY_SC_DRIVER_MASS, MMM_SETUP_KEY_SC_DRIVER_X, MMM_SETUP_KEY_SC_DRIVER_Y,          \
      MMM_SETUP_KEY_SC_PASSENGER, MMM_SETUP_KEY_SC_PASSENGER_MASS, MMM_SETUP_KEY_SC_PASSENGER_X,   \
      MMM_SETUP_KEY_SC_PASSENGER_REST, MMM_SETUP_KEY_SC_PASSENGER_REST_Y,                          \
      MMM_SETUP_KEY_SC_PASSENGER_REST_Z, MMM_SETUP_KEY_SC_PASSENGER_LEFT,                          \
      MMM_SETUP_KEY_SC_PASSENGER_LEFT_Y, MMM_SETUP_KEY_SC_PASSENGER_LEFT_Z,                        \
      MMM_SETUP_KEY_SC_PASSENGER_RIGHT, MMM_SETUP_KEY_SC_PASSENGER_RIGHT_Y,                        \
      MMM_SETUP_KEY_SC_PASSENGER_RIGHT_Z, MMM_SETUP_KEY_SC_PASSENGER_SHIFT,                        \
      MMM_SETUP_KEY_SC_PASSENGER_FIXED, MMM_SETUP_KEY_SC_CHASSIS,                                  \
      MMM_SETUP_KEY_SC_HANDLEBAR_RATIO, MMM_SETUP_KEY_SC_ROLL_GRADIENT, MMM_SETUP_KEY_SC_AERO,     \
      MMM_SETUP_KEY_SC_AIR_DENSITY, MMM_SETUP_KEY_SC_DOWNFORCE_CLA, MMM_SETUP_KEY_SC_DRAG_CDA,     \
      MMM_SETUP_KEY_SC_CP_X, MMM_SETUP_KEY_SC_CP_Y, MMM_SETUP_KEY_SC_DRIVE,                        \
      MMM_SETUP_KEY_SC_REAR_DRIVEN

#define MMM_SETUP_SC_WHEEL_KEY_STRIDE (MMM_SETUP_KEY_SC_WHEEL_REAR - MMM_SETUP_KEY_SC_WHEEL_FRONT)
