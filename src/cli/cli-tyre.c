/* Placeholder until `mmm-cli tyre` lands (issue 2). */
#include "mmm-cli.h"

int
mmm_cli_tyre_main (int argc, char **argv)
{
  fprintf (stderr, "mmm-cli tyre: not built yet\n");
  return 2;
}
