/* A tyre property file (.tir, TNO/MF-Tyre format) as read into memory.
 *
 * The coefficients keep the names they have in the file (PDY1, LMUY, ...) so a
 * reader can check them against the file and the MF6.1 literature directly. */
#pragma once

#include <stdbool.h>

#include "mmm-error.h"

typedef enum
{
  MMM_TIR_REQUIRED,
  MMM_TIR_SCALE,
  MMM_TIR_COEF,
  MMM_TIR_INFO,
} MmmTirKeyKind;

/* Index of every known key, MMM_TIR_KEY_<NAME>. */
typedef enum
{
#define MMM_TIR_KEY(section, name, kind, default_value) MMM_TIR_KEY_##name,
#include "mmm-tir-keys.h"
#undef MMM_TIR_KEY
  MMM_TIR_KEY_COUNT
} MmmTirKeyIndex;

typedef enum
{
  MMM_TYRE_SIDE_LEFT = 0, /* TYRESIDE = 'LEFT', also the default when absent */
  MMM_TYRE_SIDE_RIGHT,
} MmmTyreSide;

typedef struct
{
  int fittyp;            /* 61 (MF6.1) or 62 (read as 6.1) */
  MmmTyreSide tyre_side; /* side the coefficients were fitted for */
  char path[1024];       /* file it was read from, "" when parsed from memory */

  /* Every coefficient, SI units as in the file. */
#define MMM_TIR_KEY(section, name, kind, default_value) double name;
#include "mmm-tir-keys.h"
#undef MMM_TIR_KEY

  /* Which keys were absent and took their default (MMM_TIR_SCALE, _COEF, _INFO). */
  bool defaulted[MMM_TIR_KEY_COUNT];
  int n_defaulted;
  int n_unknown_keys; /* keys in the file that mmm does not use (kept out, not an error) */
  /* The first of them by name, comma-separated, for `tyre info` ("" if none). */
  char unknown_keys[256];
} MmmTirParams;

typedef struct
{
  const char *section; /* "LATERAL_COEFFICIENTS" */
  const char *name;    /* "PDY1" */
  MmmTirKeyKind kind;
  double default_value;
} MmmTirKeyInfo;

/* The static description of key `index` (0 <= index < MMM_TIR_KEY_COUNT). */
const MmmTirKeyInfo *mmm_tir_key_info (MmmTirKeyIndex index);

/* Value of key `index` in params. */
double mmm_tir_params_get (const MmmTirParams *params, MmmTirKeyIndex index);
void mmm_tir_params_set (MmmTirParams *params, MmmTirKeyIndex index, double value);

/* Reads a .tir file into *params. On failure returns the status, fills *error
 * (file, line, key, message) and leaves *params zeroed: nothing half-loaded. */
MmmStatus mmm_tir_load_file (const char *path, MmmTirParams *params, MmmError *error);

/* Same, from text in memory (length bytes, need not be NUL-terminated).
 * `name` is used as the file name in error messages (may be NULL). */
MmmStatus mmm_tir_parse (const char *text, unsigned long length, const char *name,
                         MmmTirParams *params, MmmError *error);
