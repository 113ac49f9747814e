/* Private: what the N–Ay diagram's layers share. */
#pragma once

#include "mmm-plot-marks.h"
#include "mmm-plot-mmd.h"

/* d's number of runs (0 when d or its runs are NULL). */
int mmm_plot_mmd_n_runs (const MmmPlotDiagram *d);

/* Whether run has nodes and a non-empty grid. */
bool mmm_plot_mmd_run_has_grid (const MmmPlotRun *run);

/* Nodes of each status over every run of d. */
void mmm_plot_mmd_status_counts (const MmmPlotDiagram *d, long counts[MMM_PLOT_NODE_STATUS_COUNT]);

/* The mark of a status that is not valid, its English name, and a KPI's marker shape. */
MmmPlotMark mmm_plot_mmd_status_mark (int status);
const char *mmm_plot_mmd_status_name (int status);
MmmPlotMark mmm_plot_mmd_kpi_mark (int kpi);

/* Whether line i of n with value v in [lo, hi] is drawn as a major line, and the step of the
 * major lines' values (0 when every line is major). */
bool mmm_plot_mmd_is_major (double v, double lo, double hi, int n);
double mmm_plot_mmd_major_step (double lo, double hi, int n);
