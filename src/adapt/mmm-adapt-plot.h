/* The plot library's input filled from the core's results: one MmmPlotRun from a solved grid,
 * its steady-state line and its KPIs, in the units the plots show (deg, g, N·m).
 *
 * The run owns copies of everything it points to (nodes, axes, steady points, names), so the
 * grid, line and KPIs may be freed as soon as it is made. Free it with
 * mmm_plot_run_free_results, which only frees what mmm_plot_run_from_results allocated. */
#pragma once

#include "mmm-error.h"
#include "mmm-grid.h"
#include "mmm-kpi.h"
#include "mmm-plot.h"
#include "mmm-steady-state.h"

/* Fills *run from grid (required), line (may be NULL: no steady-state curves, and the max
 * steady state marker unavailable) and kpis (may be NULL: every marker unavailable).
 *
 * name: legend label among overlays ("baseline @ 40 km/h"), copied; NULL: the legend shows
 * setup_name. setup_name: shown in the title block, copied; may be NULL.
 *
 * Node status: not converged (or wheel rolling backwards) → NOT_CONVERGED, rollover →
 * ROLLOVER, a lifted wheel on an otherwise valid point → WHEEL_LIFTED, else VALID. Ay is
 * given in g; C_N per N·m is 1 / (m g l) of the grid's car. Markers: origin at the grid's
 * δ = β = 0 node when the grid has one and it converged; limit, max steady state, largest and
 * smallest N at their KPI locations; a KPI that is not available gives an unavailable marker.
 * The steady line's SI is NaN where it is not available (the curve breaks there).
 *
 * Returns MMM_OK, or MMM_ERROR_NOMEM (run is then zeroed and owns nothing). error may be
 * NULL. */
MmmStatus mmm_plot_run_from_results (const MmmGrid *grid, const MmmSteadyStateLine *line,
                                     const MmmKpis *kpis, const char *name, const char *setup_name,
                                     MmmPlotRun *run, MmmError *error);

/* Frees what mmm_plot_run_from_results allocated and zeroes *run. NULL or a zeroed run: no-op. */
void mmm_plot_run_free_results (MmmPlotRun *run);

/* The grid node status the plots use for a solved point (see above). */
MmmPlotNodeStatus mmm_plot_node_status_from_point (const MmmPoint *point);
