/* Setting and reading setup values by key path and derived parameters
 * (mmm-setup-path.h), and the study reader's errors with their lines. */
#include <math.h>

#include "mmm-setup-path.h"
#include "mmm-setup-yaml.h"
#include "mmm-study.h"
#include "test-study-common.h"

static void
test_plain_paths (const MmmSetup *base)
{
  MmmSetup s;
  MmmError error;
  mmm_setup_copy (&s, base);
  /* Units convert as the reader converts them: 480 N·m/deg and 40 km/h. */
  MMM_CHECK (
      mmm_setup_set_by_path (&s, "vehicle.suspension.roll_stiffness_front_nm_per_deg", 500, &error)
      == MMM_OK);
  MMM_CHECK (s.car.roll_stiffness_front_nm_per_rad == 500 * (180.0 / M_PI));
  MMM_CHECK (mmm_setup_set_by_path (&s, "simulation.speed_kph", 40, &error) == MMM_OK);
  MMM_CHECK (s.simulation.speed_mps == 40 / 3.6);
  MMM_CHECK (mmm_setup_set_by_path (&s, "vehicle.tyres.front.pressure_kpa", 90, &error) == MMM_OK);
  MMM_CHECK (s.car.tyre_front.pressure_pa == 90000.0 && s.car.tyre_rear.pressure_pa == 83000.0);
  double v = 0;
  MMM_CHECK (mmm_setup_get_by_path (&s, "vehicle.alignment.static_camber_front_deg", &v, &error)
             == MMM_OK);
  MMM_CHECK_CLOSE (v, -1.5, 1e-15, 0);
  MMM_CHECK (mmm_setup_set_by_path (&s, "simulation.max_iterations", 300, &error) == MMM_OK);
  MMM_CHECK (s.simulation.max_iterations == 300);

  /* Unknown keys name the closest one; sections, text and the other
     vehicle's keys are refused. */
  MMM_CHECK (
      mmm_setup_set_by_path (&s, "vehicle.suspension.roll_stiffness_front_nm_per_degg", 1, &error)
      == MMM_ERROR_UNKNOWN_KEY);
  MMM_CHECK_MSG (
      strstr (error.message, "did you mean 'vehicle.suspension.roll_stiffness_front_nm_per_deg'")
          != NULL,
      "%s", error.message);
  MMM_CHECK (mmm_setup_set_by_path (&s, "vehicle.mass.cg_height", 0.3, &error)
             == MMM_ERROR_UNKNOWN_KEY);
  MMM_CHECK_MSG (strstr (error.message, "cg_height_m") != NULL, "%s", error.message);
  MMM_CHECK (mmm_setup_set_by_path (&s, "vehicle.mass", 1, &error) == MMM_ERROR_UNKNOWN_KEY);
  MMM_CHECK (mmm_setup_set_by_path (&s, "vehicle.tyres.front.tir_file", 1, &error)
             == MMM_ERROR_TYPE);
  MMM_CHECK (mmm_setup_set_by_path (&s, "vehicle.wheels.front.x_m", 1, &error)
             == MMM_ERROR_UNSUPPORTED);
  MMM_CHECK (mmm_setup_set_by_path (&s, "derived.roll_share_pct", 1, &error)
             == MMM_ERROR_UNKNOWN_KEY);
  MMM_CHECK (mmm_setup_set_by_path (&s, "derived.roll_stiffnes_front_share_pct", 1, &error)
             == MMM_ERROR_UNKNOWN_KEY);
  MMM_CHECK_MSG (strstr (error.message, "derived.roll_stiffness_front_share_pct") != NULL, "%s",
                 error.message);
  mmm_setup_clear (&s);
}

static void
test_derived (const MmmSetup *base)
{
  MmmSetup s;
  MmmError error;
  mmm_setup_copy (&s, base);
  double total = s.car.roll_stiffness_front_nm_per_rad + s.car.roll_stiffness_rear_nm_per_rad;
  MMM_CHECK (mmm_setup_set_by_path (&s, "derived.roll_stiffness_front_share_pct", 45, &error)
             == MMM_OK);
  double kf = s.car.roll_stiffness_front_nm_per_rad, kr = s.car.roll_stiffness_rear_nm_per_rad;
  MMM_CHECK_CLOSE (100 * kf / (kf + kr), 45, 1e-13, 0);
  MMM_CHECK_CLOSE (kf + kr, total, 1e-14, 0);
  MMM_CHECK_CLOSE (kf * M_PI / 180, 0.45 * 880, 1e-13, 0);
  double share;
  MMM_CHECK (mmm_setup_get_by_path (&s, "derived.roll_stiffness_front_share_pct", &share, &error)
             == MMM_OK);
  MMM_CHECK_CLOSE (share, 45, 1e-13, 0);
  MMM_CHECK (mmm_setup_set_by_path (&s, "derived.roll_stiffness_total_nm_per_deg", 1000, &error)
             == MMM_OK);
  kf = s.car.roll_stiffness_front_nm_per_rad, kr = s.car.roll_stiffness_rear_nm_per_rad;
  MMM_CHECK_CLOSE ((kf + kr) * M_PI / 180, 1000, 1e-13, 0);
  MMM_CHECK_CLOSE (100 * kf / (kf + kr), 45, 1e-12, 0);

  /* Ackermann in the quadratic map: c2 = eps (t_f / 2l) c1^2 pi/180, both wheels. */
  MMM_CHECK (mmm_setup_set_by_path (&s, "derived.ackermann_factor", 1, &error) == MMM_OK);
  double c2 = 1.22 / (2 * 1.53) * 0.22 * 0.22 * M_PI / 180;
  MMM_CHECK_CLOSE (s.car.steer_left_c2, c2, 1e-14, 0);
  MMM_CHECK_CLOSE (s.car.steer_right_c2, -c2, 1e-14, 0);
  double eps;
  MMM_CHECK (mmm_setup_get_by_path (&s, "derived.ackermann_factor", &eps, &error) == MMM_OK);
  MMM_CHECK_CLOSE (eps, 1, 1e-14, 0);
  /* The bundled car's 0.0001 is about 0.3 of kinematic. */
  MMM_CHECK (mmm_setup_get_by_path (base, "derived.ackermann_factor", &eps, &error) == MMM_OK);
  MMM_CHECK_CLOSE (eps, 0.3, 0.05, 0);

  MMM_CHECK (mmm_setup_set_by_path (&s, "derived.tyre_pressure_kpa", 70, &error) == MMM_OK);
  MMM_CHECK (s.car.tyre_front.pressure_pa == 70000 && s.car.tyre_rear.pressure_pa == 70000);
  MMM_CHECK (mmm_setup_set_by_path (&s, "derived.friction_scale", 0.7, &error) == MMM_OK);
  MMM_CHECK (s.car.tyre_front.friction_scale == 0.7 && s.car.tyre_rear.friction_scale == 0.7);
  MMM_CHECK (mmm_setup_set_by_path (&s, "derived.static_camber_front_deg", -2, &error) == MMM_OK);
  MMM_CHECK (s.car.static_camber_front_rad == -2 * (M_PI / 180));
  MMM_CHECK (mmm_setup_set_by_path (&s, "derived.aero_balance_front_pct", 40, &error) == MMM_OK);
  MMM_CHECK_CLOSE (s.car.aero_balance_front, 0.4, 1e-15, 0);
  MMM_CHECK (mmm_setup_set_by_path (&s, "derived.cg_height_m", 0.3, &error) == MMM_OK);
  MMM_CHECK (s.car.cg_height_m == 0.3);
  MMM_CHECK (mmm_setup_set_by_path (&s, "derived.speed_kph", 50, &error) == MMM_OK);
  MMM_CHECK (s.simulation.speed_mps == 50 / 3.6);
  MMM_CHECK (mmm_setup_validate (&s, &error) == MMM_OK);
  mmm_setup_clear (&s);
}

/* A study text with the base setup at setup_path and one parameter. */
static MmmStatus
test_study (const char *setup_path, const char *parameter, MmmStudy *study, MmmError *error)
{
  char text[4096];
  snprintf (text, sizeof text,
            "mmm_study: 1\n" /* line 1 */
            "setup: %s\n"    /* line 2 */
            "parameters:\n"  /* line 3 */
            "%s"             /* from line 4 */
            "kpis: [grip_g]\n",
            setup_path, parameter);
  return mmm_study_load_string (text, strlen (text), "test.yaml", ".", study, error);
}

static void
test_study_errors (const char *setup_path)
{
  MmmStudy *study = calloc (1, sizeof *study);
  MmmError error;
  MMM_CHECK (test_study (setup_path,
                         "  - path: vehicle.suspension.roll_stiffness_front_nm_per_degg\n"
                         "    values: [400, 500]\n",
                         study, &error)
             == MMM_ERROR_UNKNOWN_KEY);
  MMM_CHECK_MSG (error.line == 4 && strstr (error.message, "did you mean") != NULL, "line %d: %s",
                 error.line, error.message);
  MMM_CHECK (strcmp (error.file, "test.yaml") == 0);

  MMM_CHECK (test_study (setup_path,
                         "  - path: simulation.speed_kph\n"
                         "    range: {min: 80, step: 10, max: 40}\n",
                         study, &error)
             == MMM_ERROR_RANGE);
  MMM_CHECK_MSG (error.line == 5 && strstr (error.message, "empty range") != NULL, "line %d: %s",
                 error.line, error.message);
  MMM_CHECK (test_study (setup_path,
                         "  - path: simulation.speed_kph\n"
                         "    range: {min: 40, step: 0, max: 80}\n",
                         study, &error)
             == MMM_ERROR_RANGE);
  MMM_CHECK (error.line == 5);
  MMM_CHECK (
      test_study (setup_path, "  - path: simulation.speed_kph\n    values: []\n", study, &error)
      == MMM_ERROR_RANGE);
  MMM_CHECK_MSG (error.line == 5 && strstr (error.message, "empty") != NULL, "line %d: %s",
                 error.line, error.message);
  MMM_CHECK (
      test_study (setup_path, "  - path: simulation.speed_kph\n    valeus: [40]\n", study, &error)
      == MMM_ERROR_UNKNOWN_KEY);
  MMM_CHECK_MSG (error.line == 5 && strstr (error.message, "'values'") != NULL, "line %d: %s",
                 error.line, error.message);
  MMM_CHECK (test_study (setup_path,
                         "  - {path: simulation.speed_kph, values: [1]}\n"
                         "  - {path: derived.speed_kph, values: [1]}\n"
                         "  - {path: derived.cg_height_m, values: [1]}\n",
                         study, &error)
             == MMM_ERROR_RANGE);
  MMM_CHECK (error.line == 4);

  /* A good one: values as written, ranges as min + i step. */
  MMM_CHECK (test_study (setup_path,
                         "  - path: derived.roll_stiffness_front_share_pct\n"
                         "    range: {min: 40, step: 2.5, max: 55}\n"
                         "  - {path: simulation.speed_kph, values: [40, 80]}\n",
                         study, &error)
             == MMM_OK);
  const MmmStudySweep *sw = &study->sweeps[0];
  MMM_CHECK (study->n_sweeps == 1 && sw->n_parameters == 2 && mmm_study_sweep_variants (sw) == 14);
  MMM_CHECK (sw->parameters[0].values[2] == 45 && sw->parameters[0].values[6] == 55);
  MMM_CHECK (mmm_study_variant_value (sw, 5, 0) == 45 && mmm_study_variant_value (sw, 5, 1) == 80);
  MMM_CHECK (study->n_kpis == 1 && strcmp (study->kpis[0], "grip_g") == 0);
  mmm_study_clear (study);
  free (study);
}

int
main (void)
{
  char path[4096];
  study_test_data ("setups/fsae.yaml", path, sizeof path);
  MmmSetup base;
  MmmError error;
  if (mmm_setup_load_file (path, &base, &error) != MMM_OK)
    {
      char buf[2048];
      fprintf (stderr, "%s\n", mmm_error_format (&error, buf, sizeof buf));
      return 1;
    }
  test_plain_paths (&base);
  test_derived (&base);
  test_study_errors (path);
  mmm_setup_clear (&base);
  return mmm_test_finish ();
}
