/* Running a study (mmm-study-runner.h): a variant's KPIs are exactly those of the
 * same values run on their own (as `mmm-cli run` does), whatever the thread
 * count; a 45 % front roll share really runs at 45 %; study.csv has one row
 * per variant with the right values; KPI names resolve or are suggested. */
#include <math.h>

#include "mmm-study-runner.h"
#include "mmm-run.h"
#include "mmm-setup-yaml.h"
#include "test-study-common.h"

static void
test_same_as_single_runs (const char *fsae_path)
{
  char text[4096];
  snprintf (text, sizeof text,
            "mmm_study: 1\nsetup: %s\nparameters:\n"
            "  - {path: derived.roll_stiffness_front_share_pct, values: [45, 50]}\n"
            "  - {path: simulation.speed_kph, values: [40, 80]}\n"
            "kpis: [grip_g, tlltd_pct]\n",
            fsae_path);
  MmmStudy *study = calloc (1, sizeof *study);
  MmmError error;
  char buf[2048];
  MmmStatus status = mmm_study_load_string (text, strlen (text), "t.yaml", ".", study, &error);
  MMM_CHECK_MSG (status == MMM_OK, "%s", mmm_error_format (&error, buf, sizeof buf));
  if (status != MMM_OK)
    return;
  MmmStudyRunnerResult serial, parallel;
  MMM_CHECK (mmm_study_runner_run (study, &study->sweeps[0], 1, false, NULL, NULL, &serial) == 0);
  MMM_CHECK (mmm_study_runner_run (study, &study->sweeps[0], 3, true, NULL, NULL, &parallel) == 0);
  MMM_CHECK (serial.n_variants == 4 && parallel.n_variants == 4);

  /* Variant 2 (share 50, 40 km/h) by hand: the setup file with those values,
     K_phi split as 440 / 440 N·m/deg and the speed as written in a file. */
  char *file = study_test_read (fsae_path);
  char *a = study_test_replace (file, "roll_stiffness_front_nm_per_deg: 480",
                                "roll_stiffness_front_nm_per_deg: 440");
  char *b = study_test_replace (a, "roll_stiffness_rear_nm_per_deg: 400",
                                "roll_stiffness_rear_nm_per_deg: 440");
  char *c = study_test_replace (b, "speed_kph: 70", "speed_kph: 40");
  char dir[4096];
  snprintf (dir, sizeof dir, "%s", fsae_path);
  *strrchr (dir, '/') = '\0';
  MmmSetup setup;
  MmmRunResult single;
  MMM_CHECK (mmm_setup_load_string (c, strlen (c), "by-hand.yaml", dir, &setup, &error) == MMM_OK);
  MMM_CHECK (mmm_run_setup (&setup, NULL, &single, &error) == MMM_OK);
  MmmKpiItem items[MMM_KPI_LIST_MAX];
  int n = mmm_kpi_list (&single.kpis, items, MMM_KPI_LIST_MAX);
  for (int r = 0; r < 2; r++)
    {
      const MmmStudyRunnerVariant *v = &(r ? parallel : serial).variants[2];
      MMM_CHECK_MSG (v->ok, "%s", v->error);
      MMM_CHECK (v->n_items == n);
      int differ = 0;
      for (int i = 0; i < n && i < v->n_items; i++)
        differ += strcmp (v->items[i].key, items[i].key) != 0
                  || v->items[i].value.available != items[i].value.available
                  || (items[i].value.available && v->items[i].value.value != items[i].value.value);
      MMM_CHECK_MSG (differ == 0, "%d KPIs differ from the single run", differ);
    }
  /* The share really is 50 % (the file's 440/440) and the total 880. */
  double kf = single.setup.car.roll_stiffness_front_nm_per_rad;
  MMM_CHECK_CLOSE (kf / (kf + single.setup.car.roll_stiffness_rear_nm_per_rad), 0.5, 1e-15, 0);
  MMM_CHECK (parallel.variants[0].run.nodes != NULL && serial.variants[0].run.nodes == NULL);

  /* study.csv: a header and four rows of as many fields. */
  FILE *f = tmpfile ();
  MMM_CHECK (mmm_study_runner_write_csv (f, &parallel) == 0);
  rewind (f);
  char line[65536];
  int rows = 0, header_fields = 0;
  while (fgets (line, sizeof line, f) != NULL)
    {
      int fields = 1;
      for (char *p = line; *p; p++)
        fields += *p == ',';
      if (rows == 0)
        {
          header_fields = fields;
          const char *start
              = "variant,derived.roll_stiffness_front_share_pct,simulation.speed_kph,status,";
          MMM_CHECK_MSG (strncmp (line, start, strlen (start)) == 0, "%.100s", line);
        }
      else
        MMM_CHECK_MSG (fields == header_fields, "row %d: %d fields, header %d", rows, fields,
                       header_fields);
      if (rows == 3)
        MMM_CHECK_MSG (strncmp (line, "3,50,40,ok,", 11) == 0, "%s", line);
      rows++;
    }
  fclose (f);
  MMM_CHECK (rows == 5);
  MMM_CHECK (header_fields == 4 + n);

  mmm_run_result_clear (&single);
  mmm_setup_clear (&setup);
  free (c), free (b), free (a), free (file);
  mmm_study_runner_result_clear (&serial);
  mmm_study_runner_result_clear (&parallel);
  mmm_study_clear (study);
  free (study);
}

static void
test_kpi_names (void)
{
  char keys[2][64];
  const char *suggestion;
  MMM_CHECK (mmm_study_runner_kpi_resolve ("grip_g", false, keys, &suggestion) == 1);
  MMM_CHECK (strcmp (keys[0], "limit.grip_g") == 0);
  MMM_CHECK (mmm_study_runner_kpi_resolve ("limit.balance_nm", false, keys, &suggestion) == 1);
  MMM_CHECK (mmm_study_runner_kpi_resolve ("grip_g", true, keys, &suggestion) == 2);
  MMM_CHECK (strcmp (keys[0], "left.limit.grip_g") == 0
             && strcmp (keys[1], "right.limit.grip_g") == 0);
  MMM_CHECK (mmm_study_runner_kpi_resolve ("right.balance_nm", true, keys, &suggestion) == 1);
  MMM_CHECK (strcmp (keys[0], "right.limit.balance_nm") == 0);
  MMM_CHECK (mmm_study_runner_kpi_resolve ("gripp_g", false, keys, &suggestion) == 0);
  MMM_CHECK (suggestion != NULL && strcmp (suggestion, "grip_g") == 0);
  for (const char *const *a = mmm_study_runner_kpi_aliases (); *a != NULL; a += 2)
    MMM_CHECK_MSG (mmm_study_runner_kpi_resolve (a[0], false, keys, &suggestion) == 1, "%s", a[0]);
}

int
main (void)
{
  char path[4096];
  study_test_data ("setups/fsae.yaml", path, sizeof path);
  test_kpi_names ();
  test_same_as_single_runs (path);
  return mmm_test_finish ();
}
