/* The steady-state line by continuation in δ, MODEL.md §11. */
#include "mmm-steady-state.h"

#include "mmm-i18n.h"

#include "mmm-sidecar-trim.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#define MMM_SS_ROOT_MAX 60
/* Times the δ step is halved when no connected root is found, to walk up to a
 * fold rather than stop a whole step short of it. */
#define MMM_SS_HALVINGS 6

typedef struct
{
  const MmmSolver *solver;
  MmmSolveGuess ay_guess; /* warm start from the last solve */
  int evaluations;
} MmmSsRoot;

static double
mmm_ss_eval (MmmSsRoot *root, double delta_deg, double beta_deg, MmmPoint *point)
{
  MmmSolveGuess next;
  mmm_solver_solve (root->solver, delta_deg, beta_deg, &root->ay_guess, point, &next);
  root->evaluations += point->iterations;
  if (point->converged)
    root->ay_guess = next;
  return point->n_nm;
}

bool
mmm_steady_state_find_root (const MmmSolver *solver, double delta_deg, double beta_guess_deg,
                            double slope_nm_per_deg, double window_deg,
                            const MmmSolveGuess *ay_guess, MmmPoint *point, int *evaluations)
{
  const MmmVehicleModel *model = solver->model;
  /* N carries the Ay iteration's noise (∂N/∂Ay · tolerance); below that the
   * root cannot be pinned, so stop on a tiny C_N or a tiny β step. */
  const double n_tol = 1e-10 * model->mass_kg * MMM_GRAVITY_MPS2 * model->wheelbase_m;
  const double beta_tol = 1e-9;
  MmmSsRoot root = { .solver = solver };
  if (ay_guess != NULL)
    root.ay_guess = *ay_guess;
  double lo_b = beta_guess_deg - window_deg, hi_b = beta_guess_deg + window_deg;

  MmmPoint p0, p1;
  double b0 = beta_guess_deg;
  double n0 = mmm_ss_eval (&root, delta_deg, b0, &p0);
  bool ok = false;
  if (!mmm_point_is_valid (&p0))
    goto done;
  if (fabs (n0) <= n_tol)
    {
      *point = p0;
      ok = true;
      goto done;
    }
  double s = slope_nm_per_deg;
  if (!(s != 0) || !isfinite (s))
    {
      double b = b0 + 0.01;
      double n = mmm_ss_eval (&root, delta_deg, b, &p1);
      if (!mmm_point_is_valid (&p1) || n == n0)
        goto done;
      s = (n - n0) / 0.01;
    }
  /* Secant, safeguarded by bisection once a sign change brackets the root. */
  bool bracketed = false;
  double a_b = 0, a_n = 0, c_b = 0; /* bracket ends, a_n the sign at a_b */
  double b1 = b0 - n0 / s;
  for (int it = 0; it < MMM_SS_ROOT_MAX; it++)
    {
      if (b1 < lo_b)
        b1 = lo_b;
      if (b1 > hi_b)
        b1 = hi_b;
      double n1 = mmm_ss_eval (&root, delta_deg, b1, &p1);
      if (!mmm_point_is_valid (&p1))
        {
          /* invalid there: come back towards the last good point */
          if (fabs (b1 - b0) <= beta_tol)
            break;
          b1 = 0.5 * (b0 + b1);
          continue;
        }
      if (fabs (n1) <= n_tol || fabs (b1 - b0) <= beta_tol)
        {
          *point = p1;
          ok = true;
          break;
        }
      if ((n1 > 0) != (n0 > 0))
        {
          bracketed = true;
          a_b = b0, a_n = n0, c_b = b1;
        }
      else if (bracketed)
        {
          /* replace the bracket end on the same side as b1 */
          if ((n1 > 0) == (a_n > 0))
            a_b = b1, a_n = n1;
          else
            c_b = b1;
        }
      double next = b1 - n1 * (b1 - b0) / (n1 - n0);
      if (bracketed)
        {
          double lo = fmin (a_b, c_b), hi = fmax (a_b, c_b);
          if (!(next > lo && next < hi) || fabs (n1) > 0.5 * fabs (n0))
            next = 0.5 * (a_b + c_b);
          if (hi - lo <= beta_tol)
            {
              *point = p1;
              ok = true;
              break;
            }
        }
      else if (!isfinite (next) || ((b1 == lo_b && next < lo_b) || (b1 == hi_b && next > hi_b)))
        break; /* the root lies outside the window */
      b0 = b1;
      n0 = n1;
      p0 = p1;
      b1 = next;
    }
done:
  if (evaluations != NULL)
    *evaluations = root.evaluations;
  return ok;
}

typedef struct
{
  MmmSteadyStatePoint *points;
  int n, cap;
} MmmSsList;

static bool
mmm_ss_list_push (MmmSsList *list, const MmmSteadyStatePoint *p)
{
  if (list->n == list->cap)
    {
      int cap = list->cap ? 2 * list->cap : 64;
      MmmSteadyStatePoint *np = realloc (list->points, (size_t)cap * sizeof *np);
      if (np == NULL)
        return false;
      list->points = np;
      list->cap = cap;
    }
  list->points[list->n++] = *p;
  return true;
}

/* Fills everything but the car state from the root's solve, and the
 * stability index from fresh solves at β ± SI step. */
static void
mmm_ss_point_fill (const MmmSolver *solver, const MmmSimulation *sim, const MmmPoint *root,
                   MmmSteadyStatePoint *sp, long *evaluations)
{
  const MmmVehicleModel *model = solver->model;
  memset (sp, 0, sizeof *sp);
  sp->point = *root;
  sp->delta_deg = root->delta_deg;
  MmmVehicleSteer steer;
  mmm_vehicle_model_steer (model, root->delta_deg, &steer);
  sp->road_wheel_deg = steer.road_wheel_mean_rad * 180 / M_PI;
  sp->beta_deg = root->beta_deg;
  sp->ay_mps2 = root->ay_mps2;
  sp->ay_g = root->ay_g;
  sp->yaw_rate_radps = root->yaw_rate_radps;
  sp->radius_available = root->yaw_rate_radps != 0;
  sp->radius_m = sp->radius_available ? solver->speed_mps / root->yaw_rate_radps : 0;
  sp->n_residual_nm = root->n_nm;
  sp->flags = root->flags;
  if (root->beta_deg < sim->beta_min_deg || root->beta_deg > sim->beta_max_deg)
    sp->flags |= MMM_POINT_OUTSIDE_GRID;

  const double h = MMM_STEADY_STATE_SI_STEP_DEG;
  MmmSolveGuess guess = { root->ay_mps2, 0, false };
  MmmPoint plus, minus;
  mmm_solver_solve (solver, root->delta_deg, root->beta_deg + h, &guess, &plus, NULL);
  mmm_solver_solve (solver, root->delta_deg, root->beta_deg - h, &guess, &minus, NULL);
  *evaluations += plus.iterations + minus.iterations;
  if (mmm_point_is_valid (&plus) && mmm_point_is_valid (&minus))
    {
      sp->dn_dbeta_nm_per_deg = (plus.n_nm - minus.n_nm) / (2 * h);
      sp->day_dbeta_mps2_per_deg = (plus.ay_mps2 - minus.ay_mps2) / (2 * h);
      double d_ay_g = plus.ay_g - minus.ay_g;
      if (d_ay_g != 0)
        {
          sp->si_available = true;
          sp->stability_index_per_g = (plus.cn - minus.cn) / d_ay_g;
        }
    }
}

/* Walks from the trim towards limit_deg (one side). Appends to list in walk
 * order; returns the end reason. */
static const char *
mmm_ss_walk (const MmmSolver *solver, const MmmSimulation *sim, const MmmSteadyStatePoint *trim,
             double limit_deg, double step_deg, MmmSsList *list, bool *at_limit, long *evaluations,
             const MmmRunOptions *options, double progress_base, double progress_span,
             bool *cancelled)
{
  *at_limit = false;
  double dir = limit_deg > trim->delta_deg ? 1.0 : -1.0;
  if (limit_deg == trim->delta_deg)
    {
      *at_limit = true;
      return MMM_N_ ("the grid's steer range ends at the trim");
    }
  /* copies: the list may move when it grows */
  MmmSteadyStatePoint prev_copy = *trim, prev2_copy;
  const MmmSteadyStatePoint *prev = &prev_copy, *prev2 = NULL;
  double ref_sign = trim->dn_dbeta_nm_per_deg >= 0 ? 1.0 : -1.0;
  double step = step_deg;
  int halvings = 0;
  const char *why_stuck = NULL;
  for (;;)
    {
      double delta = prev->delta_deg + dir * step;
      if ((delta - limit_deg) * dir > -1e-9)
        delta = limit_deg; /* the last step lands on the grid's limit exactly */
      double d_step = delta - prev->delta_deg;

      /* Predict β from the last two points, and allow it to move several
       * times as far as it did last step: a root beyond that is not the
       * branch the line is on. */
      double beta_pred = prev->beta_deg, dbeta_last = 0;
      if (prev2 != NULL)
        {
          dbeta_last
              = (prev->beta_deg - prev2->beta_deg) / (prev->delta_deg - prev2->delta_deg) * d_step;
          beta_pred += dbeta_last;
        }
      double window = fmax (4 * fabs (dbeta_last), 0.25);
      MmmSolveGuess ag = { prev->ay_mps2, 0, false };
      if (prev2 != NULL)
        ag.ay_mps2
            += (prev->ay_mps2 - prev2->ay_mps2) / (prev->delta_deg - prev2->delta_deg) * d_step;
      MmmPoint root;
      int ev = 0;
      bool found = mmm_steady_state_find_root (solver, delta, beta_pred, prev->dn_dbeta_nm_per_deg,
                                               window, &ag, &root, &ev);
      *evaluations += ev;
      MmmSteadyStatePoint sp;
      if (found)
        {
          mmm_ss_point_fill (solver, sim, &root, &sp, evaluations);
          if (!sp.si_available)
            {
              found = false;
              why_stuck
                  = MMM_N_ ("the solver failed next to the line (rollover or no convergence)");
            }
          else if ((sp.dn_dbeta_nm_per_deg >= 0 ? 1.0 : -1.0) != ref_sign)
            {
              found = false;
              why_stuck = MMM_N_ ("fold: the N = 0 root nearest the prediction has ∂N/∂β of "
                                  "the other sign (another branch)");
            }
        }
      else
        why_stuck = MMM_N_ ("fold or end of grip: no N = 0 root connected to the line near "
                            "the predicted β");
      if (!found)
        {
          if (halvings++ < MMM_SS_HALVINGS)
            {
              step *= 0.5;
              continue;
            }
          return why_stuck;
        }
      if (!mmm_ss_list_push (list, &sp))
        return NULL;
      prev2_copy = prev_copy;
      prev2 = &prev2_copy;
      prev_copy = sp;
      if (options != NULL && options->progress != NULL)
        {
          double f
              = fmin (1.0, fabs (delta - trim->delta_deg) / fabs (limit_deg - trim->delta_deg));
          if (!options->progress (progress_base + progress_span * f, options->progress_data))
            {
              *cancelled = true;
              return MMM_N_ ("cancelled");
            }
        }
      if (delta == limit_deg)
        {
          *at_limit = true;
          return MMM_N_ ("reached the grid's steer limit");
        }
    }
}

MmmStatus
mmm_steady_state_solve (const MmmSolver *solver, const MmmSimulation *sim,
                        const MmmRunOptions *options, MmmSteadyStateLine **out, MmmError *error)
{
  *out = NULL;
  if (!(sim->delta_step_deg > 0) || !(sim->delta_max_deg >= sim->delta_min_deg))
    return mmm_error_set (error, MMM_ERROR_RANGE, NULL, 0, 0, "delta",
                          "the steer range needs min <= max and a positive step");
  double step = fmin (0.5, sim->delta_step_deg / 5);
  long evaluations = 0;

  /* The straight-line trim: for a car δ = 0 (clamped into the range) and the
   * N = 0 root nearest β = 0 (exactly 0 for a symmetric car); a sidecar runs
   * straight only at its own (δ, β) with Ay = N = 0 (MODEL.md §10). */
  double delta0 = 0.0, beta0 = 0.0;
  if (solver->model->type == MMM_VEHICLE_SIDECAR)
    {
      MmmSidecarTrim trim0;
      mmm_sidecar_trim_solve (solver, &trim0);
      if (!trim0.available)
        return mmm_error_set (error, MMM_ERROR_NUMERIC, NULL, 0, 0, NULL,
                              "no straight-line trim: %s", trim0.reason);
      delta0 = trim0.delta_deg;
      beta0 = trim0.beta_deg;
    }
  delta0 = fmin (fmax (delta0, sim->delta_min_deg), sim->delta_max_deg);
  MmmPoint root;
  int ev = 0;
  bool found = mmm_steady_state_find_root (solver, delta0, beta0, 0.0, 5.0, NULL, &root, &ev);
  evaluations += ev;
  MmmSteadyStatePoint trim;
  if (found)
    mmm_ss_point_fill (solver, sim, &root, &trim, &evaluations);
  if (!found || !trim.si_available)
    return mmm_error_set (error, MMM_ERROR_NUMERIC, NULL, 0, 0, NULL,
                          "no straight-line trim: N = 0 has no root near β = 0 at δ = %g°", delta0);

  MmmSsList neg = { 0 }, pos = { 0 };
  MmmSteadyStateLine *line = calloc (1, sizeof *line);
  if (line == NULL)
    return mmm_error_set (error, MMM_ERROR_NOMEM, NULL, 0, 0, NULL, "out of memory");
  bool cancelled = false;
  line->end_reason_negative
      = mmm_ss_walk (solver, sim, &trim, sim->delta_min_deg, step, &neg, &line->at_limit_negative,
                     &evaluations, options, 0.0, 0.5, &cancelled);
  if (!cancelled && line->end_reason_negative != NULL)
    line->end_reason_positive
        = mmm_ss_walk (solver, sim, &trim, sim->delta_max_deg, step, &pos, &line->at_limit_positive,
                       &evaluations, options, 0.5, 0.5, &cancelled);
  if (cancelled || line->end_reason_negative == NULL || line->end_reason_positive == NULL)
    {
      free (neg.points);
      free (pos.points);
      free (line);
      if (cancelled)
        return mmm_error_set (error, MMM_ERROR_CANCELLED, NULL, 0, 0, NULL, "cancelled");
      return mmm_error_set (error, MMM_ERROR_NOMEM, NULL, 0, 0, NULL, "out of memory");
    }

  line->n_points = neg.n + 1 + pos.n;
  line->points = malloc ((size_t)line->n_points * sizeof *line->points);
  if (line->points == NULL)
    {
      free (neg.points);
      free (pos.points);
      free (line);
      return mmm_error_set (error, MMM_ERROR_NOMEM, NULL, 0, 0, NULL, "out of memory");
    }
  for (int i = 0; i < neg.n; i++)
    line->points[i] = neg.points[neg.n - 1 - i];
  line->trim_index = neg.n;
  line->points[neg.n] = trim;
  for (int i = 0; i < pos.n; i++)
    line->points[neg.n + 1 + i] = pos.points[i];
  free (neg.points);
  free (pos.points);
  line->step_deg = step;
  line->total_iterations = evaluations;
  *out = line;
  return MMM_OK;
}

void
mmm_steady_state_line_free (MmmSteadyStateLine *line)
{
  if (line == NULL)
    return;
  free (line->points);
  free (line);
}
