/* One run's results as the files of docs/output-format.md describe them: what kpi.json,
 * grid.csv and steady_state.csv are written from (mmm-results-json.h, mmm-results-csv.h),
 * by `mmm-cli run` and the GUI's export alike, so both write the same bytes.
 *
 * Plain C11, no GLib. Numbers are written with a '.' decimal point whatever LC_NUMERIC says
 * (the GUI runs under the user's locale). */
#pragma once

#include <stdio.h>

#include "mmm-grid.h"
#include "mmm-kpi.h"
#include "mmm-setup.h"
#include "mmm-sidecar-kpi.h"
#include "mmm-steady-state.h"

/* Every pointer is borrowed; only setup, grid and kpis are required. */
typedef struct
{
  const MmmSetup *setup;
  const MmmGrid *grid;
  const MmmSteadyStateLine *line; /* NULL when the line could not be solved */
  const MmmKpis *kpis;            /* a car's (left turns) */
  const MmmSidecarKpis *sidecar;  /* a sidecar's both sides, NULL for a car */
} MmmResultsView;

/* What bounds the limit point (zone 2) of kpis on grid: "wheel lift" (a wheel of the limit
 * state carries no load), "rollover" (a neighbouring node rolled over or did not converge
 * because of it), "grid edge" (the point lies on the grid's boundary), else "tyre
 * saturation". NULL when the limit is not available. Static strings. */
const char *mmm_results_limited_by (const MmmGrid *grid, const MmmKpis *kpis);

/* v with printf's "%.<digits>g" into out, with '.' as the decimal point in any locale.
 * A non-finite v writes nothing (an empty CSV field; the JSON writer writes null itself). */
void mmm_results_write_number (FILE *out, int digits, double v);
