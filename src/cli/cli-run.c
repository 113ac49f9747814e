/* mmm-cli run SETUP.yaml: solve the diagram of a setup, print its KPI zones
 * and write grid.csv, steady_state.csv and kpi.json. */
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "mmm-parallel.h"
#include "mmm-auto-range.h"
#include "cli-plots.h"
#include "cli-run-output.h"
#include "mmm-adapt-plot.h"
#include "mmm-cli.h"
#include "mmm-grid.h"
#include "mmm-kpi.h"
#include "mmm-results-csv.h"
#include "mmm-results-json.h"
#include "mmm-setup-yaml.h"
#include "mmm-solver.h"
#include "mmm-steady-state.h"
#include "mmm-vehicle-model.h"

typedef struct
{
  const char *stage;
  double last;
} MmmCliProgress;

static bool
mmm_cli_run_progress_cb (double fraction, void *user_data)
{
  MmmCliProgress *p = user_data;
  if (fraction - p->last >= 0.01 || fraction >= 1)
    {
      fprintf (stderr, "\r%s: %3.0f%%", p->stage, 100 * fraction);
      p->last = fraction;
    }
  return true;
}

static void
mmm_cli_run_usage (FILE *out)
{
  fprintf (out, "Usage: mmm-cli run SETUP.yaml [--speed-kph V] [--delta MIN:STEP:MAX]\n"
                "                  [--beta MIN:STEP:MAX] [--out DIR] [--quiet]\n"
                "                  [--plots png,svg,pdf] [--size WxH] [--threads N]\n"
                "                  [--auto-range]\n\n"
                "Solves the Milliken Moment Diagram of a setup at one speed, prints its KPIs\n"
                "and writes DIR/grid.csv, DIR/steady_state.csv and DIR/kpi.json (DIR: out).\n\n"
                "  --speed-kph V    speed in km/h (default: the setup's)\n"
                "  --delta MIN:STEP:MAX  the steer input grid in degrees (handwheel for a\n"
                "                   car, handlebar for a sidecar), MIN <= MAX, STEP > 0\n"
                "  --beta MIN:STEP:MAX   the body slip grid in degrees\n"
                "  --out DIR        where the files go (default: out)\n"
                "  --quiet          no progress or notes on stderr (errors are still printed;\n"
                "                   the KPI table still goes to stdout)\n"
                "  --plots FORMATS  also write DIR/mmd, stability_index, delta_ay and beta_ay\n"
                "                   in each format (png, svg, pdf; comma separated)\n"
                "  --size WxH       plot size, px for PNG and SVG, pt for PDF (default 1280x800)\n"
                "  --threads N      solve the grid's iso-steer lines on N threads (default: the\n"
                "                   processors online; 1 = serial); the result does not change\n"
                "  --auto-range     choose the delta and beta ranges and the relaxation by a\n"
                "                   coarse pre-scan (as 'auto' in the setup file)\n");
}

/* "MIN:STEP:MAX" in degrees. */
static bool
mmm_cli_run_parse_range (const char *text, double *min, double *step, double *max)
{
  char *end;
  *min = strtod (text, &end);
  if (end == text || *end != ':')
    return false;
  const char *s = end + 1;
  *step = strtod (s, &end);
  if (end == s || *end != ':')
    return false;
  s = end + 1;
  *max = strtod (s, &end);
  return end != s && *end == '\0';
}

/* Why a parsed range is unusable, or NULL. */
static const char *
mmm_cli_run_range_problem (double min, double step, double max)
{
  if (!(step > 0))
    return "STEP > 0";
  if (!(max >= min))
    return "MIN <= MAX (the grid runs upward from MIN to MAX)";
  return NULL;
}

static int
mmm_cli_run_write (const char *dir, const char *name, const MmmCliRunResult *r, int which)
{
  char path[4096];
  snprintf (path, sizeof path, "%s/%s", dir, name);
  FILE *f = fopen (path, "w");
  if (f == NULL)
    {
      fprintf (stderr, "mmm-cli run: %s: %s\n", path, strerror (errno));
      return -1;
    }
  int status = which == 0   ? mmm_results_write_grid_csv (f, r->grid)
               : which == 1 ? mmm_results_write_steady_state_csv (f, r->line)
                            : mmm_results_write_kpi_json (f, r);
  if (fclose (f) != 0 || status != 0)
    {
      fprintf (stderr, "mmm-cli run: %s: write error\n", path);
      return -1;
    }
  return 0;
}

static int
mmm_cli_run_fail (const MmmError *error)
{
  char buf[2048];
  fprintf (stderr, "mmm-cli run: %s\n", mmm_error_format (error, buf, sizeof buf));
  return 1;
}

int
mmm_cli_run_main (int argc, char **argv)
{
  const char *setup_path = NULL, *out_dir = "out";
  double speed_kph = 0;
  bool quiet = false, have_delta = false, have_beta = false, auto_range = false;
  int n_threads = mmm_parallel_online_cpus ();
  MmmCliPlotOptions plots;
  mmm_cli_plot_options_init (&plots);
  int plot_arg;
  double dmin = 0, dstep = 0, dmax = 0, bmin = 0, bstep = 0, bmax = 0;
  for (int i = 1; i < argc; i++)
    {
      const char *a = argv[i];
      bool has_value = i + 1 < argc;
      if (strcmp (a, "--help") == 0 || strcmp (a, "-h") == 0)
        {
          mmm_cli_run_usage (stdout);
          return 0;
        }
      else if (strcmp (a, "--quiet") == 0)
        quiet = true;
      else if (strcmp (a, "--auto-range") == 0)
        auto_range = true;
      else if (strcmp (a, "--speed-kph") == 0 && has_value)
        {
          char *end;
          speed_kph = strtod (argv[++i], &end);
          if (*end != '\0' || !(speed_kph > 0))
            {
              fprintf (stderr, "mmm-cli run: --speed-kph needs a positive number\n");
              return 2;
            }
        }
      else if (strcmp (a, "--delta") == 0 && has_value)
        {
          const char *problem = NULL;
          if (!mmm_cli_run_parse_range (argv[++i], &dmin, &dstep, &dmax)
              || (problem = mmm_cli_run_range_problem (dmin, dstep, dmax)) != NULL)
            {
              fprintf (stderr, "mmm-cli run: --delta needs MIN:STEP:MAX%s%s, not '%s'\n",
                       problem ? " with " : " (degrees)", problem ? problem : "", argv[i]);
              return 2;
            }
          have_delta = true;
        }
      else if (strcmp (a, "--beta") == 0 && has_value)
        {
          const char *problem = NULL;
          if (!mmm_cli_run_parse_range (argv[++i], &bmin, &bstep, &bmax)
              || (problem = mmm_cli_run_range_problem (bmin, bstep, bmax)) != NULL)
            {
              fprintf (stderr, "mmm-cli run: --beta needs MIN:STEP:MAX%s%s, not '%s'\n",
                       problem ? " with " : " (degrees)", problem ? problem : "", argv[i]);
              return 2;
            }
          have_beta = true;
        }
      else if (strcmp (a, "--out") == 0 && has_value)
        out_dir = argv[++i];
      else if (strcmp (a, "--threads") == 0 && has_value)
        {
          char *end;
          long t = strtol (argv[++i], &end, 10);
          if (*end != '\0' || t < 1 || t > MMM_PARALLEL_MAX_THREADS)
            {
              fprintf (stderr, "mmm-cli run: --threads needs a whole number from 1 to %d\n",
                       MMM_PARALLEL_MAX_THREADS);
              return 2;
            }
          n_threads = (int)t;
        }
      else if ((plot_arg = mmm_cli_plot_option ("mmm-cli run", argc, argv, &i, &plots)) != 0)
        {
          if (plot_arg < 0)
            return 2;
        }
      else if (a[0] == '-' || setup_path != NULL)
        {
          fprintf (stderr, "mmm-cli run: unexpected argument '%s'\n\n", a);
          mmm_cli_run_usage (stderr);
          return 2;
        }
      else
        setup_path = a;
    }
  if (setup_path == NULL)
    {
      mmm_cli_run_usage (stderr);
      return 2;
    }

  MmmError error;
  mmm_error_clear (&error);
  MmmSetup setup;
  if (mmm_setup_load_file (setup_path, &setup, &error) != MMM_OK)
    return mmm_cli_run_fail (&error);
  MmmSimulation *sim = &setup.simulation;
  if (speed_kph > 0)
    sim->speed_mps = speed_kph / 3.6;
  if (have_delta)
    sim->delta_min_deg = dmin, sim->delta_step_deg = dstep, sim->delta_max_deg = dmax;
  if (have_beta)
    sim->beta_min_deg = bmin, sim->beta_step_deg = bstep, sim->beta_max_deg = bmax;
  /* A range given on the command line wins over 'auto' in the file. */
  if (have_delta)
    sim->delta_auto = false;
  if (have_beta)
    sim->beta_auto = false;
  /* The overrides get the same checks as the file's values (grid size, speed). */
  if (mmm_setup_validate (&setup, &error) != MMM_OK)
    {
      mmm_setup_clear (&setup);
      return mmm_cli_run_fail (&error);
    }

  int status = 1;
  MmmVehicleModel *model = malloc (sizeof *model);
  MmmGrid *grid = NULL;
  MmmSteadyStateLine *line = NULL;
  MmmSolver solver;
  if (model == NULL)
    {
      fprintf (stderr, "mmm-cli run: out of memory\n");
      goto out;
    }
  if (mmm_vehicle_model_init (model, &setup, &error) != MMM_OK
      || mmm_solver_init (&solver, model, sim, NULL, &error) != MMM_OK)
    {
      status = mmm_cli_run_fail (&error);
      goto out;
    }
  if (auto_range || mmm_auto_range_wanted (sim))
    {
      MmmAutoRange range;
      if (mmm_auto_range_prepare (&solver, sim, auto_range, &range, &error) != MMM_OK)
        {
          status = mmm_cli_run_fail (&error);
          goto out;
        }
      if (!quiet)
        fprintf (stderr,
                 "auto range: delta %g:%g:%g deg, beta %g:%g:%g deg, relaxation %.3g "
                 "(%d pre-scan%s)%s%s\n",
                 sim->delta_min_deg, sim->delta_step_deg, sim->delta_max_deg, sim->beta_min_deg,
                 sim->beta_step_deg, sim->beta_max_deg, sim->relaxation, range.scans,
                 range.scans == 1 ? "" : "s",
                 range.delta_capped ? "; delta capped: the limit may lie beyond" : "",
                 range.beta_capped ? "; beta capped: the limit may lie beyond" : "");
    }

  bool show = !quiet && isatty (fileno (stderr));
  MmmCliProgress progress = { "grid", -1 };
  MmmRunOptions options = { show ? mmm_cli_run_progress_cb : NULL, &progress };
  if (mmm_parallel_grid_run (&solver, sim, &options, n_threads, &grid, &error) != MMM_OK)
    {
      status = mmm_cli_run_fail (&error);
      goto out;
    }
  progress.stage = "\nsteady state";
  progress.last = -1;
  if (mmm_steady_state_solve (&solver, sim, &options, &line, &error) != MMM_OK)
    {
      status = mmm_cli_run_fail (&error);
      goto out;
    }
  if (show)
    fputc ('\n', stderr);
  MmmKpis kpis;
  MmmKpiInputs in = { grid, line, &solver };
  /* A sidecar has two sides: its zones for each, trim and tip limits (as mmm_run_setup, so
   * compare and report print the same numbers); its left side is the plots' markers. */
  MmmSidecarKpis sidecar_kpis;
  MmmStatus kpi_status = model->type == MMM_VEHICLE_SIDECAR
                             ? mmm_sidecar_kpi_compute (&in, &sidecar_kpis, &error)
                             : mmm_kpi_compute (&in, &kpis, &error);
  if (kpi_status != MMM_OK)
    {
      status = mmm_cli_run_fail (&error);
      goto out;
    }
  if (model->type == MMM_VEHICLE_SIDECAR)
    kpis = sidecar_kpis.left;

  MmmCliRunResult result
      = { &setup, grid, line, &kpis, model->type == MMM_VEHICLE_SIDECAR ? &sidecar_kpis : NULL };
  mmm_cli_run_print_table (stdout, &result);
  if (!quiet)
    mmm_cli_run_print_summary (NULL, stderr, &result);
  if (mkdir (out_dir, 0777) != 0 && errno != EEXIST)
    {
      fprintf (stderr, "mmm-cli run: %s: %s\n", out_dir, strerror (errno));
      goto out;
    }
  if (mmm_cli_run_write (out_dir, "grid.csv", &result, 0) != 0
      || mmm_cli_run_write (out_dir, "steady_state.csv", &result, 1) != 0
      || mmm_cli_run_write (out_dir, "kpi.json", &result, 2) != 0)
    goto out;
  if (mmm_cli_plot_options_any (&plots))
    {
      MmmPlotRun run;
      if (mmm_plot_run_from_results (grid, line, &kpis, NULL, setup.name, &run, &error) != MMM_OK)
        {
          status = mmm_cli_run_fail (&error);
          goto out;
        }
      MmmPlotDiagram diagram = { &run, 1, NULL, NULL };
      int written = mmm_cli_plot_write_all ("mmm-cli run", out_dir, &diagram, NULL, &plots);
      mmm_plot_run_free_results (&run);
      if (written != 0)
        goto out;
    }
  status = 0;
out:
  mmm_steady_state_line_free (line);
  mmm_grid_free (grid);
  free (model);
  mmm_setup_clear (&setup);
  return status;
}
