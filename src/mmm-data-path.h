/* Where the bundled data (tyres, setups, studies) lives at run time. */
#pragma once

/* Returns the data folder: $MMM_DATADIR when set; the source tree's data/ when
 * this binary runs from the build folder; otherwise the installed share/mmm.
 * The string is static and must not be freed. */
const char *mmm_data_dir (void);

/* Joins mmm_data_dir() and relative (e.g. "setups/fsae.yaml") into buf. */
char *mmm_data_path (const char *relative, char *buf, unsigned long size);
