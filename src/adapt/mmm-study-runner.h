/* A study's variants run, their KPIs, study.csv and plots: shared by
 * mmm-cli study, mmm-cli bench and the GUI's Study window. Plain C11 with
 * pthreads: no GLib, no GTK, no terminal output beyond the FILE * passed in.
 *
 * mmm-study-run.c runs every variant of a sweep on a pool of threads,
 * mmm-study-kpi.c names the KPI columns (both sides of a sidecar),
 * mmm-study-csv.c writes study.csv, mmm-study-plots.c draws the KPI plots
 * and overlays. The command line is src/cli/cli-study.c. */
#pragma once

#include <stdbool.h>
#include <stdio.h>

#include "mmm-kpi-list.h"
#include "mmm-plot.h"
#include "mmm-run.h"
#include "mmm-sidecar-kpi.h"
#include "mmm-study.h"

/* Scalar KPIs of one variant: a car's list, or a sidecar's with "left." and
 * "right." prefixes and its extras. */
#define MMM_STUDY_RUNNER_MAX_ITEMS MMM_KPI_LIST_SIDECAR_MAX

typedef struct
{
  bool ok; /* ran; otherwise error says why */
  char error[1024];
  int n_items;
  MmmKpiItem *items; /* MMM_STUDY_RUNNER_MAX_ITEMS, owned */
  MmmPlotRun run;    /* for the overlays (mmm_plot_run_from_results), owned */
  char run_name[160];
} MmmStudyRunnerVariant;

typedef struct
{
  const MmmStudy *study;
  const MmmStudySweep *sweep;
  int n_variants;
  MmmStudyRunnerVariant *variants; /* n_variants, owned */
  bool sidecar;
} MmmStudyRunnerResult;

/* Progress on the calling thread: done of total variants finished. */
typedef void (*MmmStudyRunnerProgressFunc) (int done, int total, void *user_data);

/* Runs every variant of sweep on n_threads workers (1: on the calling thread)
 * into *result (free with mmm_study_runner_result_clear). keep_runs: keep the
 * plot runs for overlays. A variant that fails is kept with its error; the
 * call fails only when out of memory. */
int mmm_study_runner_run (const MmmStudy *study, const MmmStudySweep *sweep, int n_threads,
                          bool keep_runs, MmmStudyRunnerProgressFunc progress, void *progress_data,
                          MmmStudyRunnerResult *result);

void mmm_study_runner_result_clear (MmmStudyRunnerResult *result);

/* The KPI list of a run's results (mmm-study-kpi.c): the car's or, when
 * sidecar is not NULL, both sides and the grip ratios. Returns the number of
 * items. */
int mmm_study_runner_kpi_items (const MmmRunResult *run, const MmmSidecarKpis *sidecar,
                                MmmKpiItem *items, int max);

/* Resolves a KPI name of a study ("grip_g", or a list key such as
 * "limit.ay_g") to the list keys to plot: one key for a car, "left." and
 * "right." for a sidecar. Returns the number of keys (0: unknown, and
 * *suggestion is the closest known name or NULL). */
int mmm_study_runner_kpi_resolve (const char *name, bool sidecar, char keys[2][64],
                                  const char **suggestion);

/* The study aliases, NULL-terminated pairs { alias, key }. */
const char *const *mmm_study_runner_kpi_aliases (void);

/* Writes study.csv of result to f. */
int mmm_study_runner_write_csv (FILE *f, const MmmStudyRunnerResult *result);

/* Writes the plots of result into dir: one per named KPI (KPI vs the first
 * parameter, a line per value of the second; a heat map too for two
 * parameters) and the overlaid stability-index and N–Ay diagrams. Prints
 * the files written to out (may be NULL). Returns 0, or -1 after printing the
 * error. */
int mmm_study_runner_write_plots (const char *dir, const MmmStudyRunnerResult *result, FILE *out);
