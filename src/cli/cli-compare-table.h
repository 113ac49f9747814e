/* The KPI comparison of `mmm-cli compare`: compare.csv and the terminal table.
 *
 * Runs are compared with their baseline run: the first setup at the same speed (or, with a
 * single setup at several speeds, its first speed). A delta is variant − baseline, in the
 * KPI's unit; it is empty (CSV) or "n/a" (terminal) when either value is unavailable, and the
 * reasons go in the note column. */
#pragma once

#include <stdio.h>

#include "mmm-kpi.h"
#include "mmm-sidecar-kpi.h"

typedef struct
{
  const char *name;              /* column / legend name, borrowed */
  const MmmKpis *kpis;           /* borrowed */
  const MmmSidecarKpis *sidecar; /* a sidecar's both sides (left.*, right.* rows), borrowed;
                                    NULL for a car */
  int baseline; /* index of this run's baseline run; its own index for a baseline */
} MmmCliCompareRun;

/* One row per scalar KPI (mmm-kpi-list.h; keys are kpi.json's flattened paths), the union
 * over the runs in the first run's order: key,zone,kpi,unit, then per run its value and, for a
 * run that is not a baseline, "delta <name>", then note (why a value is missing, and every
 * run whose KPI point lies on its grid's edge). Returns 0, or -1 on a write error. */
int mmm_cli_compare_write_csv (FILE *out, const MmmCliCompareRun *runs, int n_runs);

/* The same as an aligned table by zone, with runs numbered [1], [2], ... and a legend; a
 * value whose point lies on its grid's edge is marked '*' (footnote under the table). */
void mmm_cli_compare_print_table (FILE *out, const MmmCliCompareRun *runs, int n_runs);
