/* Out-of-range values: each class of range and consistency check, read from
 * a file (the error names the key's line) and checked on a struct by
 * mmm_setup_validate (the GUI's path: the key but no line). */
#include <math.h>

#include "test-setup-common.h"

static const char base[] = "mmm_setup: 1\n"
                           "vehicle:\n"
                           "  mass:\n"
                           "    mass_kg: 280\n"
                           "    front_weight_fraction: 0.47\n"
                           "    cg_height_m: 0.28\n"
                           "  geometry:\n"
                           "    wheelbase_m: 1.53\n"
                           "    track_front_m: 1.22\n"
                           "    track_rear_m: 1.18\n"
                           "  suspension:\n"
                           "    unsprung_mass_front_kg: 18\n"
                           "    unsprung_mass_rear_kg: 18\n"
                           "    unsprung_cg_height_front_m: 0.2\n"
                           "    unsprung_cg_height_rear_m: 0.2\n"
                           "    roll_stiffness_front_nm_per_deg: 480\n"
                           "    roll_stiffness_rear_nm_per_deg: 400\n"
                           "  steering:\n"
                           "    mode: ratio_ackermann\n"
                           "    steering_ratio: 0.22\n"
                           "  alignment:\n"
                           "    static_camber_front_deg: -1.5\n"
                           "  aero:\n"
                           "    aero_balance_front: 0.45\n"
                           "  tyres:\n"
                           "    front:\n"
                           "      model: linear\n"
                           "      cornering_stiffness_n_per_rad: 40000\n"
                           "      friction_scale: 1\n"
                           "    rear:\n"
                           "      model: mf61\n"
                           "      tir_file: tyres/minimal.tir\n"
                           "      pressure_kpa: 83\n"
                           "simulation:\n"
                           "  speed_kph: 70\n"
                           "  delta_deg: {min: -80, step: 5, max: 80}\n"
                           "  beta_deg: {min: -6, step: 0.5, max: 6}\n"
                           "  relaxation: 0.5\n"
                           "  tolerance_mps2: 1.0e-6\n"
                           "  max_iterations: 200\n";

/* base with the line containing match replaced by line, and optionally the
   one containing match2 by line2. */
static void
setup_test_replace (const char *text_in, const char *match, const char *line, char *text,
                    size_t size, int *line_number)
{
  const char *at = strstr (text_in, match);
  MMM_CHECK_MSG (at != NULL, "'%s' is not in the base setup", match);
  if (at == NULL)
    {
      snprintf (text, size, "%s", text_in);
      return;
    }
  const char *start = at;
  while (start > text_in && start[-1] != '\n')
    start--;
  const char *end = strchr (at, '\n');
  *line_number = 1;
  for (const char *p = text_in; p < start; p++)
    *line_number += *p == '\n';
  snprintf (text, size, "%.*s%s\n%s", (int)(start - text_in), text_in, line, end + 1);
}

/* The loader must fail with status on expect_line (0: the replaced line),
   naming field and saying message. */
static void
check_replaced2 (const char *match, const char *line, const char *match2, const char *line2,
                 int expect_line, MmmStatus status, const char *field, const char *message)
{
  char text[4096], first[4096];
  int line_number = 0, unused = 0;
  setup_test_replace (base, match, line, first, sizeof first, &line_number);
  if (match2 != NULL)
    setup_test_replace (first, match2, line2, text, sizeof text, &unused);
  else
    snprintf (text, sizeof text, "%s", first);
  MmmSetup setup;
  MmmError error;
  MmmStatus got = setup_test_load_text (text, &setup, &error);
  MMM_CHECK_MSG (got == status, "'%s' gave %s", line, mmm_status_name (got));
  if (status != MMM_OK)
    {
      SETUP_CHECK_ERROR (error, status, expect_line ? expect_line : line_number, field, message);
      MMM_CHECK (setup_test_is_zeroed (&setup));
    }
  mmm_setup_clear (&setup);
}

static void
check_replaced (const char *match, const char *line, MmmStatus status, const char *field,
                const char *message)
{
  check_replaced2 (match, line, NULL, NULL, 0, status, field, message);
}

static void
test_file_ranges (void)
{
  MmmSetup setup;
  MmmError error;
  char buf[1200];
  MMM_CHECK_MSG (setup_test_load_text (base, &setup, &error) == MMM_OK, "%s",
                 mmm_error_format (&error, buf, sizeof buf));
  mmm_setup_clear (&setup);

  char path[1024];
  MMM_CHECK (mmm_setup_load_file (setup_test_path ("bad/negative-mass.yaml", path, sizeof path),
                                  &setup, &error)
             == MMM_ERROR_RANGE);
  SETUP_CHECK_ERROR (error, MMM_ERROR_RANGE, 6, "vehicle.mass.mass_kg", "greater than 0 (is -280)");

  /* Masses and lengths. */
  check_replaced ("mass_kg: 280", "    mass_kg: 0", MMM_ERROR_RANGE, "vehicle.mass.mass_kg",
                  "greater than 0");
  check_replaced ("wheelbase_m", "    wheelbase_m: 0", MMM_ERROR_RANGE,
                  "vehicle.geometry.wheelbase_m", "greater than 0");
  check_replaced ("track_rear_m", "    track_rear_m: -1.18", MMM_ERROR_RANGE,
                  "vehicle.geometry.track_rear_m", NULL);
  check_replaced ("cg_height_m", "    cg_height_m: 0", MMM_ERROR_RANGE, "vehicle.mass.cg_height_m",
                  NULL);
  check_replaced ("unsprung_mass_front_kg", "    unsprung_mass_front_kg: -1", MMM_ERROR_RANGE,
                  "vehicle.suspension.unsprung_mass_front_kg", "0 or more");
  check_replaced ("mass_kg: 280", "    mass_kg: 1e999", MMM_ERROR_RANGE, "vehicle.mass.mass_kg",
                  "too large");

  /* Fractions. */
  check_replaced ("front_weight_fraction", "    front_weight_fraction: 1.2", MMM_ERROR_RANGE,
                  "vehicle.mass.front_weight_fraction", "between 0 and 1");
  check_replaced ("front_weight_fraction", "    front_weight_fraction: 0", MMM_ERROR_RANGE,
                  "vehicle.mass.front_weight_fraction", "between 0 and 1");
  check_replaced ("aero_balance_front", "    aero_balance_front: -0.1", MMM_ERROR_RANGE,
                  "vehicle.aero.aero_balance_front", "between 0 and 1");

  /* Roll: the sprung mass must exist and not roll over (MODEL.md §5). With
     m_s = 280 - 36 = 244 kg, h_s = (280 0.28 - 36 0.2) / 244 = 0.29180 m and
     roll centres on the ground, m_s g h2 = 12.1865 N·m/deg. */
  check_replaced2 ("roll_stiffness_front", "    roll_stiffness_front_nm_per_deg: 5",
                   "roll_stiffness_rear", "    roll_stiffness_rear_nm_per_deg: 7.1", 0,
                   MMM_ERROR_RANGE, "vehicle.suspension.roll_stiffness_front_nm_per_deg",
                   "= 12.1 N·m/deg must exceed m_s g h2 = 12.1865 N·m/deg");
  check_replaced2 ("roll_stiffness_front", "    roll_stiffness_front_nm_per_deg: 5",
                   "roll_stiffness_rear", "    roll_stiffness_rear_nm_per_deg: 7.2", 0, MMM_OK, "",
                   NULL);
  check_replaced ("roll_stiffness_rear", "    roll_stiffness_rear_nm_per_deg: -400",
                  MMM_ERROR_RANGE, "vehicle.suspension.roll_stiffness_rear_nm_per_deg",
                  "0 or more");
  check_replaced ("unsprung_mass_rear_kg", "    unsprung_mass_rear_kg: 270", MMM_ERROR_RANGE,
                  "vehicle.suspension.unsprung_mass_rear_kg", "no sprung mass");
  check_replaced2 ("unsprung_cg_height_rear_m", "    unsprung_cg_height_rear_m: 5", NULL, NULL, 6,
                   MMM_ERROR_RANGE, "vehicle.mass.cg_height_m", "sprung mass's CG");

  /* Steering, angles, tyres. */
  check_replaced ("steering_ratio", "    steering_ratio: 0", MMM_ERROR_RANGE,
                  "vehicle.steering.steering_ratio", NULL);
  check_replaced ("static_camber_front_deg", "    static_camber_front_deg: 95", MMM_ERROR_RANGE,
                  "vehicle.alignment.static_camber_front_deg", "-90 and 90");
  check_replaced ("cornering_stiffness", "      cornering_stiffness_n_per_rad: 0", MMM_ERROR_RANGE,
                  "vehicle.tyres.front.cornering_stiffness_n_per_rad", "linear tyre");
  check_replaced ("friction_scale", "      friction_scale: 0", MMM_ERROR_RANGE,
                  "vehicle.tyres.front.friction_scale", NULL);
  check_replaced ("pressure_kpa", "      pressure_kpa: -83", MMM_ERROR_RANGE,
                  "vehicle.tyres.rear.pressure_kpa", "INFLPRES");
  /* A car's sections in a sidecar setup (MODEL.md §10 has its own). */
  check_replaced2 ("vehicle:", "vehicle:\n  type: sidecar", NULL, NULL, 4, MMM_ERROR_UNKNOWN_KEY,
                   "vehicle.mass", "belongs to car setups");

  /* The grid. */
  check_replaced ("delta_deg", "  delta_deg: {min: -80, step: 0, max: 80}", MMM_ERROR_RANGE,
                  "simulation.delta_deg.step", "greater than 0");
  check_replaced ("delta_deg", "  delta_deg: {min: -80, step: -5, max: 80}", MMM_ERROR_RANGE,
                  "simulation.delta_deg.step", "min up to max");
  check_replaced ("delta_deg", "  delta_deg: {min: 80, step: 5, max: -80}", MMM_ERROR_RANGE,
                  "simulation.delta_deg.max", "below min");
  check_replaced ("beta_deg", "  beta_deg: {min: 6, step: 0.5, max: -6}", MMM_ERROR_RANGE,
                  "simulation.beta_deg.max", "below min");
  check_replaced ("delta_deg", "  delta_deg: {min: -80, step: 0.001, max: 80}", MMM_ERROR_RANGE,
                  "simulation.delta_deg.step", "160001 x 25 = 4000025 points");
  check_replaced ("beta_deg", "  beta_deg: {min: -6, step: 0.0001, max: 6}", MMM_ERROR_RANGE,
                  "simulation.beta_deg.step", "more than 200000");
  check_replaced ("beta_deg", "  beta_deg: {min: -95, step: 0.5, max: 6}", MMM_ERROR_RANGE,
                  "simulation.beta_deg.min", "-90 and 90");

  /* Solver settings. */
  check_replaced ("speed_kph", "  speed_kph: 0", MMM_ERROR_RANGE, "simulation.speed_kph",
                  "greater than 0");
  check_replaced ("speed_kph", "  speed_kph: -70", MMM_ERROR_RANGE, "simulation.speed_kph", NULL);
  check_replaced ("relaxation", "  relaxation: 0", MMM_ERROR_RANGE, "simulation.relaxation",
                  "at most 1");
  check_replaced ("relaxation", "  relaxation: 1.5", MMM_ERROR_RANGE, "simulation.relaxation",
                  "at most 1");
  check_replaced ("tolerance_mps2", "  tolerance_mps2: 0", MMM_ERROR_RANGE,
                  "simulation.tolerance_mps2", "greater than 0");
  check_replaced ("tolerance_mps2", "  tolerance_mps2: -1.0e-6", MMM_ERROR_RANGE,
                  "simulation.tolerance_mps2", NULL);
  check_replaced ("max_iterations", "  max_iterations: 0", MMM_ERROR_RANGE,
                  "simulation.max_iterations", "between 1 and");
}

/* The boundaries that are allowed. */
static void
test_file_limits_accepted (void)
{
  static const char *const good[][2] = {
    { "relaxation", "  relaxation: 1" },
    { "aero_balance_front", "    aero_balance_front: 1" },
    { "unsprung_mass_front_kg", "    unsprung_mass_front_kg: 0" },
    { "delta_deg", "  delta_deg: {min: 0, step: 5, max: 0}" },
    { "delta_deg", "  delta_deg: {min: -80, step: 0.025, max: 80}" }, /* 6401 x 25 points */
    { "pressure_kpa", "      pressure_kpa: 0" },                      /* the file's INFLPRES */
  };
  for (size_t i = 0; i < sizeof good / sizeof good[0]; i++)
    {
      const char *at = strstr (base, good[i][0]);
      const char *start = at, *end = strchr (at, '\n');
      while (start > base && start[-1] != '\n')
        start--;
      char text[4096];
      snprintf (text, sizeof text, "%.*s%s\n%s", (int)(start - base), base, good[i][1], end + 1);
      MmmSetup setup;
      MmmError error;
      char buf[1200];
      MMM_CHECK_MSG (setup_test_load_text (text, &setup, &error) == MMM_OK, "'%s': %s", good[i][1],
                     mmm_error_format (&error, buf, sizeof buf));
      mmm_setup_clear (&setup);
    }
}

/* mmm_setup_validate on edited structs, as the GUI calls it. */
static void
test_validate_struct (void)
{
  MmmSetup loaded, s;
  MmmError error;
  MMM_CHECK (setup_test_load_text (base, &loaded, &error) == MMM_OK);
  MMM_CHECK (mmm_setup_validate (&loaded, &error) == MMM_OK);

#define EDIT_CHECK(edit, status, field, message)                                                   \
  do                                                                                               \
    {                                                                                              \
      MMM_CHECK (mmm_setup_copy (&s, &loaded) == MMM_OK);                                          \
      edit;                                                                                        \
      mmm_error_clear (&error);                                                                    \
      MMM_CHECK_MSG (mmm_setup_validate (&s, &error) == (status), "%s", #edit);                    \
      SETUP_CHECK_ERROR (error, status, -1, field, message);                                       \
      MMM_CHECK (error.file[0] == '\0');                                                           \
      mmm_setup_clear (&s);                                                                        \
    }                                                                                              \
  while (0)

  EDIT_CHECK (s.car.mass_kg = -1, MMM_ERROR_RANGE, "vehicle.mass.mass_kg", "is -1");
  EDIT_CHECK (s.car.mass_kg = NAN, MMM_ERROR_RANGE, "vehicle.mass.mass_kg", NULL);
  EDIT_CHECK (s.car.wheelbase_m = 0, MMM_ERROR_RANGE, "vehicle.geometry.wheelbase_m", NULL);
  EDIT_CHECK (s.car.front_weight_fraction = 1, MMM_ERROR_RANGE,
              "vehicle.mass.front_weight_fraction", NULL);
  EDIT_CHECK (
      (s.car.roll_stiffness_front_nm_per_rad = 300, s.car.roll_stiffness_rear_nm_per_rad = 300),
      MMM_ERROR_RANGE, "roll_stiffness_front", "m_s g h2");
  /* In the unit of the file: 2 degrees of toe is shown as 2 deg. */
  EDIT_CHECK (s.car.static_toe_rear_rad = 100 * M_PI / 180, MMM_ERROR_RANGE,
              "vehicle.alignment.static_toe_rear_deg", "is 100 deg");
  EDIT_CHECK (s.simulation.delta_step_deg = 0, MMM_ERROR_RANGE, "simulation.delta_deg.step", NULL);
  EDIT_CHECK (s.simulation.beta_min_deg = 7, MMM_ERROR_RANGE, "simulation.beta_deg.max", NULL);
  EDIT_CHECK (s.simulation.relaxation = 0, MMM_ERROR_RANGE, "simulation.relaxation", NULL);
  EDIT_CHECK (s.simulation.tolerance_mps2 = 0, MMM_ERROR_RANGE, "simulation.tolerance_mps2", NULL);
  EDIT_CHECK (s.simulation.speed_mps = 0, MMM_ERROR_RANGE, "simulation.speed_kph", NULL);
  EDIT_CHECK (s.simulation.max_iterations = -5, MMM_ERROR_RANGE, "simulation.max_iterations", NULL);
  EDIT_CHECK (s.car.tyre_rear.mirror = (MmmTyreMirror)7, MMM_ERROR_RANGE,
              "vehicle.tyres.rear.mirror", NULL);
  /* a sidecar's own values are checked, not the car's (still mmm_setup_init's zeros) */
  EDIT_CHECK (s.vehicle_type = MMM_VEHICLE_SIDECAR, MMM_ERROR_RANGE,
              "vehicle.masses.vehicle_cg_height_m", NULL);
  /* An MF6.1 tyre whose file was not read yet cannot run. */
  EDIT_CHECK ((s.car.tyre_front.model = MMM_TYRE_MODEL_MF61, s.car.tyre_front.tir_file[0] = '\0'),
              MMM_ERROR_MISSING, "vehicle.tyres.front.tir_file", NULL);
  EDIT_CHECK ((s.car.tyre_front.model = MMM_TYRE_MODEL_MF61,
               snprintf (s.car.tyre_front.tir_file, sizeof s.car.tyre_front.tir_file, "x.tir")),
              MMM_ERROR_MISSING, "vehicle.tyres.front.tir_file", "not been read");
  EDIT_CHECK (s.car.tyre_rear.model = MMM_TYRE_MODEL_LINEAR, MMM_ERROR_RANGE,
              "vehicle.tyres.rear.cornering_stiffness_n_per_rad", "linear tyre");
#undef EDIT_CHECK
  mmm_setup_clear (&loaded);
}

int
main (void)
{
  test_file_ranges ();
  test_file_limits_accepted ();
  test_validate_struct ();
  return mmm_test_finish ();
}
