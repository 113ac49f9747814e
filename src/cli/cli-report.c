/* mmm-cli report SETUP.yaml --out report.pdf: a printable A4 report of one run (the pages
 * are in src/adapt/mmm-report-pages.c, shared with the GUI). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "mmm-adapt-plot.h"
#include "mmm-cli.h"
#include "mmm-report-pages.h"
#include "mmm-run.h"

static const char mmm_cli_report_help[]
    = "Usage: mmm-cli report SETUP.yaml --out REPORT.pdf [--speed-kph V] [--quiet]\n\n"
      "Solves the setup and writes a PDF of A4 landscape pages for print:\n"
      "  1      the setup: name, file, key parameters with units, notes\n"
      "  2      the seven KPI zones as tables\n"
      "  3-6    the N-Ay diagram, stability index, steer and body slip against Ay\n\n"
      "  --speed-kph V  speed in km/h (default: the setup's)\n"
      "  --quiet        no progress on stderr\n";

static int
mmm_cli_report_bad_usage (const char *what, const char *arg)
{
  if (arg != NULL)
    fprintf (stderr, "mmm-cli report: %s '%s'\n", what, arg);
  else
    fprintf (stderr, "mmm-cli report: %s\n", what);
  fprintf (stderr, "Run 'mmm-cli report --help' for its options.\n");
  return 2;
}

static int
mmm_cli_report_fail (const MmmError *error)
{
  char buf[2048];
  fprintf (stderr, "mmm-cli report: %s\n", mmm_error_format (error, buf, sizeof buf));
  return 1;
}

static bool
mmm_cli_report_progress_cb (MmmRunStage stage, double stage_fraction, double total_fraction,
                            void *user_data)
{
  double *last = user_data;
  if (total_fraction - *last >= 0.02 || total_fraction >= 1)
    {
      fprintf (stderr, "\rsolving: %3.0f%%", 100 * total_fraction);
      *last = total_fraction;
    }
  return true;
}

int
mmm_cli_report_main (int argc, char **argv)
{
  const char *setup_path = NULL, *out_path = NULL;
  double speed_kph = 0;
  bool quiet = false;
  for (int i = 1; i < argc; i++)
    {
      const char *a = argv[i];
      if (strcmp (a, "--help") == 0 || strcmp (a, "-h") == 0)
        {
          fputs (mmm_cli_report_help, stdout);
          return 0;
        }
      else if (strcmp (a, "--quiet") == 0)
        quiet = true;
      else if (strcmp (a, "--out") == 0 || strcmp (a, "--speed-kph") == 0)
        {
          if (i + 1 >= argc)
            return mmm_cli_report_bad_usage ("missing value after", a);
          const char *value = argv[++i];
          char *end;
          if (a[2] == 'o')
            out_path = value;
          else if ((speed_kph = strtod (value, &end)),
                   end == value || *end != '\0' || !(speed_kph > 0) || !isfinite (speed_kph))
            return mmm_cli_report_bad_usage ("--speed-kph needs a positive number, not", value);
        }
      else if (a[0] == '-' && a[1] != '\0')
        return mmm_cli_report_bad_usage ("unknown option", a);
      else if (setup_path != NULL)
        return mmm_cli_report_bad_usage ("unexpected argument", a);
      else
        setup_path = a;
    }
  if (setup_path == NULL)
    return mmm_cli_report_bad_usage ("needs a setup file", NULL);
  if (out_path == NULL)
    return mmm_cli_report_bad_usage ("needs --out REPORT.pdf", NULL);
  size_t len = strlen (out_path);
  if (len < 4 || strcmp (out_path + len - 4, ".pdf") != 0)
    return mmm_cli_report_bad_usage ("the report is a PDF: --out must end in .pdf, not", out_path);

  MmmRunRequest request;
  mmm_run_request_init (&request);
  request.speed_mps = speed_kph / 3.6;
  double last = -1;
  bool show = !quiet && isatty (fileno (stderr));
  if (show)
    {
      request.progress = mmm_cli_report_progress_cb;
      request.progress_data = &last;
    }
  MmmError error;
  mmm_error_clear (&error);
  /* The result embeds the setup with its tyre tables: keep it off the stack. */
  MmmRunResult *result = calloc (1, sizeof *result);
  if (result == NULL)
    {
      fprintf (stderr, "mmm-cli report: out of memory\n");
      return 1;
    }
  MmmStatus status = mmm_run_setup_file (setup_path, &request, result, &error);
  if (show)
    fputc ('\n', stderr);
  if (status != MMM_OK)
    {
      free (result);
      return mmm_cli_report_fail (&error);
    }

  int exit_status = 1;
  MmmPlotRun run;
  if (mmm_plot_run_from_results (result->grid, result->line, &result->kpis, NULL,
                                 result->setup.name, &run, &error)
      != MMM_OK)
    exit_status = mmm_cli_report_fail (&error);
  else
    {
      char date[64];
      time_t now = time (NULL);
      struct tm tm;
      strftime (date, sizeof date, "%Y-%m-%d %H:%M", localtime_r (&now, &tm));
      MmmPlotDiagram diagram = { &run, 1, NULL, NULL };
      MmmReport report = { result, &diagram, date };
      char title[512];
      snprintf (title, sizeof title, "mmm report: %s", result->setup.name);
      if (mmm_plot_export_pdf_pages (out_path, title, MMM_REPORT_WIDTH_PT, MMM_REPORT_HEIGHT_PT,
                                     MMM_REPORT_PAGES, mmm_report_draw_page_cb, &report, &error)
          != MMM_OK)
        exit_status = mmm_cli_report_fail (&error);
      else
        exit_status = 0;
      mmm_plot_run_free_results (&run);
    }
  mmm_run_result_clear (result);
  free (result);
  return exit_status;
}
