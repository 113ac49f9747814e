/* The point solver, MODEL.md §9. */
#include "mmm-solver.h"

#include <math.h>

#include "mmm-drive.h"
#include <string.h>

#define MMM_DEG (M_PI / 180.0)

/* Samples of h(Ay) on each side of the guess when the iteration fails:
 * enough to reach the bracket's ends from the finest step with steps growing
 * 1.6 times (about 20 per side from 0.2 m/s² to a linear tyre's ±1400 m/s²)
 * without costing much, as the fallback is rare. */
#define MMM_SOLVER_SCAN_SAMPLES 32
#define MMM_SOLVER_SCAN_GROWTH 1.6
/* The scan's finest step, m/s². It must not scale with the bracket alone: a
 * linear tyre's bound is ~1400 m/s², and 1 % of it (the former step) jumped
 * over the wanted root and a load-transfer jump together, so neither showed
 * as a sign change and a low-speed point with a clean fixed point came back
 * not converged. */
#define MMM_SOLVER_SCAN_STEP 0.2
#define MMM_SOLVER_BRENT_MAX 100

/* Everything one evaluation at an imposed Ay produces. */
typedef struct
{
  double ay; /* imposed */
  double h;  /* Ay_calc - Ay */
  double n;
  double r;
  bool backwards;
  bool no_drive; /* with drive: the speed cannot be held (mmm-drive.h) */
  unsigned out_of_range;
  MmmVehicleState state;
  double alpha_rad[MMM_MAX_WHEELS];
  double kappa[MMM_MAX_WHEELS];
  MmmTyreForces forces[MMM_MAX_WHEELS];
} MmmSolverEval;

/* What stays fixed while Ay varies at one (δ, β). */
typedef struct
{
  const MmmSolver *solver;
  MmmVehicleSteer steer;
  double u; /* V cos β */
  double v; /* V sin β */
  double tan_beta;
  /* Every wheel rolls forwards (V_cx > 0) for Ay strictly inside (fwd_lo,
   * fwd_hi); empty when fwd_lo >= fwd_hi. Exact for fixed contact patches,
   * where each V_cx is linear in Ay (r = Ay/u); the bracket scans only this
   * interval, and every accepted root is still checked wheel by wheel. */
  double fwd_lo, fwd_hi;
  int evaluations;
} MmmSolverPoint;

bool
mmm_point_is_valid (const MmmPoint *point)
{
  return point->converged && !(point->flags & (MMM_POINT_ROLLOVER | MMM_POINT_NO_DRIVE));
}

MmmStatus
mmm_solver_init (MmmSolver *solver, const MmmVehicleModel *model, const MmmSimulation *sim,
                 const MmmSolverOptions *options, MmmError *error)
{
  memset (solver, 0, sizeof *solver);
  if (!(sim->speed_mps > 0))
    return mmm_error_set (error, MMM_ERROR_RANGE, NULL, 0, 0, "speed",
                          "the speed must be positive");
  if (!(sim->tolerance_mps2 > 0))
    return mmm_error_set (error, MMM_ERROR_RANGE, NULL, 0, 0, "tolerance",
                          "the solver tolerance must be positive");
  if (!(sim->relaxation > 0 && sim->relaxation <= 1))
    return mmm_error_set (error, MMM_ERROR_RANGE, NULL, 0, 0, "relaxation",
                          "the relaxation parameter must lie in (0, 1]");
  if (sim->max_iterations < 1)
    return mmm_error_set (error, MMM_ERROR_RANGE, NULL, 0, 0, "max_iterations",
                          "the solver needs at least one iteration");
  solver->model = model;
  solver->speed_mps = sim->speed_mps;
  solver->tolerance_mps2 = sim->tolerance_mps2;
  solver->relaxation = sim->relaxation;
  solver->max_iterations = sim->max_iterations;
  if (options != NULL)
    solver->options = *options;
  mmm_vehicle_model_speed_terms (model, sim->speed_mps, &solver->terms);
  solver->ay_bound_mps2 = mmm_vehicle_model_ay_bound (model, &solver->terms);
  return MMM_OK;
}

/* MODEL.md §3: V_cx,i = vx_i cos δ_i + vy_i sin δ_i with vx_i = u − r y_i,
 * vy_i = v + r x_i and r = Ay/u, i.e. V_cx,i = c0 + c1·Ay. The contact
 * patches are taken at Ay = 0 (a layout whose CG moves with Ay makes this an
 * approximation; the per-evaluation check stays the rule). */
static void
mmm_solver_point_forward_interval (MmmSolverPoint *sp)
{
  const MmmSolver *solver = sp->solver;
  const MmmVehicleModel *model = solver->model;
  MmmVehicleState st;
  mmm_vehicle_model_state (model, &solver->terms, &sp->steer, 0.0, &st);
  double lo = -INFINITY, hi = INFINITY;
  for (int i = 0; i < model->n_wheels; i++)
    {
      double c = sp->steer.cos_delta[i], s = sp->steer.sin_delta[i];
      double c0 = sp->u * c + sp->v * s;
      double c1 = (st.x_m[i] * s - st.y_m[i] * c) / sp->u;
      if (c1 > 0)
        lo = fmax (lo, -c0 / c1);
      else if (c1 < 0)
        hi = fmin (hi, -c0 / c1);
      else if (!(c0 > 0))
        lo = hi = 0; /* this wheel rolls backwards at every Ay */
    }
  sp->fwd_lo = lo;
  sp->fwd_hi = hi;
}

static void
mmm_solver_point_init (MmmSolverPoint *sp, const MmmSolver *solver, double delta_deg,
                       double beta_deg)
{
  sp->solver = solver;
  mmm_vehicle_model_steer (solver->model, delta_deg, &sp->steer);
  double beta = beta_deg * MMM_DEG;
  sp->u = solver->speed_mps * cos (beta);
  sp->v = solver->speed_mps * sin (beta);
  sp->tan_beta = tan (beta);
  sp->evaluations = 0;
  sp->fwd_lo = -INFINITY;
  sp->fwd_hi = INFINITY;
}

/* MODEL.md §3, §7, §8 at one imposed Ay. */
static void
mmm_solver_point_eval (MmmSolverPoint *sp, double ay, MmmSolverEval *ev)
{
  const MmmSolver *solver = sp->solver;
  const MmmVehicleModel *model = solver->model;
  const MmmVehicleSteer *steer = &sp->steer;
  sp->evaluations++;

  ev->ay = ay;
  ev->r = ay / sp->u; /* r = Ay / (V cos β): the whole V r is normal to the path */
  mmm_vehicle_model_state (model, &solver->terms, steer, ay, &ev->state);
  const MmmVehicleState *st = &ev->state;

  bool backwards = false;
  double vcx[MMM_MAX_WHEELS];
  for (int i = 0; i < model->n_wheels; i++)
    {
      double vx = sp->u - ev->r * st->y_m[i];
      double vy = sp->v + ev->r * st->x_m[i];
      vcx[i] = vx * steer->cos_delta[i] + vy * steer->sin_delta[i];
      if (vcx[i] <= 0)
        backwards = true;
      ev->alpha_rad[i] = steer->delta_rad[i] - atan2 (vy, vx);
      ev->kappa[i] = 0;
    }
  ev->no_drive = false;
  if (model->drive)
    {
      /* Σ F_x,i − D = m Ax = −m Ay tan β */
      double required = solver->terms.drag_n - model->mass_kg * ay * sp->tan_beta;
      ev->no_drive
          = mmm_drive_forces (model, steer, st, ev->alpha_rad, vcx, required, ev->forces, ev->kappa)
            != MMM_DRIVE_OK;
    }
  else
    for (int i = 0; i < model->n_wheels; i++)
      mmm_tyre_adapter_eval (&model->wheels[i].tyre, st->fz_n[i], ev->alpha_rad[i],
                             st->gamma_v_rad[i], vcx[i], &ev->forces[i]);

  double fy_sum = 0, n = 0;
  unsigned oor = 0;
  for (int i = 0; i < model->n_wheels; i++)
    {
      const MmmTyreForces *f = &ev->forces[i];
      double c = steer->cos_delta[i], s = steer->sin_delta[i];
      oor |= f->out_of_range;
      double fxb = f->fx_n * c - f->fy_n * s;
      double fyb = f->fx_n * s + f->fy_n * c;
      fy_sum += fyb;
      n += st->x_m[i] * fyb - st->y_m[i] * fxb + f->mz_nm;
    }
  /* Drag along −x at the centre of pressure: its moment (y_cp − y_cg) D. */
  if (solver->terms.drag_n != 0)
    n += st->cp_y_m * solver->terms.drag_n;
  ev->n = n;
  ev->h = fy_sum / model->mass_kg - ay;
  ev->backwards = backwards;
  ev->out_of_range = oor;
}

static bool
mmm_solver_accepts (const MmmSolver *solver, const MmmSolverEval *ev)
{
  return fabs (ev->h) <= solver->tolerance_mps2 && !ev->backwards;
}

/* The closest miss, for a point that does not converge. A NaN residual never
 * displaces a number (NaN compares false either way). */
static void
mmm_solver_keep_best (MmmSolverEval *best, const MmmSolverEval *ev)
{
  if (isnan (best->h) || fabs (ev->h) < fabs (best->h))
    *best = *ev;
}

/* h changes sign between two samples; a NaN is no sign. */
static bool
mmm_solver_sign_change (const MmmSolverEval *a, const MmmSolverEval *b)
{
  return (a->h > 0 && b->h < 0) || (a->h < 0 && b->h > 0);
}

/* Brent's method (zeroin) on [a, b] with h(a), h(b) of opposite signs, to
 * |h| <= tolerance. Returns true with *out at the root. The evaluations travel
 * with their abscissae so the root's wheel states need no re-evaluation. */
static bool
mmm_solver_brent (MmmSolverPoint *sp, const MmmSolverEval *ea, const MmmSolverEval *eb,
                  MmmSolverEval *out)
{
  const double tol = sp->solver->tolerance_mps2;
  MmmSolverEval a = *ea, b = *eb, c = a;
  double d = b.ay - a.ay, e = d;
  for (int it = 0; it < MMM_SOLVER_BRENT_MAX; it++)
    {
      if ((b.h > 0) == (c.h > 0))
        {
          c = a;
          d = e = b.ay - a.ay;
        }
      if (fabs (c.h) < fabs (b.h))
        {
          a = b;
          b = c;
          c = a;
        }
      if (fabs (b.h) <= tol)
        {
          *out = b;
          return true;
        }
      double xtol = 4e-16 * fabs (b.ay) + 1e-14;
      double m = 0.5 * (c.ay - b.ay);
      if (fabs (m) <= xtol)
        break; /* a jump, not a root: h changes sign without passing the tolerance */
      if (fabs (e) >= xtol && fabs (a.h) > fabs (b.h))
        {
          double s = b.h / a.h, p, q;
          if (a.ay == c.ay)
            {
              p = 2 * m * s;
              q = 1 - s;
            }
          else
            {
              double qa = a.h / c.h, r = b.h / c.h;
              p = s * (2 * m * qa * (qa - r) - (b.ay - a.ay) * (r - 1));
              q = (qa - 1) * (r - 1) * (s - 1);
            }
          if (p > 0)
            q = -q;
          else
            p = -p;
          if (2 * p < fmin (3 * m * q - fabs (xtol * q), fabs (e * q)))
            {
              e = d;
              d = p / q;
            }
          else
            d = e = m;
        }
      else
        d = e = m;
      a = b;
      double x = b.ay + (fabs (d) > xtol ? d : copysign (xtol, m));
      mmm_solver_point_eval (sp, x, &b);
    }
  *out = b;
  return false;
}

/* The fallback: sample h at offsets from the guess that grow outwards (fine
 * near the guess, where the wanted root is, coarse out to ±bound, beyond which
 * h has the sign of -Ay), then Brent in each sign change, nearest the guess
 * first, until a root with every wheel rolling forwards. Only Ay at which
 * every wheel rolls forwards is sampled: roots in the backwards region are
 * not solutions (MODEL.md §9), and spending samples there left the forward
 * region too coarse at low speed, where it is narrow. */
static bool
mmm_solver_bracket (MmmSolverPoint *sp, double guess, MmmSolverEval *best, MmmSolverEval *out)
{
  const double bound = sp->solver->ay_bound_mps2;
  mmm_solver_point_forward_interval (sp);
  /* V_cx = 0 exactly on the interval's ends: keep a hair inside them. */
  double lo_end = -bound, hi_end = bound;
  if (isfinite (sp->fwd_lo))
    lo_end = fmax (lo_end, sp->fwd_lo + 1e-9 * fmax (1.0, fabs (sp->fwd_lo)));
  if (isfinite (sp->fwd_hi))
    hi_end = fmin (hi_end, sp->fwd_hi - 1e-9 * fmax (1.0, fabs (sp->fwd_hi)));
  if (!(lo_end < hi_end))
    return false; /* some wheel rolls backwards at every Ay */
  if (!(guess > lo_end && guess < hi_end))
    guess = lo_end <= 0 && 0 <= hi_end ? 0 : 0.5 * (lo_end + hi_end);
  double x[2 * MMM_SOLVER_SCAN_SAMPLES + 1 + 2 * MMM_VEHICLE_MAX_AY_BREAKS];
  int n = 0;
  double step = fmax (fmin (0.01 * bound, MMM_SOLVER_SCAN_STEP), 1e3 * sp->solver->tolerance_mps2);
  double lo = guess, hi = guess;
  x[n++] = guess;
  int side = 0;
  for (double off = step; side < MMM_SOLVER_SCAN_SAMPLES && (lo > lo_end || hi < hi_end);
       off *= MMM_SOLVER_SCAN_GROWTH, side++)
    {
      /* both sides, outermost samples exactly on the ends; the last ring
       * goes to the ends whatever the step has reached */
      bool last = side + 1 == MMM_SOLVER_SCAN_SAMPLES;
      if (lo > lo_end)
        x[n++] = lo = last ? lo_end : fmax (guess - off, lo_end);
      if (hi < hi_end)
        x[n++] = hi = last ? hi_end : fmin (guess + off, hi_end);
    }
  /* Both sides of every jump of h, so a root next to one is not hidden in
   * the same interval with it (no sign change at the ends). */
  double breaks[MMM_VEHICLE_MAX_AY_BREAKS];
  int n_breaks = mmm_vehicle_model_ay_breaks (sp->solver->model, &sp->solver->terms, breaks);
  for (int i = 0; i < n_breaks; i++)
    for (int side_sign = -1; side_sign <= 1; side_sign += 2)
      {
        double xb = breaks[i] + side_sign * 1e-9 * fmax (1.0, fabs (breaks[i]));
        if (xb > lo_end && xb < hi_end)
          x[n++] = xb;
      }
  /* sort ascending (insertion: n is small) */
  for (int i = 1; i < n; i++)
    for (int k = i; k > 0 && x[k - 1] > x[k]; k--)
      {
        double t = x[k];
        x[k] = x[k - 1];
        x[k - 1] = t;
      }
  MmmSolverEval ev[sizeof x / sizeof x[0]];
  for (int k = 0; k < n; k++)
    {
      mmm_solver_point_eval (sp, x[k], &ev[k]);
      mmm_solver_keep_best (best, &ev[k]);
      if (mmm_solver_accepts (sp->solver, &ev[k]))
        {
          *out = ev[k];
          return true;
        }
    }
  bool tried[sizeof x / sizeof x[0]] = { false };
  for (;;)
    {
      int pick = -1;
      double pick_dist = INFINITY;
      for (int k = 0; k + 1 < n; k++)
        {
          if (tried[k] || !mmm_solver_sign_change (&ev[k], &ev[k + 1]))
            continue;
          double dist = guess < x[k] ? x[k] - guess : (guess > x[k + 1] ? guess - x[k + 1] : 0);
          if (dist < pick_dist)
            {
              pick = k;
              pick_dist = dist;
            }
        }
      if (pick < 0)
        return false;
      tried[pick] = true;
      MmmSolverEval root;
      if (mmm_solver_brent (sp, &ev[pick], &ev[pick + 1], &root))
        {
          if (!root.backwards)
            {
              *out = root;
              return true;
            }
          mmm_solver_keep_best (best, &root);
        }
    }
}

/* Secant from the warm start; gives up (false) when it stalls or leaves the
 * bracket. *last_slope receives the last secant slope of h. */
static bool
mmm_solver_secant (MmmSolverPoint *sp, const MmmSolveGuess *guess, MmmSolverEval *e0,
                   MmmSolverEval *best, MmmSolverEval *out, double *last_slope)
{
  const MmmSolver *solver = sp->solver;
  double slope = -1.0; /* h' = g' - 1 with g' = 0: the plain fixed-point step */
  if (guess != NULL && guess->have_slope && guess->slope < -0.05 && guess->slope > -20)
    slope = guess->slope;
  MmmSolverEval prev = *e0, cur;
  double x = prev.ay - prev.h / slope;
  int stalls = 0;
  while (sp->evaluations < solver->max_iterations)
    {
      mmm_solver_point_eval (sp, x, &cur);
      mmm_solver_keep_best (best, &cur);
      if (fabs (cur.h) <= solver->tolerance_mps2)
        {
          *out = cur;
          return !cur.backwards;
        }
      double dx = cur.ay - prev.ay, dh = cur.h - prev.h;
      if (dx == 0 || dh == 0)
        return false;
      slope = dh / dx;
      *last_slope = slope;
      double next = cur.ay - cur.h / slope;
      if (!isfinite (next) || fabs (next) > 2 * solver->ay_bound_mps2)
        return false;
      stalls = fabs (cur.h) > 0.5 * fabs (prev.h) ? stalls + 1 : 0;
      if (stalls >= 4)
        return false;
      prev = cur;
      x = next;
    }
  return false;
}

/* The seed tool's relaxed fixed-point iteration. */
static bool
mmm_solver_relaxed (MmmSolverPoint *sp, MmmSolverEval *e0, MmmSolverEval *best, MmmSolverEval *out)
{
  const MmmSolver *solver = sp->solver;
  MmmSolverEval cur = *e0;
  while (sp->evaluations < solver->max_iterations)
    {
      double x = cur.ay + solver->relaxation * cur.h;
      if (!isfinite (x))
        return false;
      mmm_solver_point_eval (sp, x, &cur);
      mmm_solver_keep_best (best, &cur);
      if (fabs (cur.h) <= solver->tolerance_mps2)
        {
          *out = cur;
          return !cur.backwards;
        }
    }
  return false;
}

static void
mmm_solver_fill_point (const MmmSolverPoint *sp, double delta_deg, double beta_deg,
                       const MmmSolverEval *ev, bool converged, unsigned extra_flags,
                       MmmPoint *point)
{
  const MmmSolver *solver = sp->solver;
  const MmmVehicleModel *model = solver->model;
  memset (point, 0, sizeof *point);
  point->delta_deg = delta_deg;
  point->beta_deg = beta_deg;
  point->ay_mps2 = ev->ay;
  point->ay_g = ev->ay / MMM_GRAVITY_MPS2;
  point->ay_residual_mps2 = ev->h;
  point->n_nm = ev->n;
  point->cn = ev->n / (model->mass_kg * MMM_GRAVITY_MPS2 * model->wheelbase_m);
  point->yaw_rate_radps = ev->r;
  point->roll_rad = ev->state.roll_rad;
  point->converged = converged;
  point->iterations = sp->evaluations;
  point->n_wheels = model->n_wheels;
  unsigned flags = extra_flags;
  if (!converged)
    flags |= MMM_POINT_NOT_CONVERGED;
  if (ev->state.rollover)
    flags |= MMM_POINT_ROLLOVER;
  if (ev->backwards)
    flags |= MMM_POINT_WHEEL_BACKWARDS;
  if (ev->no_drive)
    flags |= MMM_POINT_NO_DRIVE;
  if (ev->out_of_range)
    flags |= MMM_POINT_TYRE_OUT_OF_RANGE;
  for (int i = 0; i < model->n_wheels; i++)
    {
      MmmWheelResult *w = &point->wheels[i];
      w->fz_n = ev->state.fz_n[i];
      w->sa_deg = ev->alpha_rad[i] / MMM_DEG;
      w->ia_deg = ev->state.gamma_v_rad[i] / MMM_DEG;
      w->fx_n = ev->forces[i].fx_n;
      w->fy_n = ev->forces[i].fy_n;
      w->mz_nm = ev->forces[i].mz_nm;
      w->kappa = ev->kappa[i];
      w->delta_deg = sp->steer.delta_rad[i] / MMM_DEG;
      w->lifted = ev->state.lifted[i];
      w->out_of_range = ev->forces[i].out_of_range;
      if (w->lifted)
        flags |= MMM_POINT_WHEEL_LIFTED;
    }
  point->flags = flags;
}

void
mmm_solver_solve (const MmmSolver *solver, double delta_deg, double beta_deg,
                  const MmmSolveGuess *guess, MmmPoint *point, MmmSolveGuess *next)
{
  MmmSolverPoint sp;
  mmm_solver_point_init (&sp, solver, delta_deg, beta_deg);
  double x0 = guess != NULL && isfinite (guess->ay_mps2) ? guess->ay_mps2 : 0.0;

  MmmSolverEval e0, best, root;
  mmm_solver_point_eval (&sp, x0, &e0);
  best = e0;
  bool found = mmm_solver_accepts (solver, &e0);
  unsigned extra = 0;
  double slope = NAN;
  if (found)
    root = e0;
  else if (solver->options.root_finder == MMM_ROOT_FINDER_RELAXED)
    found = mmm_solver_relaxed (&sp, &e0, &best, &root);
  else
    found = mmm_solver_secant (&sp, guess, &e0, &best, &root, &slope);

  if (!found && !solver->options.no_bracketing)
    {
      found = mmm_solver_bracket (&sp, x0, &best, &root);
      if (found)
        extra |= MMM_POINT_BRACKETED;
    }
  mmm_solver_fill_point (&sp, delta_deg, beta_deg, found ? &root : &best, found, extra, point);
  if (next != NULL)
    {
      next->ay_mps2 = point->ay_mps2;
      next->slope = slope;
      next->have_slope = found && isfinite (slope);
    }
}

void
mmm_solver_evaluate (const MmmSolver *solver, double delta_deg, double beta_deg, double ay_mps2,
                     MmmPoint *point, MmmVehicleState *state)
{
  MmmSolverPoint sp;
  mmm_solver_point_init (&sp, solver, delta_deg, beta_deg);
  MmmSolverEval ev;
  mmm_solver_point_eval (&sp, ay_mps2, &ev);
  mmm_solver_fill_point (&sp, delta_deg, beta_deg, &ev, mmm_solver_accepts (solver, &ev), 0, point);
  if (state != NULL)
    *state = ev.state;
}
