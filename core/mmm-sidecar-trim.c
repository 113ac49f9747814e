/* The straight-line trim by 2-D Newton, MODEL.md §10. */
#include "mmm-sidecar-trim.h"

#include "mmm-i18n.h"

#include <math.h>
#include <string.h>

#define MMM_TRIM_MAX_STEPS 40
/* Central-difference steps, deg: small against the diagram's features, large
 * against the Ay iteration's noise (tolerance / derivative ~1e-8 deg). */
#define MMM_TRIM_H_DEG 1e-3
/* A Newton step longer than this (deg) is cut back: the trim of any
 * plausible vehicle lies within a few degrees of (0, 0). */
#define MMM_TRIM_MAX_STEP_DEG 2.0

static bool
mmm_trim_eval (const MmmSolver *solver, double d, double b, double *ay, double *n, MmmPoint *p)
{
  MmmSolveGuess guess = { 0, 0, false };
  MmmPoint local;
  MmmPoint *pt = p != NULL ? p : &local;
  mmm_solver_solve (solver, d, b, &guess, pt, NULL);
  *ay = pt->ay_mps2;
  *n = pt->n_nm;
  return mmm_point_is_valid (pt);
}

void
mmm_sidecar_trim_solve (const MmmSolver *solver, MmmSidecarTrim *trim)
{
  memset (trim, 0, sizeof *trim);
  const MmmVehicleModel *model = solver->model;
  double mgl = model->mass_kg * 9.80665 * model->wheelbase_m;
  /* Converged when Ay is within a few solver tolerances of 0 and N is a
   * negligible C_N; both are limited by the inner iteration's noise. */
  const double ay_tol = fmax (10 * solver->tolerance_mps2, 1e-9);
  const double n_tol = 1e-7 * mgl;

  double ay, n;
  trim->pull_available = mmm_trim_eval (solver, 0, 0, &ay, &n, &trim->pull_point);
  trim->pull_n_nm = n;
  trim->pull_ay_mps2 = ay;
  if (!trim->pull_available)
    {
      trim->reason = MMM_N_ ("the solve at δ = β = 0 failed");
      return;
    }

  double d = 0, b = 0;
  const double h = MMM_TRIM_H_DEG;
  for (int step = 0; step <= MMM_TRIM_MAX_STEPS; step++)
    {
      if (fabs (ay) <= ay_tol && fabs (n) <= n_tol)
        {
          trim->available = true;
          trim->delta_deg = d;
          trim->beta_deg = b;
          trim->ay_mps2 = ay;
          trim->n_nm = n;
          trim->newton_steps = step;
          mmm_trim_eval (solver, d, b, &ay, &n, &trim->point);
          return;
        }
      if (step == MMM_TRIM_MAX_STEPS)
        break;
      double ay_dp, n_dp, ay_dm, n_dm, ay_bp, n_bp, ay_bm, n_bm;
      if (!mmm_trim_eval (solver, d + h, b, &ay_dp, &n_dp, NULL)
          || !mmm_trim_eval (solver, d - h, b, &ay_dm, &n_dm, NULL)
          || !mmm_trim_eval (solver, d, b + h, &ay_bp, &n_bp, NULL)
          || !mmm_trim_eval (solver, d, b - h, &ay_bm, &n_bm, NULL))
        {
          trim->reason = MMM_N_ ("a solve next to the trim failed");
          return;
        }
      double j11 = (ay_dp - ay_dm) / (2 * h), j12 = (ay_bp - ay_bm) / (2 * h);
      double j21 = (n_dp - n_dm) / (2 * h), j22 = (n_bp - n_bm) / (2 * h);
      double det = j11 * j22 - j12 * j21;
      if (!(fabs (det) > 0) || !isfinite (det))
        {
          trim->reason = MMM_N_ ("the diagram is singular at the trim (∂(Ay, N)/∂(δ, β) = 0)");
          return;
        }
      double dd = -(j22 * ay - j12 * n) / det;
      double db = -(-j21 * ay + j11 * n) / det;
      double len = hypot (dd, db);
      if (len > MMM_TRIM_MAX_STEP_DEG)
        dd *= MMM_TRIM_MAX_STEP_DEG / len, db *= MMM_TRIM_MAX_STEP_DEG / len;
      /* Damped: halve the step until the residual (scaled by the Jacobian's
       * own sizes) goes down. */
      double scale_ay = fmax (fabs (j11) + fabs (j12), 1e-12);
      double scale_n = fmax (fabs (j21) + fabs (j22), 1e-12);
      double r0 = hypot (ay / scale_ay, n / scale_n);
      double t = 1, nd = d, nb = b, nay = ay, nn = n;
      bool improved = false;
      for (int k = 0; k < 12 && !improved; k++, t *= 0.5)
        {
          nd = d + t * dd;
          nb = b + t * db;
          if (mmm_trim_eval (solver, nd, nb, &nay, &nn, NULL)
              && hypot (nay / scale_ay, nn / scale_n) < r0)
            improved = true;
        }
      if (!improved)
        {
          trim->reason = MMM_N_ ("Newton's iteration stalled before Ay = N = 0");
          return;
        }
      d = nd, b = nb, ay = nay, n = nn;
    }
  trim->reason = MMM_N_ ("Newton's iteration did not converge");
}
