/* Tyre files named by a setup: relative paths start from the setup file's
 * folder (not the working directory), the .tir is read into the setup, the
 * path is saved as written, and a bad or missing .tir is reported through the
 * setup key that named it, with the tyre reader's own message. */
#include <unistd.h>

#include "test-setup-common.h"

static void
check_loaded (const MmmSetup *setup, const char *expected_tir_path)
{
  const MmmTyreSpec *front = &setup->car.tyre_front, *rear = &setup->car.tyre_rear;
  MMM_CHECK (front->model == MMM_TYRE_MODEL_MF61 && rear->model == MMM_TYRE_MODEL_MF61);
  MMM_CHECK (strcmp (front->tir_file, "../tyres/minimal.tir") == 0);
  MMM_CHECK (front->tir.fittyp == 61 && rear->tir.fittyp == 61);
  MMM_CHECK_CLOSE (front->tir.PDY1, 2.4, 0, 0);
  MMM_CHECK_CLOSE (front->tir.NOMPRES, 85000, 0, 0);
  MMM_CHECK_MSG (strcmp (front->tir.path, expected_tir_path) == 0, "tir path '%s', expected '%s'",
                 front->tir.path, expected_tir_path);
  /* Both axles name one file: the same contents. */
  MMM_CHECK (memcmp (&front->tir, &rear->tir, sizeof front->tir) == 0);
  MMM_CHECK (front->pressure_pa == 0 && rear->pressure_pa == 90000);
}

static void
test_relative_paths (void)
{
  char dir[1024], path[1024], expected[1200], cwd[1024];
  setup_test_path ("", dir, sizeof dir);
  setup_test_path ("car/relative-tyre.yaml", path, sizeof path);
  MMM_CHECK (getcwd (cwd, sizeof cwd) != NULL);
  MmmSetup setup;
  MmmError error;
  char buf[1200];

  /* From a working directory that has nothing to do with the setup. */
  MMM_CHECK (chdir ("/") == 0);
  MmmStatus status = mmm_setup_load_file (path, &setup, &error);
  MMM_CHECK_MSG (status == MMM_OK, "%s", mmm_error_format (&error, buf, sizeof buf));
  snprintf (expected, sizeof expected, "%scar/../tyres/minimal.tir", dir);
  if (status == MMM_OK)
    check_loaded (&setup, expected);

  /* Saved as written, not resolved; reading the text back from the same
     folder gives the same setup. */
  char *text = NULL;
  MMM_CHECK (mmm_setup_save_string (&setup, &text, &error) == MMM_OK);
  MMM_CHECK (text != NULL && strstr (text, "tir_file: ../tyres/minimal.tir\n") != NULL);
  char car_dir[1100];
  snprintf (car_dir, sizeof car_dir, "%scar", dir);
  MmmSetup again;
  MMM_CHECK (text != NULL
             && mmm_setup_load_string (text, strlen (text), "again.yaml", car_dir, &again, &error)
                    == MMM_OK);
  MMM_CHECK (setup_test_compare (stderr, &setup, &again) == 0);
  mmm_setup_clear (&again);
  mmm_setup_clear (&setup);

  /* A relative setup path: the tyre is relative to the setup's folder. */
  MMM_CHECK (chdir (dir) == 0);
  status = mmm_setup_load_file ("car/relative-tyre.yaml", &setup, &error);
  MMM_CHECK_MSG (status == MMM_OK, "%s", mmm_error_format (&error, buf, sizeof buf));
  if (status == MMM_OK)
    check_loaded (&setup, "car/../tyres/minimal.tir");
  mmm_setup_clear (&setup);

  /* From a string: base_dir, or the working directory when there is none. */
  MMM_CHECK (text != NULL
             && mmm_setup_load_string (text, strlen (text), NULL, NULL, &again, &error)
                    == MMM_ERROR_IO);
  MMM_CHECK (chdir (car_dir) == 0);
  MMM_CHECK (text != NULL
             && mmm_setup_load_string (text, strlen (text), NULL, NULL, &again, &error) == MMM_OK);
  MMM_CHECK (strcmp (again.name, "relative-tyre") == 0 && again.path[0] == '\0');
  mmm_setup_clear (&again);

  /* An absolute tir_file ignores base_dir. */
  char absolute[4096];
  snprintf (absolute, sizeof absolute,
            "mmm_setup: 1\n"
            "vehicle:\n"
            "  mass: {mass_kg: 280, front_weight_fraction: 0.47, cg_height_m: 0.28}\n"
            "  geometry: {wheelbase_m: 1.53, track_front_m: 1.22, track_rear_m: 1.18}\n"
            "  suspension: {roll_stiffness_front_nm_per_deg: 480, "
            "roll_stiffness_rear_nm_per_deg: 400}\n"
            "  tyres:\n"
            "    front: {tir_file: '%styres/minimal.tir'}\n"
            "    rear: {model: linear, cornering_stiffness_n_per_rad: 45000}\n",
            dir);
  status = mmm_setup_load_string (absolute, strlen (absolute), "abs.yaml", "/nonexistent", &again,
                                  &error);
  MMM_CHECK_MSG (status == MMM_OK, "%s", mmm_error_format (&error, buf, sizeof buf));
  MMM_CHECK (again.car.tyre_front.tir.fittyp == 61 && again.car.tyre_rear.tir.fittyp == 0);
  mmm_setup_clear (&again);

  free (text);
  MMM_CHECK (chdir (cwd) == 0);
}

static void
test_bad_tyres (void)
{
  char path[1024];
  MmmSetup setup;
  MmmError error;

  /* The .tir reader's error (file, line, key) is passed through, and the
     error itself points at the setup key that named the file. */
  setup_test_path ("bad/broken-tyre.yaml", path, sizeof path);
  memset (&setup, 0x5a, sizeof setup);
  MmmStatus status = mmm_setup_load_file (path, &setup, &error);
  MMM_CHECK (status == MMM_ERROR_TYPE); /* the .tir reader's status for "not a number" */
  SETUP_CHECK_ERROR (error, status, 19, "vehicle.tyres.front.tir_file", "broken.tir:7:");
  MMM_CHECK (strcmp (error.file, path) == 0);
  MMM_CHECK (strstr (error.message, "PDY1: 'two' is not a number") != NULL);
  MMM_CHECK (strstr (error.message, "'../tyres/broken.tir'") != NULL);
  MMM_CHECK (error.column == 17);
  MMM_CHECK (setup_test_is_zeroed (&setup));

  setup_test_path ("bad/missing-tyre.yaml", path, sizeof path);
  status = mmm_setup_load_file (path, &setup, &error);
  MMM_CHECK (status == MMM_ERROR_IO);
  SETUP_CHECK_ERROR (error, MMM_ERROR_IO, 19, "vehicle.tyres.front.tir_file", "cannot open");
  MMM_CHECK (strstr (error.message, "no-such-file.tir") != NULL);
  MMM_CHECK (setup_test_is_zeroed (&setup));

  /* A setup that cannot be opened at all. */
  setup_test_path ("bad/no-such-setup.yaml", path, sizeof path);
  MMM_CHECK (mmm_setup_load_file (path, &setup, &error) == MMM_ERROR_IO);
  MMM_CHECK (strcmp (error.file, path) == 0 && setup_test_is_zeroed (&setup));
}

int
main (void)
{
  test_relative_paths ();
  test_bad_tyres ();
  return mmm_test_finish ();
}
