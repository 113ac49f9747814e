/* mmm-cli study STUDY.yaml --out DIR: runs every variant of a study
 * (docs/study-format.md) on a pool of threads and writes study.csv, a plot
 * per named KPI and the variants' diagrams overlaid. */
#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "mmm-parallel.h"
#include "cli-study.h"
#include "mmm-cli.h"

static const char mmm_cli_study_help[]
    = "Usage: mmm-cli study STUDY.yaml --out DIR [--threads N] [--no-plots] [--quiet]\n\n"
      "Runs every variant of a study (a base setup with one or two parameters swept, or\n"
      "one-at-a-time sweeps; docs/study-format.md) and writes into DIR (for one-at-a-time\n"
      "sweeps, into DIR/<sweep name>/):\n"
      "  study.csv            one row per variant: the parameter values and every scalar KPI\n"
      "                       (a sidecar's with left. and right. prefixes)\n"
      "  kpi_<name>.png       each KPI of the study's 'kpis' against the first parameter,\n"
      "                       a line per value of the second\n"
      "  heatmap_<name>.png   the same over both parameters (two-parameter sweeps)\n"
      "  stability_index.png, mmd.png   the variants' diagrams overlaid\n\n"
      "  --threads N   variants run on N threads (default: the processors online)\n"
      "  --no-plots    study.csv only\n"
      "  --quiet       no progress on stderr\n";

static void
mmm_cli_study_progress_cb (int done, int total, void *user_data)
{
  const char *name = user_data;
  fprintf (stderr, "\rstudy%s%s: %d/%d variants", name[0] ? " " : "", name, done, total);
  if (done == total)
    fputc ('\n', stderr);
}

static int
mmm_cli_study_mkdir (const char *dir)
{
  if (mkdir (dir, 0777) != 0 && errno != EEXIST)
    {
      fprintf (stderr, "mmm-cli study: %s: %s\n", dir, strerror (errno));
      return -1;
    }
  return 0;
}

/* Every KPI name of the study must resolve, or the error names its line. */
static int
mmm_cli_study_check_kpis (const MmmStudy *study)
{
  bool sidecar = study->base.vehicle_type == MMM_VEHICLE_SIDECAR;
  for (int k = 0; k < study->n_kpis; k++)
    {
      char keys[2][64];
      const char *suggestion;
      if (mmm_study_runner_kpi_resolve (study->kpis[k], sidecar, keys, &suggestion) > 0)
        continue;
      fprintf (stderr, "mmm-cli study: %s:%d: kpis: unknown KPI '%s'", study->file,
               study->kpi_lines[k], study->kpis[k]);
      if (suggestion != NULL)
        fprintf (stderr, ": did you mean '%s'?\n", suggestion);
      else
        fprintf (stderr, " (a short name such as grip_g, balance_nm, stability_index_per_g, or a "
                         "key of kpi.json such as limit.ay_g)\n");
      return -1;
    }
  return 0;
}

/* The named KPIs of every variant, as a table on stdout. */
static void
mmm_cli_study_print (FILE *out, const MmmStudyRunnerResult *r)
{
  const MmmStudySweep *sw = r->sweep;
  fprintf (out, "%s%s%s: %d variants\n", r->study->name, sw->name[0] ? " / " : "", sw->name,
           r->n_variants);
  for (int v = 0; v < r->n_variants; v++)
    {
      const MmmStudyRunnerVariant *var = &r->variants[v];
      fprintf (out, "  %-40s", var->run_name);
      if (!var->ok)
        {
          fprintf (out, "  failed: %s\n", var->error);
          continue;
        }
      for (int k = 0; k < r->study->n_kpis; k++)
        {
          char keys[2][64];
          const char *suggestion;
          int n = mmm_study_runner_kpi_resolve (r->study->kpis[k], r->sidecar, keys, &suggestion);
          for (int s = 0; s < n; s++)
            {
              int i = mmm_kpi_list_find (var->items, var->n_items, keys[s]);
              if (i >= 0 && var->items[i].value.available)
                fprintf (out, "  %s %.4g", keys[s], var->items[i].value.value);
              else
                fprintf (out, "  %s n/a", keys[s]);
            }
        }
      fputc ('\n', out);
    }
}

static int
mmm_cli_study_sweep (const MmmStudy *study, const MmmStudySweep *sweep, const char *out_dir,
                     int n_threads, bool plots, bool show)
{
  char dir[4096];
  if (sweep->name[0] != '\0')
    snprintf (dir, sizeof dir, "%s/%s", out_dir, sweep->name);
  else
    snprintf (dir, sizeof dir, "%s", out_dir);
  if (mmm_cli_study_mkdir (dir) != 0)
    return 1;
  MmmStudyRunnerResult result;
  if (mmm_study_runner_run (study, sweep, n_threads, plots, show ? mmm_cli_study_progress_cb : NULL,
                            (void *)sweep->name, &result)
      != 0)
    {
      fprintf (stderr, "mmm-cli study: out of memory\n");
      return 1;
    }
  int status = 0;
  for (int v = 0; v < result.n_variants; v++)
    if (!result.variants[v].ok)
      {
        fprintf (stderr, "mmm-cli study: variant %d (%s): %s\n", v + 1, result.variants[v].run_name,
                 result.variants[v].error);
        status = 1;
      }
  mmm_cli_study_print (stdout, &result);
  char path[4200];
  snprintf (path, sizeof path, "%s/study.csv", dir);
  FILE *f = fopen (path, "w");
  int written = f != NULL ? mmm_study_runner_write_csv (f, &result) : -1;
  if (f == NULL || fclose (f) != 0 || written != 0)
    {
      fprintf (stderr, "mmm-cli study: %s: cannot write\n", path);
      status = 1;
    }
  else
    printf ("wrote\n  %s\n", path);
  if (plots && status == 0 && mmm_study_runner_write_plots (dir, &result, stdout) != 0)
    status = 1;
  mmm_study_runner_result_clear (&result);
  return status;
}

int
mmm_cli_study_main (int argc, char **argv)
{
  const char *study_path = NULL, *out_dir = NULL;
  int n_threads = mmm_parallel_online_cpus ();
  bool quiet = false, plots = true;
  for (int i = 1; i < argc; i++)
    {
      const char *a = argv[i];
      bool has_value = i + 1 < argc;
      if (strcmp (a, "--help") == 0 || strcmp (a, "-h") == 0)
        {
          fputs (mmm_cli_study_help, stdout);
          return 0;
        }
      else if (strcmp (a, "--quiet") == 0)
        quiet = true;
      else if (strcmp (a, "--no-plots") == 0)
        plots = false;
      else if (strcmp (a, "--out") == 0 && has_value)
        out_dir = argv[++i];
      else if (strcmp (a, "--threads") == 0 && has_value)
        {
          char *end;
          long t = strtol (argv[++i], &end, 10);
          if (*end != '\0' || t < 1 || t > MMM_PARALLEL_MAX_THREADS)
            {
              fprintf (stderr, "mmm-cli study: --threads needs a whole number from 1 to %d\n",
                       MMM_PARALLEL_MAX_THREADS);
              return 2;
            }
          n_threads = (int)t;
        }
      else if (a[0] == '-' || study_path != NULL)
        {
          fprintf (stderr, "mmm-cli study: unexpected argument '%s'\n\n%s", a, mmm_cli_study_help);
          return 2;
        }
      else
        study_path = a;
    }
  if (study_path == NULL || out_dir == NULL)
    {
      fputs (mmm_cli_study_help, stderr);
      return 2;
    }
  MmmStudy *study = calloc (1, sizeof *study);
  if (study == NULL)
    return 1;
  MmmError error;
  mmm_error_clear (&error);
  if (mmm_study_load_file (study_path, study, &error) != MMM_OK)
    {
      char buf[2048];
      fprintf (stderr, "mmm-cli study: %s\n", mmm_error_format (&error, buf, sizeof buf));
      free (study);
      return 1;
    }
  int status = mmm_cli_study_check_kpis (study) != 0 || mmm_cli_study_mkdir (out_dir) != 0;
  bool show = !quiet && isatty (fileno (stderr));
  for (int s = 0; s < study->n_sweeps && status == 0; s++)
    status = mmm_cli_study_sweep (study, &study->sweeps[s], out_dir, n_threads, plots, show);
  mmm_study_clear (study);
  free (study);
  return status;
}
