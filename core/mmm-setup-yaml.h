/* Setup files: the vehicle, its tyres and the simulation settings in YAML
 * (libyaml), format in docs/setup-format.md.
 *
 * The file uses the units in its key names (mass_kg, speed_kph, pressure_kpa,
 * roll_stiffness_front_nm_per_deg, static_toe_front_deg, ...); MmmSetup holds
 * SI (see mmm-setup.h). Every problem is reported in *error with the file,
 * line, column (1-based) and the dotted key ("vehicle.mass.mass_kg") so the
 * user can go straight to it. Nothing is half-loaded: on any error *setup is
 * left zeroed (owning nothing). */
#pragma once

#include "mmm-error.h"
#include "mmm-setup.h"

/* Format version written as `mmm_setup: 1`; the reader accepts only this one. */
#define MMM_SETUP_FORMAT_VERSION 1

/* Largest simulation grid (δ points × β points) a setup may ask for: beyond it
 * a typo in a step is far more likely than a wish for hours of solving. */
#define MMM_SETUP_MAX_GRID_POINTS 200000

/* Reads the setup file at path (UTF-8 YAML) into *setup, which must not own
 * data (it is overwritten). Tyre paths (tir_file) are relative to the folder of
 * path; each MF6.1 .tir is read into MmmTyreSpec.tir. setup->path is set to
 * path, and setup->name defaults to path's base name without its extension.
 * The result is validated (mmm_setup_validate). On success the caller owns the
 * setup (free with mmm_setup_clear). error may be NULL. */
MmmStatus mmm_setup_load_file (const char *path, MmmSetup *setup, MmmError *error);

/* Same from length bytes of text (need not be NUL-terminated). name is the file
 * name used in messages and for the default setup name (may be NULL);
 * base_dir is the folder relative tyre paths start from (NULL or "": the
 * current directory). setup->path is left "". */
MmmStatus mmm_setup_load_string (const char *text, unsigned long length, const char *name,
                                 const char *base_dir, MmmSetup *setup, MmmError *error);

/* Writes *setup to path: every value, in the file's units, with the shortest
 * decimal that reads back to the identical double (so load -> save -> load is
 * exact), notes as a literal block scalar, tir_file as stored (not resolved).
 * Comments of a hand-written file are not kept. The write is atomic: a temp
 * file in the same folder is written, fsync'ed and renamed over path, so on any
 * failure path keeps its old contents and no temp file remains. The setup is
 * not validated (the GUI may save work in progress) but must hold finite
 * numbers. */
MmmStatus mmm_setup_save_file (const MmmSetup *setup, const char *path, MmmError *error);

/* Same into *text: a malloc'ed NUL-terminated UTF-8 string the caller frees
 * (NULL on error). */
MmmStatus mmm_setup_save_string (const MmmSetup *setup, char **text, MmmError *error);

/* Checks every value's range and the consistency between values (MODEL.md
 * §4-§9): positive masses and lengths, a sprung mass that does not roll over
 * (K_phi > m_s g h2), fractions within 0-1, a grid with positive steps, min <=
 * max and at most MMM_SETUP_MAX_GRID_POINTS points, 0 < relaxation <= 1,
 * tolerance > 0, speed > 0, MF6.1 tyres with their .tir read. The loader calls
 * it too (then the error carries the key's line); here the error names the key
 * but no file or line, as the values may have been edited. */
MmmStatus mmm_setup_validate (const MmmSetup *setup, MmmError *error);
