/* The run pipeline of mmm-run.h. */
#include "mmm-run.h"

#include <stdlib.h>
#include <string.h>

#include "mmm-auto-range.h"
#include "mmm-setup-yaml.h"

typedef struct
{
  const MmmRunRequest *request;
  MmmRunStage stage;
  double start, share; /* of the total, for this stage */
} MmmRunProgress;

static bool
mmm_run_progress_cb (double fraction, void *user_data)
{
  MmmRunProgress *p = user_data;
  return p->request->progress (p->stage, fraction, p->start + p->share * fraction,
                               p->request->progress_data);
}

static MmmStatus
mmm_run_grid_default (const MmmSolver *solver, const MmmSimulation *sim,
                      const MmmRunOptions *options, MmmGrid **grid, MmmError *error,
                      void *user_data)
{
  (void)user_data;
  return mmm_grid_run (solver, sim, options, grid, error);
}

void
mmm_run_request_init (MmmRunRequest *request)
{
  memset (request, 0, sizeof *request);
}

static MmmStatus
mmm_run_fail (MmmRunResult *result, MmmStatus status)
{
  mmm_run_result_clear (result);
  return status;
}

MmmStatus
mmm_run_setup (const MmmSetup *setup, const MmmRunRequest *request, MmmRunResult *result,
               MmmError *error)
{
  MmmRunRequest defaults;
  if (request == NULL)
    {
      mmm_run_request_init (&defaults);
      request = &defaults;
    }
  memset (result, 0, sizeof *result);

  MmmStatus status = mmm_setup_copy (&result->setup, setup);
  if (status != MMM_OK)
    {
      memset (&result->setup, 0, sizeof result->setup);
      return mmm_error_set (error, status, NULL, 0, 0, NULL, "out of memory");
    }
  MmmSimulation *sim = &result->setup.simulation;
  if (request->speed_mps > 0)
    sim->speed_mps = request->speed_mps;
  status = mmm_setup_validate (&result->setup, error);
  if (status != MMM_OK)
    return mmm_run_fail (result, status);

  /* The model is large (tyre tables per wheel): keep it off the caller's stack. */
  result->model = calloc (1, sizeof *result->model);
  if (result->model == NULL)
    return mmm_run_fail (result,
                         mmm_error_set (error, MMM_ERROR_NOMEM, NULL, 0, 0, NULL, "out of memory"));
  status = mmm_vehicle_model_init (result->model, &result->setup, error);
  if (status == MMM_OK)
    status = mmm_solver_init (&result->solver, result->model, sim, NULL, error);
  /* 'auto' ranges or p_r in the setup: a pre-scan fills them in the result's copy. */
  if (status == MMM_OK)
    status = mmm_auto_range_prepare (&result->solver, sim, false, NULL, error);
  if (status != MMM_OK)
    return mmm_run_fail (result, status);

  MmmRunProgress progress = { request, MMM_RUN_STAGE_GRID, 0.0, MMM_RUN_GRID_SHARE };
  MmmRunOptions options = { request->progress ? mmm_run_progress_cb : NULL, &progress };
  MmmRunGridFunc solve_grid = request->solve_grid ? request->solve_grid : mmm_run_grid_default;
  status
      = solve_grid (&result->solver, sim, &options, &result->grid, error, request->solve_grid_data);
  if (status != MMM_OK)
    return mmm_run_fail (result, status);

  progress.stage = MMM_RUN_STAGE_STEADY;
  progress.start = MMM_RUN_GRID_SHARE;
  progress.share = 1.0 - MMM_RUN_GRID_SHARE;
  MmmError line_error;
  mmm_error_clear (&line_error);
  status = mmm_steady_state_solve (&result->solver, sim, &options, &result->line, &line_error);
  if (status == MMM_ERROR_CANCELLED)
    {
      if (error != NULL)
        *error = line_error;
      return mmm_run_fail (result, status);
    }
  if (status != MMM_OK)
    {
      result->line = NULL;
      mmm_error_format (&line_error, result->line_error, sizeof result->line_error);
    }

  if (request->progress
      && !request->progress (MMM_RUN_STAGE_KPIS, 0.0, 1.0, request->progress_data))
    return mmm_run_fail (result, mmm_error_set (error, MMM_ERROR_CANCELLED, NULL, 0, 0, NULL,
                                                "the run was cancelled"));
  MmmKpiInputs inputs = { .grid = result->grid, .line = result->line, .solver = &result->solver };
  /* A sidecar: the per-side computation of `mmm-cli run` (understeer gradient fitted per
   * side), so run, compare, report and the GUI print one number. */
  result->is_sidecar = result->setup.vehicle_type == MMM_VEHICLE_SIDECAR;
  if (result->is_sidecar)
    {
      status = mmm_sidecar_kpi_compute (&inputs, &result->sidecar, error);
      if (status == MMM_OK)
        result->kpis = result->sidecar.left;
    }
  else
    status = mmm_kpi_compute (&inputs, &result->kpis, error);
  if (status != MMM_OK)
    return mmm_run_fail (result, status);
  if (request->progress)
    request->progress (MMM_RUN_STAGE_KPIS, 1.0, 1.0, request->progress_data);
  return MMM_OK;
}

MmmStatus
mmm_run_setup_file (const char *path, const MmmRunRequest *request, MmmRunResult *result,
                    MmmError *error)
{
  memset (result, 0, sizeof *result);
  MmmSetup setup;
  MmmStatus status = mmm_setup_load_file (path, &setup, error);
  if (status != MMM_OK)
    return status;
  status = mmm_run_setup (&setup, request, result, error);
  mmm_setup_clear (&setup);
  return status;
}

void
mmm_run_result_clear (MmmRunResult *result)
{
  mmm_steady_state_line_free (result->line);
  mmm_grid_free (result->grid);
  free (result->model);
  mmm_setup_clear (&result->setup);
  memset (result, 0, sizeof *result);
}

long
mmm_run_result_valid_points (const MmmRunResult *result)
{
  long valid = 0;
  if (result->grid == NULL)
    return 0;
  for (long i = 0; i < (long)result->grid->n_delta * result->grid->n_beta; i++)
    valid += mmm_point_is_valid (&result->grid->points[i]);
  return valid;
}
