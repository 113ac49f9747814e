#include <string.h>

#include "mmm-cli.h"

int
mmm_cli_bench_main (int argc, char **argv)
{
  if (argc > 1 && (strcmp (argv[1], "--help") == 0 || strcmp (argv[1], "-h") == 0))
    {
      printf ("Usage: mmm-cli bench\n\nTimes the MF6.1 tyre model, the Moment Method solver and "
              "the N-Ay diagram's draw on one core.\n");
      return 0;
    }
  int status = mmm_cli_bench_tyre (stdout);
  status |= mmm_cli_bench_solver (stdout);
  status |= mmm_cli_bench_plot (stdout);
  status |= mmm_cli_bench_study (stdout);
  return status;
}
