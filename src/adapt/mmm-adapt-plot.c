/* Core results → MmmPlotRun (see mmm-adapt-plot.h). */
#include "mmm-adapt-plot.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mmm-car-model.h"

MmmPlotNodeStatus
mmm_plot_node_status_from_point (const MmmPoint *point)
{
  /* Rollover first: such a point may have converged, but it is not a car state. */
  if (point->flags & MMM_POINT_ROLLOVER)
    return MMM_PLOT_NODE_ROLLOVER;
  if (!mmm_point_is_valid (point))
    return MMM_PLOT_NODE_NOT_CONVERGED;
  if (point->flags & MMM_POINT_WHEEL_LIFTED)
    return MMM_PLOT_NODE_WHEEL_LIFTED;
  return MMM_PLOT_NODE_VALID;
}

static MmmPlotMarker
mmm_plot_marker_from_location (const MmmKpiLocation *location)
{
  MmmPlotMarker marker = { 0 };
  marker.available = location->ay_g.available && location->n_nm.available
                     && isfinite (location->ay_g.value) && isfinite (location->n_nm.value);
  if (marker.available)
    {
      marker.ay_g = location->ay_g.value;
      marker.n_nm = location->n_nm.value;
    }
  return marker;
}

/* δ = β = 0 is a KPI zone of its own (corner entry) but MmmKpis keeps only its derivatives:
 * the point itself is the grid's node there, when there is one. */
static MmmPlotMarker
mmm_plot_marker_origin (const MmmGrid *grid)
{
  MmmPlotMarker marker = { 0 };
  for (int j = 0; j < grid->n_delta; j++)
    {
      if (fabs (grid->delta_deg[j]) > 1e-9)
        continue;
      for (int k = 0; k < grid->n_beta; k++)
        {
          const MmmPoint *p = mmm_grid_point (grid, j, k);
          if (fabs (grid->beta_deg[k]) > 1e-9 || !mmm_point_is_valid (p))
            continue;
          marker.available = isfinite (p->ay_g) && isfinite (p->n_nm);
          marker.ay_g = p->ay_g;
          marker.n_nm = p->n_nm;
        }
    }
  return marker;
}

static char *
mmm_plot_strdup (const char *s)
{
  if (s == NULL)
    return NULL;
  size_t n = strlen (s) + 1;
  char *copy = malloc (n);
  if (copy != NULL)
    memcpy (copy, s, n);
  return copy;
}

MmmStatus
mmm_plot_run_from_results (const MmmGrid *grid, const MmmSteadyStateLine *line, const MmmKpis *kpis,
                           const char *name, const char *setup_name, MmmPlotRun *run,
                           MmmError *error)
{
  memset (run, 0, sizeof *run);
  if (grid == NULL)
    return mmm_error_set (error, MMM_ERROR_RANGE, NULL, 0, 0, "grid", "no grid to plot");

  long n = (long)grid->n_delta * grid->n_beta;
  int n_steady = line != NULL ? line->n_points : 0;
  /* Nothing is borrowed, so the caller may free the results at once. */
  MmmPlotNode *nodes = calloc (n > 0 ? (size_t)n : 1, sizeof *nodes);
  double *delta = calloc (grid->n_delta > 0 ? (size_t)grid->n_delta : 1, sizeof *delta);
  double *beta = calloc (grid->n_beta > 0 ? (size_t)grid->n_beta : 1, sizeof *beta);
  MmmPlotSteadyPoint *steady = n_steady > 0 ? calloc ((size_t)n_steady, sizeof *steady) : NULL;
  char *name_copy = mmm_plot_strdup (name);
  char *setup_copy = mmm_plot_strdup (setup_name);
  if (nodes == NULL || delta == NULL || beta == NULL || (n_steady > 0 && steady == NULL)
      || (name != NULL && name_copy == NULL) || (setup_name != NULL && setup_copy == NULL))
    {
      free (nodes), free (delta), free (beta), free (steady), free (name_copy), free (setup_copy);
      return mmm_error_set (error, MMM_ERROR_NOMEM, NULL, 0, 0, NULL, "out of memory");
    }

  for (long i = 0; i < n; i++)
    {
      const MmmPoint *p = &grid->points[i];
      nodes[i] = (MmmPlotNode){
        .delta_deg = p->delta_deg,
        .beta_deg = p->beta_deg,
        .ay_g = p->ay_g,
        .n_nm = p->n_nm,
        .cn = p->cn,
        .status = mmm_plot_node_status_from_point (p),
      };
    }
  if (grid->n_delta > 0)
    memcpy (delta, grid->delta_deg, (size_t)grid->n_delta * sizeof *delta);
  if (grid->n_beta > 0)
    memcpy (beta, grid->beta_deg, (size_t)grid->n_beta * sizeof *beta);
  for (int i = 0; i < n_steady; i++)
    {
      const MmmSteadyStatePoint *p = &line->points[i];
      steady[i] = (MmmPlotSteadyPoint){
        .delta_deg = p->delta_deg,
        .beta_deg = p->beta_deg,
        .ay_g = p->ay_g,
        .si_per_g = p->si_available ? p->stability_index_per_g : NAN,
      };
    }

  run->name = name_copy;
  run->setup_name = setup_copy;
  run->speed_mps = grid->speed_mps;
  run->n_delta = grid->n_delta;
  run->n_beta = grid->n_beta;
  run->delta_deg = delta;
  run->beta_deg = beta;
  run->nodes = nodes;
  run->cn_per_nm = grid->mass_kg > 0 && grid->wheelbase_m > 0
                       ? 1.0 / (grid->mass_kg * MMM_GRAVITY_MPS2 * grid->wheelbase_m)
                       : 0.0;
  run->steady = steady;
  run->n_steady = n_steady;

  run->markers[MMM_PLOT_KPI_ORIGIN] = mmm_plot_marker_origin (grid);
  if (kpis != NULL)
    {
      run->markers[MMM_PLOT_KPI_LIMIT] = mmm_plot_marker_from_location (&kpis->limit);
      /* Without a line the steady KPIs are unavailable already; say so on the plot too. */
      if (line != NULL)
        run->markers[MMM_PLOT_KPI_MAX_STEADY] = mmm_plot_marker_from_location (&kpis->steady);
      run->markers[MMM_PLOT_KPI_MAX_N] = mmm_plot_marker_from_location (&kpis->yaw_max);
      run->markers[MMM_PLOT_KPI_MIN_N] = mmm_plot_marker_from_location (&kpis->yaw_min);
    }
  else
    run->markers[MMM_PLOT_KPI_ORIGIN].available = false;
  return MMM_OK;
}

void
mmm_plot_run_free_results (MmmPlotRun *run)
{
  if (run == NULL)
    return;
  /* The run's pointers are const for its readers; this adapter allocated them. */
  free ((void *)run->name);
  free ((void *)run->setup_name);
  free ((void *)run->delta_deg);
  free ((void *)run->beta_deg);
  free ((void *)run->nodes);
  free ((void *)run->steady);
  memset (run, 0, sizeof *run);
}
