/* A design study off the main thread (STYLE.md: GTask, inputs moved into the
 * task, a GCancellable, progress to the main loop at most ~10 times a second,
 * an immutable result).
 *
 * Variants run one after another, each through the whole pipeline of
 * `mmm-cli run` (mmm_run_setup) with its grid on every core: a variant's KPIs
 * are bit for bit those of `mmm-cli study` and `mmm-cli run`, and a cancel
 * stops within one grid line instead of waiting for a variant to finish. */
#pragma once

#include <gio/gio.h>

#include "mmm-study-runner.h"

G_BEGIN_DECLS

#define MMM_TYPE_STUDY_RESULT (mmm_study_result_get_type ())
G_DECLARE_FINAL_TYPE (MmmStudyResult, mmm_study_result, MMM, STUDY_RESULT, GObject)

/* The study that ran (its first sweep is the one that ran), owned by the result. */
const MmmStudy *mmm_study_result_get_study (MmmStudyResult *self);
const MmmStudySweep *mmm_study_result_get_sweep (MmmStudyResult *self);
int mmm_study_result_get_n_variants (MmmStudyResult *self);
gboolean mmm_study_result_get_sidecar (MmmStudyResult *self);

/* Whether variant v ran; otherwise its error message. */
gboolean mmm_study_result_variant_ok (MmmStudyResult *self, int v);
const char *mmm_study_result_variant_error (MmmStudyResult *self, int v);

/* KPI key (a mmm_kpi_list key, "limit.ay_g") of variant v; NaN when the
 * variant failed or the KPI is unavailable. */
double mmm_study_result_get_value (MmmStudyResult *self, int v, const char *key);

/* The list item of key in the first variant that has it (label, unit), or NULL. */
const MmmKpiItem *mmm_study_result_find_item (MmmStudyResult *self, const char *key);

/* *setup = variant v's setup (caller clears it); FALSE with *error set. */
gboolean mmm_study_result_variant_setup (MmmStudyResult *self, int v, MmmSetup *setup,
                                         GError **error);

/* Called on the caller's thread-default main context, never after cancel. */
typedef void (*MmmStudyJobProgressFunc) (int done, int total, gpointer user_data);

/* Runs the first sweep of *study, whose contents are moved into the job
 * (*study is left zeroed). progress_data lives until the job is done with
 * it: the caller keeps it alive (the window that started the job cancels it
 * when disposed). */
void mmm_study_job_start_async (MmmStudy *study, GCancellable *cancellable,
                                MmmStudyJobProgressFunc progress, gpointer progress_data,
                                GAsyncReadyCallback callback, gpointer user_data);

/* The result (owned by the caller), or NULL with *error set:
 * G_IO_ERROR_CANCELLED when cancelled. */
MmmStudyResult *mmm_study_job_finish (GAsyncResult *result, GError **error);

G_END_DECLS
