/* Sidecar setup files (MODEL.md §10, docs/setup-format.md): the bundled
 * sidecar loads and survives load -> save -> load; bad sidecars (wheels in a
 * line, CG outside the wheel triangle, passenger outside the vehicle, a car
 * section, a missing key, a range) fail naming the file, line and key. */
#include "test-setup-common.h"

#include "mmm-sidecar-model.h"

/* A sidecar on linear tyres: line numbers are counted in the checks below. */
static const char base[] = "mmm_setup: 1\n"     /* 1 */
                           "vehicle:\n"         /* 2 */
                           "  type: sidecar\n"  /* 3 */
                           "  wheels:\n"        /* 4 */
                           "    front:\n"       /* 5 */
                           "      x_m: 2.175\n" /* 6 */
                           "      y_m: 0.045\n" /* 7 */
                           "      tyre: {model: linear, cornering_stiffness_n_per_rad: 30000}\n"
                           "    rear:\n"    /* 9 */
                           "      x_m: 0\n" /* 10 */
                           "      y_m: 0\n" /* 11 */
                           "      tyre: {model: linear, cornering_stiffness_n_per_rad: 50000}\n"
                           "    side:\n"       /* 13 */
                           "      x_m: 1.15\n" /* 14 */
                           "      y_m: 1.15\n" /* 15 */
                           "      tyre: {model: linear, cornering_stiffness_n_per_rad: 30000}\n"
                           "  masses:\n"                                /* 17 */
                           "    vehicle_mass_kg: 377\n"                 /* 18 */
                           "    vehicle_cg_x_m: 0.94\n"                 /* 19 */
                           "    vehicle_cg_y_m: 0.25\n"                 /* 20 */
                           "    vehicle_cg_height_m: 0.3\n"             /* 21 */
                           "    passenger:\n"                           /* 22 */
                           "      mass_kg: 65\n"                        /* 23 */
                           "      x_m: 0.6\n"                           /* 24 */
                           "      rest: {y_m: 0.55, z_m: 0.3}\n"        /* 25 */
                           "      left_turn: {y_m: 1.0, z_m: 0.25}\n"   /* 26 */
                           "      right_turn: {y_m: -0.1, z_m: 0.45}\n" /* 27 */
                           "      ay_shift_g: 0.5\n"                    /* 28 */
                           "  chassis: {handlebar_ratio: 1}\n"          /* 29 */
                           "simulation:\n"                              /* 30 */
                           "  speed_kph: 95\n"                          /* 31 */
                           "  delta_deg: {min: -20, step: 2, max: 20}\n";

/* base with the first line containing match replaced by line. */
static void
replace (const char *match, const char *line, char *text, size_t size)
{
  const char *at = strstr (base, match);
  MMM_CHECK_MSG (at != NULL, "'%s' not in the base text", match);
  if (at == NULL)
    {
      snprintf (text, size, "%s", base);
      return;
    }
  const char *start = at;
  while (start > base && start[-1] != '\n')
    start--;
  const char *end = strchr (at, '\n');
  snprintf (text, size, "%.*s%s\n%s", (int)(start - base), base, line, end + 1);
}

static void
check_bad (const char *match, const char *line, MmmStatus status, int expect_line,
           const char *field, const char *message)
{
  char text[4096];
  replace (match, line, text, sizeof text);
  MmmSetup setup;
  MmmError error;
  MmmStatus got = setup_test_load_text (text, &setup, &error);
  MMM_CHECK_MSG (got == status, "'%s' gave %s (%s)", line, mmm_status_name (got), error.message);
  if (got != MMM_OK)
    {
      SETUP_CHECK_ERROR (error, status, expect_line, field, message);
      MMM_CHECK (strcmp (error.file, "inline.yaml") == 0);
    }
  mmm_setup_clear (&setup);
}

static void
test_base (void)
{
  MmmSetup setup;
  MmmError error;
  MMM_CHECK_MSG (setup_test_load_text (base, &setup, &error) == MMM_OK, "%s: %s", error.field,
                 error.message);
  MMM_CHECK (setup.vehicle_type == MMM_VEHICLE_SIDECAR);
  MMM_CHECK (setup.sidecar.side.y_m == 1.15);
  MMM_CHECK (setup.sidecar.passenger_left_y_m == 1.0);
  MMM_CHECK (setup.sidecar.rear_wheel_driven); /* the default */
  mmm_setup_clear (&setup);
  /* without turn positions the passenger stays at rest */
  char text[4096];
  replace ("left_turn", "", text, sizeof text);
  MMM_CHECK (setup_test_load_text (text, &setup, &error) == MMM_OK);
  MMM_CHECK (setup.sidecar.passenger_left_y_m == 0.55 && setup.sidecar.passenger_left_z_m == 0.3);
  mmm_setup_clear (&setup);
}

static void
test_errors (void)
{
  /* all three wheels in a line (the side wheel on the front-rear line) */
  check_bad ("      y_m: 1.15", "      y_m: 0.0239", MMM_ERROR_RANGE, 15, "vehicle.wheels.side.y_m",
             "in a line");
  /* the CG outside the wheel triangle, beyond the front-rear edge */
  check_bad ("vehicle_cg_y_m", "    vehicle_cg_y_m: -0.4", MMM_ERROR_RANGE, 20,
             "vehicle.masses.vehicle_cg_y_m", "outside the triangle");
  /* and beyond the rear-side edge (fore and aft) */
  check_bad ("vehicle_cg_x_m", "    vehicle_cg_x_m: -0.3", MMM_ERROR_RANGE, 19,
             "vehicle.masses.vehicle_cg_x_m", "outside the triangle");
  /* passenger positions outside the vehicle */
  check_bad ("left_turn", "      left_turn: {y_m: 2.0, z_m: 0.25}", MMM_ERROR_RANGE, 26,
             "vehicle.masses.passenger.left_turn.y_m", "outside the vehicle");
  check_bad ("right_turn", "      right_turn: {y_m: -0.7, z_m: 0.45}", MMM_ERROR_RANGE, 27,
             "vehicle.masses.passenger.right_turn.y_m", "outside the vehicle");
  check_bad ("      x_m: 0.6", "      x_m: 3.5", MMM_ERROR_RANGE, 24,
             "vehicle.masses.passenger.x_m", "outside the vehicle");
  check_bad ("rest:", "      rest: {y_m: 0.55, z_m: -0.3}", MMM_ERROR_RANGE, 25,
             "vehicle.masses.passenger.rest.z_m", "0 or more");
  /* usual range errors */
  check_bad ("chassis", "  chassis: {handlebar_ratio: 0}", MMM_ERROR_RANGE, 29,
             "vehicle.chassis.handlebar_ratio", "greater than 0");
  check_bad ("vehicle_cg_height_m", "    vehicle_cg_height_m: 0", MMM_ERROR_RANGE, 21,
             "vehicle.masses.vehicle_cg_height_m", NULL);
  check_bad ("mass_kg: 65", "      mass_kg: -65", MMM_ERROR_RANGE, 23,
             "vehicle.masses.passenger.mass_kg", NULL);
  /* a missing key, at its section's line */
  check_bad ("vehicle_mass_kg", "", MMM_ERROR_MISSING, 17, "vehicle.masses.vehicle_mass_kg",
             "input: cg");
  check_bad ("      x_m: 2.175", "", MMM_ERROR_MISSING, 5, "vehicle.wheels.front.x_m", NULL);
  /* corner weights need their section */
  check_bad ("vehicle_mass_kg", "    input: corner_weights", MMM_ERROR_MISSING, 17,
             "vehicle.masses.corner_weights", "corner_weights");
  /* a car's section in a sidecar */
  check_bad ("  chassis", "  mass: {mass_kg: 280}", MMM_ERROR_UNKNOWN_KEY, 29, "vehicle.mass",
             "belongs to car setups");
  /* an unknown key in a sidecar section */
  check_bad ("ay_shift_g", "      ay_shift: 0.5", MMM_ERROR_UNKNOWN_KEY, 28,
             "vehicle.masses.passenger.ay_shift", "ay_shift_g");
}

/* data/setups/sidecar.yaml: loads, runs through the model, round-trips. */
static void
test_bundled (void)
{
  const char *datadir = getenv ("MMM_DATADIR");
  if (datadir == NULL)
    return;
  char path[4096];
  snprintf (path, sizeof path, "%s/setups/sidecar.yaml", datadir);
  MmmSetup a, b;
  MmmError error;
  MMM_CHECK_MSG (mmm_setup_load_file (path, &a, &error) == MMM_OK, "%s: %s: %s", error.file,
                 error.field, error.message);
  MMM_CHECK (a.vehicle_type == MMM_VEHICLE_SIDECAR);
  MMM_CHECK (a.sidecar.mass_input == MMM_SIDECAR_MASS_CORNER_WEIGHTS);
  MMM_CHECK (a.sidecar.side.tyre.tir.fittyp == 61);
  MmmSidecarModel sc;
  MMM_CHECK (mmm_sidecar_model_init (&sc, &a.sidecar, &error) == MMM_OK);
  MMM_CHECK_CLOSE (sc.mass_kg, 442, 1e-12, 0);
  MMM_CHECK (sc.left[MMM_SIDECAR_SIDE] && !sc.left[MMM_SIDECAR_REAR]);

  char *text = NULL;
  MMM_CHECK (mmm_setup_save_string (&a, &text, &error) == MMM_OK);
  if (text != NULL)
    {
      char dir[4096];
      snprintf (dir, sizeof dir, "%s/setups", datadir);
      MMM_CHECK_MSG (mmm_setup_load_string (text, strlen (text), "saved.yaml", dir, &b, &error)
                         == MMM_OK,
                     "%s: %s\n%s", error.field, error.message, text);
      MMM_CHECK (memcmp (&a.sidecar, &b.sidecar, sizeof a.sidecar) == 0);
      MMM_CHECK (memcmp (&a.simulation, &b.simulation, sizeof a.simulation) == 0);
      MMM_CHECK (strstr (text, "corner_weights:") != NULL);
      MMM_CHECK (strstr (text, "suspension") == NULL); /* no car sections */
      mmm_setup_clear (&b);
      free (text);
    }
  mmm_setup_clear (&a);
}

int
main (void)
{
  test_base ();
  test_errors ();
  test_bundled ();
  return mmm_test_finish ();
}
