/* Decides when the document is solved: now (Run), after a short pause in
 * typing (live mode), never two at once (a new run cancels the one in
 * flight). Emits the outcome on the main thread. */
#pragma once

#include <glib-object.h>

#include "mmm-document.h"
#include "mmm-result.h"

G_BEGIN_DECLS

/* The pause after the last edit before a live re-run, in ms. */
#define MMM_RUNNER_DEBOUNCE_MS 150

#define MMM_TYPE_RUNNER (mmm_runner_get_type ())
G_DECLARE_FINAL_TYPE (MmmRunner, mmm_runner, MMM, RUNNER, GObject)

MmmRunner *mmm_runner_new (MmmDocument *document);

/* Cancels any run and starts one on the document's current setup. */
void mmm_runner_run_now (MmmRunner *self);

/* Starts a run MMM_RUNNER_DEBOUNCE_MS after the last call (cancelling the
 * run in flight at once, as its result is already stale). */
void mmm_runner_run_later (MmmRunner *self);

/* Cancels the pending or running run; emits "cancelled" if one was running. */
void mmm_runner_cancel (MmmRunner *self);

gboolean mmm_runner_get_running (MmmRunner *self);

G_END_DECLS
