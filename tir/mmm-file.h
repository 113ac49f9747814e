/* A whole file into memory, for the readers that parse text (.tir, setups, studies, CSV):
 * one loop instead of one per reader. Plain C11, no GLib. */
#pragma once

#include <stdio.h>

#include "mmm-error.h"

/* Reads the file at path (opened "rb") to its end. On MMM_OK *text is a malloc'd copy of the
 * bytes plus a terminating NUL (free it with free) and *length the number of bytes before that
 * NUL; on an error *text is NULL, *length 0, and error (may be NULL) names path:
 * MMM_ERROR_IO "cannot open: <strerror>", "read error: <strerror>" or, past max_bytes (0: no
 * limit), "file is larger than <max_bytes in MiB> MiB: not <kind>" (kind e.g. "a .tir file";
 * may be NULL, then the sentence ends at "MiB"); MMM_ERROR_NOMEM "out of memory". */
MmmStatus mmm_file_read_all (const char *path, unsigned long max_bytes, const char *kind,
                             char **text, unsigned long *length, MmmError *error);

/* The same from an open stream (e.g. stdin), which stays open; name is what the error names. */
MmmStatus mmm_file_read_stream (FILE *file, const char *name, unsigned long max_bytes,
                                const char *kind, char **text, unsigned long *length,
                                MmmError *error);
