/* Round trips: load -> save -> load gives the identical setup (every field
 * compared) and the second save writes the same text as the first, for the
 * bundled fsae.yaml and for a setup that gives every key a non-default value. */
#include <locale.h>
#include <math.h>

#include "test-setup-common.h"

/* Every key of the format, each with a value that is not its default (so a key
   the writer forgot would come back as the default and fail the comparison),
   numbers with awkward decimals, and notes that need a block scalar. */
static const char every_key[]
    = "mmm_setup: 1\n"
      "name: '2025'\n"
      "notes: |2\n"
      "    indented first line\n"
      "  Ünïcode: φ, δ and β; \"quotes\" and 'apostrophes': #not a comment\n"
      "\n"
      "  after a blank line\n"
      "vehicle:\n"
      "  type: car\n"
      "  mass: {mass_kg: 281.123456789, front_weight_fraction: 0.4712345678901234, "
      "cg_height_m: 0.2812, yaw_inertia_kgm2: 105.5}\n"
      "  geometry: {wheelbase_m: 1.5312, track_front_m: 1.2213, track_rear_m: 1.1814}\n"
      "  suspension:\n"
      "    unsprung_mass_front_kg: 17.5\n"
      "    unsprung_mass_rear_kg: 18.25\n"
      "    unsprung_cg_height_front_m: 0.205\n"
      "    unsprung_cg_height_rear_m: 0.215\n"
      "    roll_centre_height_front_m: -0.005\n"
      "    roll_centre_height_rear_m: 0.0525\n"
      "    roll_stiffness_front_nm_per_deg: 481.7\n"
      "    roll_stiffness_rear_nm_per_deg: 399.3\n"
      "  steering:\n"
      "    mode: ratio_ackermann\n"
      "    left_c1: 0.221\n"
      "    left_c2_per_deg: 1.1e-4\n"
      "    right_c1: 0.219\n"
      "    right_c2_per_deg: -9.5e-5\n"
      "    steering_ratio: 0.2233\n"
      "    ackermann_factor: -0.3\n"
      "  alignment:\n"
      "    static_toe_front_deg: -0.1\n"
      "    static_toe_rear_deg: 0.15\n"
      "    static_camber_front_deg: -1.55\n"
      "    static_camber_rear_deg: -0.95\n"
      "  camber_kinematics:\n"
      "    roll_camber_front_c1: -0.71\n"
      "    roll_camber_front_c2_per_deg: 0.011\n"
      "    roll_camber_rear_c1: -0.76\n"
      "    roll_camber_rear_c2_per_deg: 0.009\n"
      "    kpi_front_deg: 6.3\n"
      "    kpi_front_c1: 0.69\n"
      "    kpi_front_c2_per_deg: -0.012\n"
      "    caster_front_deg: 5.2\n"
      "    caster_front_c1: 0.03\n"
      "  aero:\n"
      "    air_density_kg_per_m3: 1.18\n"
      "    downforce_cla_m2: 3.1\n"
      "    aero_balance_front: 0.44\n"
      "    drag_cda_m2: 1.45\n"
      "  drive:\n"
      "    rear_axle_driven: true\n"
      "  tyres:\n"
      "    front:\n"
      "      model: mf61\n"
      "      tir_file: tyres/minimal.tir\n"
      "      pressure_kpa: 82.7\n"
      "      friction_scale: 0.63\n"
      "      mirror: never\n"
      "      cornering_stiffness_n_per_rad: 41000\n"
      "      camber_stiffness_n_per_rad: 1500\n"
      "      slip_stiffness_n: 52000\n"
      "      rolling_resistance_coefficient: 0.013\n"
      "    rear:\n"
      "      model: linear\n"
      "      tir_file: not-read-for-a-linear-tyre.tir\n"
      "      pressure_kpa: 90\n"
      "      friction_scale: 0.7\n"
      "      mirror: always\n"
      "      cornering_stiffness_n_per_rad: 45000.5\n"
      "      camber_stiffness_n_per_rad: -1200\n"
      "      slip_stiffness_n: 60000\n"
      "      rolling_resistance_coefficient: 0.015\n"
      "simulation:\n"
      "  speed_kph: 63.3\n"
      "  delta_deg: {min: -70, step: 2.5, max: 75}\n"
      "  beta_deg: {min: -5.5, step: 0.25, max: 6.25}\n"
      "  relaxation: 0.35\n"
      "  tolerance_mps2: 1.0e-9\n"
      "  max_iterations: 321\n"
      "  tyre_limits: true\n";

/* load (already done) -> save -> load -> save: identical setup, identical text. */
static void
roundtrip (const MmmSetup *first, const char *name, const char *base_dir)
{
  MmmError error;
  char *text1 = NULL, *text2 = NULL;
  MmmSetup second;
  MMM_CHECK (mmm_setup_save_string (first, &text1, &error) == MMM_OK);
  if (text1 == NULL)
    return;
  MmmStatus status = mmm_setup_load_string (text1, strlen (text1), name, base_dir, &second, &error);
  char buf[1200];
  MMM_CHECK_MSG (status == MMM_OK, "%s\n%s", mmm_error_format (&error, buf, sizeof buf), text1);
  if (status == MMM_OK)
    {
      MMM_CHECK_MSG (setup_test_compare (stderr, first, &second) == 0,
                     "%s changed in the round trip", name);
      MMM_CHECK (mmm_setup_save_string (&second, &text2, &error) == MMM_OK);
      MMM_CHECK_MSG (text2 != NULL && strcmp (text1, text2) == 0,
                     "second save differs:\n%s\n---\n%s", text1, text2 ? text2 : "(none)");
    }
  mmm_setup_clear (&second);
  free (text1);
  free (text2);
}

static void
test_every_key (void)
{
  MmmSetup setup, defaults;
  MmmError error;
  char buf[1200];
  MMM_CHECK (setup_test_struct_sizes_known ());
  MmmStatus status = setup_test_load_text (every_key, &setup, &error);
  MMM_CHECK_MSG (status == MMM_OK, "%s", mmm_error_format (&error, buf, sizeof buf));
  if (status != MMM_OK)
    return;

  /* Each value landed in its field, in SI. */
  MMM_CHECK (strcmp (setup.name, "2025") == 0);
  MMM_CHECK (setup.notes != NULL
             && strncmp (setup.notes, "  indented first line\nÜnïcode", 29) == 0);
  MMM_CHECK (setup.notes != NULL && strstr (setup.notes, "\n\nafter a blank line\n") != NULL);
  MMM_CHECK_CLOSE (setup.car.mass_kg, 281.123456789, 0, 0);
  MMM_CHECK_CLOSE (setup.car.roll_stiffness_front_nm_per_rad, 481.7 * 180 / M_PI, 1e-15, 0);
  MMM_CHECK_CLOSE (setup.car.static_toe_front_rad, -0.1 * M_PI / 180, 1e-15, 0);
  MMM_CHECK_CLOSE (setup.car.tyre_front.pressure_pa, 82700, 1e-15, 0);
  MMM_CHECK_CLOSE (setup.simulation.speed_mps, 63.3 / 3.6, 1e-15, 0);
  MMM_CHECK (setup.car.steering_mode == MMM_STEERING_RATIO_ACKERMANN);
  MMM_CHECK (setup.car.tyre_front.mirror == MMM_TYRE_MIRROR_OFF);
  MMM_CHECK (setup.car.tyre_rear.mirror == MMM_TYRE_MIRROR_ON);
  MMM_CHECK (setup.car.tyre_front.tir.fittyp == 61);
  MMM_CHECK (setup.car.tyre_rear.tir.fittyp == 0); /* a linear tyre reads no file */
  MMM_CHECK (setup.car.rear_axle_driven && setup.simulation.use_tyre_limits);
  MMM_CHECK (setup.simulation.max_iterations == 321);

  /* No field kept its default: every key reached the struct. */
  mmm_setup_init (&defaults);
  MMM_CHECK (setup_test_compare (NULL, &setup, &defaults) > 60);

  char dir[1024];
  roundtrip (&setup, "inline.yaml", setup_test_path ("", dir, sizeof dir));

  /* The text keeps the user's short decimals and the notes as a block. */
  char *text = NULL;
  MMM_CHECK (mmm_setup_save_string (&setup, &text, &error) == MMM_OK);
  if (text != NULL)
    {
      static const char *const expected[] = {
        "static_toe_front_deg: -0.1\n",
        "speed_kph: 63.3\n",
        "pressure_kpa: 82.7\n",
        "tolerance_mps2: 1.0e-9\n",
        "left_c2_per_deg: 0.00011\n",
        "notes: |2\n",
        "delta_deg: {min: -70, step: 2.5, max: 75}\n",
        "name: '2025'\n",
        "roll_stiffness_front_nm_per_deg: 481.7\n",
        "mass_kg: 281.123456789\n",
      };
      for (size_t i = 0; i < sizeof expected / sizeof expected[0]; i++)
        MMM_CHECK_MSG (strstr (text, expected[i]) != NULL, "saved text lacks '%s':\n%s",
                       expected[i], text);
    }
  free (text);
  mmm_setup_clear (&setup);
}

static void
test_bundled (void)
{
  const char *datadir = getenv ("MMM_DATADIR");
  if (datadir == NULL)
    MMM_TEST_SKIP ("MMM_DATADIR is not set (run through meson test)");
  char path[1024], dir[1024];
  snprintf (path, sizeof path, "%s/setups/fsae.yaml", datadir);
  snprintf (dir, sizeof dir, "%s/setups", datadir);
  MmmSetup setup;
  MmmError error;
  char buf[1200];
  MmmStatus status = mmm_setup_load_file (path, &setup, &error);
  MMM_CHECK_MSG (status == MMM_OK, "%s", mmm_error_format (&error, buf, sizeof buf));
  if (status != MMM_OK)
    return;
  MMM_CHECK (strcmp (setup.path, path) == 0);
  MMM_CHECK (setup.notes != NULL && strstr (setup.notes, "Not a specific team's car") != NULL);
  roundtrip (&setup, path, dir);

  /* The saved text of the bundled file keeps its values as written. */
  char *text = NULL;
  MMM_CHECK (mmm_setup_save_string (&setup, &text, &error) == MMM_OK);
  if (text != NULL)
    {
      static const char *const expected[] = {
        "mass_kg: 280\n",
        "static_toe_front_deg: -0.1\n",
        "static_camber_rear_deg: -1\n",
        "roll_stiffness_front_nm_per_deg: 480\n",
        "speed_kph: 70\n",
        "tir_file: ../tyres/fsae-10in-slick.tir\n",
        "pressure_kpa: 83\n",
        "beta_deg: {min: -6, step: 0.5, max: 6}\n",
        "tolerance_mps2: 1.0e-6\n",
      };
      for (size_t i = 0; i < sizeof expected / sizeof expected[0]; i++)
        MMM_CHECK_MSG (strstr (text, expected[i]) != NULL, "saved text lacks '%s':\n%s",
                       expected[i], text);
    }
  free (text);
  mmm_setup_clear (&setup);
}

/* Notes: absent stays NULL, empty stays "", and values set outside a file
   (the GUI) settle after one save. */
static void
test_edge_values (void)
{
  static const char base[]
      = "mmm_setup: 1\n"
        "vehicle:\n"
        "  mass: {mass_kg: 280, front_weight_fraction: 0.47, cg_height_m: 0.28}\n"
        "  geometry: {wheelbase_m: 1.53, track_front_m: 1.22, track_rear_m: 1.18}\n"
        "  suspension: {roll_stiffness_front_nm_per_deg: 480, "
        "roll_stiffness_rear_nm_per_deg: 400}\n"
        "  tyres:\n"
        "    front: {model: linear, cornering_stiffness_n_per_rad: 40000}\n"
        "    rear: {model: linear, cornering_stiffness_n_per_rad: 40000}\n";
  MmmSetup setup;
  MmmError error;
  char dir[1024];
  setup_test_path ("", dir, sizeof dir);
  MMM_CHECK (setup_test_load_text (base, &setup, &error) == MMM_OK);
  MMM_CHECK (setup.notes == NULL);
  MMM_CHECK (strcmp (setup.name, "inline") == 0); /* defaults to the file's base name */
  /* A missing right-wheel map mirrors the left (MODEL.md §4). */
  MMM_CHECK (setup.car.steer_right_c1 == setup.car.steer_left_c1);
  roundtrip (&setup, "inline.yaml", dir);

  setup.notes = strdup ("");
  roundtrip (&setup, "inline.yaml", dir);
  free (setup.notes);
  setup.notes = strdup ("one line, no newline at the end");
  roundtrip (&setup, "inline.yaml", dir);

  /* 20 m/s has no exact km/h decimal; after one save it is stable. */
  setup.simulation.speed_mps = 20.0;
  setup.car.static_toe_rear_rad = 0.001;
  snprintf (setup.name, sizeof setup.name, "true");
  char *text = NULL;
  MMM_CHECK (mmm_setup_save_string (&setup, &text, &error) == MMM_OK);
  MmmSetup again;
  MMM_CHECK (text != NULL
             && mmm_setup_load_string (text, strlen (text), "x.yaml", dir, &again, &error)
                    == MMM_OK);
  MMM_CHECK_CLOSE (again.simulation.speed_mps, 20.0, 1e-15, 0);
  MMM_CHECK (strcmp (again.name, "true") == 0);
  roundtrip (&again, "x.yaml", dir);
  free (text);
  mmm_setup_clear (&again);

  /* "on"/"off" are read for the mirror option and written as always/never,
     which YAML 1.1 readers do not take for booleans. */
  static const char mirrors[]
      = "mmm_setup: 1\n"
        "vehicle:\n"
        "  mass: {mass_kg: 280, front_weight_fraction: 0.47, cg_height_m: 0.28}\n"
        "  geometry: {wheelbase_m: 1.53, track_front_m: 1.22, track_rear_m: 1.18}\n"
        "  suspension: {roll_stiffness_front_nm_per_deg: 480, roll_stiffness_rear_nm_per_deg: "
        "400}\n"
        "  tyres:\n"
        "    front: {tir_file: tyres/minimal.tir, mirror: on}\n"
        "    rear: {tir_file: tyres/minimal.tir, mirror: off}\n";
  MMM_CHECK (setup_test_load_text (mirrors, &again, &error) == MMM_OK);
  MMM_CHECK (again.car.tyre_front.mirror == MMM_TYRE_MIRROR_ON
             && again.car.tyre_rear.mirror == MMM_TYRE_MIRROR_OFF);
  text = NULL;
  MMM_CHECK (mmm_setup_save_string (&again, &text, &error) == MMM_OK);
  MMM_CHECK (text != NULL && strstr (text, "mirror: always\n") != NULL
             && strstr (text, "mirror: never\n") != NULL);
  free (text);
  mmm_setup_clear (&again);

  /* The defaults alone (no tyre file yet) save, but do not load or validate. */
  MmmSetup fresh;
  mmm_setup_init (&fresh);
  text = NULL;
  MMM_CHECK (mmm_setup_save_string (&fresh, &text, &error) == MMM_OK);
  MMM_CHECK (mmm_setup_validate (&fresh, &error) != MMM_OK);
  if (text != NULL)
    {
      MMM_CHECK (mmm_setup_load_string (text, strlen (text), "fresh.yaml", dir, &again, &error)
                 != MMM_OK);
      MMM_CHECK (setup_test_is_zeroed (&again));
    }
  free (text);

  /* Text that is not UTF-8 (set by a caller, not read from a file) is refused. */
  char saved_name[sizeof setup.name];
  memcpy (saved_name, setup.name, sizeof saved_name);
  snprintf (setup.name, sizeof setup.name, "caf\xe9");
  text = NULL;
  MMM_CHECK (mmm_setup_save_string (&setup, &text, &error) == MMM_ERROR_RANGE);
  MMM_CHECK (text == NULL && strcmp (error.field, "name") == 0);
  memcpy (setup.name, saved_name, sizeof saved_name);

  /* Non-finite numbers are not written. */
  setup.car.mass_kg = NAN;
  text = NULL;
  MMM_CHECK (mmm_setup_save_string (&setup, &text, &error) == MMM_ERROR_RANGE);
  MMM_CHECK (text == NULL && strcmp (error.field, "vehicle.mass.mass_kg") == 0);
  mmm_setup_clear (&setup);
}

int
main (void)
{
  test_every_key ();
  test_edge_values ();
  test_bundled ();

  /* A GUI sets LC_NUMERIC from the environment; files must still read and
     write "0.47". Run again under a decimal-comma locale where one exists. */
  static const char *const comma_locales[] = { "de_DE.UTF-8", "fr_FR.UTF-8", "de_DE", "fr_FR" };
  const char *used = NULL;
  for (size_t i = 0; i < 4 && used == NULL; i++)
    used = setlocale (LC_ALL, comma_locales[i]) != NULL ? comma_locales[i] : NULL;
  if (used != NULL && strcmp (localeconv ()->decimal_point, ",") == 0)
    {
      test_every_key ();
      test_bundled ();
      setlocale (LC_ALL, "C");
    }
  else
    printf ("no decimal-comma locale installed: locale independence not exercised\n");
  return mmm_test_finish ();
}
