/* The parts of reading, checking and writing setups that depend on the
 * vehicle type: which sections belong to the car and which to the sidecar
 * (MODEL.md §10), the sidecar's conditional keys, and its consistency checks
 * with the line of the key concerned. */
#include "mmm-setup-schema.h"
#include "mmm-setup-yaml.h"
#include "mmm-sidecar-model.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

/* 1 car, 2 sidecar, 0 both. */
static int
mmm_setup_section_owner (MmmSetupSection section)
{
  switch (section)
    {
    case MMM_SETUP_SECTION_MASS:
    case MMM_SETUP_SECTION_GEOMETRY:
    case MMM_SETUP_SECTION_SUSPENSION:
    case MMM_SETUP_SECTION_STEERING:
    case MMM_SETUP_SECTION_ALIGNMENT:
    case MMM_SETUP_SECTION_CAMBER:
    case MMM_SETUP_SECTION_AERO:
    case MMM_SETUP_SECTION_DRIVE:
    case MMM_SETUP_SECTION_TYRES:
    case MMM_SETUP_SECTION_TYRE_FRONT:
    case MMM_SETUP_SECTION_TYRE_REAR: return 1;
    default:
      return section >= MMM_SETUP_SECTION_SC_WHEELS && section <= MMM_SETUP_SECTION_SC_DRIVE ? 2
                                                                                             : 0;
    }
}

static int
mmm_setup_key_owner (MmmSetupKey key)
{
  const MmmSetupKeyInfo *info = mmm_setup_key_info (key);
  if (info->kind == MMM_SETUP_KIND_MAP && mmm_setup_section_owner (info->opens) != 0)
    return mmm_setup_section_owner (info->opens);
  for (MmmSetupSection s = info->parent; s != MMM_SETUP_SECTION_ROOT;)
    {
      int owner = mmm_setup_section_owner (s);
      if (owner != 0)
        return owner;
      MmmSetupKey opener = mmm_setup_section_key (s);
      if (opener == MMM_SETUP_KEY_COUNT)
        break;
      s = mmm_setup_key_info (opener)->parent;
    }
  return 0;
}

bool
mmm_setup_key_applies (MmmSetupKey key, MmmVehicleType type)
{
  int owner = mmm_setup_key_owner (key);
  return owner == 0 || owner == (type == MMM_VEHICLE_SIDECAR ? 2 : 1);
}

static const MmmSidecarWheel *
mmm_setup_sidecar_wheel (const MmmSetup *setup, int wheel)
{
  const MmmSidecarParams *p = &setup->sidecar;
  return wheel == 0 ? &p->front : wheel == 1 ? &p->rear : &p->side;
}

int
mmm_setup_sidecar_key_used (const MmmSetup *setup, MmmSetupKey key)
{
  const MmmSidecarParams *p = &setup->sidecar;
  if (key >= MMM_SETUP_KEY_SC_WHEEL_FRONT && key <= MMM_SETUP_KEY_SC_TYRE_SIDE_ROLLING_RESISTANCE)
    {
      int wheel = (key - MMM_SETUP_KEY_SC_WHEEL_FRONT) / MMM_SETUP_SC_WHEEL_KEY_STRIDE;
      MmmSetupKey front_key = (MmmSetupKey)(key - wheel * MMM_SETUP_SC_WHEEL_KEY_STRIDE);
      bool mf61 = mmm_setup_sidecar_wheel (setup, wheel)->tyre.model == MMM_TYRE_MODEL_MF61;
      switch (front_key)
        {
        case MMM_SETUP_KEY_SC_TYRE_FRONT_TIR_FILE:
        case MMM_SETUP_KEY_SC_TYRE_FRONT_PRESSURE:
        case MMM_SETUP_KEY_SC_TYRE_FRONT_FRICTION_SCALE:
        case MMM_SETUP_KEY_SC_TYRE_FRONT_MIRROR: return mf61;
        case MMM_SETUP_KEY_SC_TYRE_FRONT_CORNERING_STIFFNESS:
        case MMM_SETUP_KEY_SC_TYRE_FRONT_CAMBER_STIFFNESS:
        case MMM_SETUP_KEY_SC_TYRE_FRONT_SLIP_STIFFNESS:
        case MMM_SETUP_KEY_SC_TYRE_FRONT_ROLLING_RESISTANCE: return !mf61;
        default: return -1;
        }
    }
  bool corner = p->mass_input == MMM_SIDECAR_MASS_CORNER_WEIGHTS;
  switch (key)
    {
    case MMM_SETUP_KEY_SC_VEHICLE_MASS:
    case MMM_SETUP_KEY_SC_VEHICLE_CG_X:
    case MMM_SETUP_KEY_SC_VEHICLE_CG_Y: return !corner;
    case MMM_SETUP_KEY_SC_CORNER_WEIGHTS:
    case MMM_SETUP_KEY_SC_CORNER_FRONT:
    case MMM_SETUP_KEY_SC_CORNER_REAR:
    case MMM_SETUP_KEY_SC_CORNER_SIDE:
    case MMM_SETUP_KEY_SC_CREW_ON_BOARD: return corner;
    case MMM_SETUP_KEY_SC_DRIVER_MASS:
    case MMM_SETUP_KEY_SC_DRIVER_X:
    case MMM_SETUP_KEY_SC_DRIVER_Y: return corner && !p->corner_crew_on_board;
    case MMM_SETUP_KEY_SC_PASSENGER_SHIFT: return !p->passenger_fixed;
    default: return -1;
    }
}

static MmmStatus mmm_setup_sidecar_fail (const MmmSetupMarks *marks, MmmError *error,
                                         MmmStatus status, MmmSetupKey key, const char *format, ...)
    __attribute__ ((format (printf, 5, 6)));

/* An error about key, at its line (or its nearest given section's) when marks
 * is not NULL. */
static MmmStatus
mmm_setup_sidecar_fail (const MmmSetupMarks *marks, MmmError *error, MmmStatus status,
                        MmmSetupKey key, const char *format, ...)
{
  char message[MMM_ERROR_MESSAGE_MAX], path[MMM_ERROR_FIELD_MAX];
  va_list args;
  va_start (args, format);
  vsnprintf (message, sizeof message, format, args);
  va_end (args);
  mmm_setup_key_path (key, path, sizeof path);
  int line = 0, column = 0;
  const char *file = NULL;
  if (marks != NULL)
    {
      file = marks->file;
      for (MmmSetupKey k = key; k != MMM_SETUP_KEY_COUNT && line == 0;
           k = mmm_setup_section_key (mmm_setup_key_info (k)->parent))
        {
          line = marks->line[k];
          column = marks->column[k];
        }
    }
  return mmm_error_set (error, status, file, line, column, path, "%s", message);
}

static bool
mmm_setup_given (const MmmSetupMarks *marks, MmmSetupKey key)
{
  return marks->line[key] != 0;
}

/* A section of the other vehicle type is a mistake worth naming, not an
 * unknown key: the user mixed the two formats. */
static MmmStatus
mmm_setup_sidecar_check_owner (const MmmSetup *setup, const MmmSetupMarks *marks, MmmError *error)
{
  for (int k = 0; k < MMM_SETUP_KEY_COUNT; k++)
    {
      MmmSetupKey key = (MmmSetupKey)k;
      if (!mmm_setup_given (marks, key) || mmm_setup_key_applies (key, setup->vehicle_type))
        continue;
      const char *name = mmm_setup_key_info (key)->name;
      if (setup->vehicle_type == MMM_VEHICLE_SIDECAR)
        return mmm_setup_sidecar_fail (
            marks, error, MMM_ERROR_UNKNOWN_KEY, key,
            "'%s' belongs to car setups; a sidecar (vehicle type 'sidecar') is described by "
            "wheels, masses, chassis, aerodynamics and drivetrain (docs/setup-format.md)",
            name);
      return mmm_setup_sidecar_fail (
          marks, error, MMM_ERROR_UNKNOWN_KEY, key,
          "'%s' belongs to sidecar setups: set 'type: sidecar' under vehicle, or describe the "
          "car with mass, geometry, suspension, ... (docs/setup-format.md)",
          name);
    }
  return MMM_OK;
}

static MmmStatus
mmm_setup_sidecar_require (const MmmSetupMarks *marks, MmmError *error, MmmSetupKey key,
                           const char *why)
{
  if (mmm_setup_given (marks, key))
    return MMM_OK;
  const MmmSetupKeyInfo *info = mmm_setup_key_info (key);
  char parent[MMM_ERROR_FIELD_MAX];
  mmm_setup_key_path (mmm_setup_section_key (info->parent), parent, sizeof parent);
  return mmm_setup_sidecar_fail (marks, error, MMM_ERROR_MISSING, key,
                                 "required key '%s' is missing from %s%s", info->name, parent, why);
}

MmmStatus
mmm_setup_sidecar_complete (MmmSetup *setup, const MmmSetupMarks *marks, MmmError *error)
{
  MmmStatus status = mmm_setup_sidecar_check_owner (setup, marks, error);
  if (status != MMM_OK || setup->vehicle_type != MMM_VEHICLE_SIDECAR)
    return status;
  MmmSidecarParams *p = &setup->sidecar;
  /* A missing section is the generic required-key check's to report. */
  if (!mmm_setup_given (marks, MMM_SETUP_KEY_SC_MASSES))
    ;
  else if (p->mass_input == MMM_SIDECAR_MASS_CG)
    {
      const char *why = " (with input: cg, the vehicle's mass and CG are given directly)";
      MmmSetupKey keys[] = { MMM_SETUP_KEY_SC_VEHICLE_MASS, MMM_SETUP_KEY_SC_VEHICLE_CG_X,
                             MMM_SETUP_KEY_SC_VEHICLE_CG_Y };
      for (size_t i = 0; i < sizeof keys / sizeof keys[0] && status == MMM_OK; i++)
        status = mmm_setup_sidecar_require (marks, error, keys[i], why);
    }
  else
    {
      status = mmm_setup_sidecar_require (marks, error, MMM_SETUP_KEY_SC_CORNER_WEIGHTS,
                                          " (input: corner_weights)");
      if (status == MMM_OK && !p->corner_crew_on_board)
        {
          const char *why = " (weighed without the crew: the driver is added)";
          MmmSetupKey keys[] = { MMM_SETUP_KEY_SC_DRIVER_MASS, MMM_SETUP_KEY_SC_DRIVER_X,
                                 MMM_SETUP_KEY_SC_DRIVER_Y };
          for (size_t i = 0; i < sizeof keys / sizeof keys[0] && status == MMM_OK; i++)
            status = mmm_setup_sidecar_require (marks, error, keys[i], why);
        }
    }
  for (int w = 0; w < MMM_SIDECAR_N_WHEELS && status == MMM_OK; w++)
    {
      if (!mmm_setup_given (marks, (MmmSetupKey)(MMM_SETUP_KEY_SC_TYRE_FRONT
                                                 + w * MMM_SETUP_SC_WHEEL_KEY_STRIDE)))
        continue;
      bool mf61 = mmm_setup_sidecar_wheel (setup, w)->tyre.model == MMM_TYRE_MODEL_MF61;
      MmmSetupKey needed = mf61 ? MMM_SETUP_KEY_SC_TYRE_FRONT_TIR_FILE
                                : MMM_SETUP_KEY_SC_TYRE_FRONT_CORNERING_STIFFNESS;
      needed = (MmmSetupKey)(needed + w * MMM_SETUP_SC_WHEEL_KEY_STRIDE);
      status = mmm_setup_sidecar_require (marks, error, needed,
                                          mf61 ? " (an mf61 tyre is read from a .tir file)"
                                               : " (a linear tyre needs its cornering stiffness)");
    }
  if (status != MMM_OK)
    return status;
  /* A passenger who does not move to one side stays at rest on it. */
  if (!mmm_setup_given (marks, MMM_SETUP_KEY_SC_PASSENGER_LEFT))
    {
      p->passenger_left_y_m = p->passenger_rest_y_m;
      p->passenger_left_z_m = p->passenger_rest_z_m;
    }
  if (!mmm_setup_given (marks, MMM_SETUP_KEY_SC_PASSENGER_RIGHT))
    {
      p->passenger_right_y_m = p->passenger_rest_y_m;
      p->passenger_right_z_m = p->passenger_rest_z_m;
    }
  return MMM_OK;
}

/* The key whose dotted path is path (the sidecar model names its fields so). */
static MmmSetupKey
mmm_setup_sidecar_key_of_path (const char *path)
{
  char buf[MMM_ERROR_FIELD_MAX];
  for (int k = 0; k < MMM_SETUP_KEY_COUNT; k++)
    if (mmm_setup_key_applies ((MmmSetupKey)k, MMM_VEHICLE_SIDECAR)
        && strcmp (mmm_setup_key_path ((MmmSetupKey)k, buf, sizeof buf), path) == 0)
      return (MmmSetupKey)k;
  return MMM_SETUP_KEY_COUNT;
}

MmmStatus
mmm_setup_sidecar_validate (const MmmSetup *setup, const MmmSetupMarks *marks, MmmError *error)
{
  for (int w = 0; w < MMM_SIDECAR_N_WHEELS; w++)
    {
      const MmmTyreSpec *tyre = &mmm_setup_sidecar_wheel (setup, w)->tyre;
      int shift = w * MMM_SETUP_SC_WHEEL_KEY_STRIDE;
      if (tyre->model == MMM_TYRE_MODEL_MF61)
        {
          MmmSetupKey file_key = (MmmSetupKey)(MMM_SETUP_KEY_SC_TYRE_FRONT_TIR_FILE + shift);
          if (tyre->tir_file[0] == '\0')
            return mmm_setup_sidecar_fail (marks, error, MMM_ERROR_MISSING, file_key,
                                           "an mf61 tyre needs its .tir file");
          if (tyre->tir.fittyp == 0)
            return mmm_setup_sidecar_fail (marks, error, MMM_ERROR_MISSING, file_key,
                                           "the tyre file '%s' has not been read", tyre->tir_file);
        }
      else if (!(tyre->cornering_stiffness_n_per_rad > 0))
        return mmm_setup_sidecar_fail (
            marks, error, MMM_ERROR_RANGE,
            (MmmSetupKey)(MMM_SETUP_KEY_SC_TYRE_FRONT_CORNERING_STIFFNESS + shift),
            "a linear tyre's cornering stiffness must be greater than 0 (is %g N/rad, MODEL.md "
            "§7)",
            tyre->cornering_stiffness_n_per_rad);
    }
  MmmSidecarModel model;
  MmmError model_error;
  mmm_error_clear (&model_error);
  MmmStatus status = mmm_sidecar_model_init (&model, &setup->sidecar, &model_error);
  if (status == MMM_OK)
    return MMM_OK;
  MmmSetupKey key = mmm_setup_sidecar_key_of_path (model_error.field);
  if (key == MMM_SETUP_KEY_COUNT)
    key = MMM_SETUP_KEY_SC_WHEELS;
  return mmm_setup_sidecar_fail (marks, error, status, key, "%s (MODEL.md §10)",
                                 model_error.message);
}
