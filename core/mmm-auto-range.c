/* The coarse pre-scan that chooses δ and β ranges and p_r (mmm-auto-range.h). */
#include "mmm-auto-range.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mmm-grid.h"
#include "mmm-steady-state.h"

/* Nodes per axis of a coarse scan: enough to see where Ay peaks, cheap
   enough (169 points) to repeat. */
#define MMM_AUTO_RANGE_COARSE_NODES 13
#define MMM_AUTO_RANGE_MAX_SCANS 8
#define MMM_AUTO_RANGE_GROWTH 1.5
#define MMM_AUTO_RANGE_MARGIN 1.25
/* The seed's default grid has 33 × 25 nodes: a range of ±D gets 32 steps. */
#define MMM_AUTO_RANGE_DELTA_STEPS 32
#define MMM_AUTO_RANGE_BETA_STEPS 24

bool
mmm_auto_range_wanted (const MmmSimulation *sim)
{
  return sim->delta_auto || sim->beta_auto || sim->relaxation_auto;
}

/* The smallest of 1, 2, 2.5, 5 × 10^k that is at least x. */
static double
mmm_auto_range_nice_step (double x)
{
  double decade = pow (10.0, floor (log10 (x)));
  static const double mantissas[] = { 1.0, 2.0, 2.5, 5.0, 10.0 };
  for (size_t i = 0; i < sizeof mantissas / sizeof mantissas[0]; i++)
    if (mantissas[i] * decade >= x * (1 - 1e-12))
      return mantissas[i] * decade;
  return 10.0 * decade;
}

/* ±half_range on n_steps round steps: *step, and *half_range rounded up to a
   whole number of them. */
static void
mmm_auto_range_round (double *half_range, int n_steps, double *step)
{
  *step = mmm_auto_range_nice_step (2.0 * *half_range / n_steps);
  *half_range = ceil (*half_range / *step - 1e-9) * *step;
}

typedef struct
{
  bool found;
  bool grow_delta, grow_beta;
  double delta_reach, beta_reach;
  bool steady_found;
} MmmAutoScan;

static void
mmm_auto_range_reach (MmmAutoScan *scan, double delta_deg, double beta_deg)
{
  scan->delta_reach = fmax (scan->delta_reach, fabs (delta_deg));
  scan->beta_reach = fmax (scan->beta_reach, fabs (beta_deg));
}

/* The limit of each turn direction on grid: a valid point of largest Ay (sign
   +1) or smallest Ay (sign -1). */
static void
mmm_auto_range_limits (const MmmGrid *grid, MmmAutoScan *scan)
{
  for (int sign = -1; sign <= 1; sign += 2)
    {
      int best_j = -1, best_k = -1;
      double best = -INFINITY;
      for (int j = 0; j < grid->n_delta; j++)
        for (int k = 0; k < grid->n_beta; k++)
          {
            const MmmPoint *p = mmm_grid_point (grid, j, k);
            if (mmm_point_is_valid (p) && sign * p->ay_mps2 > best)
              best = sign * p->ay_mps2, best_j = j, best_k = k;
          }
      if (best_j < 0)
        continue;
      scan->found = true;
      mmm_auto_range_reach (scan, grid->delta_deg[best_j], grid->beta_deg[best_k]);
      if (best_j == 0 || best_j == grid->n_delta - 1)
        scan->grow_delta = true;
      if (best_k == 0 || best_k == grid->n_beta - 1)
        scan->grow_beta = true;
    }
}

/* The steady-state line's largest |Ay| on each side: cut by the δ range, or
   beyond the β range, that axis must grow. */
static void
mmm_auto_range_steady (const MmmSteadyStateLine *line, double beta_half, MmmAutoScan *scan)
{
  scan->steady_found = line->n_points > 0;
  for (int side = 0; side < 2; side++)
    {
      int best = -1;
      for (int i = 0; i < line->n_points; i++)
        {
          double ay = line->points[i].ay_mps2;
          if ((side == 0 ? ay > 0 : ay < 0)
              && (best < 0 || fabs (ay) > fabs (line->points[best].ay_mps2)))
            best = i;
        }
      if (best < 0)
        continue;
      const MmmSteadyStatePoint *p = &line->points[best];
      mmm_auto_range_reach (scan, p->delta_deg, p->beta_deg);
      bool at_end = side == 0 ? best == line->n_points - 1 : best == 0;
      bool cut = side == 0 ? line->at_limit_positive : line->at_limit_negative;
      if (at_end && cut)
        scan->grow_delta = true;
      if (fabs (p->beta_deg) > beta_half)
        scan->grow_beta = true;
    }
}

static MmmStatus
mmm_auto_range_scan (const MmmSolver *solver, const MmmSimulation *base, double delta_half,
                     double beta_half, MmmAutoScan *scan, MmmError *error)
{
  memset (scan, 0, sizeof *scan);
  MmmSimulation sim = *base;
  int steps = MMM_AUTO_RANGE_COARSE_NODES - 1;
  sim.delta_min_deg = -delta_half;
  sim.delta_max_deg = delta_half;
  sim.delta_step_deg = 2.0 * delta_half / steps;
  sim.beta_min_deg = -beta_half;
  sim.beta_max_deg = beta_half;
  sim.beta_step_deg = 2.0 * beta_half / steps;
  MmmGrid *grid = NULL;
  MmmStatus status = mmm_grid_run (solver, &sim, NULL, &grid, error);
  if (status != MMM_OK)
    return status;
  mmm_auto_range_limits (grid, scan);
  mmm_grid_free (grid);
  /* No line is not fatal: the grid's limits still place the range. */
  MmmSteadyStateLine *line = NULL;
  if (mmm_steady_state_solve (solver, &sim, NULL, &line, NULL) == MMM_OK)
    {
      mmm_auto_range_steady (line, beta_half, scan);
      mmm_steady_state_line_free (line);
    }
  return MMM_OK;
}

static int
mmm_auto_range_compare_cb (const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return x < y ? -1 : x > y;
}

/* With h(Ay) = Ay_calc - Ay, p_r = -1/h' puts the relaxed iteration on the
   root in one step where h is linear, and it converges for p_r < -2/h'
   (MODEL.md §9). Taken: the median point's optimum, but no more than 1.9 x
   the optimum of the stiffest tenth, so that nearly every point converges
   without the fallback; one extreme point (near a tip-over) does not drag p_r
   down for the rest. Points with h' >= 0 have no such p_r at all; the
   bracketing fallback solves them whatever p_r is. */
static double
mmm_auto_range_relaxation (const MmmSolver *solver, const MmmSimulation *sim, int *n_points)
{
  double optimum[2 * 7 * 7];
  *n_points = 0;
  int n_delta = mmm_grid_axis_count (sim->delta_min_deg, sim->delta_step_deg, sim->delta_max_deg);
  int n_beta = mmm_grid_axis_count (sim->beta_min_deg, sim->beta_step_deg, sim->beta_max_deg);
  /* A 7 × 7 sample of the chosen grid, at Ay = 0 and at the solved Ay. */
  for (int a = 0; a < 7; a++)
    for (int b = 0; b < 7; b++)
      {
        double delta = sim->delta_min_deg + sim->delta_step_deg * (int)((n_delta - 1) * a / 6);
        double beta = sim->beta_min_deg + sim->beta_step_deg * (int)((n_beta - 1) * b / 6);
        MmmPoint solved;
        mmm_solver_solve (solver, delta, beta, NULL, &solved, NULL);
        double at[2] = { 0.0, solved.ay_mps2 };
        for (int i = 0; i < (mmm_point_is_valid (&solved) ? 2 : 1); i++)
          {
            double eps = 1e-4 * fmax (1.0, fabs (at[i]));
            MmmPoint p0, p1;
            mmm_solver_evaluate (solver, delta, beta, at[i], &p0, NULL);
            mmm_solver_evaluate (solver, delta, beta, at[i] + eps, &p1, NULL);
            double slope = (p1.ay_residual_mps2 - p0.ay_residual_mps2) / eps;
            if (!(slope < 0) || !isfinite (slope))
              continue;
            optimum[(*n_points)++] = -1.0 / slope;
          }
      }
  if (*n_points == 0)
    return 0.5;
  qsort (optimum, (size_t)*n_points, sizeof optimum[0], mmm_auto_range_compare_cb);
  double best = fmin (optimum[*n_points / 2], 1.9 * optimum[*n_points / 10]);
  return fmax (0.05, fmin (1.0, best));
}

MmmStatus
mmm_auto_range_find (const MmmSolver *solver, const MmmSimulation *sim, MmmAutoRange *range,
                     MmmError *error)
{
  memset (range, 0, sizeof *range);
  double delta_half = fmax (fabs (sim->delta_min_deg), fabs (sim->delta_max_deg));
  double beta_half = fmax (fabs (sim->beta_min_deg), fabs (sim->beta_max_deg));
  if (!(delta_half > 0))
    delta_half = 30.0;
  if (!(beta_half > 0))
    beta_half = 6.0;
  delta_half = fmin (delta_half, MMM_AUTO_RANGE_DELTA_CAP_DEG);
  beta_half = fmin (beta_half, MMM_AUTO_RANGE_BETA_CAP_DEG);

  MmmAutoScan scan;
  for (;;)
    {
      MmmStatus status = mmm_auto_range_scan (solver, sim, delta_half, beta_half, &scan, error);
      if (status != MMM_OK)
        return status;
      range->scans++;
      if (!scan.found)
        return mmm_error_set (error, MMM_ERROR_NUMERIC, NULL, 0, 0, "simulation",
                              "automatic range: no point of the %g° x %g° pre-scan converged",
                              delta_half, beta_half);
      range->delta_capped = scan.grow_delta && delta_half >= MMM_AUTO_RANGE_DELTA_CAP_DEG;
      range->beta_capped = scan.grow_beta && beta_half >= MMM_AUTO_RANGE_BETA_CAP_DEG;
      bool grow_delta = scan.grow_delta && !range->delta_capped;
      bool grow_beta = scan.grow_beta && !range->beta_capped;
      if ((!grow_delta && !grow_beta) || range->scans >= MMM_AUTO_RANGE_MAX_SCANS)
        break;
      if (grow_delta)
        delta_half = fmin (delta_half * MMM_AUTO_RANGE_GROWTH, MMM_AUTO_RANGE_DELTA_CAP_DEG);
      if (grow_beta)
        beta_half = fmin (beta_half * MMM_AUTO_RANGE_GROWTH, MMM_AUTO_RANGE_BETA_CAP_DEG);
    }
  range->steady_found = scan.steady_found;
  range->delta_reach_deg = scan.delta_reach;
  range->beta_reach_deg = scan.beta_reach;

  /* The margin, plus half a coarse step: the coarse grid places a peak only
     to within a step. */
  int coarse = MMM_AUTO_RANGE_COARSE_NODES - 1;
  double d = MMM_AUTO_RANGE_MARGIN * scan.delta_reach + delta_half / coarse;
  double b = MMM_AUTO_RANGE_MARGIN * scan.beta_reach + beta_half / coarse;
  d = fmin (fmax (d, 1.0), MMM_AUTO_RANGE_DELTA_CAP_DEG);
  b = fmin (fmax (b, 1.0), MMM_AUTO_RANGE_BETA_CAP_DEG);
  mmm_auto_range_round (&d, MMM_AUTO_RANGE_DELTA_STEPS, &range->delta_step_deg);
  mmm_auto_range_round (&b, MMM_AUTO_RANGE_BETA_STEPS, &range->beta_step_deg);
  /* β stays inside the open ±90° the setup allows. */
  if (b >= 90.0)
    b = 90.0 - range->beta_step_deg;
  range->delta_min_deg = -d;
  range->delta_max_deg = d;
  range->beta_min_deg = -b;
  range->beta_max_deg = b;

  MmmSimulation chosen = *sim;
  chosen.delta_min_deg = range->delta_min_deg, chosen.delta_step_deg = range->delta_step_deg;
  chosen.delta_max_deg = range->delta_max_deg;
  chosen.beta_min_deg = range->beta_min_deg, chosen.beta_step_deg = range->beta_step_deg;
  chosen.beta_max_deg = range->beta_max_deg;
  range->relaxation = mmm_auto_range_relaxation (solver, &chosen, &range->relaxation_points);
  return MMM_OK;
}

void
mmm_auto_range_apply (const MmmAutoRange *range, bool force_all, MmmSimulation *sim)
{
  if (force_all || sim->delta_auto)
    {
      sim->delta_min_deg = range->delta_min_deg;
      sim->delta_step_deg = range->delta_step_deg;
      sim->delta_max_deg = range->delta_max_deg;
    }
  if (force_all || sim->beta_auto)
    {
      sim->beta_min_deg = range->beta_min_deg;
      sim->beta_step_deg = range->beta_step_deg;
      sim->beta_max_deg = range->beta_max_deg;
    }
  if ((force_all || sim->relaxation_auto) && range->relaxation > 0)
    sim->relaxation = range->relaxation;
  sim->delta_auto = sim->beta_auto = sim->relaxation_auto = false;
}

MmmStatus
mmm_auto_range_prepare (MmmSolver *solver, MmmSimulation *sim, bool force_all, MmmAutoRange *range,
                        MmmError *error)
{
  MmmAutoRange local;
  if (range == NULL)
    range = &local;
  memset (range, 0, sizeof *range);
  if (!force_all && !mmm_auto_range_wanted (sim))
    return MMM_OK;
  MmmStatus status = mmm_auto_range_find (solver, sim, range, error);
  if (status != MMM_OK)
    return status;
  mmm_auto_range_apply (range, force_all, sim);
  MmmSolverOptions options = solver->options;
  return mmm_solver_init (solver, solver->model, sim, &options, error);
}
