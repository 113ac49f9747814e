/* One setup value by key path, or a derived parameter (mmm-setup-path.h).
 *
 * Plain paths walk the schema table (mmm-setup-yaml.c) section by section,
 * so a study names exactly the keys a setup file has, with the reader's unit
 * conversion. Derived parameters are written in terms of plain paths where
 * they can be, so they convert the same way. */
#include "mmm-setup-path.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "mmm-edit-distance.h"
#include "mmm-roll-springs.h"
#include "mmm-setup-schema.h"

#define MMM_SETUP_PATH_MAX 256

/* ---- derived parameters ------------------------------------------------ */

typedef enum
{
  MMM_DERIVED_ROLL_SHARE = 0,
  MMM_DERIVED_ROLL_TOTAL,
  MMM_DERIVED_ACKERMANN,
  MMM_DERIVED_TOE_FRONT,
  MMM_DERIVED_TOE_REAR,
  MMM_DERIVED_CAMBER_FRONT,
  MMM_DERIVED_CAMBER_REAR,
  MMM_DERIVED_PRESSURE,
  MMM_DERIVED_FRICTION,
  MMM_DERIVED_CG_HEIGHT,
  MMM_DERIVED_AERO_BALANCE,
  MMM_DERIVED_SPEED,
  MMM_DERIVED_COUNT
} MmmDerived;

static const MmmSetupDerivedInfo mmm_setup_derived[MMM_DERIVED_COUNT + 1] = {
  [MMM_DERIVED_ROLL_SHARE]
  = { "derived.roll_stiffness_front_share_pct", "%",
      "front share of the total roll stiffness, the total kept", true, false },
  [MMM_DERIVED_ROLL_TOTAL] = { "derived.roll_stiffness_total_nm_per_deg", "N·m/deg",
                               "total roll stiffness, the front share kept", true, false },
  [MMM_DERIVED_ACKERMANN] = { "derived.ackermann_factor", "-",
                              "Ackermann factor epsilon in either steering mode", true, false },
  [MMM_DERIVED_TOE_FRONT]
  = { "derived.static_toe_front_deg", "deg", "static toe of the front wheel(s)", true, true },
  [MMM_DERIVED_TOE_REAR]
  = { "derived.static_toe_rear_deg", "deg", "static toe of the rear wheel(s)", true, true },
  [MMM_DERIVED_CAMBER_FRONT]
  = { "derived.static_camber_front_deg", "deg", "static camber of the front wheel(s)", true, true },
  [MMM_DERIVED_CAMBER_REAR]
  = { "derived.static_camber_rear_deg", "deg", "static camber of the rear wheel(s)", true, true },
  [MMM_DERIVED_PRESSURE]
  = { "derived.tyre_pressure_kpa", "kPa", "inflation pressure of every tyre", true, true },
  [MMM_DERIVED_FRICTION]
  = { "derived.friction_scale", "-", "friction scale of every tyre", true, true },
  [MMM_DERIVED_CG_HEIGHT]
  = { "derived.cg_height_m", "m", "CG height (sidecar: of the vehicle)", true, true },
  [MMM_DERIVED_AERO_BALANCE]
  = { "derived.aero_balance_front_pct", "%", "front share of the downforce", true, false },
  [MMM_DERIVED_SPEED] = { "derived.speed_kph", "km/h", "the run's speed", true, true },
  [MMM_DERIVED_COUNT] = { NULL, NULL, NULL, false, false },
};

const MmmSetupDerivedInfo *
mmm_setup_derived_list (void)
{
  return mmm_setup_derived;
}

/* The plain key a one-target derived parameter stands for, per vehicle. */
static const char *
mmm_setup_derived_alias (MmmDerived d, MmmVehicleType type)
{
  bool car = type == MMM_VEHICLE_CAR;
  switch (d)
    {
    case MMM_DERIVED_TOE_FRONT:
      return car ? "vehicle.alignment.static_toe_front_deg" : "vehicle.wheels.front.static_toe_deg";
    case MMM_DERIVED_TOE_REAR:
      return car ? "vehicle.alignment.static_toe_rear_deg" : "vehicle.wheels.rear.static_toe_deg";
    case MMM_DERIVED_CAMBER_FRONT:
      return car ? "vehicle.alignment.static_camber_front_deg"
                 : "vehicle.wheels.front.static_camber_deg";
    case MMM_DERIVED_CAMBER_REAR:
      return car ? "vehicle.alignment.static_camber_rear_deg"
                 : "vehicle.wheels.rear.static_camber_deg";
    case MMM_DERIVED_CG_HEIGHT:
      return car ? "vehicle.mass.cg_height_m" : "vehicle.masses.vehicle_cg_height_m";
    case MMM_DERIVED_SPEED: return "simulation.speed_kph";
    default: return NULL;
    }
}

/* The tyres of every axle or wheel, as key paths' sections. */
static int
mmm_setup_derived_tyres (MmmVehicleType type, const char *const **sections)
{
  static const char *const car[] = { "vehicle.tyres.front", "vehicle.tyres.rear" };
  static const char *const sidecar[]
      = { "vehicle.wheels.front.tyre", "vehicle.wheels.rear.tyre", "vehicle.wheels.side.tyre" };
  *sections = type == MMM_VEHICLE_CAR ? car : sidecar;
  return type == MMM_VEHICLE_CAR ? 2 : 3;
}

static int
mmm_setup_derived_find (const char *path)
{
  for (int d = 0; d < MMM_DERIVED_COUNT; d++)
    if (strcmp (mmm_setup_derived[d].path, path) == 0)
      return d;
  return -1;
}

static MmmStatus
mmm_setup_derived_unknown (const char *path, MmmError *error)
{
  const char *best = NULL;
  size_t best_distance = (size_t)-1;
  for (int d = 0; d < MMM_DERIVED_COUNT; d++)
    {
      size_t distance = mmm_edit_distance (path, mmm_setup_derived[d].path);
      if (distance < best_distance)
        best_distance = distance, best = mmm_setup_derived[d].path;
    }
  if (best != NULL && best_distance <= strlen (path) / 3)
    return mmm_error_set (error, MMM_ERROR_UNKNOWN_KEY, NULL, 0, 0, path,
                          "unknown derived parameter '%s': did you mean '%s'?", path, best);
  char valid[1024];
  size_t used = 0;
  valid[0] = '\0';
  for (int d = 0; d < MMM_DERIVED_COUNT && used < sizeof valid; d++)
    used += snprintf (valid + used, sizeof valid - used, "%s%s", d ? ", " : "",
                      mmm_setup_derived[d].path + strlen ("derived."));
  return mmm_error_set (error, MMM_ERROR_UNKNOWN_KEY, NULL, 0, 0, path,
                        "unknown derived parameter '%s' (derived parameters: %s)", path, valid);
}

/* ε from the quadratic map: c2 = ε (t_f / 2l) c1² π/180 (docs/setup-format.md). */
static double
mmm_setup_ackermann_per_epsilon (const MmmCarParams *car, double c1)
{
  return car->track_front_m / (2.0 * car->wheelbase_m) * c1 * c1 * M_PI / 180.0;
}

static MmmStatus mmm_setup_plain_set (MmmSetup *setup, const char *path, double value,
                                      MmmError *error);
static MmmStatus mmm_setup_plain_get (const MmmSetup *setup, const char *path, double *value,
                                      MmmError *error);

static MmmStatus
mmm_setup_derived_get (const MmmSetup *setup, MmmDerived d, double *value, MmmError *error)
{
  const MmmCarParams *car = &setup->car;
  const char *alias = mmm_setup_derived_alias (d, setup->vehicle_type);
  if (alias != NULL)
    return mmm_setup_plain_get (setup, alias, value, error);
  double kf = car->roll_stiffness_front_nm_per_rad, kr = car->roll_stiffness_rear_nm_per_rad;
  switch (d)
    {
    case MMM_DERIVED_ROLL_SHARE:
      if (!(kf + kr > 0))
        return mmm_error_set (error, MMM_ERROR_RANGE, NULL, 0, 0, mmm_setup_derived[d].path,
                              "the total roll stiffness is 0: there is no share to take");
      *value = 100.0 * kf / (kf + kr);
      return MMM_OK;
    case MMM_DERIVED_ROLL_TOTAL:
      *value = mmm_setup_unit_from_si (MMM_SETUP_UNIT_NM_PER_DEG, kf + kr);
      return MMM_OK;
    case MMM_DERIVED_ACKERMANN:
      if (car->steering_mode == MMM_STEERING_RATIO_ACKERMANN)
        *value = car->ackermann_factor;
      else
        *value = car->steer_left_c2 / mmm_setup_ackermann_per_epsilon (car, car->steer_left_c1);
      return MMM_OK;
    case MMM_DERIVED_PRESSURE:
    case MMM_DERIVED_FRICTION:
      {
        /* The first tyre's: a study sets them all alike. */
        const char *const *tyres;
        mmm_setup_derived_tyres (setup->vehicle_type, &tyres);
        char path[MMM_SETUP_PATH_MAX];
        snprintf (path, sizeof path, "%s.%s", tyres[0],
                  d == MMM_DERIVED_PRESSURE ? "pressure_kpa" : "friction_scale");
        return mmm_setup_plain_get (setup, path, value, error);
      }
    case MMM_DERIVED_AERO_BALANCE: *value = 100.0 * car->aero_balance_front; return MMM_OK;
    default: break;
    }
  return mmm_setup_derived_unknown (mmm_setup_derived[d].path, error);
}

static MmmStatus
mmm_setup_derived_set (MmmSetup *setup, MmmDerived d, double value, MmmError *error)
{
  MmmCarParams *car = &setup->car;
  const char *alias = mmm_setup_derived_alias (d, setup->vehicle_type);
  if (alias != NULL)
    return mmm_setup_plain_set (setup, alias, value, error);
  const char *path = mmm_setup_derived[d].path;
  /* A share or a total of K_phi sets K_phi itself: springs no longer give it. */
  if (d == MMM_DERIVED_ROLL_SHARE || d == MMM_DERIVED_ROLL_TOTAL)
    car->roll_stiffness_from = MMM_ROLL_STIFFNESS_DIRECT;
  double kf = car->roll_stiffness_front_nm_per_rad, kr = car->roll_stiffness_rear_nm_per_rad;
  switch (d)
    {
    case MMM_DERIVED_ROLL_SHARE:
      {
        if (!(kf + kr > 0))
          return mmm_error_set (error, MMM_ERROR_RANGE, NULL, 0, 0, path,
                                "the total roll stiffness is 0: there is no share to set");
        /* The total in the file's unit, split, then each half converted as the
           reader would convert it: the total is kept to the last bit the
           file's decimals allow. */
        double total = mmm_setup_unit_from_si (MMM_SETUP_UNIT_NM_PER_DEG, kf + kr);
        double front = total * value / 100.0;
        MmmStatus status = mmm_setup_plain_set (
            setup, "vehicle.suspension.roll_stiffness_front_nm_per_deg", front, error);
        if (status == MMM_OK)
          status = mmm_setup_plain_set (setup, "vehicle.suspension.roll_stiffness_rear_nm_per_deg",
                                        total - front, error);
        return status;
      }
    case MMM_DERIVED_ROLL_TOTAL:
      {
        double share = kf + kr > 0 ? kf / (kf + kr) : 0.5;
        MmmStatus status = mmm_setup_plain_set (
            setup, "vehicle.suspension.roll_stiffness_front_nm_per_deg", value * share, error);
        if (status == MMM_OK)
          status = mmm_setup_plain_set (setup, "vehicle.suspension.roll_stiffness_rear_nm_per_deg",
                                        value - value * share, error);
        return status;
      }
    case MMM_DERIVED_ACKERMANN:
      if (car->steering_mode == MMM_STEERING_RATIO_ACKERMANN)
        car->ackermann_factor = value;
      else
        {
          /* The quadratic map's pro-Ackermann term, mirrored on the right. */
          double c2 = value * mmm_setup_ackermann_per_epsilon (car, car->steer_left_c1);
          car->steer_left_c2 = c2;
          car->steer_right_c2 = -c2;
        }
      return MMM_OK;
    case MMM_DERIVED_PRESSURE:
    case MMM_DERIVED_FRICTION:
      {
        const char *const *tyres;
        int n = mmm_setup_derived_tyres (setup->vehicle_type, &tyres);
        for (int t = 0; t < n; t++)
          {
            char key[MMM_SETUP_PATH_MAX];
            snprintf (key, sizeof key, "%s.%s", tyres[t],
                      d == MMM_DERIVED_PRESSURE ? "pressure_kpa" : "friction_scale");
            MmmStatus status = mmm_setup_plain_set (setup, key, value, error);
            if (status != MMM_OK)
              return status;
          }
        return MMM_OK;
      }
    case MMM_DERIVED_AERO_BALANCE: car->aero_balance_front = value / 100.0; return MMM_OK;
    default: break;
    }
  return mmm_setup_derived_unknown (path, error);
}

/* ---- plain key paths ----------------------------------------------------- */

static MmmStatus
mmm_setup_path_unknown (const char *path, MmmSetupSection section, const char *name,
                        MmmError *error)
{
  char where[MMM_ERROR_FIELD_MAX] = "the top level";
  MmmSetupKey parent = mmm_setup_section_key (section);
  if (parent != MMM_SETUP_KEY_COUNT)
    mmm_setup_key_path (parent, where, sizeof where);
  MmmSetupKey elsewhere;
  const char *suggestion = mmm_setup_key_suggest (section, name, &elsewhere);
  char full[MMM_ERROR_FIELD_MAX];
  if (suggestion != NULL)
    {
      if (parent != MMM_SETUP_KEY_COUNT)
        snprintf (full, sizeof full, "%s.%s", where, suggestion);
      else
        snprintf (full, sizeof full, "%s", suggestion);
      return mmm_error_set (error, MMM_ERROR_UNKNOWN_KEY, NULL, 0, 0, path,
                            "unknown key '%s' in %s: did you mean '%s'?", name, where, full);
    }
  if (elsewhere != MMM_SETUP_KEY_COUNT)
    return mmm_error_set (error, MMM_ERROR_UNKNOWN_KEY, NULL, 0, 0, path,
                          "unknown key '%s' in %s: did you mean '%s'?", name, where,
                          mmm_setup_key_path (elsewhere, full, sizeof full));
  /* The whole path may be a slip for a derived parameter's name. */
  for (const MmmSetupDerivedInfo *d = mmm_setup_derived; d->path != NULL; d++)
    if (strcmp (d->path + strlen ("derived."), name) == 0)
      return mmm_error_set (error, MMM_ERROR_UNKNOWN_KEY, NULL, 0, 0, path,
                            "unknown key '%s' in %s: did you mean '%s'?", name, where, d->path);
  return mmm_error_set (error, MMM_ERROR_UNKNOWN_KEY, NULL, 0, 0, path,
                        "unknown key '%s' in %s (see docs/setup-format.md for the keys, "
                        "docs/study-format.md for derived.* parameters)",
                        name, where);
}

/* The numeric key at path. */
static MmmStatus
mmm_setup_path_find (MmmVehicleType type, const char *path, MmmSetupKey *found, MmmError *error)
{
  char buf[MMM_SETUP_PATH_MAX];
  if (strlen (path) >= sizeof buf)
    return mmm_error_set (error, MMM_ERROR_UNKNOWN_KEY, NULL, 0, 0, NULL, "path too long");
  memcpy (buf, path, strlen (path) + 1);
  MmmSetupSection section = MMM_SETUP_SECTION_ROOT;
  for (char *part = buf;;)
    {
      char *dot = strchr (part, '.');
      if (dot != NULL)
        *dot = '\0';
      MmmSetupKey key = mmm_setup_key_find (section, part);
      if (key == MMM_SETUP_KEY_COUNT)
        return mmm_setup_path_unknown (path, section, part, error);
      const MmmSetupKeyInfo *info = mmm_setup_key_info (key);
      if (dot != NULL)
        {
          if (info->kind != MMM_SETUP_KIND_MAP)
            return mmm_error_set (error, MMM_ERROR_UNKNOWN_KEY, NULL, 0, 0, path,
                                  "'%s' is a value, not a section: the path ends there", part);
          section = info->opens;
          part = dot + 1;
          continue;
        }
      if (info->kind == MMM_SETUP_KIND_MAP)
        return mmm_error_set (error, MMM_ERROR_UNKNOWN_KEY, NULL, 0, 0, path,
                              "'%s' is a section: name one of its values ('%s.KEY')", part, path);
      if (info->kind != MMM_SETUP_KIND_NUMBER && info->kind != MMM_SETUP_KIND_INTEGER)
        return mmm_error_set (error, MMM_ERROR_TYPE, NULL, 0, 0, path,
                              "'%s' is not a number: only numeric values can be varied", part);
      if (!mmm_setup_key_applies (key, type))
        return mmm_error_set (error, MMM_ERROR_UNSUPPORTED, NULL, 0, 0, path,
                              "'%s' is a key of %s setups, and this one is a %s", path,
                              type == MMM_VEHICLE_CAR ? "sidecar" : "car",
                              type == MMM_VEHICLE_CAR ? "car" : "sidecar");
      *found = key;
      return MMM_OK;
    }
}

static MmmStatus
mmm_setup_plain_set (MmmSetup *setup, const char *path, double value, MmmError *error)
{
  MmmSetupKey key;
  MmmStatus status = mmm_setup_path_find (setup->vehicle_type, path, &key, error);
  if (status != MMM_OK)
    return status;
  const MmmSetupKeyInfo *info = mmm_setup_key_info (key);
  if (!isfinite (value))
    return mmm_error_set (error, MMM_ERROR_RANGE, NULL, 0, 0, path, "is not a finite number");
  if (info->kind == MMM_SETUP_KIND_INTEGER)
    {
      if (value != floor (value) || fabs (value) > 2147483647.0)
        return mmm_error_set (error, MMM_ERROR_TYPE, NULL, 0, 0, path,
                              "expected a whole number, found %g", value);
      *mmm_setup_key_int (setup, key) = (int)value;
      return MMM_OK;
    }
  *mmm_setup_key_number (setup, key) = mmm_setup_unit_to_si (info->unit, value);
  /* Roll stiffness computed from springs follows its inputs. */
  mmm_roll_springs_update (setup);
  return MMM_OK;
}

static MmmStatus
mmm_setup_plain_get (const MmmSetup *setup, const char *path, double *value, MmmError *error)
{
  MmmSetupKey key;
  MmmStatus status = mmm_setup_path_find (setup->vehicle_type, path, &key, error);
  if (status != MMM_OK)
    return status;
  const MmmSetupKeyInfo *info = mmm_setup_key_info (key);
  if (info->kind == MMM_SETUP_KIND_INTEGER)
    *value = *mmm_setup_key_int_const (setup, key);
  else
    *value = mmm_setup_unit_from_si (info->unit, *mmm_setup_key_number_const (setup, key));
  return MMM_OK;
}

static MmmStatus
mmm_setup_derived_check (const MmmSetup *setup, const char *path, int *index, MmmError *error)
{
  *index = mmm_setup_derived_find (path);
  if (*index < 0)
    return mmm_setup_derived_unknown (path, error);
  const MmmSetupDerivedInfo *d = &mmm_setup_derived[*index];
  bool car = setup->vehicle_type == MMM_VEHICLE_CAR;
  if (car ? !d->car : !d->sidecar)
    return mmm_error_set (error, MMM_ERROR_UNSUPPORTED, NULL, 0, 0, path,
                          "'%s' applies to %s setups only", path, car ? "sidecar" : "car");
  return MMM_OK;
}

MmmStatus
mmm_setup_set_by_path (MmmSetup *setup, const char *path, double value_in_file_units,
                       MmmError *error)
{
  if (strncmp (path, "derived.", 8) != 0)
    return mmm_setup_plain_set (setup, path, value_in_file_units, error);
  int d;
  MmmStatus status = mmm_setup_derived_check (setup, path, &d, error);
  if (status == MMM_OK && !isfinite (value_in_file_units))
    status = mmm_error_set (error, MMM_ERROR_RANGE, NULL, 0, 0, path, "is not a finite number");
  if (status == MMM_OK)
    status = mmm_setup_derived_set (setup, (MmmDerived)d, value_in_file_units, error);
  return status;
}

MmmStatus
mmm_setup_get_by_path (const MmmSetup *setup, const char *path, double *value, MmmError *error)
{
  if (strncmp (path, "derived.", 8) != 0)
    return mmm_setup_plain_get (setup, path, value, error);
  int d;
  MmmStatus status = mmm_setup_derived_check (setup, path, &d, error);
  if (status == MMM_OK)
    status = mmm_setup_derived_get (setup, (MmmDerived)d, value, error);
  return status;
}

const char *
mmm_setup_path_unit (const char *path)
{
  int d = mmm_setup_derived_find (path);
  if (d >= 0)
    return mmm_setup_derived[d].unit;
  MmmSetupKey key;
  if (mmm_setup_path_find (MMM_VEHICLE_CAR, path, &key, NULL) != MMM_OK
      && mmm_setup_path_find (MMM_VEHICLE_SIDECAR, path, &key, NULL) != MMM_OK)
    return "";
  return mmm_setup_unit_name (mmm_setup_key_info (key)->unit);
}
