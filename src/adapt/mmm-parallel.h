/* A grid run on several threads for mmm-cli and the GUI (pthreads; the core stays
 * thread-free, STYLE.md).
 *
 * The iso-δ lines of a grid are independent (mmm-grid.h): workers take line
 * numbers from an atomic counter and solve them with mmm_grid_solve_line into
 * their own rows of the one grid, so the result is bit for bit the serial
 * mmm_grid_run's whatever the thread count or the order lines finish in. The
 * calling thread only waits, reports progress and asks the workers to stop.
 * mmm-cli does not link GLib; the GUI can use the same design with GTask. */
#pragma once

#include "mmm-error.h"
#include "mmm-grid.h"
#include "mmm-setup.h"
#include "mmm-solver.h"

/* Upper limit on n_threads (more are clamped to it). */
#define MMM_PARALLEL_MAX_THREADS 64

/* Processors online (sysconf), at least 1. */
int mmm_parallel_online_cpus (void);

/* mmm_grid_run with n_threads workers: the same arguments, result and errors.
 * n_threads <= 1 runs serially on the calling thread (mmm_grid_run itself).
 * options->progress is called on the calling thread only, as lines finish
 * (fraction = finished lines / lines); returning false stops the workers after
 * their current line and the run returns MMM_ERROR_CANCELLED with *grid NULL.
 * solver is shared read-only by the workers (mmm-solver.h: solving is pure).
 * When a thread cannot be started the run continues on those that did (at
 * least the calling thread's own worker, so it never fails for that). */
MmmStatus mmm_parallel_grid_run (const MmmSolver *solver, const MmmSimulation *sim,
                                 const MmmRunOptions *options, int n_threads, MmmGrid **grid,
                                 MmmError *error);
