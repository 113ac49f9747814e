/* A study: one base setup and one or two parameters swept over lists or
 * ranges of values, the KPIs to plot, and optional setup overrides; or a
 * one-at-a-time list of such sweeps sharing the base (docs/study-format.md).
 *
 * mmm_study_load_file reads and checks the study and loads its base setup
 * (relative to the study file); every parameter path is checked against that
 * setup (mmm-setup-path.h), so errors name the study's line. The variants of
 * a sweep are made with mmm_study_variant_setup. KPI names are kept as
 * written: they name KPI list entries, which the runner (src/) resolves.
 *
 * A study owns its base setup and value arrays: free with mmm_study_clear. */
#pragma once

#include <stdbool.h>

#include "mmm-error.h"
#include "mmm-setup.h"

#define MMM_STUDY_FORMAT_VERSION 1
#define MMM_STUDY_MAX_PARAMETERS 2
#define MMM_STUDY_MAX_SWEEPS 32
#define MMM_STUDY_MAX_KPIS 32
#define MMM_STUDY_MAX_OVERRIDES 32
/* Variants of one sweep: the product of its parameters' value counts. */
#define MMM_STUDY_MAX_VARIANTS 10000

typedef struct
{
  char path[128];  /* setup key path or derived.* (mmm-setup-path.h) */
  char label[128]; /* axis and column label: "label" key, or the path */
  bool offset;     /* values are added to the base setup's value */
  double base;     /* the base setup's value at path (file units) */
  int n_values;
  double *values; /* n_values, in file units (offsets when offset), owned */
  int line;       /* 1-based line of the parameter in the study file */
} MmmStudyParameter;

typedef struct
{
  char name[64];    /* "" for the single sweep of a plain study; a folder name otherwise */
  int n_parameters; /* 1 or 2 */
  MmmStudyParameter parameters[MMM_STUDY_MAX_PARAMETERS];
  int line;
} MmmStudySweep;

typedef struct
{
  char path[128]; /* setup key path, e.g. "simulation.delta_deg.step" */
  double value;   /* file units */
  bool is_auto;   /* "auto" for simulation.delta_deg, beta_deg or relaxation */
  int line;
} MmmStudyOverride;

typedef struct
{
  char name[256];        /* "name" key, or the file's base name */
  char file[1024];       /* the study file as given */
  char setup_file[1024]; /* "setup" as written */
  MmmSetup base;         /* the base setup with the overrides applied */
  int n_sweeps;
  MmmStudySweep sweeps[MMM_STUDY_MAX_SWEEPS];
  bool one_at_a_time; /* written with "sweeps:" */
  int n_kpis;
  char kpis[MMM_STUDY_MAX_KPIS][64]; /* as written */
  int kpi_lines[MMM_STUDY_MAX_KPIS];
  int n_overrides;
  MmmStudyOverride overrides[MMM_STUDY_MAX_OVERRIDES];
} MmmStudy;

/* Reads the study at path into *study (overwritten). On error *study owns
 * nothing and error names the study file and line (or, for an error in the
 * base setup, that file's). */
MmmStatus mmm_study_load_file (const char *path, MmmStudy *study, MmmError *error);

/* The same from text; base_dir is where the setup path starts (NULL: "."). */
MmmStatus mmm_study_load_string (const char *text, unsigned long length, const char *name,
                                 const char *base_dir, MmmStudy *study, MmmError *error);

void mmm_study_clear (MmmStudy *study);

/* Number of variants of a sweep (product of value counts). */
int mmm_study_sweep_variants (const MmmStudySweep *sweep);

/* The value index of each parameter for variant v: the first parameter
 * varies slowest (v = i0 * n1 + i1). */
void mmm_study_variant_indices (const MmmStudySweep *sweep, int v, int indices[]);

/* The value parameter p has in variant v (file units, the offset added). */
double mmm_study_variant_value (const MmmStudySweep *sweep, int v, int p);

/* *setup = a copy of the study's base with variant v's values set (through
 * mmm_setup_set_by_path) and validated. The caller clears *setup. */
MmmStatus mmm_study_variant_setup (const MmmStudy *study, const MmmStudySweep *sweep, int v,
                                   MmmSetup *setup, MmmError *error);
