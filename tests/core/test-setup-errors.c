/* Errors of the file itself: unknown keys (with a suggestion), wrong types,
 * YAML syntax, missing required keys and duplicates. Each error must name the
 * file, the line and column, and the key; the setup must be left zeroed. */
#include "test-setup-common.h"

static void
check_file (const char *relative, MmmStatus status, int line, const char *field,
            const char *message)
{
  char path[1024];
  setup_test_path (relative, path, sizeof path);
  MmmSetup setup;
  MmmError error;
  mmm_error_clear (&error);
  memset (&setup, 0xab, sizeof setup); /* must come back zeroed, whatever it held */
  MMM_CHECK_MSG (mmm_setup_load_file (path, &setup, &error) == status, "%s", relative);
  SETUP_CHECK_ERROR (error, status, line, field, message);
  MMM_CHECK_MSG (strcmp (error.file, path) == 0, "error names file '%s'", error.file);
  MMM_CHECK_MSG (setup_test_is_zeroed (&setup), "%s: setup half-loaded", relative);
}

static void
check_text (const char *text, MmmStatus status, int line, const char *field, const char *message)
{
  MmmSetup setup;
  MmmError error;
  MMM_CHECK_MSG (setup_test_load_text (text, &setup, &error) == status, "%s", text);
  SETUP_CHECK_ERROR (error, status, line, field, message);
  MMM_CHECK (strcmp (error.file, "inline.yaml") == 0);
  MMM_CHECK (setup_test_is_zeroed (&setup));
  mmm_setup_clear (&setup);
}

/* A valid setup from line 1; tests append or replace its lines. */
#define HEAD "mmm_setup: 1\n" /* line 1 */
#define CAR                                                                                        \
  "vehicle:\n"                                                                 /* 2 */             \
  "  mass: {mass_kg: 280, front_weight_fraction: 0.47, cg_height_m: 0.28}\n"   /* 3 */             \
  "  geometry: {wheelbase_m: 1.53, track_front_m: 1.22, track_rear_m: 1.18}\n" /* 4 */             \
  "  suspension: {roll_stiffness_front_nm_per_deg: 480, roll_stiffness_rear_nm_per_deg: 400}\n"    \
  "  tyres:\n"                                                         /* 6 */                     \
  "    front: {model: linear, cornering_stiffness_n_per_rad: 40000}\n" /* 7 */                     \
  "    rear: {model: linear, cornering_stiffness_n_per_rad: 45000}\n"  /* 8 */

static void
test_unknown_keys (void)
{
  check_file ("bad/unknown-key.yaml", MMM_ERROR_UNKNOWN_KEY, 6, "vehicle.mass.mass_kgg",
              "did you mean 'mass_kg'?");
  /* The unit left out of the name. */
  check_text (HEAD CAR "simulation:\n  speed: 70\n", MMM_ERROR_UNKNOWN_KEY, 10, "simulation.speed",
              "did you mean 'speed_kph'?");
  /* A right key in the wrong section. */
  check_text (HEAD CAR "  aero: {wheelbase_m: 1.5}\n", MMM_ERROR_UNKNOWN_KEY, 9,
              "vehicle.aero.wheelbase_m", "belongs in vehicle.geometry");
  /* Nothing close: the valid keys are listed. */
  check_text (HEAD CAR "  drive: {engine: v8}\n", MMM_ERROR_UNKNOWN_KEY, 9, "vehicle.drive.engine",
              "valid keys: rear_axle_driven");
  check_text (HEAD "vehicel:\n  type: car\n", MMM_ERROR_UNKNOWN_KEY, 2, "vehicel",
              "did you mean 'vehicle'?");
}

static void
test_wrong_types (void)
{
  check_file ("bad/wrong-type-text.yaml", MMM_ERROR_TYPE, 8, "vehicle.mass.cg_height_m",
              "expected a number, found 'high'");
  check_file ("bad/wrong-type-list.yaml", MMM_ERROR_TYPE, 9, "vehicle.geometry", "found a list");
  check_text (HEAD CAR "simulation: {speed_kph: '70'}\n", MMM_ERROR_TYPE, 9, "simulation.speed_kph",
              "quoted");
  check_text (HEAD CAR "simulation: {speed_kph: {value: 70}}\n", MMM_ERROR_TYPE, 9,
              "simulation.speed_kph", "found a mapping");
  check_text (HEAD CAR "simulation: {max_iterations: 2.5}\n", MMM_ERROR_TYPE, 9,
              "simulation.max_iterations", "whole number");
  check_text (HEAD CAR "simulation: {tyre_limits: yes}\n", MMM_ERROR_TYPE, 9,
              "simulation.tyre_limits", "true or false");
  check_text (HEAD CAR "simulation: 70\n", MMM_ERROR_TYPE, 9, "simulation",
              "expected a mapping of keys under 'simulation'");
  check_text (HEAD CAR "simulation: {speed_kph: 0x46}\n", MMM_ERROR_TYPE, 9, "simulation.speed_kph",
              NULL);
  check_text (HEAD CAR "  steering: {mode: quadratik}\n", MMM_ERROR_RANGE, 9,
              "vehicle.steering.mode", "expected one of quadratic, ratio_ackermann");
  check_text ("- mmm_setup: 1\n", MMM_ERROR_TYPE, 1, "", "found a list");
  check_text (HEAD CAR "? [a, b]\n: 1\n", MMM_ERROR_TYPE, 9, "", "expected a key name");
  check_text (HEAD "base: &b {mass_kg: 1}\n", MMM_ERROR_UNKNOWN_KEY, 2, "base", NULL);
  check_text (HEAD CAR "simulation: {speed_kph: *v}\n", MMM_ERROR_UNSUPPORTED, 9, "simulation",
              "aliases");
}

static void
test_syntax (void)
{
  /* libyaml finds the missing ':' on the next line; the key's line is named. */
  check_file ("bad/syntax.yaml", MMM_ERROR_SYNTAX, 8, "vehicle.mass",
              "could not find expected ':'");
  check_text (HEAD CAR "simulation: {speed_kph: 70\n", MMM_ERROR_SYNTAX, 0, "simulation", NULL);
  /* libyaml scans ahead: the error comes before the section is entered. */
  check_text (HEAD "vehicle:\n\tmass: {}\n", MMM_ERROR_SYNTAX, 3, "", NULL);
  check_text (HEAD CAR "---\nmmm_setup: 1\n", MMM_ERROR_SYNTAX, 9, "", "one YAML document");
  check_text ("", MMM_ERROR_MISSING, 1, "mmm_setup", "empty");
  check_text (HEAD "name: \"bad \\q escape\"\n", MMM_ERROR_SYNTAX, 2, "", NULL);
  /* Invalid UTF-8 is a reader error with a byte offset, turned into a mark. */
  check_text (HEAD "name: caf\xe9\n", MMM_ERROR_SYNTAX, 2, "", NULL);
}

static void
test_missing (void)
{
  check_file ("bad/missing-required.yaml", MMM_ERROR_MISSING, 5, "vehicle.mass.cg_height_m",
              "required key 'cg_height_m' is missing from vehicle.mass");
  check_text (CAR, MMM_ERROR_MISSING, -1, "mmm_setup", "required key 'mmm_setup'");
  check_text (HEAD "simulation: {speed_kph: 70}\n", MMM_ERROR_MISSING, -1, "vehicle", NULL);
  check_text (HEAD CAR "simulation: {speed_kph: }\n", MMM_ERROR_MISSING, 9, "simulation.speed_kph",
              "has no value");
  check_text (HEAD "vehicle:\n"
                   "  mass: {mass_kg: 280, front_weight_fraction: 0.47, cg_height_m: 0.28}\n"
                   "  geometry: {wheelbase_m: 1.53, track_front_m: 1.22, track_rear_m: 1.18}\n"
                   "  suspension: {roll_stiffness_front_nm_per_deg: 480, "
                   "roll_stiffness_rear_nm_per_deg: 400}\n"
                   "  tyres:\n"
                   "    front: {model: linear}\n"
                   "    rear: {model: linear, cornering_stiffness_n_per_rad: 45000}\n",
              MMM_ERROR_MISSING, 7, "vehicle.tyres.front.cornering_stiffness_n_per_rad", "linear");
  check_text (HEAD "vehicle:\n"
                   "  mass: {mass_kg: 280, front_weight_fraction: 0.47, cg_height_m: 0.28}\n"
                   "  geometry: {wheelbase_m: 1.53, track_front_m: 1.22, track_rear_m: 1.18}\n"
                   "  suspension: {roll_stiffness_front_nm_per_deg: 480, "
                   "roll_stiffness_rear_nm_per_deg: 400}\n"
                   "  tyres:\n"
                   "    front: {model: linear, cornering_stiffness_n_per_rad: 40000}\n"
                   "    rear: {pressure_kpa: 80}\n",
              MMM_ERROR_MISSING, 8, "vehicle.tyres.rear.tir_file", ".tir");
  check_text (HEAD CAR "mmm_setup: 2\n", MMM_ERROR_DUPLICATE, 9, "mmm_setup", "line 1");
  check_text ("mmm_setup: 2\n" CAR, MMM_ERROR_UNSUPPORTED, 1, "mmm_setup", "version 2");
}

static void
test_duplicate (void)
{
  check_file ("bad/duplicate.yaml", MMM_ERROR_DUPLICATE, 13, "vehicle.geometry.track_front_m",
              "first given at line 11");
  check_text (HEAD CAR "  tyres: {}\n", MMM_ERROR_DUPLICATE, 9, "vehicle.tyres", "line 6");
}

int
main (void)
{
  test_unknown_keys ();
  test_wrong_types ();
  test_syntax ();
  test_missing ();
  test_duplicate ();
  return mmm_test_finish ();
}
