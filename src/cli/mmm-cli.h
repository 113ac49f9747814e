/* Sub-commands of mmm-cli. Each returns the process exit status:
 * 0 success, 1 failure of the work (bad file, solver error), 2 bad usage. */
#pragma once

#include <stdio.h>

int mmm_cli_tyre_main (int argc, char **argv);    /* mmm-cli tyre info|eval|curve ... */
int mmm_cli_bench_main (int argc, char **argv);   /* mmm-cli bench */
int mmm_cli_run_main (int argc, char **argv);     /* mmm-cli run SETUP.yaml ... */
int mmm_cli_compare_main (int argc, char **argv); /* mmm-cli compare BASE.yaml VARIANT.yaml ... */
int mmm_cli_report_main (int argc, char **argv);  /* mmm-cli report SETUP.yaml --out FILE.pdf */
int mmm_cli_study_main (int argc, char **argv);   /* mmm-cli study STUDY.yaml --out DIR */

/* Parts of `mmm-cli bench`, each printing its own section to out. */
int mmm_cli_bench_tyre (FILE *out);
int mmm_cli_bench_solver (FILE *out);
int mmm_cli_bench_plot (FILE *out);  /* the N–Ay diagram's draw time, default and fine grid */
int mmm_cli_bench_study (FILE *out); /* 100 variants of the bundled car (cli-bench-study.c) */
