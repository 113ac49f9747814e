#include "mmm-run-job.h"

#include <glib/gi18n.h>
#include <string.h>

#include "mmm-gerror.h"
#include "mmm-parallel.h"
#include "mmm-run.h"

/* Seconds between two progress reports: 10 a second keeps the bar smooth
 * without flooding the main loop from a fast solver. */
#define MMM_RUN_JOB_PROGRESS_INTERVAL_US (G_USEC_PER_SEC / 10)

/* Shared by the worker and the progress messages it posts; reference
 * counted because a message may still be queued when the task is gone. */
typedef struct
{
  GMainContext *context;
  GCancellable *cancellable;
  MmmRunJobProgressFunc func;
  gpointer data;
  GDestroyNotify destroy;
} MmmRunJobReporter;

static void
mmm_run_job_reporter_clear (gpointer data)
{
  MmmRunJobReporter *reporter = data;

  if (reporter->destroy != NULL)
    reporter->destroy (reporter->data);
  g_clear_object (&reporter->cancellable);
  g_main_context_unref (reporter->context);
}

typedef struct
{
  MmmSetup setup;
  MmmRunJobReporter *reporter;
  gint64 last_report_us;
  gint64 start_us;
} MmmRunJobData;

static void
mmm_run_job_data_free (gpointer data)
{
  MmmRunJobData *job = data;

  mmm_setup_clear (&job->setup);
  g_atomic_rc_box_release_full (job->reporter, mmm_run_job_reporter_clear);
  g_free (job);
}

typedef struct
{
  MmmRunJobReporter *reporter;
  double fraction;
} MmmRunJobMessage;

static gboolean
mmm_run_job_deliver_cb (gpointer data)
{
  MmmRunJobMessage *message = data;
  MmmRunJobReporter *reporter = message->reporter;

  /* A superseded run's last reports must not overwrite the new run's bar. */
  if (!g_cancellable_is_cancelled (reporter->cancellable))
    reporter->func (message->fraction, reporter->data);
  return G_SOURCE_REMOVE;
}

static void
mmm_run_job_message_free (gpointer data)
{
  MmmRunJobMessage *message = data;

  g_atomic_rc_box_release_full (message->reporter, mmm_run_job_reporter_clear);
  g_free (message);
}

/* The core's plain-C progress callback, on the worker thread. */
static bool
mmm_run_job_progress_cb (double fraction, void *user_data)
{
  MmmRunJobData *job = user_data;
  MmmRunJobReporter *reporter = job->reporter;
  gint64 now = g_get_monotonic_time ();

  if (g_cancellable_is_cancelled (reporter->cancellable))
    return false;
  if (reporter->func == NULL || now - job->last_report_us < MMM_RUN_JOB_PROGRESS_INTERVAL_US)
    return true;
  job->last_report_us = now;

  MmmRunJobMessage *message = g_new0 (MmmRunJobMessage, 1);
  message->reporter = g_atomic_rc_box_acquire (reporter);
  message->fraction = fraction;
  g_main_context_invoke_full (reporter->context, G_PRIORITY_DEFAULT, mmm_run_job_deliver_cb,
                              message, mmm_run_job_message_free);
  return true;
}

static gboolean
mmm_run_job_fail (GTask *task, MmmStatus status, const MmmError *core_error)
{
  if (status == MMM_ERROR_CANCELLED || g_task_return_error_if_cancelled (task))
    {
      if (status == MMM_ERROR_CANCELLED)
        g_task_return_new_error (task, G_IO_ERROR, G_IO_ERROR_CANCELLED, "%s",
                                 _ ("The run was cancelled"));
      return FALSE;
    }
  GError *error = NULL;
  mmm_gerror_from_core (&error, core_error);
  g_task_return_error (task, error);
  return FALSE;
}

/* The shared pipeline's progress, on the worker thread. */
static bool
mmm_run_job_pipeline_progress_cb (MmmRunStage stage, double stage_fraction, double total_fraction,
                                  void *user_data)
{
  return mmm_run_job_progress_cb (total_fraction, user_data);
}

/* The grid's iso-δ lines on every core (the core itself is thread-free):
 * the same result as the serial run, bit for bit. */
static MmmStatus
mmm_run_job_solve_grid (const MmmSolver *solver, const MmmSimulation *sim,
                        const MmmRunOptions *options, MmmGrid **grid, MmmError *error,
                        void *user_data)
{
  return mmm_parallel_grid_run (solver, sim, options, (int)g_get_num_processors (), grid, error);
}

static void
mmm_run_job_thread (GTask *task, gpointer source_object, gpointer task_data,
                    GCancellable *cancellable)
{
  MmmRunJobData *job = task_data;
  MmmError core_error = { 0 };
  MmmRunRequest request;
  MmmRunResult run;

  /* The same pipeline as mmm-cli run, so the GUI shows the CLI's numbers. */
  mmm_run_request_init (&request);
  request.progress = mmm_run_job_pipeline_progress_cb;
  request.progress_data = job;
  request.solve_grid = mmm_run_job_solve_grid;
  MmmStatus status = mmm_run_setup (&job->setup, &request, &run, &core_error);
  if (status != MMM_OK)
    {
      mmm_run_job_fail (task, status, &core_error);
      return;
    }
  if (g_task_return_error_if_cancelled (task))
    {
      mmm_run_result_clear (&run);
      return;
    }

  /* A sidecar has no symmetry: both turn directions, the grip ratio and the trim. */
  g_autofree MmmSidecarKpis *sidecar = NULL;
  if (run.setup.vehicle_type == MMM_VEHICLE_SIDECAR)
    {
      MmmKpiInputs inputs = { .grid = run.grid, .line = run.line, .solver = &run.solver };
      sidecar = g_new0 (MmmSidecarKpis, 1);
      if (mmm_sidecar_kpi_compute (&inputs, sidecar, &core_error) != MMM_OK)
        {
          mmm_run_result_clear (&run);
          mmm_run_job_fail (task, core_error.status, &core_error);
          return;
        }
    }

  double elapsed = (g_get_monotonic_time () - job->start_us) / (double)G_USEC_PER_SEC;
  GError *error = NULL;
  MmmResult *result = mmm_result_new (&run, sidecar, elapsed, &error);
  if (result == NULL)
    {
      g_task_return_error (task, error);
      return;
    }
  g_task_return_pointer (task, result, g_object_unref);
}

void
mmm_run_job_start_async (const MmmSetup *setup, GCancellable *cancellable,
                         MmmRunJobProgressFunc progress, gpointer progress_data,
                         GDestroyNotify progress_destroy, GAsyncReadyCallback callback,
                         gpointer user_data)
{
  g_autoptr (GTask) task = g_task_new (NULL, cancellable, callback, user_data);
  MmmRunJobData *job = g_new0 (MmmRunJobData, 1);

  g_task_set_source_tag (task, mmm_run_job_start_async);
  job->reporter = g_atomic_rc_box_new0 (MmmRunJobReporter);
  job->reporter->context = g_main_context_ref_thread_default ();
  job->reporter->cancellable
      = cancellable != NULL ? g_object_ref (cancellable) : g_cancellable_new ();
  job->reporter->func = progress;
  job->reporter->data = progress_data;
  job->reporter->destroy = progress_destroy;
  job->start_us = g_get_monotonic_time ();
  job->last_report_us = 0;
  if (mmm_setup_copy (&job->setup, setup) != MMM_OK)
    {
      mmm_run_job_data_free (job);
      g_task_return_new_error (task, G_IO_ERROR, G_IO_ERROR_FAILED, "%s", _ ("Out of memory"));
      return;
    }
  g_task_set_task_data (task, job, mmm_run_job_data_free);
  g_task_run_in_thread (task, mmm_run_job_thread);
}

MmmResult *
mmm_run_job_finish (GAsyncResult *result, GError **error)
{
  g_return_val_if_fail (g_task_is_valid (result, NULL), NULL);
  return g_task_propagate_pointer (G_TASK (result), error);
}
