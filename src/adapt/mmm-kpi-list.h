/* The KPIs of a run as a flat list of named scalars, in MODEL.md §11's zone order: what
 * compare tables, CSV files and the report print. GLib-free; labels are plain English
 * (ASCII, so terminal columns line up), units UTF-8 as the run table prints them.
 *
 * Keys are kpi.json's paths flattened with dots ("limit.grip_g", "limit_car_state.fl.fy_n";
 * a sidecar's "left.limit.grip_g", "right.…", "tip_limit.left_turn.ay_g"; see
 * docs/output-format.md): stable, the same KPI across runs and across kpi.json, compare.csv
 * and study.csv, so two lists are matched by key, not by position (a sidecar has other wheels
 * than a car). */
#pragma once

#include <stdbool.h>

#include "mmm-kpi.h"
#include "mmm-sidecar-kpi.h"

/* Zones are numbered 1..MMM_KPI_LIST_ZONES as in MODEL.md §11. */
#define MMM_KPI_LIST_ZONES 7

/* More than any run fills: 60 scalars plus 2 × 4 wheels × 4 values. */
#define MMM_KPI_LIST_MAX 128
/* A sidecar's: both sides and its extras (grip ratios, trim, pull, tip limits). */
#define MMM_KPI_LIST_SIDECAR_MAX (2 * MMM_KPI_LIST_MAX + 16)
/* "left.max_steady_state.grid_crossing.ay_interpolated_g" and its NUL fit. */
#define MMM_KPI_LIST_KEY_MAX 64

typedef struct
{
  char key[MMM_KPI_LIST_KEY_MAX]; /* "limit.grip_g" */
  int zone;                       /* 1..7 */
  char label[64];                 /* "grip", "fl Fy" */
  const char *unit;               /* static: "g", "N·m", "-" */
  MmmKpiValue value;              /* reason static, as in MmmKpis */
  bool at_grid_edge;              /* the KPI's point lies on the grid's boundary */
} MmmKpiItem;

/* Fills items (room for max, MMM_KPI_LIST_MAX is always enough) with every scalar of kpis.
 * Returns the number of items (at most max). */
int mmm_kpi_list (const MmmKpis *kpis, MmmKpiItem *items, int max);

/* A sidecar's KPIs: every item of mmm_kpi_list for each side, keys and labels prefixed
 * "left." / "right." (labels say handlebar, not handwheel), then its extras in zone 0:
 * left_right_grip_ratio.limit, left_right_grip_ratio.max_steady_state,
 * straight_line_trim.delta_deg, .beta_deg, .pull_n_nm, tip_limit.left_turn.ay_g,
 * tip_limit.right_turn.ay_g. Room for MMM_KPI_LIST_SIDECAR_MAX is always enough. */
int mmm_kpi_list_sidecar (const MmmSidecarKpis *kpis, MmmKpiItem *items, int max);

/* "Corner entry", "Limit behaviour", ... for zone 1..7; "Sidecar: trim, tip limits, grip
 * ratio" for zone 0; "" otherwise. */
const char *mmm_kpi_list_zone_title (int zone);

/* The index of the item with key in items[0..n), or -1. */
int mmm_kpi_list_find (const MmmKpiItem *items, int n, const char *key);
