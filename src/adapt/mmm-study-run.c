/* The variants of a study on a pool of threads (mmm-study-runner.h).
 *
 * Workers take variant numbers from an atomic counter; each variant runs the
 * whole one-setup pipeline (mmm_run_setup, serial grid) on its worker and
 * writes only its own slot, so the results do not depend on the thread
 * count: a variant's KPIs are those of `mmm-cli run` on the same values. */
#include <pthread.h>
#include <stdatomic.h>
#include <stdlib.h>
#include <string.h>

#include "mmm-parallel.h"
#include "mmm-study-runner.h"
#include "mmm-adapt-plot.h"

typedef struct
{
  MmmStudyRunnerResult *result;
  bool keep_runs;
  atomic_int next;
  pthread_mutex_t lock;
  pthread_cond_t wake;
  int done;
  int running;
} MmmStudyRunnerPool;

/* "share_pct = 45, speed_kph = 80": the parameters' last path parts. */
static void
mmm_study_runner_variant_name (const MmmStudySweep *sweep, int v, char *buf, size_t size)
{
  size_t used = 0;
  buf[0] = '\0';
  for (int p = 0; p < sweep->n_parameters && used < size; p++)
    {
      const MmmStudyParameter *param = &sweep->parameters[p];
      const char *dot = strrchr (param->path, '.');
      const char *name = dot != NULL ? dot + 1 : param->path;
      int indices[MMM_STUDY_MAX_PARAMETERS];
      mmm_study_variant_indices (sweep, v, indices);
      used += (size_t)snprintf (buf + used, size - used, "%s%s %s %g", p ? ", " : "", name,
                                param->offset ? "+" : "=", param->values[indices[p]]);
    }
}

static void
mmm_study_runner_run_one (MmmStudyRunnerPool *pool, int v)
{
  MmmStudyRunnerResult *result = pool->result;
  MmmStudyRunnerVariant *out = &result->variants[v];
  MmmError error;
  mmm_error_clear (&error);
  MmmSetup setup;
  MmmRunResult run;
  memset (&run, 0, sizeof run);
  mmm_study_runner_variant_name (result->sweep, v, out->run_name, sizeof out->run_name);
  MmmStatus status = mmm_study_variant_setup (result->study, result->sweep, v, &setup, &error);
  if (status == MMM_OK)
    {
      status = mmm_run_setup (&setup, NULL, &run, &error);
      mmm_setup_clear (&setup);
    }
  /* mmm_run_setup computed a sidecar's both sides as `mmm-cli run` does. */
  bool is_sidecar = status == MMM_OK && run.is_sidecar;
  if (status == MMM_OK)
    {
      out->n_items = mmm_study_runner_kpi_items (&run, is_sidecar ? &run.sidecar : NULL, out->items,
                                                 MMM_STUDY_RUNNER_MAX_ITEMS);
      if (pool->keep_runs)
        status = mmm_plot_run_from_results (run.grid, run.line, &run.kpis, out->run_name,
                                            run.setup.name, &out->run, &error);
    }
  out->ok = status == MMM_OK;
  if (!out->ok)
    mmm_error_format (&error, out->error, sizeof out->error);
  mmm_run_result_clear (&run);
}

static void *
mmm_study_runner_worker (void *data)
{
  MmmStudyRunnerPool *pool = data;
  for (;;)
    {
      int v = atomic_fetch_add (&pool->next, 1);
      if (v >= pool->result->n_variants)
        break;
      mmm_study_runner_run_one (pool, v);
      pthread_mutex_lock (&pool->lock);
      pool->done++;
      pthread_cond_signal (&pool->wake);
      pthread_mutex_unlock (&pool->lock);
    }
  pthread_mutex_lock (&pool->lock);
  pool->running--;
  pthread_cond_signal (&pool->wake);
  pthread_mutex_unlock (&pool->lock);
  return NULL;
}

int
mmm_study_runner_run (const MmmStudy *study, const MmmStudySweep *sweep, int n_threads,
                      bool keep_runs, MmmStudyRunnerProgressFunc progress, void *progress_data,
                      MmmStudyRunnerResult *result)
{
  memset (result, 0, sizeof *result);
  result->study = study;
  result->sweep = sweep;
  result->sidecar = study->base.vehicle_type == MMM_VEHICLE_SIDECAR;
  result->n_variants = mmm_study_sweep_variants (sweep);
  result->variants = calloc ((size_t)result->n_variants, sizeof *result->variants);
  if (result->variants == NULL)
    return -1;
  for (int v = 0; v < result->n_variants; v++)
    {
      result->variants[v].items = calloc (MMM_STUDY_RUNNER_MAX_ITEMS, sizeof (MmmKpiItem));
      if (result->variants[v].items == NULL)
        {
          mmm_study_runner_result_clear (result);
          return -1;
        }
    }

  MmmStudyRunnerPool pool = { .result = result, .keep_runs = keep_runs };
  atomic_init (&pool.next, 0);
  pthread_mutex_init (&pool.lock, NULL);
  pthread_cond_init (&pool.wake, NULL);
  if (n_threads > result->n_variants)
    n_threads = result->n_variants;
  if (n_threads > MMM_PARALLEL_MAX_THREADS)
    n_threads = MMM_PARALLEL_MAX_THREADS;
  pthread_t threads[MMM_PARALLEL_MAX_THREADS];
  int started = 0;
  pthread_mutex_lock (&pool.lock);
  for (int t = 0; t < n_threads && n_threads > 1; t++)
    if (pthread_create (&threads[started], NULL, mmm_study_runner_worker, &pool) == 0)
      started++, pool.running++;
  pthread_mutex_unlock (&pool.lock);
  if (started == 0)
    for (int v = 0; v < result->n_variants; v++)
      {
        mmm_study_runner_run_one (&pool, v);
        if (progress != NULL)
          progress (v + 1, result->n_variants, progress_data);
      }
  else
    {
      /* The calling thread waits and reports; the callback is never called
         with the lock held. */
      int reported = 0;
      pthread_mutex_lock (&pool.lock);
      while (pool.running > 0 || pool.done != reported)
        {
          while (pool.done == reported && pool.running > 0)
            pthread_cond_wait (&pool.wake, &pool.lock);
          int done = pool.done;
          pthread_mutex_unlock (&pool.lock);
          if (done != reported && progress != NULL)
            progress (done, result->n_variants, progress_data);
          reported = done;
          pthread_mutex_lock (&pool.lock);
        }
      pthread_mutex_unlock (&pool.lock);
      for (int t = 0; t < started; t++)
        pthread_join (threads[t], NULL);
    }
  pthread_cond_destroy (&pool.wake);
  pthread_mutex_destroy (&pool.lock);
  return 0;
}

void
mmm_study_runner_result_clear (MmmStudyRunnerResult *result)
{
  for (int v = 0; v < result->n_variants && result->variants != NULL; v++)
    {
      free (result->variants[v].items);
      mmm_plot_run_free_results (&result->variants[v].run);
    }
  free (result->variants);
  memset (result, 0, sizeof *result);
}
