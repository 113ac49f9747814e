/* The immutable outcome of one run: the setup it was solved for, the grid,
 * the steady-state line and the KPIs. Built by the run job on its worker
 * thread and handed to the window, which only reads it; safe to share between
 * the plots, the KPI panel and the baseline. */
#pragma once

#include <glib-object.h>

#include "mmm-plot.h"
#include "mmm-run.h"
#include "mmm-sidecar-kpi.h"

G_BEGIN_DECLS

#define MMM_TYPE_RESULT (mmm_result_get_type ())
G_DECLARE_FINAL_TYPE (MmmResult, mmm_result, MMM, RESULT, GObject)

/* Takes over everything run owns (run is left zeroed, whatever the outcome); sidecar (NULL
 * for a car) is copied. NULL, with error (may be NULL) set from the core's own message, when
 * the plots' copy of the results cannot be made. */
MmmResult *mmm_result_new (MmmRunResult *run, const MmmSidecarKpis *sidecar, double elapsed_s,
                           GError **error);

const MmmSetup *mmm_result_get_setup (MmmResult *self);
const MmmGrid *mmm_result_get_grid (MmmResult *self);
/* NULL when the line could not be solved. */
const MmmSteadyStateLine *mmm_result_get_steady_state (MmmResult *self);
const char *mmm_result_get_steady_state_error (MmmResult *self);
/* A car's KPIs (left turns); for a sidecar its left-turn KPIs. */
const MmmKpis *mmm_result_get_kpis (MmmResult *self);

/* Whether the result has KPIs for both turn directions (a sidecar). */
gboolean mmm_result_has_sides (MmmResult *self);

/* The KPIs of one turn direction: a car answers its only side for both. */
const MmmKpis *mmm_result_get_side_kpis (MmmResult *self, MmmKpiSide side);

/* The sidecar's extras (grip ratio, trim), NULL for a car. */
const MmmSidecarKpis *mmm_result_get_sidecar_kpis (MmmResult *self);
double mmm_result_get_elapsed (MmmResult *self);

/* The run as src/adapt produced it (valid as long as the result): for the
 * report, which `mmm-cli report` draws from the same struct. */
const MmmRunResult *mmm_result_get_run (MmmResult *self);

/* The result as the plot library reads it (valid as long as the result). */
const MmmPlotRun *mmm_result_get_plot_run (MmmResult *self);

/* Points that did not converge or are invalid (rollover, wheel backwards). */
int mmm_result_count_failed (MmmResult *self);

/* A short translated list of the failed points ("δ 40°, β −6°: not converged"),
 * at most max_lines lines. */
char *mmm_result_dup_failed_summary (MmmResult *self, int max_lines);

/* The point of the grid nearest to (ay_g, n_nm) in the scaled plot space,
 * for hover read-outs; NULL when the grid is empty. */
const MmmPoint *mmm_result_find_nearest (MmmResult *self, double ay_g, double n_nm, double ay_scale,
                                         double n_scale);

G_END_DECLS
