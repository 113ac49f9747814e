/* Placeholder until the tyre benchmark lands (issue 2). */
#include "mmm-cli.h"

int
mmm_cli_bench_tyre (FILE *out)
{
  fprintf (out, "tyre benchmark: not built yet\n");
  return 1;
}
