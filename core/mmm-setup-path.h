/* Setting and reading one numeric setup value by its key path in the setup
 * file ("vehicle.suspension.roll_stiffness_front_nm_per_deg",
 * "simulation.speed_kph") or by a derived parameter ("derived.*", several
 * values at once, e.g. the front roll stiffness share at a constant total).
 *
 * Values are in the file's units (the unit in the key's name): a value set
 * here is converted by the same schema function as the YAML reader uses, so
 * setting x gives bit for bit the setup a file with x would give. Studies
 * (mmm-study.h) vary setups through these functions. */
#pragma once

#include <stdbool.h>
#include <stddef.h>

#include "mmm-error.h"
#include "mmm-setup.h"

/* A derived parameter: what it sets, in which unit, on which vehicles. */
typedef struct
{
  const char *path;  /* "derived.roll_stiffness_front_share_pct" */
  const char *unit;  /* "%", "deg", "kPa", "-", ... */
  const char *about; /* one line for docs and --help */
  bool car, sidecar; /* applies to */
} MmmSetupDerivedInfo;

/* The derived parameters, NULL-terminated (a static table). */
const MmmSetupDerivedInfo *mmm_setup_derived_list (void);

/* Sets the value at path to value (file units) in *setup. The number is
 * stored as the reader would store it; a derived parameter sets all its
 * targets (see docs/study-format.md). Ranges are not checked here (validate
 * the setup afterwards: mmm_setup_validate). Errors (error may be NULL):
 * MMM_ERROR_UNKNOWN_KEY for a path that names no numeric value, with the
 * closest valid name suggested in the message; MMM_ERROR_UNSUPPORTED for a
 * key of the other vehicle type; MMM_ERROR_RANGE for a value a derived
 * parameter cannot reach (a 0 total roll stiffness to share). error->field is
 * path. */
MmmStatus mmm_setup_set_by_path (MmmSetup *setup, const char *path, double value_in_file_units,
                                 MmmError *error);

/* Reads the value at path in file units into *value. Same errors. */
MmmStatus mmm_setup_get_by_path (const MmmSetup *setup, const char *path, double *value,
                                 MmmError *error);

/* The unit of path's value as its name gives it (" deg", " km/h", "%", ""),
 * "" when path is unknown. */
const char *mmm_setup_path_unit (const char *path);
