/* What `mmm-cli run` prints: the KPI tables and the summary. Its files (grid.csv,
 * steady_state.csv, kpi.json) are src/adapt's writers, shared with the GUI's export. */
#pragma once

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#include "mmm-results.h"

typedef MmmResultsView MmmCliRunResult;

void mmm_cli_run_print_table (FILE *out, const MmmCliRunResult *result);

/* The run's one-line summary: points, valid ones and how many of them extrapolate a tyre
 * beyond its .tir ranges; and, when fewer than half the points are valid, a warning saying
 * why (on warn, may be NULL). */
/* A KPI value for the terminal tables (5 significant figures; see cli-run-output.c). */
void mmm_cli_run_format_value (char *buf, size_t size, double v, bool residual);

void mmm_cli_run_print_summary (FILE *out, FILE *warn, const MmmCliRunResult *result);
/* result->sidecar's two sides side by side (cli-run-sidecar.c). */
void mmm_cli_run_print_sidecar_table (FILE *out, const MmmCliRunResult *result);
