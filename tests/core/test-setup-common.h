/* Helpers shared by the setup-file tests (test-setup-*.c): where the test
 * files are, loading inline text, checking an error's mark, and comparing two
 * setups field by field. */
#pragma once

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mmm-setup-yaml.h"
#include "mmm-test.h"

/* $MMM_SOURCE_ROOT/tests/core/setups/<relative> into buf. */
static inline const char *
setup_test_path (const char *relative, char *buf, size_t size)
{
  const char *root = getenv ("MMM_SOURCE_ROOT");
  if (root == NULL)
    MMM_TEST_SKIP ("MMM_SOURCE_ROOT is not set (run through meson test)");
  snprintf (buf, size, "%s/tests/core/setups/%s", root, relative);
  return buf;
}

/* Loads inline text as if it were the file "inline.yaml" in tests/core/setups. */
static inline MmmStatus
setup_test_load_text (const char *text, MmmSetup *setup, MmmError *error)
{
  char dir[1024];
  setup_test_path ("", dir, sizeof dir);
  mmm_error_clear (error);
  return mmm_setup_load_string (text, strlen (text), "inline.yaml", dir, setup, error);
}

static inline int
setup_test_is_zeroed (const MmmSetup *setup)
{
  const unsigned char *bytes = (const unsigned char *)setup;
  for (size_t i = 0; i < sizeof *setup; i++)
    if (bytes[i] != 0)
      return 0;
  return 1;
}

/* Whether text contains part; a NULL part is in any text. */
static inline int
setup_test_contains (const char *text, const char *part)
{
  return part == NULL || strstr (text, part) != NULL;
}

static inline const char *
setup_test_or_empty (const char *text)
{
  return text != NULL ? text : "";
}

/* Checks an error: its status, its line (0: any line > 0, -1: no line), that the
   field contains field_part and the message contains message_part (NULL: any). */
#define SETUP_CHECK_ERROR(error, status_, line_, field_part, message_part)                         \
  do                                                                                               \
    {                                                                                              \
      char setup_buf_[1200];                                                                       \
      mmm_error_format (&(error), setup_buf_, sizeof setup_buf_);                                  \
      MMM_CHECK_MSG ((error).status == (status_), "status %s, expected %s: %s",                    \
                     mmm_status_name ((error).status), mmm_status_name (status_), setup_buf_);     \
      if ((line_) > 0)                                                                             \
        MMM_CHECK_MSG ((error).line == (line_), "line %d, expected %d: %s", (error).line, (line_), \
                       setup_buf_);                                                                \
      else if ((line_) == 0)                                                                       \
        MMM_CHECK_MSG ((error).line > 0 && (error).column > 0, "no mark: %s", setup_buf_);         \
      else                                                                                         \
        MMM_CHECK_MSG ((error).line == 0, "unexpected line: %s", setup_buf_);                      \
      MMM_CHECK_MSG (strstr ((error).field, (field_part)) != NULL, "field '%s', expected '%s'",    \
                     (error).field, (field_part));                                                 \
      MMM_CHECK_MSG (setup_test_contains ((error).message, (message_part)),                        \
                     "message '%s' lacks '%s'", (error).message,                                   \
                     setup_test_or_empty (message_part));                                          \
    }                                                                                              \
  while (0)

/* The layout of the setup structs when the schema was last brought up to date
   with mmm-setup.h. A field added there changes these sizes: add its key to
   core/mmm-setup-yaml.c, docs/setup-format.md and the comparison below. */
static inline int
setup_test_struct_sizes_known (void)
{
  size_t car = sizeof (MmmCarParams) - 2 * sizeof (MmmTyreSpec);
  size_t tyre = sizeof (MmmTyreSpec) - sizeof (MmmTirParams);
  size_t sim = sizeof (MmmSimulation);
  size_t sidecar = sizeof (MmmSidecarParams) - 3 * sizeof (MmmTyreSpec);
  size_t top = sizeof (MmmSetup) - sizeof (MmmCarParams) - sizeof (MmmSimulation)
               - sizeof (MmmSidecarParams);
  int known = car == 488 && tyre == 1088 && sim == 80 && top == 1296 && sidecar == 392;
  if (!known)
    fprintf (stderr,
             "setup struct sizes changed (car %zu, tyre %zu, simulation %zu, sidecar %zu, top "
             "%zu): a field was added to mmm-setup.h without a setup-file key\n",
             car, tyre, sim, sidecar, top);
  return known;
}

#define SETUP_CMP(field)                                                                           \
  do                                                                                               \
    if (!(a->field == b->field))                                                                   \
      {                                                                                            \
        if (log)                                                                                   \
          fprintf (log, "  %s differs: %.17g != %.17g\n", #field, (double)a->field,                \
                   (double)b->field);                                                              \
        diffs++;                                                                                   \
      }                                                                                            \
  while (0)

#define SETUP_CMP_STR(field)                                                                       \
  do                                                                                               \
    if (strcmp (a->field, b->field) != 0)                                                          \
      {                                                                                            \
        if (log)                                                                                   \
          fprintf (log, "  %s differs: '%s' != '%s'\n", #field, a->field, b->field);               \
        diffs++;                                                                                   \
      }                                                                                            \
  while (0)

static inline int
setup_test_compare_tyre (FILE *log, const char *axle, const MmmTyreSpec *a, const MmmTyreSpec *b)
{
  int diffs = 0;
  SETUP_CMP (model);
  SETUP_CMP_STR (tir_file);
  SETUP_CMP (pressure_pa);
  SETUP_CMP (friction_scale);
  SETUP_CMP (mirror);
  SETUP_CMP (cornering_stiffness_n_per_rad);
  SETUP_CMP (camber_stiffness_n_per_rad);
  SETUP_CMP (slip_stiffness_n);
  SETUP_CMP (rolling_resistance_coefficient);
  SETUP_CMP (tir.fittyp);
  SETUP_CMP (tir.tyre_side);
  SETUP_CMP_STR (tir.path);
  SETUP_CMP (tir.n_defaulted);
  SETUP_CMP (tir.n_unknown_keys);
  for (int k = 0; k < MMM_TIR_KEY_COUNT; k++)
    if (mmm_tir_params_get (&a->tir, k) != mmm_tir_params_get (&b->tir, k)
        || a->tir.defaulted[k] != b->tir.defaulted[k])
      {
        if (log)
          fprintf (log, "  tir.%s differs\n", mmm_tir_key_info (k)->name);
        diffs++;
      }
  if (diffs && log)
    fprintf (log, "  (in the %s tyre)\n", axle);
  return diffs;
}

/* Number of fields that differ (each printed to log unless it is NULL), every
   field of MmmSetup but path (where the setup was read from). */
static inline int
setup_test_compare (FILE *log, const MmmSetup *sa, const MmmSetup *sb)
{
  int diffs = 0;
  {
    const MmmSetup *a = sa, *b = sb;
    SETUP_CMP_STR (name);
    if ((a->notes == NULL) != (b->notes == NULL)
        || (a->notes != NULL && strcmp (a->notes, b->notes) != 0))
      {
        if (log)
          fprintf (log, "  notes differ\n");
        diffs++;
      }
    SETUP_CMP (vehicle_type);
  }
  {
    const MmmCarParams *a = &sa->car, *b = &sb->car;
    SETUP_CMP (mass_kg);
    SETUP_CMP (front_weight_fraction);
    SETUP_CMP (cg_height_m);
    SETUP_CMP (yaw_inertia_kgm2);
    SETUP_CMP (wheelbase_m);
    SETUP_CMP (track_front_m);
    SETUP_CMP (track_rear_m);
    SETUP_CMP (unsprung_mass_front_kg);
    SETUP_CMP (unsprung_mass_rear_kg);
    SETUP_CMP (unsprung_cg_height_front_m);
    SETUP_CMP (unsprung_cg_height_rear_m);
    SETUP_CMP (roll_centre_height_front_m);
    SETUP_CMP (roll_centre_height_rear_m);
    SETUP_CMP (roll_stiffness_front_nm_per_rad);
    SETUP_CMP (roll_stiffness_rear_nm_per_rad);
    SETUP_CMP (roll_stiffness_from);
    for (int axle = 0; axle < 2; axle++)
      {
        const MmmRollSprings *sa_s = axle ? &sa->car.springs_rear : &sa->car.springs_front;
        const MmmRollSprings *sb_s = axle ? &sb->car.springs_rear : &sb->car.springs_front;
        if (memcmp (sa_s, sb_s, sizeof *sa_s) != 0)
          {
            if (log)
              fprintf (log, "  springs (%s) differ\n", axle ? "rear" : "front");
            diffs++;
          }
      }
    SETUP_CMP (steering_mode);
    SETUP_CMP (steer_left_c1);
    SETUP_CMP (steer_left_c2);
    SETUP_CMP (steer_right_c1);
    SETUP_CMP (steer_right_c2);
    SETUP_CMP (steering_ratio);
    SETUP_CMP (ackermann_factor);
    SETUP_CMP (static_toe_front_rad);
    SETUP_CMP (static_toe_rear_rad);
    SETUP_CMP (static_camber_front_rad);
    SETUP_CMP (static_camber_rear_rad);
    SETUP_CMP (roll_camber_front_c1);
    SETUP_CMP (roll_camber_front_c2);
    SETUP_CMP (roll_camber_rear_c1);
    SETUP_CMP (roll_camber_rear_c2);
    SETUP_CMP (kpi_front_c0_deg);
    SETUP_CMP (kpi_front_c1);
    SETUP_CMP (kpi_front_c2);
    SETUP_CMP (caster_front_c0_deg);
    SETUP_CMP (caster_front_c1);
    SETUP_CMP (air_density_kg_per_m3);
    SETUP_CMP (downforce_cla_m2);
    SETUP_CMP (aero_balance_front);
    SETUP_CMP (drag_cda_m2);
    SETUP_CMP (rear_axle_driven);
    diffs += setup_test_compare_tyre (log, "front", &a->tyre_front, &b->tyre_front);
    diffs += setup_test_compare_tyre (log, "rear", &a->tyre_rear, &b->tyre_rear);
  }
  {
    const MmmSimulation *a = &sa->simulation, *b = &sb->simulation;
    SETUP_CMP (speed_mps);
    SETUP_CMP (delta_min_deg);
    SETUP_CMP (delta_step_deg);
    SETUP_CMP (delta_max_deg);
    SETUP_CMP (beta_min_deg);
    SETUP_CMP (beta_step_deg);
    SETUP_CMP (beta_max_deg);
    SETUP_CMP (relaxation);
    SETUP_CMP (tolerance_mps2);
    SETUP_CMP (max_iterations);
    SETUP_CMP (use_tyre_limits);
    SETUP_CMP (delta_auto);
    SETUP_CMP (beta_auto);
    SETUP_CMP (relaxation_auto);
  }
  return diffs;
}
