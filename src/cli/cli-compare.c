/* mmm-cli compare BASE.yaml VARIANT.yaml ...: runs every setup at every speed, overlays their
 * plots and tabulates the KPIs against the baseline. */
#include <errno.h>
#include <libgen.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli-compare-table.h"
#include "cli-plots.h"
#include "mmm-adapt-plot.h"
#include "mmm-cli.h"
#include "mmm-run.h"
#include "mmm-setup-yaml.h"

#define MMM_CLI_COMPARE_MAX_SETUPS 16
#define MMM_CLI_COMPARE_MAX_SPEEDS 8
#define MMM_CLI_COMPARE_MAX_RUNS (MMM_CLI_COMPARE_MAX_SETUPS * MMM_CLI_COMPARE_MAX_SPEEDS)

static const char mmm_cli_compare_help[]
    = "Usage: mmm-cli compare BASE.yaml VARIANT.yaml [MORE.yaml...] --out DIR\n"
      "                       [--speed-kph V,V,...] [--plots FORMATS] [--size WxH] [--quiet]\n\n"
      "Solves every setup (at every speed given, else at its own) and writes into DIR:\n"
      "  mmd, stability_index, delta_ay, beta_ay   the runs overlaid (PNG unless --plots)\n"
      "  compare.csv   one row per scalar KPI: key (kpi.json's path, dotted; a sidecar's\n"
      "                left.* and right.*), zone, kpi, unit, each run's value and, for a\n"
      "                variant, its delta to the baseline (variant - baseline); an\n"
      "                unavailable value is empty and the note column says why, and names\n"
      "                every run whose KPI point lies on its grid's edge (at_grid_edge)\n"
      "and prints the same comparison as a table. The baseline is the first setup at the\n"
      "same speed; with a single setup at several speeds, its first speed.\n\n"
      "  --speed-kph V,...  speeds in km/h (at most 8)\n"
      "  --plots FORMATS    png, svg, pdf, comma separated (default png)\n"
      "  --size WxH         plot size, px for PNG and SVG, pt for PDF (default 1280x800)\n"
      "  --quiet            no progress on stderr\n";

typedef struct
{
  const char *paths[MMM_CLI_COMPARE_MAX_SETUPS];
  int n_setups;
  double speeds_kph[MMM_CLI_COMPARE_MAX_SPEEDS];
  int n_speeds; /* 0: each setup at its own speed */
  const char *out_dir;
  MmmCliPlotOptions plots;
  bool quiet;
} MmmCliCompareArgs;

static int
mmm_cli_compare_bad_usage (const char *what, const char *arg)
{
  if (arg != NULL)
    fprintf (stderr, "mmm-cli compare: %s '%s'\n", what, arg);
  else
    fprintf (stderr, "mmm-cli compare: %s\n", what);
  fprintf (stderr, "Run 'mmm-cli compare --help' for its options.\n");
  return 2;
}

static bool
mmm_cli_compare_parse_speeds (const char *text, MmmCliCompareArgs *a)
{
  char list[256];
  if (snprintf (list, sizeof list, "%s", text) >= (int)sizeof list)
    return false;
  a->n_speeds = 0;
  for (char *save = NULL, *tok = strtok_r (list, ",", &save); tok != NULL;
       tok = strtok_r (NULL, ",", &save))
    {
      char *end;
      double v = strtod (tok, &end);
      if (end == tok || *end != '\0' || !(v > 0) || !isfinite (v)
          || a->n_speeds == MMM_CLI_COMPARE_MAX_SPEEDS)
        return false;
      a->speeds_kph[a->n_speeds++] = v;
    }
  return a->n_speeds > 0;
}

/* Returns -1 to go on, else the exit status. */
static int
mmm_cli_compare_parse (int argc, char **argv, MmmCliCompareArgs *a)
{
  memset (a, 0, sizeof *a);
  mmm_cli_plot_options_init (&a->plots);
  for (int i = 1; i < argc; i++)
    {
      const char *arg = argv[i];
      int plot_arg;
      if (strcmp (arg, "--help") == 0 || strcmp (arg, "-h") == 0)
        {
          fputs (mmm_cli_compare_help, stdout);
          return 0;
        }
      else if (strcmp (arg, "--quiet") == 0)
        a->quiet = true;
      else if (strcmp (arg, "--out") == 0 || strcmp (arg, "--speed-kph") == 0)
        {
          if (i + 1 >= argc)
            return mmm_cli_compare_bad_usage ("missing value after", arg);
          const char *value = argv[++i];
          if (arg[2] == 'o')
            a->out_dir = value;
          else if (!mmm_cli_compare_parse_speeds (value, a))
            return mmm_cli_compare_bad_usage (
                "--speed-kph needs up to 8 positive speeds in km/h separated by commas, not",
                value);
        }
      else if ((plot_arg = mmm_cli_plot_option ("mmm-cli compare", argc, argv, &i, &a->plots)) != 0)
        {
          if (plot_arg < 0)
            return 2;
        }
      else if (arg[0] == '-' && arg[1] != '\0')
        return mmm_cli_compare_bad_usage ("unknown option", arg);
      else if (a->n_setups == MMM_CLI_COMPARE_MAX_SETUPS)
        return mmm_cli_compare_bad_usage ("too many setups (at most 16)", NULL);
      else
        a->paths[a->n_setups++] = arg;
    }
  if (a->n_setups == 0)
    return mmm_cli_compare_bad_usage ("needs a baseline setup and at least one variant", NULL);
  if (a->n_setups == 1 && a->n_speeds < 2)
    return mmm_cli_compare_bad_usage ("needs a variant setup (or one setup at several --speed-kph)",
                                      NULL);
  if (a->out_dir == NULL)
    return mmm_cli_compare_bad_usage ("needs --out DIR", NULL);
  if (!mmm_cli_plot_options_any (&a->plots))
    a->plots.formats[MMM_PLOT_FORMAT_PNG] = true;
  return -1;
}

/* Legend names: the setup's name, its file's base name when two setups share a name, and the
 * speed when the runs are not all at one speed. */
static void
mmm_cli_compare_setup_names (const MmmCliCompareArgs *a, const MmmSetup *setups, char names[][320])
{
  for (int s = 0; s < a->n_setups; s++)
    {
      bool shared = false;
      for (int t = 0; t < a->n_setups; t++)
        shared |= t != s && strcmp (setups[s].name, setups[t].name) == 0;
      if (!shared)
        {
          snprintf (names[s], 320, "%.300s", setups[s].name);
          continue;
        }
      char copy[1024];
      snprintf (copy, sizeof copy, "%s", a->paths[s]);
      /* The same file given twice is still two columns: number them. */
      int same_file = 0;
      for (int t = 0; t < s; t++)
        same_file += strcmp (a->paths[s], a->paths[t]) == 0;
      if (same_file > 0)
        snprintf (names[s], 320, "%.200s (%.80s #%d)", setups[s].name, basename (copy),
                  same_file + 1);
      else
        snprintf (names[s], 320, "%.200s (%.100s)", setups[s].name, basename (copy));
    }
}

typedef struct
{
  const char *label;
  bool show;
  double last;
} MmmCliCompareProgress;

static bool
mmm_cli_compare_progress_cb (MmmRunStage stage, double stage_fraction, double total_fraction,
                             void *user_data)
{
  MmmCliCompareProgress *p = user_data;
  if (p->show && (total_fraction - p->last >= 0.02 || total_fraction >= 1))
    {
      fprintf (stderr, "\r%s: %3.0f%%", p->label, 100 * total_fraction);
      p->last = total_fraction;
    }
  return true;
}

static int
mmm_cli_compare_fail (const MmmError *error)
{
  char buf[2048];
  fprintf (stderr, "mmm-cli compare: %s\n", mmm_error_format (error, buf, sizeof buf));
  return 1;
}

typedef struct
{
  MmmPlotRun plot_runs[MMM_CLI_COMPARE_MAX_RUNS];
  MmmKpis kpis[MMM_CLI_COMPARE_MAX_RUNS];
  MmmSidecarKpis sidecar[MMM_CLI_COMPARE_MAX_RUNS];
  char names[MMM_CLI_COMPARE_MAX_RUNS][352];
  MmmCliCompareRun runs[MMM_CLI_COMPARE_MAX_RUNS];
  int n_runs;
  MmmSetup setups[MMM_CLI_COMPARE_MAX_SETUPS];
  char setup_names[MMM_CLI_COMPARE_MAX_SETUPS][320];
} MmmCliCompareState;

/* Solves run (speed sp, setup s) into state: its KPIs and its plot run; the rest of the
 * results is freed at once. */
static int
mmm_cli_compare_solve (const MmmCliCompareArgs *a, MmmCliCompareState *st, int s, int sp,
                       bool several_speeds)
{
  int r = st->n_runs;
  MmmRunRequest request;
  mmm_run_request_init (&request);
  if (a->n_speeds > 0)
    request.speed_mps = a->speeds_kph[sp] / 3.6;
  double speed_kph = a->n_speeds > 0 ? a->speeds_kph[sp] : st->setups[s].simulation.speed_mps * 3.6;
  char name[sizeof st->names[0]];
  if (several_speeds)
    snprintf (name, sizeof name, "%.320s @ %g km/h", st->setup_names[s], speed_kph);
  else
    snprintf (name, sizeof name, "%.320s", st->setup_names[s]);
  memcpy (st->names[r], name, sizeof name);

  MmmCliCompareProgress progress = { st->names[r], !a->quiet && isatty (fileno (stderr)), -1 };
  request.progress = mmm_cli_compare_progress_cb;
  request.progress_data = &progress;
  MmmError error;
  mmm_error_clear (&error);
  MmmRunResult result;
  MmmStatus status = mmm_run_setup (&st->setups[s], &request, &result, &error);
  if (progress.show)
    fputc ('\n', stderr);
  if (status != MMM_OK)
    return mmm_cli_compare_fail (&error);
  if (result.line == NULL && !a->quiet)
    fprintf (stderr, "mmm-cli compare: %s: no steady-state line (%s)\n", st->names[r],
             result.line_error);
  status = mmm_plot_run_from_results (result.grid, result.line, &result.kpis, st->names[r],
                                      result.setup.name, &st->plot_runs[r], &error);
  st->kpis[r] = result.kpis;
  bool is_sidecar = result.is_sidecar;
  if (is_sidecar)
    st->sidecar[r] = result.sidecar;
  mmm_run_result_clear (&result);
  if (status != MMM_OK)
    return mmm_cli_compare_fail (&error);
  /* Baseline: the first setup at this speed; one setup at several speeds: its first speed. */
  int baseline = a->n_setups > 1 ? r - s : 0;
  st->runs[r] = (MmmCliCompareRun){ st->names[r], &st->kpis[r], is_sidecar ? &st->sidecar[r] : NULL,
                                    baseline };
  st->n_runs++;
  return 0;
}

static bool
mmm_cli_compare_several_speeds (const MmmCliCompareArgs *a, const MmmSetup *setups)
{
  if (a->n_speeds > 0)
    return a->n_speeds > 1;
  for (int s = 1; s < a->n_setups; s++)
    if (setups[s].simulation.speed_mps != setups[0].simulation.speed_mps)
      return true;
  return false;
}

/* What the plots compare, for their titles: "A vs B", "A vs 3 variants", "A at 40, 80 km/h". */
static void
mmm_cli_compare_subject (const MmmCliCompareArgs *a, const MmmCliCompareState *st, char *buf,
                         size_t size)
{
  if (a->n_setups == 2)
    snprintf (buf, size, "%.300s vs %.300s", st->setup_names[0], st->setup_names[1]);
  else if (a->n_setups > 2)
    snprintf (buf, size, "%.300s vs %d variants", st->setup_names[0], a->n_setups - 1);
  else
    {
      int n = snprintf (buf, size, "%.300s at ", st->setup_names[0]);
      for (int sp = 0; sp < a->n_speeds && n > 0 && (size_t)n < size; sp++)
        n += snprintf (buf + n, size - (size_t)n, "%s%g", sp ? ", " : "", a->speeds_kph[sp]);
      if (n > 0 && (size_t)n < size)
        snprintf (buf + n, size - (size_t)n, " km/h");
    }
}

static int
mmm_cli_compare_write (const MmmCliCompareArgs *a, MmmCliCompareState *st)
{
  if (mkdir (a->out_dir, 0777) != 0 && errno != EEXIST)
    {
      fprintf (stderr, "mmm-cli compare: %s: %s\n", a->out_dir, strerror (errno));
      return 1;
    }
  MmmPlotDiagram diagram = { st->plot_runs, st->n_runs, NULL, NULL };
  char subject[1024];
  mmm_cli_compare_subject (a, st, subject, sizeof subject);
  if (mmm_cli_plot_write_all ("mmm-cli compare", a->out_dir, &diagram, subject, &a->plots) != 0)
    return 1;

  char path[4096];
  snprintf (path, sizeof path, "%s/compare.csv", a->out_dir);
  FILE *f = fopen (path, "w");
  if (f == NULL)
    {
      fprintf (stderr, "mmm-cli compare: %s: %s\n", path, strerror (errno));
      return 1;
    }
  int written = mmm_cli_compare_write_csv (f, st->runs, st->n_runs);
  if (fclose (f) != 0 || written != 0)
    {
      fprintf (stderr, "mmm-cli compare: %s: write error\n", path);
      return 1;
    }
  mmm_cli_compare_print_table (stdout, st->runs, st->n_runs);
  return 0;
}

int
mmm_cli_compare_main (int argc, char **argv)
{
  MmmCliCompareArgs args;
  int status = mmm_cli_compare_parse (argc, argv, &args);
  if (status >= 0)
    return status;

  /* Several setups with two tyre tables each: far too big for the stack. */
  MmmCliCompareState *st = calloc (1, sizeof *st);
  if (st == NULL)
    {
      fprintf (stderr, "mmm-cli compare: out of memory\n");
      return 1;
    }
  status = 0;
  int n_loaded = 0;
  for (int s = 0; s < args.n_setups && status == 0; s++, n_loaded++)
    {
      MmmError error;
      mmm_error_clear (&error);
      if (mmm_setup_load_file (args.paths[s], &st->setups[s], &error) != MMM_OK)
        status = mmm_cli_compare_fail (&error);
    }
  if (status == 0)
    {
      mmm_cli_compare_setup_names (&args, st->setups, st->setup_names);
      bool several = mmm_cli_compare_several_speeds (&args, st->setups);
      int n_speeds = args.n_speeds > 0 ? args.n_speeds : 1;
      /* Speed-major, so each speed's baseline comes first among its runs. */
      for (int sp = 0; sp < n_speeds && status == 0; sp++)
        for (int s = 0; s < args.n_setups && status == 0; s++)
          status = mmm_cli_compare_solve (&args, st, s, sp, several);
    }
  if (status == 0)
    status = mmm_cli_compare_write (&args, st);

  for (int r = 0; r < st->n_runs; r++)
    mmm_plot_run_free_results (&st->plot_runs[r]);
  for (int s = 0; s < n_loaded; s++)
    mmm_setup_clear (&st->setups[s]);
  free (st);
  return status;
}
