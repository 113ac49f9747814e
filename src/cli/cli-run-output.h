/* What `mmm-cli run` writes: the KPI table, grid.csv, steady_state.csv and
 * kpi.json. Each returns 0 on success, -1 on a write error (errno set). */
#pragma once

#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>

#include "mmm-grid.h"
#include "mmm-kpi.h"
#include "mmm-setup.h"
#include "mmm-sidecar-kpi.h"
#include "mmm-steady-state.h"

typedef struct
{
  const MmmSetup *setup;
  const MmmGrid *grid;
  const MmmSteadyStateLine *line;
  const MmmKpis *kpis;            /* a car's (left turns) */
  const MmmSidecarKpis *sidecar;  /* a sidecar's both sides, NULL for a car */
} MmmCliRunResult;

void mmm_cli_run_print_table (FILE *out, const MmmCliRunResult *result);

/* What bounds the limit point (zone 2) of kpis on grid: "wheel lift" (a wheel of the limit
 * state carries no load), "rollover" (a neighbouring node rolled over or did not converge
 * because of it), "grid edge" (the point lies on the grid's boundary), else "tyre
 * saturation". NULL when the limit is not available. */
const char *mmm_cli_run_limited_by (const MmmGrid *grid, const MmmKpis *kpis);

/* The run's one-line summary: points, valid ones and how many of them extrapolate a tyre
 * beyond its .tir ranges; and, when fewer than half the points are valid, a warning saying
 * why (on warn, may be NULL). */
/* A KPI value for the terminal tables (5 significant figures; see cli-run-output.c). */
void mmm_cli_run_format_value (char *buf, size_t size, double v, bool residual);

void mmm_cli_run_print_summary (FILE *out, FILE *warn, const MmmCliRunResult *result);
/* result->sidecar's two sides side by side (cli-run-sidecar.c). */
void mmm_cli_run_print_sidecar_table (FILE *out, const MmmCliRunResult *result);
int mmm_cli_run_write_grid_csv (FILE *out, const MmmGrid *grid);
int mmm_cli_run_write_steady_state_csv (FILE *out, const MmmSteadyStateLine *line);
int mmm_cli_run_write_kpi_json (FILE *out, const MmmCliRunResult *result);
