/* A grid run on several threads, see mmm-parallel.h. */
#include "mmm-parallel.h"

#include <pthread.h>
#include <stdatomic.h>
#include <stdbool.h>
#include <unistd.h>

/* Shared by the workers and the calling thread. */
typedef struct
{
  const MmmSolver *solver;
  MmmGrid *grid;
  atomic_int next_line; /* the next line to hand out */
  atomic_bool cancel;   /* set by the calling thread: take no new line */
  pthread_mutex_t lock; /* guards done and running, signals wake */
  pthread_cond_t wake;  /* a line finished or a worker ended */
  int done;             /* lines finished */
  int running;          /* workers not yet ended */
} MmmParallelRun;

int
mmm_parallel_online_cpus (void)
{
  long n = sysconf (_SC_NPROCESSORS_ONLN);
  return n >= 1 ? (n > MMM_PARALLEL_MAX_THREADS ? MMM_PARALLEL_MAX_THREADS : (int)n) : 1;
}

static void *
mmm_parallel_worker (void *data)
{
  MmmParallelRun *run = data;
  int n = run->grid->n_delta;
  while (!atomic_load (&run->cancel))
    {
      int j = atomic_fetch_add (&run->next_line, 1);
      if (j >= n)
        break;
      /* Line j's rows are this worker's alone; the solver is read-only. */
      mmm_grid_solve_line (run->solver, run->grid, j);
      pthread_mutex_lock (&run->lock);
      run->done++;
      pthread_cond_signal (&run->wake);
      pthread_mutex_unlock (&run->lock);
    }
  pthread_mutex_lock (&run->lock);
  run->running--;
  pthread_cond_signal (&run->wake);
  pthread_mutex_unlock (&run->lock);
  return NULL;
}

/* On the calling thread while the workers run: report each new count of
 * finished lines until every worker has ended. Returns false when the
 * progress callback asked to stop. */
static bool
mmm_parallel_wait (MmmParallelRun *run, MmmProgressFunc progress, void *progress_data)
{
  int n = run->grid->n_delta, reported = 0;
  bool go_on = true;
  pthread_mutex_lock (&run->lock);
  for (;;)
    {
      while (run->done == reported && run->running > 0)
        pthread_cond_wait (&run->wake, &run->lock);
      int done = run->done;
      bool finished = run->running == 0;
      /* Never call out with the lock held: the callback may take its time. */
      pthread_mutex_unlock (&run->lock);
      if (done != reported && go_on)
        {
          if (progress != NULL && !progress ((double)done / n, progress_data))
            {
              go_on = false;
              atomic_store (&run->cancel, true);
            }
        }
      reported = done;
      pthread_mutex_lock (&run->lock);
      if (finished && run->done == reported)
        break;
    }
  pthread_mutex_unlock (&run->lock);
  return go_on;
}

/* The serial loop of mmm_grid_run on a prepared grid, for when no worker
 * could be started. */
static bool
mmm_parallel_serial (const MmmSolver *solver, MmmGrid *grid, MmmProgressFunc progress,
                     void *progress_data)
{
  for (int j = 0; j < grid->n_delta; j++)
    {
      mmm_grid_solve_line (solver, grid, j);
      if (progress != NULL && !progress ((double)(j + 1) / grid->n_delta, progress_data))
        return false;
    }
  return true;
}

MmmStatus
mmm_parallel_grid_run (const MmmSolver *solver, const MmmSimulation *sim,
                       const MmmRunOptions *options, int n_threads, MmmGrid **out, MmmError *error)
{
  if (n_threads <= 1)
    return mmm_grid_run (solver, sim, options, out, error);
  if (n_threads > MMM_PARALLEL_MAX_THREADS)
    n_threads = MMM_PARALLEL_MAX_THREADS;
  *out = NULL;
  MmmGrid *grid = NULL;
  MmmStatus status = mmm_grid_prepare (solver, sim, &grid, error);
  if (status != MMM_OK)
    return status;
  MmmProgressFunc progress = options != NULL ? options->progress : NULL;
  void *progress_data = options != NULL ? options->progress_data : NULL;
  /* No more workers than lines: a spare thread would only start and end. */
  if (n_threads > grid->n_delta)
    n_threads = grid->n_delta;

  MmmParallelRun run = { .solver = solver, .grid = grid };
  atomic_init (&run.next_line, 0);
  atomic_init (&run.cancel, false);
  pthread_mutex_init (&run.lock, NULL);
  pthread_cond_init (&run.wake, NULL);
  pthread_t threads[MMM_PARALLEL_MAX_THREADS];
  int started = 0;
  pthread_mutex_lock (&run.lock);
  for (int t = 0; t < n_threads; t++)
    {
      if (pthread_create (&threads[started], NULL, mmm_parallel_worker, &run) != 0)
        break;
      started++;
      run.running++;
    }
  pthread_mutex_unlock (&run.lock);

  bool go_on;
  if (started == 0)
    go_on = mmm_parallel_serial (solver, grid, progress, progress_data);
  else
    {
      go_on = mmm_parallel_wait (&run, progress, progress_data);
      for (int t = 0; t < started; t++)
        pthread_join (threads[t], NULL);
    }
  pthread_cond_destroy (&run.wake);
  pthread_mutex_destroy (&run.lock);
  if (!go_on)
    {
      mmm_grid_free (grid);
      return mmm_error_set (error, MMM_ERROR_CANCELLED, NULL, 0, 0, NULL, "cancelled");
    }
  mmm_grid_finish (grid);
  *out = grid;
  return MMM_OK;
}
