/* What the Study window offers: the common parameters (the core's derived
 * ones, with translated names and sensible default ranges) and the KPIs a
 * study can plot, by their study short names (docs/study-format.md). */
#pragma once

#include <glib.h>

#include "mmm-setup.h"

G_BEGIN_DECLS

typedef struct
{
  const char *path;  /* "derived.roll_stiffness_front_share_pct" */
  const char *label; /* N_() marked: translate with _() */
  /* Default range in file units; NaN min: around the base setup's value. */
  double min, step, max;
} MmmStudyParamName;

typedef struct
{
  const char *name;    /* study short name: "grip_g" */
  const char *label;   /* N_() marked, for the check box and the plot selector */
  const char *heading; /* N_() marked, short: a table column */
  gboolean checked;    /* shown by default */
} MmmStudyKpiName;

/* The common parameters, NULL-path-terminated. */
const MmmStudyParamName *mmm_study_param_names (void);

/* Whether a derived path applies to setups of this vehicle type (any other
 * path: TRUE, the path check says the rest). */
gboolean mmm_study_param_name_applies (const char *path, MmmVehicleType type);

/* The KPIs, NULL-name-terminated. */
const MmmStudyKpiName *mmm_study_kpi_names (void);

/* The entry for name, or NULL. */
const MmmStudyKpiName *mmm_study_kpi_name_find (const char *name);

G_END_DECLS
