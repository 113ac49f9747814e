/* Setup files for the GUI: the core's YAML reader and writer with GError. */
#pragma once

#include <glib.h>

#include "mmm-setup.h"

G_BEGIN_DECLS

/* Reads path into *setup (which must own nothing). On error *setup is left
 * zeroed and the GError message names file, line and key. */
gboolean mmm_setup_io_load (const char *path, MmmSetup *setup, GError **error);

/* Writes setup to path atomically (the old file survives any failure). */
gboolean mmm_setup_io_save (const MmmSetup *setup, const char *path, GError **error);

/* Rewrites the setup's relative tyre paths, which were relative to from_dir
 * (NULL: the current folder), so that they point at the same files from
 * to_dir: relative when the tyre lies in or below to_dir, absolute otherwise
 * (to_dir NULL: always absolute). */
void mmm_setup_io_rebase_tyres (MmmSetup *setup, const char *from_dir, const char *to_dir);

/* A new, unsaved setup: the bundled Formula SAE car as a template (tyre paths
 * made absolute, no name, no notes), or mmm's defaults if it cannot be read. */
void mmm_setup_io_new_from_template (MmmSetup *setup);

/* Reads the bundled setup data/setups/<name> as an unsaved template (tyre
 * paths absolute, no name, path or notes). FALSE, and mmm's defaults in
 * *setup (which must own nothing), when it cannot be read. */
gboolean mmm_setup_io_load_template (const char *name, MmmSetup *setup);

/* Validates setup; on error *key_out (may be NULL) receives the dotted key of
 * the offending value (free with g_free). */
gboolean mmm_setup_io_validate (const MmmSetup *setup, char **key_out, GError **error);

G_END_DECLS
