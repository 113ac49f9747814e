/* What the KPI panel shows, as data: one row per number of MODEL.md §11, with
 * its zone, label, unit, where it lives in MmmKpis and which way is better
 * (for colouring the difference to the baseline). */
#pragma once

#include <glib.h>

#include "mmm-kpi.h"

G_BEGIN_DECLS

typedef enum
{
  MMM_KPI_ZONE_ENTRY = 0,
  MMM_KPI_ZONE_LIMIT,
  MMM_KPI_ZONE_LIMIT_STATE,
  MMM_KPI_ZONE_STEADY,
  MMM_KPI_ZONE_STEADY_STATE,
  MMM_KPI_ZONE_YAW,
  MMM_KPI_ZONE_ROLL,
  MMM_KPI_ZONE_COUNT
} MmmKpiZone;

typedef enum
{
  MMM_KPI_BETTER_NONE = 0,          /* a property, not a merit: the delta is not coloured */
  MMM_KPI_BETTER_HIGHER,            /* more grip, more control, more restoring moment */
  MMM_KPI_BETTER_LOWER,             /* e.g. the stability index (more negative = more stable) */
  MMM_KPI_BETTER_SMALLER_MAGNITUDE, /* closer to zero: balance, roll gradient */
} MmmKpiBetter;

#define MMM_KPI_NO_OFFSET ((gsize)-1)

typedef struct
{
  const char *key; /* stable id for tests and exports: "limit.grip" */
  MmmKpiZone zone;
  const char *label; /* untranslated (N_()), translated when shown */
  const char *unit;  /* untranslated, shown after the value */
  gsize offset;      /* MmmKpiValue in MmmKpis */
  gsize cn_offset;   /* the same moment as C_N, or MMM_KPI_NO_OFFSET */
  gsize edge_offset; /* bool at_grid_edge of its MmmKpiLocation, or MMM_KPI_NO_OFFSET */
  double scale;      /* shown = value * scale (rad/s to deg/s) */
  int digits;
  MmmKpiBetter better;
} MmmKpiRow;

const MmmKpiRow *mmm_kpi_rows (guint *n_rows);

/* The row's explanation for its tooltip, untranslated: a longer text for the
 * short labels, else the label itself. */
const char *mmm_kpi_row_tooltip (const MmmKpiRow *row);

const MmmKpiValue *mmm_kpi_row_value (const MmmKpiRow *row, const MmmKpis *kpis);
/* NULL when the row has no C_N value. */
const MmmKpiValue *mmm_kpi_row_cn (const MmmKpiRow *row, const MmmKpis *kpis);
gboolean mmm_kpi_row_at_grid_edge (const MmmKpiRow *row, const MmmKpis *kpis);

/* -1 worse, 0 neutral or equal, +1 better, for variant minus baseline. */
int mmm_kpi_row_compare (const MmmKpiRow *row, double variant, double baseline);

/* The car state zone's MmmKpiCarState (zones 3 and 5). */
const MmmKpiCarState *mmm_kpi_zone_car_state (MmmKpiZone zone, const MmmKpis *kpis);

G_END_DECLS
