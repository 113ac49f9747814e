/* One solve of a setup off the main thread (STYLE.md: GTask, a deep copy of
 * the inputs, a GCancellable, progress to the main loop at most ~10 times a
 * second, an immutable result). */
#pragma once

#include <gio/gio.h>

#include "mmm-result.h"
#include "mmm-setup.h"

G_BEGIN_DECLS

/* Called on the thread-default main context of the caller of
 * mmm_run_job_start_async, never after the job was cancelled. */
typedef void (*MmmRunJobProgressFunc) (double fraction, gpointer user_data);

/* Solves a deep copy of setup (the caller may edit its own at once). progress
 * may be NULL; progress_data is released with progress_destroy when the job
 * is done with it. */
void mmm_run_job_start_async (const MmmSetup *setup, GCancellable *cancellable,
                              MmmRunJobProgressFunc progress, gpointer progress_data,
                              GDestroyNotify progress_destroy, GAsyncReadyCallback callback,
                              gpointer user_data);

/* The result (owned by the caller), or NULL with *error set: MMM_GERROR for
 * invalid input or a failed solve, G_IO_ERROR_CANCELLED when cancelled. */
MmmResult *mmm_run_job_finish (GAsyncResult *result, GError **error);

G_END_DECLS
