/* mmm-cli: the headless command line over the tyre and vehicle libraries. */
#include <stdio.h>
#include <string.h>

#include "cli-plots.h"
#include "mmm-cli.h"
#include "mmm-config.h"

typedef struct
{
  const char *name;
  int (*main) (int argc, char **argv);
  const char *summary;
} MmmCliCommand;

static const MmmCliCommand mmm_cli_commands[] = {
  { "tyre", mmm_cli_tyre_main,
    "tyre info|eval|curve FILE.tir ...  inspect and evaluate a .tir file" },
  { "run", mmm_cli_run_main,
    "run SETUP.yaml [--speed-kph V] [--delta A:S:B] [--beta A:S:B] [--out DIR]  solve a diagram" },
  { "compare", mmm_cli_compare_main,
    "compare BASE.yaml VARIANT.yaml... --out DIR [--speed-kph V,...]  overlay runs, KPI deltas" },
  { "report", mmm_cli_report_main,
    "report SETUP.yaml --out FILE.pdf [--speed-kph V]  printable PDF report" },
  { "study", mmm_cli_study_main,
    "study STUDY.yaml --out DIR [--threads N]  sweep parameters, KPI plots" },
  { "bench", mmm_cli_bench_main, "bench                          time the tyre model and solver" },
};

static void
mmm_cli_print_usage (FILE *out)
{
  fprintf (out, "Usage: mmm-cli COMMAND [ARGS...]\n\nCommands:\n");
  for (size_t i = 0; i < sizeof mmm_cli_commands / sizeof mmm_cli_commands[0]; i++)
    fprintf (out, "  %s\n", mmm_cli_commands[i].summary);
  fprintf (out, "\nRun 'mmm-cli COMMAND --help' for a command's options.\n");
}

int
main (int argc, char **argv)
{
  if (argc < 2)
    {
      mmm_cli_print_usage (stderr);
      return 2;
    }
  if (strcmp (argv[1], "--help") == 0 || strcmp (argv[1], "-h") == 0)
    {
      mmm_cli_print_usage (stdout);
      return 0;
    }
  if (strcmp (argv[1], "--version") == 0)
    {
      printf ("mmm-cli %s\n", MMM_VERSION);
      return 0;
    }
  for (size_t i = 0; i < sizeof mmm_cli_commands / sizeof mmm_cli_commands[0]; i++)
    if (strcmp (argv[1], mmm_cli_commands[i].name) == 0)
      {
        int status = mmm_cli_commands[i].main (argc - 1, argv + 1);
        mmm_cli_plot_release_fonts ();
        return status;
      }
  fprintf (stderr, "mmm-cli: unknown command '%s'\n\n", argv[1]);
  mmm_cli_print_usage (stderr);
  return 2;
}
