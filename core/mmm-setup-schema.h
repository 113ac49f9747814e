/* The setup file's schema, shared by its reader, writer and validator (private
 * to core/; the public API is mmm-setup-yaml.h).
 *
 * One table describes every key: where it sits in the file, its type, the
 * MmmSetup field it fills, the unit conversion and the valid range. The table
 * order is the order the writer uses, so a key's place in the file is decided
 * in one spot. Sections are keys too (kind MAP) that open a nested mapping. */
#pragma once

#include <stdbool.h>
#include <stddef.h>

#include "mmm-error.h"
#include "mmm-setup.h"
#include "mmm-setup-sidecar-schema.h"

typedef enum
{
  MMM_SETUP_SECTION_ROOT = 0,
  MMM_SETUP_SECTION_VEHICLE,
  MMM_SETUP_SECTION_MASS,
  MMM_SETUP_SECTION_GEOMETRY,
  MMM_SETUP_SECTION_SUSPENSION,
  MMM_SETUP_SECTION_SPRINGS,
  MMM_SETUP_SECTION_SPRINGS_FRONT,
  MMM_SETUP_SECTION_SPRINGS_REAR,
  MMM_SETUP_SECTION_STEERING,
  MMM_SETUP_SECTION_ALIGNMENT,
  MMM_SETUP_SECTION_CAMBER,
  MMM_SETUP_SECTION_AERO,
  MMM_SETUP_SECTION_DRIVE,
  MMM_SETUP_SECTION_TYRES,
  MMM_SETUP_SECTION_TYRE_FRONT,
  MMM_SETUP_SECTION_TYRE_REAR,
  MMM_SETUP_SIDECAR_SECTIONS,
  MMM_SETUP_SECTION_SIMULATION,
  MMM_SETUP_SECTION_DELTA,
  MMM_SETUP_SECTION_BETA,
  MMM_SETUP_SECTION_COUNT
} MmmSetupSection;

/* Every key, in file order. The tyre keys come twice (front, rear). */
typedef enum
{
  MMM_SETUP_KEY_VERSION = 0,
  MMM_SETUP_KEY_NAME,
  MMM_SETUP_KEY_NOTES,
  MMM_SETUP_KEY_VEHICLE,
  MMM_SETUP_KEY_VEHICLE_TYPE,
  MMM_SETUP_KEY_MASS,
  MMM_SETUP_KEY_MASS_KG,
  MMM_SETUP_KEY_FRONT_WEIGHT_FRACTION,
  MMM_SETUP_KEY_CG_HEIGHT,
  MMM_SETUP_KEY_YAW_INERTIA,
  MMM_SETUP_KEY_GEOMETRY,
  MMM_SETUP_KEY_WHEELBASE,
  MMM_SETUP_KEY_TRACK_FRONT,
  MMM_SETUP_KEY_TRACK_REAR,
  MMM_SETUP_KEY_SUSPENSION,
  MMM_SETUP_KEY_UNSPRUNG_MASS_FRONT,
  MMM_SETUP_KEY_UNSPRUNG_MASS_REAR,
  MMM_SETUP_KEY_UNSPRUNG_CG_HEIGHT_FRONT,
  MMM_SETUP_KEY_UNSPRUNG_CG_HEIGHT_REAR,
  MMM_SETUP_KEY_ROLL_CENTRE_FRONT,
  MMM_SETUP_KEY_ROLL_CENTRE_REAR,
  MMM_SETUP_KEY_ROLL_STIFFNESS_FRONT,
  MMM_SETUP_KEY_ROLL_STIFFNESS_REAR,
  MMM_SETUP_KEY_ROLL_STIFFNESS_FROM,
  MMM_SETUP_KEY_SPRINGS,
#define MMM_SETUP_SPRING_KEYS(AXLE)                                                                \
  MMM_SETUP_KEY_SPRINGS_##AXLE, MMM_SETUP_KEY_SPRINGS_##AXLE##_RATE,                               \
      MMM_SETUP_KEY_SPRINGS_##AXLE##_MOTION_RATIO, MMM_SETUP_KEY_SPRINGS_##AXLE##_ARB_RATE,        \
      MMM_SETUP_KEY_SPRINGS_##AXLE##_ARB_DIAMETER, MMM_SETUP_KEY_SPRINGS_##AXLE##_ARB_INNER,       \
      MMM_SETUP_KEY_SPRINGS_##AXLE##_ARB_LENGTH, MMM_SETUP_KEY_SPRINGS_##AXLE##_ARB_SHEAR,         \
      MMM_SETUP_KEY_SPRINGS_##AXLE##_ARB_ARM, MMM_SETUP_KEY_SPRINGS_##AXLE##_ARB_MOTION_RATIO,     \
      MMM_SETUP_KEY_SPRINGS_##AXLE##_TYRE_RATE
  MMM_SETUP_SPRING_KEYS (FRONT),
  MMM_SETUP_SPRING_KEYS (REAR),
#undef MMM_SETUP_SPRING_KEYS
  MMM_SETUP_KEY_STEERING,
  MMM_SETUP_KEY_STEERING_MODE,
  MMM_SETUP_KEY_STEER_LEFT_C1,
  MMM_SETUP_KEY_STEER_LEFT_C2,
  MMM_SETUP_KEY_STEER_RIGHT_C1,
  MMM_SETUP_KEY_STEER_RIGHT_C2,
  MMM_SETUP_KEY_STEERING_RATIO,
  MMM_SETUP_KEY_ACKERMANN_FACTOR,
  MMM_SETUP_KEY_ALIGNMENT,
  MMM_SETUP_KEY_TOE_FRONT,
  MMM_SETUP_KEY_TOE_REAR,
  MMM_SETUP_KEY_CAMBER_FRONT,
  MMM_SETUP_KEY_CAMBER_REAR,
  MMM_SETUP_KEY_CAMBER_KINEMATICS,
  MMM_SETUP_KEY_ROLL_CAMBER_FRONT_C1,
  MMM_SETUP_KEY_ROLL_CAMBER_FRONT_C2,
  MMM_SETUP_KEY_ROLL_CAMBER_REAR_C1,
  MMM_SETUP_KEY_ROLL_CAMBER_REAR_C2,
  MMM_SETUP_KEY_KPI_FRONT,
  MMM_SETUP_KEY_KPI_FRONT_C1,
  MMM_SETUP_KEY_KPI_FRONT_C2,
  MMM_SETUP_KEY_CASTER_FRONT,
  MMM_SETUP_KEY_CASTER_FRONT_C1,
  MMM_SETUP_KEY_AERO,
  MMM_SETUP_KEY_AIR_DENSITY,
  MMM_SETUP_KEY_DOWNFORCE_CLA,
  MMM_SETUP_KEY_AERO_BALANCE_FRONT,
  MMM_SETUP_KEY_DRAG_CDA,
  MMM_SETUP_KEY_DRIVE,
  MMM_SETUP_KEY_REAR_AXLE_DRIVEN,
  MMM_SETUP_KEY_TYRES,
#define MMM_SETUP_TYRE_KEYS(AXLE)                                                                  \
  MMM_SETUP_KEY_TYRE_##AXLE, MMM_SETUP_KEY_TYRE_##AXLE##_MODEL,                                    \
      MMM_SETUP_KEY_TYRE_##AXLE##_TIR_FILE, MMM_SETUP_KEY_TYRE_##AXLE##_PRESSURE,                  \
      MMM_SETUP_KEY_TYRE_##AXLE##_FRICTION_SCALE, MMM_SETUP_KEY_TYRE_##AXLE##_MIRROR,              \
      MMM_SETUP_KEY_TYRE_##AXLE##_CORNERING_STIFFNESS,                                             \
      MMM_SETUP_KEY_TYRE_##AXLE##_CAMBER_STIFFNESS, MMM_SETUP_KEY_TYRE_##AXLE##_SLIP_STIFFNESS,    \
      MMM_SETUP_KEY_TYRE_##AXLE##_ROLLING_RESISTANCE
  MMM_SETUP_TYRE_KEYS (FRONT),
  MMM_SETUP_TYRE_KEYS (REAR),
#undef MMM_SETUP_TYRE_KEYS
  MMM_SETUP_SIDECAR_KEYS,
  MMM_SETUP_KEY_SIMULATION,
  MMM_SETUP_KEY_SPEED,
  MMM_SETUP_KEY_DELTA,
  MMM_SETUP_KEY_DELTA_MIN,
  MMM_SETUP_KEY_DELTA_STEP,
  MMM_SETUP_KEY_DELTA_MAX,
  MMM_SETUP_KEY_BETA,
  MMM_SETUP_KEY_BETA_MIN,
  MMM_SETUP_KEY_BETA_STEP,
  MMM_SETUP_KEY_BETA_MAX,
  MMM_SETUP_KEY_RELAXATION,
  MMM_SETUP_KEY_TOLERANCE,
  MMM_SETUP_KEY_MAX_ITERATIONS,
  MMM_SETUP_KEY_TYRE_LIMITS,
  MMM_SETUP_KEY_COUNT
} MmmSetupKey;

/* Offset between a tyre key of the rear axle and the same key of the front. */
#define MMM_SETUP_TYRE_KEY_STRIDE (MMM_SETUP_KEY_TYRE_REAR - MMM_SETUP_KEY_TYRE_FRONT)

typedef enum
{
  MMM_SETUP_KIND_MAP = 0, /* a section: a nested mapping */
  MMM_SETUP_KIND_NUMBER,  /* double */
  MMM_SETUP_KIND_INTEGER, /* int */
  MMM_SETUP_KIND_BOOL,    /* bool */
  MMM_SETUP_KIND_STRING,  /* char[size], one line */
  MMM_SETUP_KIND_TEXT,    /* char *, owned, free text (notes) */
  MMM_SETUP_KIND_ENUM,    /* an enum stored as int, by name */
  MMM_SETUP_KIND_VERSION, /* the format version, not stored */
} MmmSetupKind;

/* File unit -> SI conversion. */
typedef enum
{
  MMM_SETUP_UNIT_NONE = 0,
  MMM_SETUP_UNIT_DEG,        /* deg in the file, rad inside */
  MMM_SETUP_UNIT_KPH,        /* km/h in the file, m/s inside */
  MMM_SETUP_UNIT_KPA,        /* kPa in the file, Pa inside */
  MMM_SETUP_UNIT_NM_PER_DEG, /* N·m/deg in the file, N·m/rad inside */
  MMM_SETUP_UNIT_N_PER_MM,   /* N/mm in the file, N/m inside */
  MMM_SETUP_UNIT_MM,         /* mm in the file, m inside */
  MMM_SETUP_UNIT_GPA,        /* GPa in the file, Pa inside */
} MmmSetupUnit;

/* Valid values, checked in file units. */
typedef enum
{
  MMM_SETUP_RANGE_FINITE = 0, /* any finite number */
  MMM_SETUP_RANGE_POSITIVE,   /* > 0 */
  MMM_SETUP_RANGE_NON_NEGATIVE,
  MMM_SETUP_RANGE_OPEN_UNIT,  /* 0 < x < 1 */
  MMM_SETUP_RANGE_UNIT,       /* 0 <= x <= 1 */
  MMM_SETUP_RANGE_RELAXATION, /* 0 < x <= 1 */
  MMM_SETUP_RANGE_ANGLE,      /* -90 < x < 90 (deg) */
  MMM_SETUP_RANGE_ITERATIONS, /* 1 <= n <= 1 000 000 */
} MmmSetupRange;

typedef struct
{
  const char *name;
  int value;
} MmmSetupEnumName;

typedef struct
{
  const char *name;       /* key in the file */
  MmmSetupSection parent; /* section holding it */
  MmmSetupKind kind;
  MmmSetupSection opens; /* MAP: the section it opens */
  size_t offset;         /* field in MmmSetup (not MAP, VERSION) */
  size_t size;           /* STRING: buffer size */
  MmmSetupUnit unit;
  MmmSetupRange range;
  const MmmSetupEnumName *names; /* ENUM: canonical names first, { NULL, 0 }-terminated */
  bool required;                 /* must be in the file (MF6.1/linear tyre keys: see reader) */
  bool flow;                     /* MAP: written as a one-line {k: v, ...} mapping */
} MmmSetupKeyInfo;

/* Where each key was found while reading, for messages about ranges. */
typedef struct
{
  const char *file;                /* file name for messages, may be NULL */
  int line[MMM_SETUP_KEY_COUNT];   /* 1-based line of the key's value, 0 if absent */
  int column[MMM_SETUP_KEY_COUNT]; /* 1-based column of the value */
} MmmSetupMarks;

const MmmSetupKeyInfo *mmm_setup_key_info (MmmSetupKey key);

/* "vehicle.mass.mass_kg" into buf (always NUL-terminated). */
char *mmm_setup_key_path (MmmSetupKey key, char *buf, size_t size);

/* The key named name directly in section, or MMM_SETUP_KEY_COUNT. */
MmmSetupKey mmm_setup_key_find (MmmSetupSection section, const char *name);

/* The key that opens section (MMM_SETUP_KEY_COUNT for the root). */
MmmSetupKey mmm_setup_section_key (MmmSetupSection section);

/* The closest key name in section to name (edit distance), or NULL when none
 * is close; *elsewhere is set to a key of that exact name in another section,
 * or MMM_SETUP_KEY_COUNT. */
const char *mmm_setup_key_suggest (MmmSetupSection section, const char *name,
                                   MmmSetupKey *elsewhere);

/* Access to a key's field in a setup. */
double *mmm_setup_key_number (MmmSetup *setup, MmmSetupKey key);
const double *mmm_setup_key_number_const (const MmmSetup *setup, MmmSetupKey key);
int *mmm_setup_key_int (MmmSetup *setup, MmmSetupKey key);
const int *mmm_setup_key_int_const (const MmmSetup *setup, MmmSetupKey key);

/* Unit conversion: the reader applies mmm_setup_unit_to_si to the number it
 * parsed, the writer searches the decimal whose conversion gives the stored
 * double back (mmm_setup_format_number), so both must use these. */
double mmm_setup_unit_to_si (MmmSetupUnit unit, double file_value);
double mmm_setup_unit_from_si (MmmSetupUnit unit, double si_value);
const char *mmm_setup_unit_name (MmmSetupUnit unit);

/* Parses a YAML plain scalar as a decimal number in the C locale ("-1.5e3");
 * false if it is not one. .inf and .nan are not accepted. */
bool mmm_setup_parse_number (const char *text, double *value);
bool mmm_setup_parse_integer (const char *text, long *value);

/* The shortest decimal d (C locale) with to_si(strtod(d)) == si_value. buf
 * needs 32 bytes. si_value must be finite. */
void mmm_setup_format_number (double si_value, MmmSetupUnit unit, char *buf, size_t size);

/* Whether key matters for this setup (a linear tyre's stiffness does not for an
 * MF6.1 tyre, the ratio/Ackermann pair not in quadratic steering). The writer
 * leaves out a key that does not matter and holds its default. */
bool mmm_setup_key_is_used (const MmmSetup *setup, MmmSetupKey key);

/* Whether the key's value equals what the reader fills in when it is absent
 * (defaults: a setup from mmm_setup_init). */
bool mmm_setup_key_is_default (const MmmSetup *setup, const MmmSetup *defaults, MmmSetupKey key);

/* The name of the enum value stored in key, NULL if it is not a valid one. */
const char *mmm_setup_enum_name (const MmmSetup *setup, MmmSetupKey key);

/* Parses the YAML text into *setup (holding mmm_setup_init's values) and
 * records where each key was in *marks (zeroed by the caller); checks the
 * syntax, the keys and the types, not the ranges. Runs in the C locale
 * (mmm_setup_with_c_locale). */
MmmStatus mmm_setup_read_yaml (const char *text, size_t length, const char *name, MmmSetup *setup,
                               MmmSetupMarks *marks, MmmError *error);

/* mmm_setup_validate, with the key marks of the file it was read from (NULL
 * for none). */
MmmStatus mmm_setup_validate_marked (const MmmSetup *setup, const MmmSetupMarks *marks,
                                     MmmError *error);

/* Runs fn with the C locale for numbers in this thread (strtod, snprintf),
 * so files read and write "0.47" whatever LC_NUMERIC the GUI set. */
MmmStatus mmm_setup_with_c_locale (MmmStatus (*fn) (void *data), void *data, MmmError *error);

/* The vehicle type a key belongs to (mmm-setup-sidecar.c): the car's sections
 * are read, checked and written for cars only, the sidecar's for sidecars. */
bool mmm_setup_key_applies (MmmSetupKey key, MmmVehicleType type);

/* Whether a sidecar key matters for this setup (a linear tyre's stiffness on
 * an MF6.1 tyre does not, nor the corner weights when the CG is given): 1 or
 * 0, -1 when key is not one whose use depends on others. */
int mmm_setup_sidecar_key_used (const MmmSetup *setup, MmmSetupKey key);

/* After reading a sidecar: the keys each mass input and tyre model needs, and
 * the defaults that depend on other keys (the passenger's turn positions are
 * the rest position unless given). Errors carry the marks' file and line. */
MmmStatus mmm_setup_sidecar_complete (MmmSetup *setup, const MmmSetupMarks *marks, MmmError *error);

/* The sidecar's consistency (MODEL.md §10: wheels not in a line, the CG
 * inside the wheel triangle, the passenger within the vehicle, tyres read),
 * each error at the line of its key when marks is not NULL. */
MmmStatus mmm_setup_sidecar_validate (const MmmSetup *setup, const MmmSetupMarks *marks,
                                      MmmError *error);
