/* Sub-commands of mmm-cli. Each returns the process exit status:
 * 0 success, 1 failure of the work (bad file, solver error), 2 bad usage. */
#pragma once

#include <stdio.h>

int mmm_cli_tyre_main (int argc, char **argv);  /* mmm-cli tyre info|eval|curve ... */
int mmm_cli_bench_main (int argc, char **argv); /* mmm-cli bench */
int mmm_cli_run_main (int argc, char **argv);   /* mmm-cli run SETUP.yaml ... */

/* Parts of `mmm-cli bench`, each printing its own section to out. */
int mmm_cli_bench_tyre (FILE *out);
int mmm_cli_bench_solver (FILE *out);

