/* Loading a setup: the YAML (mmm-setup-reader.c), then what needs the whole
 * file: required keys, defaults that depend on other keys, the tyre files
 * (relative to the setup file) and the range checks (mmm-setup-validate.c),
 * each error at the line of the key concerned.
 *
 * The setup is built in a private copy and only handed to the caller once all
 * of it passed, so nothing is ever half-loaded. */
#include "mmm-file.h"
#include "mmm-roll-springs.h"
#include "mmm-setup-schema.h"
#include "mmm-setup-yaml.h"

#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* A setup is a few kilobytes; anything far larger is not one. */
#define MMM_SETUP_MAX_FILE_BYTES (4L * 1024 * 1024)

typedef struct
{
  const char *text;
  size_t length;
  const char *name;     /* file name for messages, may be NULL */
  const char *base_dir; /* folder of relative tyre paths, may be NULL */
  MmmSetup *setup;
  MmmSetupMarks marks;
  MmmError *error;
} MmmSetupLoader;

static MmmStatus mmm_setup_loader_fail (MmmSetupLoader *l, MmmStatus status, MmmSetupKey at,
                                        MmmSetupKey key, const char *format, ...)
    __attribute__ ((format (printf, 5, 6)));

/* An error about key, shown at the mark of at (MMM_SETUP_KEY_COUNT: no line). */
static MmmStatus
mmm_setup_loader_fail (MmmSetupLoader *l, MmmStatus status, MmmSetupKey at, MmmSetupKey key,
                       const char *format, ...)
{
  char message[MMM_ERROR_MESSAGE_MAX], path[MMM_ERROR_FIELD_MAX];
  va_list args;
  va_start (args, format);
  vsnprintf (message, sizeof message, format, args);
  va_end (args);
  int line = at != MMM_SETUP_KEY_COUNT ? l->marks.line[at] : 0;
  int column = at != MMM_SETUP_KEY_COUNT ? l->marks.column[at] : 0;
  return mmm_error_set (l->error, status, l->name, line, column,
                        mmm_setup_key_path (key, path, sizeof path), "%s", message);
}

/* Shown at the section that lacks it; a top-level key has no such line. */
static MmmStatus
mmm_setup_loader_missing (MmmSetupLoader *l, MmmSetupKey key, const char *why)
{
  const MmmSetupKeyInfo *info = mmm_setup_key_info (key);
  MmmSetupKey parent = mmm_setup_section_key (info->parent);
  char parent_path[MMM_ERROR_FIELD_MAX];
  if (parent != MMM_SETUP_KEY_COUNT)
    mmm_setup_key_path (parent, parent_path, sizeof parent_path);
  else
    snprintf (parent_path, sizeof parent_path, "the top level");
  return mmm_setup_loader_fail (l, MMM_ERROR_MISSING, parent, key,
                                "required key '%s' is missing from %s%s", info->name, parent_path,
                                why);
}

/* A car's roll stiffness: given (direct, required) or computed from each
   axle's springs, bar and tyre (mmm-roll-springs.h), which then need the keys
   their formulas use. */
static MmmStatus
mmm_setup_loader_roll (MmmSetupLoader *l)
{
  MmmCarParams *car = &l->setup->car;
  bool suspension_given = l->marks.line[MMM_SETUP_KEY_SUSPENSION] != 0;
  MmmSetupKey k_phi[2] = { MMM_SETUP_KEY_ROLL_STIFFNESS_FRONT, MMM_SETUP_KEY_ROLL_STIFFNESS_REAR };
  if (car->roll_stiffness_from == MMM_ROLL_STIFFNESS_DIRECT)
    {
      for (int axle = 0; axle < 2 && suspension_given; axle++)
        if (l->marks.line[k_phi[axle]] == 0)
          return mmm_setup_loader_missing (l, k_phi[axle], "");
      return MMM_OK;
    }
  for (int axle = 0; axle < 2; axle++)
    if (l->marks.line[k_phi[axle]] != 0)
      return mmm_setup_loader_fail (l, MMM_ERROR_RANGE, k_phi[axle], k_phi[axle],
                                    "with 'roll_stiffness_from: springs' the roll stiffness is "
                                    "computed from the springs: leave this key out");
  MmmSetupKey axles[2] = { MMM_SETUP_KEY_SPRINGS_FRONT, MMM_SETUP_KEY_SPRINGS_REAR };
  if (l->marks.line[MMM_SETUP_KEY_SPRINGS] == 0)
    return mmm_setup_loader_missing (l, MMM_SETUP_KEY_SPRINGS, " (roll_stiffness_from is springs)");
  for (int axle = 0; axle < 2; axle++)
    {
      if (l->marks.line[axles[axle]] == 0)
        return mmm_setup_loader_missing (l, axles[axle], " (one section per axle)");
      const MmmRollSprings *s = axle ? &car->springs_rear : &car->springs_front;
      int stride = MMM_SETUP_KEY_SPRINGS_REAR - MMM_SETUP_KEY_SPRINGS_FRONT;
#define MMM_SPRING_KEY(NAME) ((MmmSetupKey)(MMM_SETUP_KEY_SPRINGS_FRONT_##NAME + axle * stride))
      if (l->marks.line[MMM_SPRING_KEY (RATE)] == 0)
        return mmm_setup_loader_missing (l, MMM_SPRING_KEY (RATE), "");
      if (s->arb_diameter_m > 0)
        {
          if (s->arb_rate_n_per_m != 0)
            return mmm_setup_loader_fail (l, MMM_ERROR_RANGE, MMM_SPRING_KEY (ARB_RATE),
                                          MMM_SPRING_KEY (ARB_RATE),
                                          "give the bar's rate or its geometry "
                                          "(arb_diameter_mm), not both");
          MmmSetupKey needed[2] = { MMM_SPRING_KEY (ARB_LENGTH), MMM_SPRING_KEY (ARB_ARM) };
          for (int n = 0; n < 2; n++)
            if (!(*mmm_setup_key_number (l->setup, needed[n]) > 0))
              return mmm_setup_loader_fail (l, MMM_ERROR_RANGE, needed[n], needed[n],
                                            "a bar given by its diameter needs a torsion length "
                                            "and an arm length greater than 0");
          if (!(s->arb_inner_diameter_m < s->arb_diameter_m))
            return mmm_setup_loader_fail (l, MMM_ERROR_RANGE, MMM_SPRING_KEY (ARB_INNER),
                                          MMM_SPRING_KEY (ARB_INNER),
                                          "the bore must be smaller than the bar's diameter");
        }
#undef MMM_SPRING_KEY
    }
  mmm_roll_springs_update (l->setup);
  return MMM_OK;
}

/* Required keys, the keys each tyre model needs, and the defaults that depend
   on other keys. */
static MmmStatus
mmm_setup_loader_complete (MmmSetupLoader *l)
{
  /* Sections of the other vehicle type first (a car file marked sidecar is
     better told so than asked for the sidecar's keys), then the sidecar's
     conditional keys and defaults (mmm-setup-sidecar.c). */
  MmmStatus status = mmm_setup_sidecar_complete (l->setup, &l->marks, l->error);
  if (status != MMM_OK)
    return status;
  for (int k = 0; k < MMM_SETUP_KEY_COUNT; k++)
    {
      const MmmSetupKeyInfo *info = mmm_setup_key_info ((MmmSetupKey)k);
      MmmSetupKey parent = mmm_setup_section_key (info->parent);
      bool parent_given = parent == MMM_SETUP_KEY_COUNT || l->marks.line[parent] != 0;
      if (info->required && parent_given && l->marks.line[k] == 0
          && mmm_setup_key_applies ((MmmSetupKey)k, l->setup->vehicle_type))
        return mmm_setup_loader_missing (l, (MmmSetupKey)k, "");
    }
  for (int axle = 0; axle < 2 && l->setup->vehicle_type == MMM_VEHICLE_CAR; axle++)
    {
      const MmmTyreSpec *tyre = axle ? &l->setup->car.tyre_rear : &l->setup->car.tyre_front;
      bool mf61 = tyre->model == MMM_TYRE_MODEL_MF61;
      MmmSetupKey needed
          = mf61 ? MMM_SETUP_KEY_TYRE_FRONT_TIR_FILE : MMM_SETUP_KEY_TYRE_FRONT_CORNERING_STIFFNESS;
      needed = (MmmSetupKey)(needed + axle * MMM_SETUP_TYRE_KEY_STRIDE);
      if (l->marks.line[needed] == 0)
        return mmm_setup_loader_missing (l, needed,
                                         mf61 ? " (an mf61 tyre is read from a .tir file)"
                                              : " (a linear tyre needs its cornering stiffness)");
    }

  if (l->setup->vehicle_type == MMM_VEHICLE_CAR)
    {
      status = mmm_setup_loader_roll (l);
      if (status != MMM_OK)
        return status;
    }

  /* The right wheel mirrors the left unless given (MODEL.md §4). */
  MmmCarParams *car = &l->setup->car;
  if (l->marks.line[MMM_SETUP_KEY_STEER_RIGHT_C1] == 0)
    car->steer_right_c1 = car->steer_left_c1;
  if (l->marks.line[MMM_SETUP_KEY_STEER_RIGHT_C2] == 0)
    car->steer_right_c2 = -car->steer_left_c2;

  if (l->marks.line[MMM_SETUP_KEY_NAME] == 0 && l->name != NULL)
    {
      const char *base = strrchr (l->name, '/');
      base = base != NULL ? base + 1 : l->name;
      const char *dot = strrchr (base, '.');
      size_t length = dot != NULL && dot != base ? (size_t)(dot - base) : strlen (base);
      if (length >= sizeof l->setup->name)
        length = sizeof l->setup->name - 1;
      memcpy (l->setup->name, base, length);
      l->setup->name[length] = '\0';
    }
  return MMM_OK;
}

static MmmStatus
mmm_setup_loader_tyre (MmmSetupLoader *l, MmmTyreSpec *tyre, MmmSetupKey file_key,
                       const MmmTyreSpec *other)
{
  if (tyre->model != MMM_TYRE_MODEL_MF61)
    return MMM_OK;
  if (tyre->tir_file[0] == '\0')
    return mmm_setup_loader_fail (l, MMM_ERROR_MISSING, file_key, file_key,
                                  "an mf61 tyre needs its .tir file");
  char resolved[2 * MMM_ERROR_PATH_MAX];
  int n;
  if (tyre->tir_file[0] == '/' || l->base_dir == NULL || l->base_dir[0] == '\0')
    n = snprintf (resolved, sizeof resolved, "%s", tyre->tir_file);
  else
    {
      bool slash = l->base_dir[strlen (l->base_dir) - 1] == '/';
      n = snprintf (resolved, sizeof resolved, "%s%s%s", l->base_dir, slash ? "" : "/",
                    tyre->tir_file);
    }
  if (n < 0 || (size_t)n >= sizeof resolved)
    return mmm_setup_loader_fail (l, MMM_ERROR_IO, file_key, file_key, "the tyre path is too long");

  /* Both axles on one file is the usual case: read it once. */
  if (other != NULL && other->model == MMM_TYRE_MODEL_MF61 && other->tir.fittyp != 0
      && strcmp (other->tir.path, resolved) == 0)
    {
      tyre->tir = other->tir;
      return MMM_OK;
    }
  MmmError tir_error;
  mmm_error_clear (&tir_error);
  MmmStatus status = mmm_tir_load_file (resolved, &tyre->tir, &tir_error);
  if (status == MMM_OK)
    return MMM_OK;
  /* The error points at the setup key; the .tir reader's own mark is kept in
     the message, so both files can be found. */
  char detail[MMM_ERROR_MESSAGE_MAX];
  mmm_error_format (&tir_error, detail, sizeof detail);
  return mmm_setup_loader_fail (l, status, file_key, file_key, "cannot use the tyre file '%s': %s",
                                tyre->tir_file, detail);
}

/* The sidecar's three tyres; a file shared by several wheels is read once. */
static MmmStatus
mmm_setup_loader_sidecar_tyres (MmmSetupLoader *l)
{
  MmmSidecarParams *p = &l->setup->sidecar;
  MmmTyreSpec *tyres[3] = { &p->front.tyre, &p->rear.tyre, &p->side.tyre };
  MmmStatus status = MMM_OK;
  for (int w = 0; w < 3 && status == MMM_OK; w++)
    {
      const MmmTyreSpec *other = NULL;
      for (int v = 0; v < w; v++)
        if (strcmp (tyres[v]->tir_file, tyres[w]->tir_file) == 0)
          other = tyres[v];
      status = mmm_setup_loader_tyre (
          l, tyres[w],
          (MmmSetupKey)(MMM_SETUP_KEY_SC_TYRE_FRONT_TIR_FILE + w * MMM_SETUP_SC_WHEEL_KEY_STRIDE),
          other);
    }
  return status;
}

static MmmStatus
mmm_setup_loader_run (void *data)
{
  MmmSetupLoader *l = data;
  MmmStatus status
      = mmm_setup_read_yaml (l->text, l->length, l->name, l->setup, &l->marks, l->error);
  if (status == MMM_OK)
    status = mmm_setup_loader_complete (l);
  if (status == MMM_OK && l->setup->vehicle_type == MMM_VEHICLE_SIDECAR)
    status = mmm_setup_loader_sidecar_tyres (l);
  if (status == MMM_OK && l->setup->vehicle_type == MMM_VEHICLE_CAR)
    status = mmm_setup_loader_tyre (l, &l->setup->car.tyre_front, MMM_SETUP_KEY_TYRE_FRONT_TIR_FILE,
                                    NULL);
  if (status == MMM_OK && l->setup->vehicle_type == MMM_VEHICLE_CAR)
    status = mmm_setup_loader_tyre (l, &l->setup->car.tyre_rear, MMM_SETUP_KEY_TYRE_REAR_TIR_FILE,
                                    &l->setup->car.tyre_front);
  if (status == MMM_OK)
    status = mmm_setup_validate_marked (l->setup, &l->marks, l->error);
  return status;
}

MmmStatus
mmm_setup_load_string (const char *text, unsigned long length, const char *name,
                       const char *base_dir, MmmSetup *setup, MmmError *error)
{
  memset (setup, 0, sizeof *setup);
  MmmSetupLoader *l = calloc (1, sizeof *l);
  MmmSetup *result = calloc (1, sizeof *result);
  if (l == NULL || result == NULL)
    {
      free (l);
      free (result);
      return mmm_error_set (error, MMM_ERROR_NOMEM, name, 0, 0, NULL, "out of memory");
    }
  mmm_setup_init (result);
  l->text = text;
  l->length = length;
  l->name = name;
  l->base_dir = base_dir;
  l->setup = result;
  l->marks.file = name;
  l->error = error;

  MmmStatus status = mmm_setup_with_c_locale (mmm_setup_loader_run, l, error);
  free (l);
  if (status == MMM_OK)
    *setup = *result; /* moves the notes too */
  else
    mmm_setup_clear (result);
  free (result);
  return status;
}

MmmStatus
mmm_setup_load_file (const char *path, MmmSetup *setup, MmmError *error)
{
  memset (setup, 0, sizeof *setup);
  if (strlen (path) >= sizeof setup->path)
    return mmm_error_set (error, MMM_ERROR_IO, NULL, 0, 0, NULL, "path too long: %s", path);
  char *text;
  unsigned long length;
  MmmStatus status
      = mmm_file_read_all (path, MMM_SETUP_MAX_FILE_BYTES, "a setup file", &text, &length, error);

  if (status == MMM_OK)
    {
      /* Tyre paths start from the setup file's folder. */
      char base_dir[sizeof setup->path];
      const char *slash = strrchr (path, '/');
      if (slash == NULL)
        snprintf (base_dir, sizeof base_dir, ".");
      else if (slash == path)
        snprintf (base_dir, sizeof base_dir, "/");
      else
        snprintf (base_dir, sizeof base_dir, "%.*s", (int)(slash - path), path);
      status = mmm_setup_load_string (text, length, path, base_dir, setup, error);
    }
  free (text);
  if (status == MMM_OK)
    snprintf (setup->path, sizeof setup->path, "%s", path);
  return status;
}
