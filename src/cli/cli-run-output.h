/* What `mmm-cli run` writes: the KPI table, grid.csv, steady_state.csv and
 * kpi.json. Each returns 0 on success, -1 on a write error (errno set). */
#pragma once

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
/* result->sidecar's two sides side by side (cli-run-sidecar.c). */
void mmm_cli_run_print_sidecar_table (FILE *out, const MmmCliRunResult *result);
int mmm_cli_run_write_grid_csv (FILE *out, const MmmGrid *grid);
int mmm_cli_run_write_steady_state_csv (FILE *out, const MmmSteadyStateLine *line);
int mmm_cli_run_write_kpi_json (FILE *out, const MmmCliRunResult *result);
