/* grid.csv and steady_state.csv (docs/output-format.md), as `mmm-cli run` writes them and the
 * GUI exports them. A non-finite number (a failed point's best estimate) is an empty field,
 * never "nan". Each returns 0 on success, -1 on a write error (ferror on out; errno set). */
#pragma once

#include <stdio.h>

#include "mmm-results.h"

/* One row per grid point, every wheel's state in columns. grid is borrowed. */
int mmm_results_write_grid_csv (FILE *out, const MmmGrid *grid);

/* One row per point of the steady-state line. line is borrowed, not NULL. */
int mmm_results_write_steady_state_csv (FILE *out, const MmmSteadyStateLine *line);
