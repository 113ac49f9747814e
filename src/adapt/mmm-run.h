/* Run one setup: load → vehicle model → solver → grid → steady-state line → KPIs, the one
 * pipeline behind `mmm-cli compare`, `mmm-cli report` and the GUI's run job.
 *
 * Plain C11 (no GLib, no threads): call it from whatever thread should do the work. The
 * progress callback is called on that thread; returning false stops the run with
 * MMM_ERROR_CANCELLED. A run that cannot solve its steady-state line is not a failure: the
 * grid and the other KPIs are kept, result->line is NULL and result->line_error says why
 * (zones 4 and 5 are then unavailable), as the diagram itself is still worth showing. */
#pragma once

#include <stdbool.h>

#include "mmm-error.h"
#include "mmm-grid.h"
#include "mmm-kpi.h"
#include "mmm-setup.h"
#include "mmm-sidecar-kpi.h"
#include "mmm-solver.h"
#include "mmm-steady-state.h"
#include "mmm-vehicle-model.h"

typedef enum
{
  MMM_RUN_STAGE_GRID = 0, /* solving the (δ, β) grid */
  MMM_RUN_STAGE_STEADY,   /* solving the steady-state line */
  MMM_RUN_STAGE_KPIS,     /* the KPIs (fast; reported once, at 0 and 1) */
  MMM_RUN_STAGE_COUNT,
} MmmRunStage;

/* stage_fraction in [0, 1] within stage; total_fraction in [0, 1] over the whole run (the grid
 * counts for MMM_RUN_GRID_SHARE of it). Return false to stop. */
typedef bool (*MmmRunProgressFunc) (MmmRunStage stage, double stage_fraction, double total_fraction,
                                    void *user_data);

#define MMM_RUN_GRID_SHARE 0.8

/* How to solve the grid: mmm_grid_run's signature plus user data, so a caller with workers
 * (threads over mmm_grid_solve_line) can plug in its own. */
typedef MmmStatus (*MmmRunGridFunc) (const MmmSolver *solver, const MmmSimulation *sim,
                                     const MmmRunOptions *options, MmmGrid **grid, MmmError *error,
                                     void *user_data);

typedef struct
{
  double speed_mps;            /* > 0: overrides the setup's speed; 0: the setup's */
  MmmRunProgressFunc progress; /* may be NULL */
  void *progress_data;         /* borrowed, passed to progress */
  MmmRunGridFunc solve_grid;   /* NULL: mmm_grid_run */
  void *solve_grid_data;       /* borrowed, passed to solve_grid */
} MmmRunRequest;

typedef struct
{
  MmmSetup setup;           /* owned copy of the setup as run (speed override applied) */
  MmmVehicleModel *model;   /* owned; self-contained (MF6.1 copies its .tir parameters
                               into MmmMf61Tyre), borrows nothing from setup */
  MmmSolver solver;         /* borrows model: valid while the result lives */
  MmmGrid *grid;            /* owned, never NULL after a successful run */
  MmmSteadyStateLine *line; /* owned; NULL when the line could not be solved */
  char line_error[MMM_ERROR_MESSAGE_MAX + MMM_ERROR_PATH_MAX]; /* why line is NULL, else "" */
  MmmKpis kpis;    /* zones 1-7: a car's (left turns); a sidecar's left turns, = sidecar.left */
  bool is_sidecar; /* setup.vehicle_type is MMM_VEHICLE_SIDECAR: sidecar is filled */
  MmmSidecarKpis sidecar; /* both sides, trim, tip limits (mmm_sidecar_kpi_compute), exactly
                             what `mmm-cli run` prints for a sidecar */
} MmmRunResult;

/* Fills request with the defaults: the setup's speed, no progress, mmm_grid_run. */
void mmm_run_request_init (MmmRunRequest *request);

/* Runs setup (validated here; copied, so the caller keeps its own). request may be NULL (the
 * defaults). On MMM_OK *result owns everything in it (free with mmm_run_result_clear); on any
 * error *result is zeroed and owns nothing, and error (may be NULL) says why. */
MmmStatus mmm_run_setup (const MmmSetup *setup, const MmmRunRequest *request, MmmRunResult *result,
                         MmmError *error);

/* The same from a setup file (mmm_setup_load_file, then mmm_run_setup). */
MmmStatus mmm_run_setup_file (const char *path, const MmmRunRequest *request, MmmRunResult *result,
                              MmmError *error);

/* Frees what result owns and zeroes it. A zeroed result: no-op. */
void mmm_run_result_clear (MmmRunResult *result);

/* Number of valid points (converged, not rolled over) of the result's grid. */
long mmm_run_result_valid_points (const MmmRunResult *result);
