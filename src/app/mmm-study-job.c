#include "mmm-study-job.h"

#include <glib/gi18n.h>
#include <math.h>
#include <string.h>

#include "mmm-parallel.h"
#include "mmm-gerror.h"

/* Ten reports a second keep the bar moving without flooding the main loop
 * when the variants are small. */
#define MMM_STUDY_JOB_PROGRESS_INTERVAL_US (G_USEC_PER_SEC / 10)

struct _MmmStudyResult
{
  GObject parent_instance;

  MmmStudy study;
  MmmStudyRunnerResult run; /* run.study and run.sweep point into study */
};

G_DEFINE_FINAL_TYPE (MmmStudyResult, mmm_study_result, G_TYPE_OBJECT)

static void
mmm_study_result_finalize (GObject *object)
{
  MmmStudyResult *self = MMM_STUDY_RESULT (object);

  mmm_study_runner_result_clear (&self->run);
  mmm_study_clear (&self->study);
  G_OBJECT_CLASS (mmm_study_result_parent_class)->finalize (object);
}

static void
mmm_study_result_class_init (MmmStudyResultClass *klass)
{
  G_OBJECT_CLASS (klass)->finalize = mmm_study_result_finalize;
}

static void
mmm_study_result_init (MmmStudyResult *self)
{
}

const MmmStudy *
mmm_study_result_get_study (MmmStudyResult *self)
{
  g_return_val_if_fail (MMM_IS_STUDY_RESULT (self), NULL);
  return &self->study;
}

const MmmStudySweep *
mmm_study_result_get_sweep (MmmStudyResult *self)
{
  g_return_val_if_fail (MMM_IS_STUDY_RESULT (self), NULL);
  return &self->study.sweeps[0];
}

int
mmm_study_result_get_n_variants (MmmStudyResult *self)
{
  g_return_val_if_fail (MMM_IS_STUDY_RESULT (self), 0);
  return self->run.n_variants;
}

gboolean
mmm_study_result_get_sidecar (MmmStudyResult *self)
{
  g_return_val_if_fail (MMM_IS_STUDY_RESULT (self), FALSE);
  return self->run.sidecar;
}

gboolean
mmm_study_result_variant_ok (MmmStudyResult *self, int v)
{
  g_return_val_if_fail (MMM_IS_STUDY_RESULT (self), FALSE);
  g_return_val_if_fail (v >= 0 && v < self->run.n_variants, FALSE);
  return self->run.variants[v].ok;
}

const char *
mmm_study_result_variant_error (MmmStudyResult *self, int v)
{
  g_return_val_if_fail (MMM_IS_STUDY_RESULT (self), NULL);
  g_return_val_if_fail (v >= 0 && v < self->run.n_variants, NULL);
  return self->run.variants[v].ok ? NULL : self->run.variants[v].error;
}

double
mmm_study_result_get_value (MmmStudyResult *self, int v, const char *key)
{
  g_return_val_if_fail (MMM_IS_STUDY_RESULT (self), NAN);
  g_return_val_if_fail (v >= 0 && v < self->run.n_variants, NAN);
  const MmmStudyRunnerVariant *var = &self->run.variants[v];
  if (!var->ok)
    return NAN;
  int i = mmm_kpi_list_find (var->items, var->n_items, key);
  if (i < 0 || !var->items[i].value.available)
    return NAN;
  return var->items[i].value.value;
}

const MmmKpiItem *
mmm_study_result_find_item (MmmStudyResult *self, const char *key)
{
  g_return_val_if_fail (MMM_IS_STUDY_RESULT (self), NULL);
  for (int v = 0; v < self->run.n_variants; v++)
    {
      const MmmStudyRunnerVariant *var = &self->run.variants[v];
      int i = var->ok ? mmm_kpi_list_find (var->items, var->n_items, key) : -1;
      if (i >= 0)
        return &var->items[i];
    }
  return NULL;
}

gboolean
mmm_study_result_variant_setup (MmmStudyResult *self, int v, MmmSetup *setup, GError **error)
{
  MmmError core_error = { 0 };

  g_return_val_if_fail (MMM_IS_STUDY_RESULT (self), FALSE);
  g_return_val_if_fail (v >= 0 && v < self->run.n_variants, FALSE);
  if (mmm_study_variant_setup (&self->study, &self->study.sweeps[0], v, setup, &core_error)
      != MMM_OK)
    {
      mmm_gerror_from_core (error, &core_error);
      return FALSE;
    }
  return TRUE;
}

/* Shared by the worker and the progress messages it posts: reference
 * counted, since a message may still be queued when the task is gone. */
typedef struct
{
  GMainContext *context;
  GCancellable *cancellable;
  MmmStudyJobProgressFunc func;
  gpointer data;
} MmmStudyJobReporter;

static void
mmm_study_job_reporter_clear (gpointer data)
{
  MmmStudyJobReporter *reporter = data;

  g_clear_object (&reporter->cancellable);
  g_main_context_unref (reporter->context);
}

typedef struct
{
  MmmStudyResult *result;
  MmmStudyJobReporter *reporter;
  gint64 last_report_us;
} MmmStudyJobData;

static void
mmm_study_job_data_free (gpointer data)
{
  MmmStudyJobData *job = data;

  g_clear_object (&job->result);
  g_atomic_rc_box_release_full (job->reporter, mmm_study_job_reporter_clear);
  g_free (job);
}

typedef struct
{
  MmmStudyJobReporter *reporter;
  int done, total;
} MmmStudyJobMessage;

static gboolean
mmm_study_job_deliver_cb (gpointer data)
{
  MmmStudyJobMessage *message = data;
  MmmStudyJobReporter *reporter = message->reporter;

  /* A cancelled study's last reports must not overwrite the next one's. */
  if (!g_cancellable_is_cancelled (reporter->cancellable))
    reporter->func (message->done, message->total, reporter->data);
  return G_SOURCE_REMOVE;
}

static void
mmm_study_job_message_free (gpointer data)
{
  MmmStudyJobMessage *message = data;

  g_atomic_rc_box_release_full (message->reporter, mmm_study_job_reporter_clear);
  g_free (message);
}

/* On the worker: at most ten reports a second, but always the last one. */
static void
mmm_study_job_report (MmmStudyJobData *job, int done, int total)
{
  MmmStudyJobReporter *reporter = job->reporter;
  gint64 now = g_get_monotonic_time ();

  if (reporter->func == NULL
      || (done < total && now - job->last_report_us < MMM_STUDY_JOB_PROGRESS_INTERVAL_US))
    return;
  job->last_report_us = now;
  MmmStudyJobMessage *message = g_new0 (MmmStudyJobMessage, 1);
  message->reporter = g_atomic_rc_box_acquire (reporter);
  message->done = done;
  message->total = total;
  g_main_context_invoke_full (reporter->context, G_PRIORITY_DEFAULT, mmm_study_job_deliver_cb,
                              message, mmm_study_job_message_free);
}

/* The pipeline's progress: only asks it to stop when the study is cancelled. */
static bool
mmm_study_job_stop_cb (MmmRunStage stage, double stage_fraction, double total_fraction,
                       void *user_data)
{
  return !g_cancellable_is_cancelled (G_CANCELLABLE (user_data));
}

static MmmStatus
mmm_study_job_solve_grid (const MmmSolver *solver, const MmmSimulation *sim,
                          const MmmRunOptions *options, MmmGrid **grid, MmmError *error,
                          void *user_data)
{
  return mmm_parallel_grid_run (solver, sim, options, (int)g_get_num_processors (), grid, error);
}

/* One variant into its slot, as mmm-study-run.c (src/adapt) does (without the plot runs:
 * the window plots KPIs only). */
static void
mmm_study_job_run_variant (MmmStudyResult *result, int v, GCancellable *cancellable)
{
  MmmStudyRunnerVariant *out = &result->run.variants[v];
  MmmError error = { 0 };
  MmmSetup setup;
  MmmRunResult run;
  MmmRunRequest request;

  memset (&run, 0, sizeof run);
  mmm_run_request_init (&request);
  request.progress = mmm_study_job_stop_cb;
  request.progress_data = cancellable;
  request.solve_grid = mmm_study_job_solve_grid;
  MmmStatus status
      = mmm_study_variant_setup (&result->study, &result->study.sweeps[0], v, &setup, &error);
  if (status == MMM_OK)
    {
      status = mmm_run_setup (&setup, &request, &run, &error);
      mmm_setup_clear (&setup);
    }
  MmmSidecarKpis sidecar;
  gboolean is_sidecar = status == MMM_OK && run.setup.vehicle_type == MMM_VEHICLE_SIDECAR;
  if (is_sidecar)
    {
      MmmKpiInputs inputs = { run.grid, run.line, &run.solver };
      status = mmm_sidecar_kpi_compute (&inputs, &sidecar, &error);
    }
  if (status == MMM_OK)
    out->n_items = mmm_study_runner_kpi_items (&run, is_sidecar ? &sidecar : NULL, out->items,
                                               MMM_STUDY_RUNNER_MAX_ITEMS);
  out->ok = status == MMM_OK;
  if (!out->ok)
    mmm_error_format (&error, out->error, sizeof out->error);
  mmm_run_result_clear (&run);
}

static void
mmm_study_job_thread (GTask *task, gpointer source_object, gpointer task_data,
                      GCancellable *cancellable)
{
  MmmStudyJobData *job = task_data;
  MmmStudyResult *result = job->result;
  int n = result->run.n_variants;

  for (int v = 0; v < n; v++)
    {
      if (g_cancellable_is_cancelled (cancellable))
        break;
      mmm_study_job_run_variant (result, v, cancellable);
      mmm_study_job_report (job, v + 1, n);
    }
  if (g_cancellable_is_cancelled (cancellable))
    {
      g_task_return_new_error (task, G_IO_ERROR, G_IO_ERROR_CANCELLED, "%s",
                               _ ("The study was cancelled"));
      return;
    }
  g_task_return_pointer (task, g_steal_pointer (&job->result), g_object_unref);
}

void
mmm_study_job_start_async (MmmStudy *study, GCancellable *cancellable,
                           MmmStudyJobProgressFunc progress, gpointer progress_data,
                           GAsyncReadyCallback callback, gpointer user_data)
{
  g_autoptr (GTask) task = g_task_new (NULL, cancellable, callback, user_data);
  MmmStudyJobData *job = g_new0 (MmmStudyJobData, 1);
  MmmStudyResult *result = g_object_new (MMM_TYPE_STUDY_RESULT, NULL);

  g_task_set_source_tag (task, mmm_study_job_start_async);
  /* The study is moved, not copied: it owns its base setup and values. */
  result->study = *study;
  memset (study, 0, sizeof *study);
  result->run.study = &result->study;
  result->run.sweep = &result->study.sweeps[0];
  result->run.sidecar = result->study.base.vehicle_type == MMM_VEHICLE_SIDECAR;
  result->run.n_variants = mmm_study_sweep_variants (&result->study.sweeps[0]);
  result->run.variants = g_new0 (MmmStudyRunnerVariant, result->run.n_variants);
  for (int v = 0; v < result->run.n_variants; v++)
    result->run.variants[v].items = g_new0 (MmmKpiItem, MMM_STUDY_RUNNER_MAX_ITEMS);

  job->result = result;
  job->reporter = g_atomic_rc_box_new0 (MmmStudyJobReporter);
  job->reporter->context = g_main_context_ref_thread_default ();
  job->reporter->cancellable
      = cancellable != NULL ? g_object_ref (cancellable) : g_cancellable_new ();
  job->reporter->func = progress;
  job->reporter->data = progress_data;
  g_task_set_task_data (task, job, mmm_study_job_data_free);
  g_task_run_in_thread (task, mmm_study_job_thread);
}

MmmStudyResult *
mmm_study_job_finish (GAsyncResult *result, GError **error)
{
  g_return_val_if_fail (g_task_is_valid (result, NULL), NULL);
  return g_task_propagate_pointer (G_TASK (result), error);
}
