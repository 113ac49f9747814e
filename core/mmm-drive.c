/* Drive, MODEL.md §8. */
#include "mmm-drive.h"

#include <math.h>

/* Slip range searched for a driven wheel: beyond it the wheel spins or locks. */
#define MMM_DRIVE_KAPPA_MIN -0.95
#define MMM_DRIVE_KAPPA_MAX 1.5
#define MMM_DRIVE_SLIP_ITERATIONS 60
#define MMM_DRIVE_BALANCE_ITERATIONS 30
/* Golden-section steps for a tyre's peak Fx when the demand may exceed it. */
#define MMM_DRIVE_PEAK_ITERATIONS 40

/* One driven wheel at fixed load, slip angle, camber and speed. */
typedef struct
{
  const MmmTyreAdapter *tyre;
  double fz, alpha, gamma, vcx;
} MmmDriveWheel;

static double
mmm_drive_wheel_fx (const MmmDriveWheel *w, double kappa, MmmTyreForces *f)
{
  mmm_tyre_adapter_eval_slip (w->tyre, w->fz, kappa, w->alpha, w->gamma, w->vcx, f);
  return f->fx_n;
}

/* The largest dir·Fx on [a, b] (golden section; Fx is unimodal there). */
static double
mmm_drive_wheel_peak (const MmmDriveWheel *w, double dir, double a, double b, double *kappa_peak)
{
  const double r = 0.5 * (sqrt (5.0) - 1);
  MmmTyreForces f;
  double c = b - r * (b - a), d = a + r * (b - a);
  double fc = dir * mmm_drive_wheel_fx (w, c, &f), fd = dir * mmm_drive_wheel_fx (w, d, &f);
  for (int it = 0; it < MMM_DRIVE_PEAK_ITERATIONS; it++)
    {
      if (fc > fd)
        {
          b = d, d = c, fd = fc;
          c = b - r * (b - a);
          fc = dir * mmm_drive_wheel_fx (w, c, &f);
        }
      else
        {
          a = c, c = d, fc = fd;
          d = a + r * (b - a);
          fd = dir * mmm_drive_wheel_fx (w, d, &f);
        }
    }
  *kappa_peak = fc > fd ? c : d;
  return fmax (fc, fd);
}

/* Slip κ at which the tyre's Fx is target (N) within tol, on the stable
 * branch (between the braking and driving peaks), starting from k0 on it with
 * a slope estimate *slope (N per unit slip; updated to the last secant slope
 * for the next call). False when the tyre cannot deliver target; *f holds the
 * forces at the returned (or last) slip. */
static bool
mmm_drive_wheel_slip (const MmmDriveWheel *w, double target, double tol, double k0, double *slope,
                      double *kappa, MmmTyreForces *f)
{
  double c = *slope;
  if (w->tyre->kind == MMM_TYRE_MODEL_LINEAR)
    {
      /* Fx = C_κ κ exactly, no friction limit */
      *kappa = c > 0 ? target / c : 0;
      mmm_drive_wheel_fx (w, *kappa, f);
      return c > 0 || target == 0;
    }
  double ga = mmm_drive_wheel_fx (w, k0, f) - target, ka = k0;
  *kappa = k0;
  if (fabs (ga) <= tol)
    return true;
  /* Secant from k0 while Fx rises with κ and the error shrinks: a few
   * evaluations in the linear and transition range, where nearly every
   * point lies. Anything else falls back to the bracketing below. */
  double k = k0, g = ga;
  for (int it = 0; it < 8 && c > 0; it++)
    {
      double step = -g / c;
      step = fmin (fmax (step, -0.05), 0.05);
      double kn = fmin (fmax (k + step, MMM_DRIVE_KAPPA_MIN), MMM_DRIVE_KAPPA_MAX);
      if (kn == k)
        break;
      double gn = mmm_drive_wheel_fx (w, kn, f) - target;
      *kappa = kn;
      double cn = (gn - g) / (kn - k);
      if (fabs (gn) <= tol && cn > 0)
        {
          *slope = cn;
          return true;
        }
      if (!(cn > 0) || !(fabs (gn) < fabs (g)))
        break;
      k = kn, g = gn, c = cn;
      *slope = c;
    }
  if (k != k0)
    {
      /* restart the bracketing from the last good secant point */
      ka = k0 = k;
      ga = mmm_drive_wheel_fx (w, ka, f) - target;
      *kappa = ka;
    }
  c = *slope;
  /* March in the direction that raises dir·Fx, steps doubling from the
   * linear estimate, until the sign changes or the tyre passes its peak. */
  double dir = ga < 0 ? 1.0 : -1.0;
  double step = c > 0 ? fabs (ga) / c : 0.01;
  step = fmin (fmax (step, 1e-7), 0.05);
  double kprev = ka, kb = ka, gb = ga;
  for (;;)
    {
      kb = fmin (fmax (ka + dir * step, MMM_DRIVE_KAPPA_MIN), MMM_DRIVE_KAPPA_MAX);
      gb = mmm_drive_wheel_fx (w, kb, f) - target;
      *kappa = kb;
      if (fabs (gb) <= tol)
        return true;
      if ((gb > 0) != (ga > 0))
        break;
      if (dir * (gb - ga) <= 0)
        {
          /* dir·Fx fell: its peak lies in [kprev, kb]. Short of the target
           * even there, the tyre cannot deliver it. */
          double kp, peak = mmm_drive_wheel_peak (w, dir, fmin (kprev, kb), fmax (kprev, kb), &kp);
          if (peak < dir * target)
            return false;
          ka = kprev;
          ga = mmm_drive_wheel_fx (w, ka, f) - target;
          kb = kp;
          gb = mmm_drive_wheel_fx (w, kb, f) - target;
          *kappa = kb;
          if ((gb > 0) == (ga > 0))
            return false;
          break;
        }
      if (kb == MMM_DRIVE_KAPPA_MIN || kb == MMM_DRIVE_KAPPA_MAX)
        return false;
      kprev = ka;
      ka = kb;
      ga = gb;
      step *= 2;
    }
  /* Illinois (regula falsi that halves the stale end's weight). */
  for (int it = 0; it < MMM_DRIVE_SLIP_ITERATIONS; it++)
    {
      double kc = (ka * gb - kb * ga) / (gb - ga);
      if (!(kc > fmin (ka, kb) && kc < fmax (ka, kb)))
        kc = 0.5 * (ka + kb);
      double gc = mmm_drive_wheel_fx (w, kc, f) - target;
      *kappa = kc;
      if (fabs (gc) <= tol || fabs (kb - ka) <= 1e-15)
        return true;
      if ((gc > 0) != (gb > 0))
        {
          ka = kb;
          ga = gb;
        }
      else
        ga *= 0.5;
      kb = kc;
      gb = gc;
    }
  return true; /* closest slip found: the balance's own check decides */
}

double
mmm_drive_body_fx (const MmmVehicleModel *model, const MmmVehicleSteer *steer,
                   const MmmTyreForces forces[MMM_MAX_WHEELS])
{
  double sum = 0;
  for (int i = 0; i < model->n_wheels; i++)
    sum += forces[i].fx_n * steer->cos_delta[i] - forces[i].fy_n * steer->sin_delta[i];
  return sum;
}

MmmDriveStatus
mmm_drive_forces (const MmmVehicleModel *model, const MmmVehicleSteer *steer,
                  const MmmVehicleState *state, const double alpha_rad[MMM_MAX_WHEELS],
                  const double vcx_mps[MMM_MAX_WHEELS], double required_n,
                  MmmTyreForces forces[MMM_MAX_WHEELS], double kappa[MMM_MAX_WHEELS])
{
  const double tol = MMM_DRIVE_TOLERANCE * model->mass_kg * MMM_GRAVITY_MPS2;
  MmmDriveWheel dw[MMM_MAX_WHEELS];
  double slope[MMM_MAX_WHEELS];
  double fixed = 0, cos_sum = 0; /* Σ F_x,i of the free wheels; Σ cos δ_i of the driven */
  int n_driven = 0;
  /* A driven wheel without load delivers nothing: the speed cannot be held.
   * Every wheel then rolls free, for a complete state to report. */
  bool unloaded = false;
  for (int i = 0; i < model->n_wheels; i++)
    if (model->wheels[i].driven && !(state->fz_n[i] > 0))
      unloaded = true;
  for (int i = 0; i < model->n_wheels; i++)
    {
      const MmmWheel *wheel = &model->wheels[i];
      dw[i] = (MmmDriveWheel){ &wheel->tyre, state->fz_n[i], alpha_rad[i], state->gamma_v_rad[i],
                               vcx_mps[i] };
      kappa[i] = 0;
      mmm_drive_wheel_fx (&dw[i], 0.0, &forces[i]);
      if (!wheel->driven || unloaded)
        {
          forces[i].fx_n
              += mmm_tyre_adapter_rolling_resistance (&wheel->tyre, dw[i].fz, &forces[i]);
          fixed += forces[i].fx_n * steer->cos_delta[i] - forces[i].fy_n * steer->sin_delta[i];
          continue;
        }
      n_driven++;
      cos_sum += steer->cos_delta[i];
      slope[i] = mmm_tyre_adapter_slip_stiffness (&wheel->tyre, dw[i].fz, dw[i].alpha, dw[i].gamma,
                                                  dw[i].vcx);
    }
  if (unloaded)
    return MMM_DRIVE_UNLOADED;
  if (n_driven == 0)
    return MMM_DRIVE_OK;

  /* The driven wheels' share T of tyre Fx, each the same (open differential).
   * Their Fy and rolling resistance move a little with κ: iterate on T with
   * the balance's slope Σ cos δ_i (the coupling through Fy sin δ_i is weak:
   * δ_i of a driven rear wheel is its toe). */
  double driven_other = 0;
  for (int i = 0; i < model->n_wheels; i++)
    if (model->wheels[i].driven)
      {
        double rr
            = mmm_tyre_adapter_rolling_resistance (&model->wheels[i].tyre, dw[i].fz, &forces[i]);
        driven_other += rr * steer->cos_delta[i] - forces[i].fy_n * steer->sin_delta[i];
      }
  double target = (required_n - fixed - driven_other) / cos_sum;
  const double wheel_tol = 0.25 * tol / n_driven;
  MmmDriveStatus status = MMM_DRIVE_OK;
  for (int it = 0; it < MMM_DRIVE_BALANCE_ITERATIONS; it++)
    {
      double sum = fixed;
      for (int i = 0; i < model->n_wheels; i++)
        {
          if (!model->wheels[i].driven)
            continue;
          MmmTyreForces *f = &forces[i];
          if (!mmm_drive_wheel_slip (&dw[i], target, wheel_tol, kappa[i], &slope[i], &kappa[i], f))
            status = MMM_DRIVE_GRIP_LIMIT;
          f->fx_n += mmm_tyre_adapter_rolling_resistance (&model->wheels[i].tyre, dw[i].fz, f);
          sum += f->fx_n * steer->cos_delta[i] - f->fy_n * steer->sin_delta[i];
        }
      if (status != MMM_DRIVE_OK)
        return status;
      double residual = sum - required_n;
      if (fabs (residual) <= tol)
        return MMM_DRIVE_OK;
      target -= residual / cos_sum;
    }
  return MMM_DRIVE_NO_BALANCE;
}
