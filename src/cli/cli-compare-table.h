/* The KPI comparison of `mmm-cli compare`: compare.csv and the terminal table.
 *
 * Runs are compared with their baseline run: the first setup at the same speed (or, with a
 * single setup at several speeds, its first speed). A delta is variant − baseline, in the
 * KPI's unit; it is empty (CSV) or "n/a" (terminal) when either value is unavailable, and the
 * reasons go in the note column. */
#pragma once

#include <stdio.h>

#include "mmm-kpi.h"

typedef struct
{
  const char *name;    /* column / legend name, borrowed */
  const MmmKpis *kpis; /* borrowed */
  int baseline;        /* index of this run's baseline run; its own index for a baseline */
} MmmCliCompareRun;

/* One row per scalar KPI (mmm-kpi-list.h): key,zone,kpi,unit, then per run its value and,
 * for a run that is not a baseline, "delta <name>", then note. Returns 0, or -1 on a write
 * error. */
int mmm_cli_compare_write_csv (FILE *out, const MmmCliCompareRun *runs, int n_runs);

/* The same as an aligned table by zone, with runs numbered [1], [2], ... and a legend. */
void mmm_cli_compare_print_table (FILE *out, const MmmCliCompareRun *runs, int n_runs);
