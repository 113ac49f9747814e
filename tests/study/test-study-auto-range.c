/* Automatic ranges (mmm-auto-range.h): the grid the pre-scan chooses holds
 * the limit points (not on its edge) and the steady-state line's largest Ay
 * of the bundled car and sidecar, on both turn directions. */
#include <math.h>

#include "mmm-auto-range.h"
#include "mmm-run.h"
#include "mmm-setup-yaml.h"
#include "mmm-sidecar-kpi.h"
#include "test-study-common.h"

static void
test_location_inside (const char *what, const MmmKpiLocation *at, const MmmSimulation *sim)
{
  MMM_CHECK_MSG (at->ay_g.available, "%s: not available", what);
  MMM_CHECK_MSG (!at->at_grid_edge, "%s on the grid's edge (delta %g, beta %g)", what,
                 at->delta_deg.value, at->beta_deg.value);
  if (at->delta_deg.available)
    MMM_CHECK_MSG (at->delta_deg.value > sim->delta_min_deg
                       && at->delta_deg.value < sim->delta_max_deg,
                   "%s: delta %g outside %g..%g", what, at->delta_deg.value, sim->delta_min_deg,
                   sim->delta_max_deg);
  if (at->beta_deg.available)
    MMM_CHECK_MSG (at->beta_deg.value > sim->beta_min_deg && at->beta_deg.value < sim->beta_max_deg,
                   "%s: beta %g outside %g..%g", what, at->beta_deg.value, sim->beta_min_deg,
                   sim->beta_max_deg);
}

static void
test_setup (const char *relative)
{
  char path[4096];
  study_test_data (relative, path, sizeof path);
  MmmSetup setup;
  MmmError error;
  char buf[2048];
  if (mmm_setup_load_file (path, &setup, &error) != MMM_OK)
    {
      MMM_CHECK_MSG (false, "%s", mmm_error_format (&error, buf, sizeof buf));
      return;
    }
  setup.simulation.delta_auto = setup.simulation.beta_auto = true;
  setup.simulation.relaxation_auto = true;
  MmmRunResult run;
  MmmStatus status = mmm_run_setup (&setup, NULL, &run, &error);
  MMM_CHECK_MSG (status == MMM_OK, "%s", mmm_error_format (&error, buf, sizeof buf));
  if (status == MMM_OK)
    {
      const MmmSimulation *sim = &run.setup.simulation;
      MMM_CHECK (!sim->delta_auto && !sim->beta_auto && !sim->relaxation_auto);
      MMM_CHECK (sim->relaxation > 0 && sim->relaxation <= 1);
      MMM_CHECK (sim->delta_min_deg == -sim->delta_max_deg && sim->delta_step_deg > 0);
      MMM_CHECK (run.line != NULL);
      if (run.setup.vehicle_type == MMM_VEHICLE_SIDECAR)
        {
          MmmSidecarKpis sc;
          MmmKpiInputs in = { run.grid, run.line, &run.solver };
          MMM_CHECK (mmm_sidecar_kpi_compute (&in, &sc, &error) == MMM_OK);
          test_location_inside ("sidecar left limit", &sc.left.limit, sim);
          test_location_inside ("sidecar right limit", &sc.right.limit, sim);
          test_location_inside ("sidecar left max steady state", &sc.left.steady, sim);
          test_location_inside ("sidecar right max steady state", &sc.right.steady, sim);
        }
      else
        {
          test_location_inside ("car limit", &run.kpis.limit, sim);
          test_location_inside ("car max steady state", &run.kpis.steady, sim);
        }
      /* At least as much grip as the setup's own grid finds. */
      MmmRunResult fixed;
      if (mmm_run_setup_file (path, NULL, &fixed, &error) == MMM_OK)
        {
          MMM_CHECK (run.kpis.limit.ay_g.value >= fixed.kpis.limit.ay_g.value - 0.01);
          mmm_run_result_clear (&fixed);
        }
      mmm_run_result_clear (&run);
    }
  mmm_setup_clear (&setup);
}

/* "auto" in the file reads back as auto; the writer keeps it. */
static void
test_yaml (void)
{
  char path[4096];
  study_test_data ("setups/fsae.yaml", path, sizeof path);
  char *text = study_test_read (path);
  char *a = study_test_replace (text, "delta_deg: {min: -80, step: 5, max: 80}", "delta_deg: auto");
  char *b = study_test_replace (a, "relaxation: 0.5", "relaxation: auto");
  char dir[4096];
  snprintf (dir, sizeof dir, "%s", path);
  *strrchr (dir, '/') = '\0';
  MmmSetup s, back;
  MmmError error;
  MMM_CHECK (mmm_setup_load_string (b, strlen (b), "auto.yaml", dir, &s, &error) == MMM_OK);
  MMM_CHECK (s.simulation.delta_auto && !s.simulation.beta_auto && s.simulation.relaxation_auto);
  char *saved = NULL;
  MMM_CHECK (mmm_setup_save_string (&s, &saved, &error) == MMM_OK);
  MMM_CHECK (saved != NULL && strstr (saved, "delta_deg: auto") != NULL);
  MMM_CHECK (saved != NULL && strstr (saved, "relaxation: auto") != NULL);
  MMM_CHECK (saved != NULL
             && mmm_setup_load_string (saved, strlen (saved), "back.yaml", dir, &back, &error)
                    == MMM_OK);
  MMM_CHECK (back.simulation.delta_auto && back.simulation.relaxation_auto);
  mmm_setup_clear (&back);
  mmm_setup_clear (&s);
  free (saved), free (b), free (a), free (text);
}

int
main (void)
{
  test_yaml ();
  test_setup ("setups/fsae.yaml");
  char path[4096];
  FILE *f = fopen (study_test_data ("setups/sidecar.yaml", path, sizeof path), "r");
  if (f != NULL)
    {
      fclose (f);
      test_setup ("setups/sidecar.yaml");
    }
  return mmm_test_finish ();
}
