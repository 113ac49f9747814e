/* The KPIs of a run as a flat list of named scalars, in MODEL.md §11's zone order: what
 * compare tables, CSV files and the report print. GLib-free; labels are plain English
 * (ASCII, so terminal columns line up), units UTF-8 as the run table prints them.
 *
 * Keys are stable ("limit.grip", "limit_state.fl.fy_n") and say the same KPI across runs, so
 * two lists are matched by key, not by position (a sidecar has other wheels than a car). */
#pragma once

#include <stdbool.h>

#include "mmm-kpi.h"

/* Zones are numbered 1..MMM_KPI_LIST_ZONES as in MODEL.md §11. */
#define MMM_KPI_LIST_ZONES 7

/* More than any run fills: 60 scalars plus 2 × 4 wheels × 4 values. */
#define MMM_KPI_LIST_MAX 128

typedef struct
{
  char key[48];      /* "limit.grip" */
  int zone;          /* 1..7 */
  char label[64];    /* "grip", "fl Fy" */
  const char *unit;  /* static: "g", "N·m", "-" */
  MmmKpiValue value; /* reason static, as in MmmKpis */
  bool at_grid_edge; /* the KPI's point lies on the grid's boundary */
} MmmKpiItem;

/* Fills items (room for max, MMM_KPI_LIST_MAX is always enough) with every scalar of kpis.
 * Returns the number of items (at most max). */
int mmm_kpi_list (const MmmKpis *kpis, MmmKpiItem *items, int max);

/* "Corner entry", "Limit behaviour", ... for zone 1..7; "" otherwise. */
const char *mmm_kpi_list_zone_title (int zone);

/* The index of the item with key in items[0..n), or -1. */
int mmm_kpi_list_find (const MmmKpiItem *items, int n, const char *key);
