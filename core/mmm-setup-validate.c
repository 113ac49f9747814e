/* Range and consistency checks of a setup (MODEL.md §4-§9), shared by the
 * reader (which passes the marks of the file, so the error names the key's
 * line) and the GUI (which checks edited values). The first problem in file
 * order is reported. */
#include "mmm-setup-schema.h"
#include "mmm-setup-yaml.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

/* Standard gravity, as the vehicle model uses (MODEL.md §5). */
#define MMM_SETUP_GRAVITY_MPS2 9.80665

typedef struct
{
  const MmmSetup *setup;
  const MmmSetupMarks *marks; /* NULL when the values were not read from a file */
  MmmError *error;
} MmmSetupValidator;

static MmmStatus mmm_setup_validator_fail (MmmSetupValidator *v, MmmStatus status, MmmSetupKey key,
                                           const char *format, ...)
    __attribute__ ((format (printf, 4, 5)));

static MmmStatus
mmm_setup_validator_fail (MmmSetupValidator *v, MmmStatus status, MmmSetupKey key,
                          const char *format, ...)
{
  char message[MMM_ERROR_MESSAGE_MAX];
  va_list args;
  va_start (args, format);
  vsnprintf (message, sizeof message, format, args);
  va_end (args);
  char path[MMM_ERROR_FIELD_MAX];
  mmm_setup_key_path (key, path, sizeof path);
  int line = 0, column = 0;
  const char *file = NULL;
  if (v->marks != NULL)
    {
      file = v->marks->file;
      /* A key that was not in the file (a default) is shown at its section. */
      for (MmmSetupKey k = key; k != MMM_SETUP_KEY_COUNT && line == 0;
           k = mmm_setup_section_key (mmm_setup_key_info (k)->parent))
        {
          line = v->marks->line[k];
          column = v->marks->column[k];
        }
    }
  return mmm_error_set (v->error, status, file, line, column, path, "%s", message);
}

static double
mmm_setup_validator_file_value (const MmmSetupValidator *v, MmmSetupKey key)
{
  const MmmSetupKeyInfo *info = mmm_setup_key_info (key);
  return mmm_setup_unit_from_si (info->unit, *mmm_setup_key_number_const (v->setup, key));
}

static bool
mmm_setup_range_holds (MmmSetupRange range, double x, const char **requirement)
{
  switch (range)
    {
    case MMM_SETUP_RANGE_FINITE: *requirement = "must be a finite number"; return isfinite (x);
    case MMM_SETUP_RANGE_POSITIVE:
      *requirement = "must be greater than 0";
      return x > 0 && isfinite (x);
    case MMM_SETUP_RANGE_NON_NEGATIVE:
      *requirement = "must be 0 or more";
      return x >= 0 && isfinite (x);
    case MMM_SETUP_RANGE_OPEN_UNIT:
      *requirement = "must be between 0 and 1 (exclusive)";
      return x > 0 && x < 1;
    case MMM_SETUP_RANGE_UNIT: *requirement = "must be between 0 and 1"; return x >= 0 && x <= 1;
    case MMM_SETUP_RANGE_RELAXATION:
      *requirement = "must be greater than 0 and at most 1";
      return x > 0 && x <= 1;
    case MMM_SETUP_RANGE_ANGLE:
      *requirement = "must be between -90 and 90 deg (exclusive)";
      return x > -90 && x < 90;
    case MMM_SETUP_RANGE_ITERATIONS:
      *requirement = "must be between 1 and 1000000";
      return x >= 1 && x <= 1e6;
    }
  *requirement = "is not valid";
  return false;
}

/* Why a value in range would still be wrong, appended to the message. */
static const char *
mmm_setup_range_hint (MmmSetupKey key)
{
  switch (key)
    {
    case MMM_SETUP_KEY_DELTA_STEP:
    case MMM_SETUP_KEY_BETA_STEP: return ": the grid runs from min up to max";
    case MMM_SETUP_KEY_FRONT_WEIGHT_FRACTION: return ": the front axle's share of the weight";
    case MMM_SETUP_KEY_TYRE_FRONT_PRESSURE:
    case MMM_SETUP_KEY_TYRE_REAR_PRESSURE: return ": 0 (or no key) uses the file's INFLPRES";
    case MMM_SETUP_KEY_STEER_LEFT_C1:
    case MMM_SETUP_KEY_STEER_RIGHT_C1: return ": a positive steer input turns the wheels left";
    case MMM_SETUP_KEY_RELAXATION: return ": Ay <- Ay + p_r (Ay_calc - Ay), MODEL.md §9";
    default: return "";
    }
}

/* Every key's own range, in file units, in file order. */
static MmmStatus
mmm_setup_validate_keys (MmmSetupValidator *v)
{
  for (int k = 0; k < MMM_SETUP_KEY_COUNT; k++)
    {
      MmmSetupKey key = (MmmSetupKey)k;
      const MmmSetupKeyInfo *info = mmm_setup_key_info (key);
      const char *requirement = NULL;
      /* The other vehicle type's keys hold mmm_setup_init's zeros. */
      if (!mmm_setup_key_applies (key, v->setup->vehicle_type))
        continue;
      switch (info->kind)
        {
        case MMM_SETUP_KIND_NUMBER:
          {
            double x = mmm_setup_validator_file_value (v, key);
            if (!mmm_setup_range_holds (info->range, x, &requirement))
              return mmm_setup_validator_fail (v, MMM_ERROR_RANGE, key, "%s (is %g%s)%s",
                                               requirement, x, mmm_setup_unit_name (info->unit),
                                               mmm_setup_range_hint (key));
            break;
          }
        case MMM_SETUP_KIND_INTEGER:
          {
            int n = *mmm_setup_key_int_const (v->setup, key);
            if (!mmm_setup_range_holds (info->range, n, &requirement))
              return mmm_setup_validator_fail (v, MMM_ERROR_RANGE, key, "%s (is %d)", requirement,
                                               n);
            break;
          }
        case MMM_SETUP_KIND_ENUM:
          if (mmm_setup_enum_name (v->setup, key) == NULL)
            return mmm_setup_validator_fail (v, MMM_ERROR_RANGE, key, "invalid value %d",
                                             *mmm_setup_key_int_const (v->setup, key));
          break;
        case MMM_SETUP_KIND_STRING:
          if (memchr ((const char *)v->setup + info->offset, '\0', info->size) == NULL)
            return mmm_setup_validator_fail (v, MMM_ERROR_RANGE, key, "is not NUL-terminated");
          break;
        case MMM_SETUP_KIND_MAP:
        case MMM_SETUP_KIND_VERSION:
        case MMM_SETUP_KIND_BOOL:
        case MMM_SETUP_KIND_TEXT: break;
        }
    }
  return MMM_OK;
}

/* MODEL.md §5: the sprung mass, its CG and the roll axis under it. */
static MmmStatus
mmm_setup_validate_roll (MmmSetupValidator *v)
{
  const MmmCarParams *car = &v->setup->car;
  double m = car->mass_kg, l = car->wheelbase_m;
  double m_uf = car->unsprung_mass_front_kg, m_ur = car->unsprung_mass_rear_kg;
  double m_s = m - m_uf - m_ur;
  if (!(m_s > 0))
    return mmm_setup_validator_fail (v, MMM_ERROR_RANGE, MMM_SETUP_KEY_UNSPRUNG_MASS_REAR,
                                     "the unsprung masses (%g + %g kg) leave no sprung mass of "
                                     "the %g kg car (MODEL.md §5)",
                                     m_uf, m_ur, m);
  double a = l * (1.0 - car->front_weight_fraction);
  double a_s = (m * a - m_ur * l) / m_s;
  double h_s = (m * car->cg_height_m - m_uf * car->unsprung_cg_height_front_m
                - m_ur * car->unsprung_cg_height_rear_m)
               / m_s;
  if (!(h_s > 0))
    return mmm_setup_validator_fail (v, MMM_ERROR_RANGE, MMM_SETUP_KEY_CG_HEIGHT,
                                     "the sprung mass's CG would be at %g m, not above the "
                                     "ground: check the unsprung masses and their heights "
                                     "(MODEL.md §5)",
                                     h_s);
  double z_rf = car->roll_centre_height_front_m, z_rr = car->roll_centre_height_rear_m;
  double z_ra = z_rf + (z_rr - z_rf) * a_s / l;
  double h2 = h_s - z_ra;
  double k_phi = car->roll_stiffness_front_nm_per_rad + car->roll_stiffness_rear_nm_per_rad;
  double overturning = m_s * MMM_SETUP_GRAVITY_MPS2 * h2;
  if (!(k_phi > overturning))
    {
      double per_deg = M_PI / 180.0;
      return mmm_setup_validator_fail (
          v, MMM_ERROR_RANGE, MMM_SETUP_KEY_ROLL_STIFFNESS_FRONT,
          "the roll stiffness K_phi = front + rear = %g N·m/deg must exceed m_s g h2 = %g "
          "N·m/deg (sprung mass %g kg, %g m above the roll axis), or the body rolls over "
          "without lateral acceleration (MODEL.md §5)",
          k_phi * per_deg, overturning * per_deg, m_s, h2);
    }
  return MMM_OK;
}

static MmmStatus
mmm_setup_validate_tyre (MmmSetupValidator *v, const MmmTyreSpec *tyre, MmmSetupKey tyre_key)
{
  /* Keys of the rear tyre sit MMM_SETUP_TYRE_KEY_STRIDE after the front's. */
  int shift = (int)tyre_key - (int)MMM_SETUP_KEY_TYRE_FRONT;
  if (tyre->model == MMM_TYRE_MODEL_MF61)
    {
      MmmSetupKey file_key = (MmmSetupKey)(MMM_SETUP_KEY_TYRE_FRONT_TIR_FILE + shift);
      if (tyre->tir_file[0] == '\0')
        return mmm_setup_validator_fail (v, MMM_ERROR_MISSING, file_key,
                                         "an mf61 tyre needs its .tir file");
      if (tyre->tir.fittyp == 0)
        return mmm_setup_validator_fail (v, MMM_ERROR_MISSING, file_key,
                                         "the tyre file '%s' has not been read", tyre->tir_file);
    }
  else if (!(tyre->cornering_stiffness_n_per_rad > 0))
    return mmm_setup_validator_fail (
        v, MMM_ERROR_RANGE, (MmmSetupKey)(MMM_SETUP_KEY_TYRE_FRONT_CORNERING_STIFFNESS + shift),
        "a linear tyre's cornering stiffness must be greater than 0 (is %g N/rad, MODEL.md §7)",
        tyre->cornering_stiffness_n_per_rad);
  return MMM_OK;
}

/* Number of grid points from min to max by step (the last one within max). */
static double
mmm_setup_grid_count (double min, double step, double max)
{
  /* A hair of slack so that -6..6 by 0.5 counts 25 whatever the rounding. */
  return floor ((max - min) / step * (1.0 + 1e-12) + 1e-9) + 1.0;
}

static MmmStatus
mmm_setup_validate_grid (MmmSetupValidator *v)
{
  const MmmSimulation *sim = &v->setup->simulation;
  if (sim->delta_min_deg > sim->delta_max_deg)
    return mmm_setup_validator_fail (v, MMM_ERROR_RANGE, MMM_SETUP_KEY_DELTA_MAX,
                                     "max (%g deg) is below min (%g deg): the grid runs "
                                     "upward from min to max by a positive step",
                                     sim->delta_max_deg, sim->delta_min_deg);
  if (sim->beta_min_deg > sim->beta_max_deg)
    return mmm_setup_validator_fail (v, MMM_ERROR_RANGE, MMM_SETUP_KEY_BETA_MAX,
                                     "max (%g deg) is below min (%g deg): the grid runs "
                                     "upward from min to max by a positive step",
                                     sim->beta_max_deg, sim->beta_min_deg);
  double n_delta
      = mmm_setup_grid_count (sim->delta_min_deg, sim->delta_step_deg, sim->delta_max_deg);
  double n_beta = mmm_setup_grid_count (sim->beta_min_deg, sim->beta_step_deg, sim->beta_max_deg);
  if (!(n_delta * n_beta <= MMM_SETUP_MAX_GRID_POINTS))
    return mmm_setup_validator_fail (
        v, MMM_ERROR_RANGE, n_delta >= n_beta ? MMM_SETUP_KEY_DELTA_STEP : MMM_SETUP_KEY_BETA_STEP,
        "the grid would have %.0f x %.0f = %.0f points, more than "
        "%d: use a larger step or a smaller range",
        n_delta, n_beta, n_delta * n_beta, MMM_SETUP_MAX_GRID_POINTS);
  return MMM_OK;
}

MmmStatus
mmm_setup_validate_marked (const MmmSetup *setup, const MmmSetupMarks *marks, MmmError *error)
{
  MmmSetupValidator v = { setup, marks, error };
  MmmStatus status = mmm_setup_validate_keys (&v);
  if (setup->vehicle_type == MMM_VEHICLE_SIDECAR)
    {
      /* MODEL.md §10 (mmm-setup-sidecar.c) */
      if (status == MMM_OK)
        status = mmm_setup_sidecar_validate (setup, marks, error);
      if (status == MMM_OK)
        status = mmm_setup_validate_grid (&v);
      return status;
    }
  if (status == MMM_OK)
    status = mmm_setup_validate_roll (&v);
  if (status == MMM_OK)
    status = mmm_setup_validate_tyre (&v, &setup->car.tyre_front, MMM_SETUP_KEY_TYRE_FRONT);
  if (status == MMM_OK)
    status = mmm_setup_validate_tyre (&v, &setup->car.tyre_rear, MMM_SETUP_KEY_TYRE_REAR);
  if (status == MMM_OK)
    status = mmm_setup_validate_grid (&v);
  return status;
}

MmmStatus
mmm_setup_validate (const MmmSetup *setup, MmmError *error)
{
  return mmm_setup_validate_marked (setup, NULL, error);
}
