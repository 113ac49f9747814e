#include "mmm-runner.h"

#include "mmm-run-job.h"

struct _MmmRunner
{
  GObject parent_instance;

  MmmDocument *document;
  GCancellable *cancellable; /* of the run in flight, NULL when idle */
  guint debounce_id;
  gint64 start_us;
};

G_DEFINE_FINAL_TYPE (MmmRunner, mmm_runner, G_TYPE_OBJECT)

enum
{
  PROP_0,
  PROP_RUNNING,
  N_PROPS
};

enum
{
  SIGNAL_STARTED,
  SIGNAL_PROGRESS,
  SIGNAL_FINISHED,
  SIGNAL_FAILED,
  SIGNAL_CANCELLED,
  N_SIGNALS
};

static GParamSpec *mmm_runner_props[N_PROPS];
static guint mmm_runner_signals[N_SIGNALS];

static void
mmm_runner_set_cancellable (MmmRunner *self, GCancellable *cancellable)
{
  gboolean was_running = self->cancellable != NULL;

  g_clear_object (&self->cancellable);
  self->cancellable = cancellable;
  if (was_running != (cancellable != NULL))
    g_object_notify_by_pspec (G_OBJECT (self), mmm_runner_props[PROP_RUNNING]);
}

/* The job calls this on the main thread only while its cancellable is not
 * cancelled, and the runner cancels it before it goes away, so no reference
 * is needed. */
static void
mmm_runner_progress_cb (double fraction, gpointer user_data)
{
  MmmRunner *self = MMM_RUNNER (user_data);
  double elapsed = (g_get_monotonic_time () - self->start_us) / (double)G_USEC_PER_SEC;

  g_signal_emit (self, mmm_runner_signals[SIGNAL_PROGRESS], 0, fraction, elapsed);
}

typedef struct
{
  MmmRunner *runner; /* weak: the window may close while a run is in flight */
  GCancellable *cancellable;
} MmmRunnerCall;

static void
mmm_runner_job_done_cb (GObject *source, GAsyncResult *async_result, gpointer user_data)
{
  MmmRunnerCall *call = user_data;
  g_autoptr (GError) error = NULL;
  g_autoptr (MmmResult) result = mmm_run_job_finish (async_result, &error);
  g_autoptr (GCancellable) cancellable = call->cancellable;
  MmmRunner *self = call->runner;

  if (self != NULL)
    g_object_remove_weak_pointer (G_OBJECT (self), (gpointer *)&call->runner);
  g_free (call);
  /* A superseded run (its cancellable is no longer the current one) says nothing. */
  if (self == NULL || self->cancellable != cancellable)
    return;
  mmm_runner_set_cancellable (self, NULL);
  if (result != NULL)
    g_signal_emit (self, mmm_runner_signals[SIGNAL_FINISHED], 0, result);
  else if (g_error_matches (error, G_IO_ERROR, G_IO_ERROR_CANCELLED))
    g_signal_emit (self, mmm_runner_signals[SIGNAL_CANCELLED], 0);
  else
    g_signal_emit (self, mmm_runner_signals[SIGNAL_FAILED], 0, error);
}

static void
mmm_runner_cancel_job (MmmRunner *self)
{
  if (self->cancellable != NULL)
    g_cancellable_cancel (self->cancellable);
}

void
mmm_runner_run_now (MmmRunner *self)
{
  g_return_if_fail (MMM_IS_RUNNER (self));

  g_clear_handle_id (&self->debounce_id, g_source_remove);
  mmm_runner_cancel_job (self);
  /* Replacing the cancellable makes the old job's completion a no-op. */
  mmm_runner_set_cancellable (self, g_cancellable_new ());
  self->start_us = g_get_monotonic_time ();

  MmmRunnerCall *call = g_new0 (MmmRunnerCall, 1);
  call->runner = self;
  call->cancellable = g_object_ref (self->cancellable);
  g_object_add_weak_pointer (G_OBJECT (self), (gpointer *)&call->runner);
  g_signal_emit (self, mmm_runner_signals[SIGNAL_STARTED], 0);
  mmm_run_job_start_async (mmm_document_get_setup (self->document), self->cancellable,
                           mmm_runner_progress_cb, self, NULL, mmm_runner_job_done_cb, call);
}

static gboolean
mmm_runner_debounce_cb (gpointer user_data)
{
  MmmRunner *self = MMM_RUNNER (user_data);

  self->debounce_id = 0;
  mmm_runner_run_now (self);
  return G_SOURCE_REMOVE;
}

void
mmm_runner_run_later (MmmRunner *self)
{
  g_return_if_fail (MMM_IS_RUNNER (self));

  /* Drop the stale run silently: the next one follows within the debounce. */
  mmm_runner_cancel_job (self);
  mmm_runner_set_cancellable (self, NULL);
  g_clear_handle_id (&self->debounce_id, g_source_remove);
  self->debounce_id = g_timeout_add (MMM_RUNNER_DEBOUNCE_MS, mmm_runner_debounce_cb, self);
}

void
mmm_runner_cancel (MmmRunner *self)
{
  g_return_if_fail (MMM_IS_RUNNER (self));

  g_clear_handle_id (&self->debounce_id, g_source_remove);
  if (self->cancellable == NULL)
    return;
  mmm_runner_cancel_job (self);
  mmm_runner_set_cancellable (self, NULL);
  g_signal_emit (self, mmm_runner_signals[SIGNAL_CANCELLED], 0);
}

gboolean
mmm_runner_get_running (MmmRunner *self)
{
  g_return_val_if_fail (MMM_IS_RUNNER (self), FALSE);
  return self->cancellable != NULL;
}

static void
mmm_runner_dispose (GObject *object)
{
  MmmRunner *self = MMM_RUNNER (object);

  g_clear_handle_id (&self->debounce_id, g_source_remove);
  mmm_runner_cancel_job (self);
  g_clear_object (&self->cancellable);
  g_clear_object (&self->document);
  G_OBJECT_CLASS (mmm_runner_parent_class)->dispose (object);
}

static void
mmm_runner_get_property (GObject *object, guint prop_id, GValue *value, GParamSpec *pspec)
{
  MmmRunner *self = MMM_RUNNER (object);

  switch (prop_id)
    {
    case PROP_RUNNING: g_value_set_boolean (value, mmm_runner_get_running (self)); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
    }
}

static void
mmm_runner_class_init (MmmRunnerClass *klass)
{
  GObjectClass *object_class = G_OBJECT_CLASS (klass);

  object_class->dispose = mmm_runner_dispose;
  object_class->get_property = mmm_runner_get_property;

  mmm_runner_props[PROP_RUNNING]
      = g_param_spec_boolean ("running", NULL, NULL, FALSE,
                              G_PARAM_READABLE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  g_object_class_install_properties (object_class, N_PROPS, mmm_runner_props);

  mmm_runner_signals[SIGNAL_STARTED] = g_signal_new (
      "started", G_TYPE_FROM_CLASS (klass), G_SIGNAL_RUN_LAST, 0, NULL, NULL, NULL, G_TYPE_NONE, 0);
  /* fraction in [0, 1], elapsed seconds */
  mmm_runner_signals[SIGNAL_PROGRESS]
      = g_signal_new ("progress", G_TYPE_FROM_CLASS (klass), G_SIGNAL_RUN_LAST, 0, NULL, NULL, NULL,
                      G_TYPE_NONE, 2, G_TYPE_DOUBLE, G_TYPE_DOUBLE);
  mmm_runner_signals[SIGNAL_FINISHED]
      = g_signal_new ("finished", G_TYPE_FROM_CLASS (klass), G_SIGNAL_RUN_LAST, 0, NULL, NULL, NULL,
                      G_TYPE_NONE, 1, MMM_TYPE_RESULT);
  mmm_runner_signals[SIGNAL_FAILED]
      = g_signal_new ("failed", G_TYPE_FROM_CLASS (klass), G_SIGNAL_RUN_LAST, 0, NULL, NULL, NULL,
                      G_TYPE_NONE, 1, G_TYPE_ERROR);
  mmm_runner_signals[SIGNAL_CANCELLED]
      = g_signal_new ("cancelled", G_TYPE_FROM_CLASS (klass), G_SIGNAL_RUN_LAST, 0, NULL, NULL,
                      NULL, G_TYPE_NONE, 0);
}

static void
mmm_runner_init (MmmRunner *self)
{
}

MmmRunner *
mmm_runner_new (MmmDocument *document)
{
  MmmRunner *self = g_object_new (MMM_TYPE_RUNNER, NULL);

  self->document = g_object_ref (document);
  return self;
}
