/* MF6.1 behaviour the MFeval references do not cover: scaling factors against
 * their formulas, sign conventions, the approach to zero load, mirroring, limit
 * flags and clamping, eval_forces against eval, and the bundled tyre's figures. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mmm-mf61.h"
#include "mmm-test.h"

#define DEG (M_PI / 180.0)

static int
mmm_test_load (const char *path, MmmTirParams *params)
{
  MmmError error;
  if (mmm_tir_load_file (path, params, &error) != MMM_OK)
    {
      char buf[2048];
      fprintf (stderr, "%s\n", mmm_error_format (&error, buf, sizeof buf));
      return 0;
    }
  return 1;
}

static MmmMf61Output
mmm_test_eval (const MmmMf61Tyre *tyre, double fz, double kappa, double alpha, double gamma,
               const MmmMf61Options *options)
{
  MmmMf61Input in
      = { .fz_n = fz, .kappa = kappa, .alpha_rad = alpha, .gamma_rad = gamma, .vx_mps = 15.0 };
  MmmMf61Output out;
  mmm_mf61_eval (tyre, &in, options, &out);
  return out;
}

/* Largest |Fy| / Fz over a slip-angle sweep (pure cornering, 0.01 deg steps). */
static double
mmm_test_peak_muy (const MmmMf61Tyre *tyre, double fz, double gamma)
{
  double peak = 0;
  for (double a = -20.0; a <= 20.0; a += 0.01)
    {
      MmmMf61Output o = mmm_test_eval (tyre, fz, 0, a * DEG, gamma, NULL);
      if (fabs (o.fy_n) / fz > peak)
        peak = fabs (o.fy_n) / fz;
    }
  return peak;
}

static int
mmm_test_output_finite (const MmmMf61Output *o)
{
  const double v[] = { o->fx_n,   o->fy_n, o->mx_nm, o->my_nm,         o->mz_nm, o->trail_m,
                       o->mzr_nm, o->mu_x, o->mu_y,  o->kya_n_per_rad, o->kxk_n };
  for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
    if (!isfinite (v[i]))
      return 0;
  return 1;
}

/* Every field equal bit for bit (memcmp of the whole struct would see padding). */
static int
mmm_test_output_same (const MmmMf61Output *a, const MmmMf61Output *b)
{
  const double va[] = { a->fx_n,   a->fy_n, a->mx_nm, a->my_nm,         a->mz_nm, a->trail_m,
                        a->mzr_nm, a->mu_x, a->mu_y,  a->kya_n_per_rad, a->kxk_n };
  const double vb[] = { b->fx_n,   b->fy_n, b->mx_nm, b->my_nm,         b->mz_nm, b->trail_m,
                        b->mzr_nm, b->mu_x, b->mu_y,  b->kya_n_per_rad, b->kxk_n };
  return memcmp (va, vb, sizeof va) == 0 && a->flags == b->flags;
}

static int
mmm_test_output_zero (const MmmMf61Output *o)
{
  return o->fx_n == 0 && o->fy_n == 0 && o->mx_nm == 0 && o->my_nm == 0 && o->mz_nm == 0
         && o->trail_m == 0 && o->mzr_nm == 0 && o->mu_x == 0 && o->mu_y == 0
         && o->kya_n_per_rad == 0 && o->kxk_n == 0;
}

/* LMUY, LMUX, LKY, LKX and LFZO against what the equations say they do. */
static void
mmm_test_scaling (const MmmTirParams *base)
{
  MmmMf61Tyre ref, scaled;
  mmm_mf61_prepare (&ref, base);
  const double fz = 700;

  /* LMUY = 0.7. Dy, SVy (through LMU' = LMU* with MFeval's A_mu = 1) scale by
   * 0.7 and By by 1/0.7, so Fy0 at alpha is 0.7 Fy0 of the unscaled tyre at the
   * slip angle whose shifted value alpha + SHy is 1/0.7 times larger. With the
   * book's A_mu = 10 the SVy part would scale by 0.96 instead and this fails. */
  MmmTirParams p = *base;
  p.LMUY = 0.7;
  mmm_mf61_prepare (&scaled, &p);
  double dfz = (fz - base->FNOMIN * base->LFZO) / (base->FNOMIN * base->LFZO);
  double shy = (base->PHY1 + base->PHY2 * dfz) * base->LHY;
  for (double a = -12; a <= 12; a += 1.5)
    {
      double alpha = a * DEG;
      double alpha_ref = (alpha + shy) / 0.7 - shy;
      MmmMf61Output os = mmm_test_eval (&scaled, fz, 0, alpha, 0, NULL);
      MmmMf61Output orf = mmm_test_eval (&ref, fz, 0, alpha_ref, 0, NULL);
      /* 1e-9: the 1e-6 epsilon in By (4.E26) does not scale with LMUY */
      MMM_CHECK_CLOSE (os.fy_n, 0.7 * orf.fy_n, 1e-9, 1e-9);
    }
  MmmMf61Output os = mmm_test_eval (&scaled, fz, 0, 0, 0, NULL);
  MmmMf61Output orf = mmm_test_eval (&ref, fz, 0, 0, 0, NULL);
  MMM_CHECK_CLOSE (os.mu_y, 0.7 * orf.mu_y, 1e-14, 0);
  MMM_CHECK_CLOSE (os.kya_n_per_rad, orf.kya_n_per_rad, 1e-14, 0);
  MMM_CHECK_CLOSE (mmm_test_peak_muy (&scaled, fz, 0), 0.7 * mmm_test_peak_muy (&ref, fz, 0), 2e-4,
                   0);
  /* Trail: Bt carries LKY/LMUY* (A58), so t/cos'(alpha) at alpha_t is that of the
   * unscaled tyre at alpha_t / 0.7 (kappa = 0: alpha_t,eq = alpha_t). */
  double sht = base->QHZ1 + base->QHZ2 * dfz;
  for (double a = 1; a <= 9; a += 2)
    {
      double alpha = a * DEG;
      double alpha_ref = (alpha + sht) / 0.7 - sht;
      double cp = 15.0 / (15.0 / cos (alpha) + 1e-6),
             cp_ref = 15.0 / (15.0 / cos (alpha_ref) + 1e-6);
      MmmMf61Output ts = mmm_test_eval (&scaled, fz, 0, alpha, 0, NULL);
      MmmMf61Output tr = mmm_test_eval (&ref, fz, 0, alpha_ref, 0, NULL);
      MMM_CHECK_CLOSE (ts.trail_m / cp, tr.trail_m / cp_ref, 1e-10, 1e-15);
    }

  /* LKY = 1.3: Kya scales exactly (4.E25). */
  p = *base;
  p.LKY = 1.3;
  mmm_mf61_prepare (&scaled, &p);
  os = mmm_test_eval (&scaled, fz, 0, 0.02, 0.01, NULL);
  orf = mmm_test_eval (&ref, fz, 0, 0.02, 0.01, NULL);
  MMM_CHECK_CLOSE (os.kya_n_per_rad, 1.3 * orf.kya_n_per_rad, 1e-14, 0);
  MMM_CHECK_CLOSE (os.mu_y, orf.mu_y, 1e-15, 0);

  /* LMUX = 0.8 at alpha = 0: Dx scales, Bx by 1/0.8 (PHX/PVX are 0 in the bundled
   * tyre, so no shifts); Gxa is exactly 1 at alpha = 0 with RHX1 = 0. */
  p = *base;
  p.LMUX = 0.8;
  mmm_mf61_prepare (&scaled, &p);
  for (double k = -0.2; k <= 0.2; k += 0.05)
    {
      MmmMf61Output xs = mmm_test_eval (&scaled, fz, k, 0, 0, NULL);
      MmmMf61Output xr = mmm_test_eval (&ref, fz, k / 0.8, 0, 0, NULL);
      /* 1e-9: the 1e-6 epsilon in Bx (4.E16) does not scale with LMUX */
      MMM_CHECK_CLOSE (xs.fx_n, 0.8 * xr.fx_n, 1e-9, 1e-9);
      MMM_CHECK_CLOSE (xs.mu_x, 0.8 * xr.mu_x, 1e-14, 0);
    }

  /* LKX = 1.2: Kxk scales exactly (4.E15). */
  p = *base;
  p.LKX = 1.2;
  mmm_mf61_prepare (&scaled, &p);
  MMM_CHECK_CLOSE (mmm_test_eval (&scaled, fz, 0.05, 0, 0, NULL).kxk_n,
                   1.2 * mmm_test_eval (&ref, fz, 0.05, 0, 0, NULL).kxk_n, 1e-14, 0);

  /* LFZO = 1.25: Fz0' = 1.25 FNOMIN in dfz and Kya (4.E1, 4.E23, 4.E25). */
  p = *base;
  p.LFZO = 1.25;
  mmm_mf61_prepare (&scaled, &p);
  double fz0p = 1.25 * p.FNOMIN;
  double dfzp = (fz - fz0p) / fz0p;
  double kya = p.PKY1 * fz0p * sin (p.PKY4 * atan (fz / fz0p / p.PKY2)) * p.LKY;
  double muy = (p.PDY1 + p.PDY2 * dfzp) * p.LMUY;
  os = mmm_test_eval (&scaled, fz, 0, 0.03, 0, NULL);
  MMM_CHECK_CLOSE (os.kya_n_per_rad, kya, 1e-13, 0);
  MMM_CHECK_CLOSE (os.mu_y, muy, 1e-14, 0);
}

/* ISO-W signs: alpha > 0 gives Fy < 0 and (small alpha) Mz > 0; gamma > 0 gives
 * Fy < 0 at zero slip; kappa > 0 drives; My resists rolling. */
static void
mmm_test_signs (const MmmMf61Tyre *tyre, const char *name)
{
  double fz = tyre->params.FNOMIN;
  MmmMf61Output o = mmm_test_eval (tyre, fz, 0, 0.5 * DEG, 0, NULL);
  MMM_CHECK_MSG (o.fy_n < 0, "%s: Fy(alpha = +0.5 deg) = %g", name, o.fy_n);
  MMM_CHECK_MSG (o.mz_nm > 0, "%s: Mz(alpha = +0.5 deg) = %g", name, o.mz_nm);
  MMM_CHECK_MSG (o.kya_n_per_rad < 0, "%s: Kya = %g", name, o.kya_n_per_rad);
  o = mmm_test_eval (tyre, fz, 0, 5 * DEG, 0, NULL);
  MMM_CHECK_MSG (o.fy_n < 0, "%s: Fy(alpha = +5 deg) = %g", name, o.fy_n);
  o = mmm_test_eval (tyre, fz, 0, -5 * DEG, 0, NULL);
  MMM_CHECK_MSG (o.fy_n > 0, "%s: Fy(alpha = -5 deg) = %g", name, o.fy_n);
  o = mmm_test_eval (tyre, fz, 0, 0, 3 * DEG, NULL);
  MMM_CHECK_MSG (o.fy_n < 0, "%s: Fy(gamma = +3 deg) = %g", name, o.fy_n);
  MMM_CHECK_MSG (o.fy_n < mmm_test_eval (tyre, fz, 0, 0, 0, NULL).fy_n, "%s: camber thrust", name);
  o = mmm_test_eval (tyre, fz, 0.05, 0, 0, NULL);
  MMM_CHECK_MSG (o.fx_n > 0, "%s: Fx(kappa = +0.05) = %g", name, o.fx_n);
  o = mmm_test_eval (tyre, fz, -0.05, 0, 0, NULL);
  MMM_CHECK_MSG (o.fx_n < 0, "%s: Fx(kappa = -0.05) = %g", name, o.fx_n);
  MMM_CHECK_MSG (o.my_nm < 0, "%s: My = %g", name, o.my_nm);
}

/* Zero load: exactly zero at and below, continuous toward it, never NaN. */
static void
mmm_test_zero_load (const MmmMf61Tyre *tyre)
{
  const double loads[] = { 0.0, -0.0, -1e-9, -100.0, -1e300 };
  for (size_t i = 0; i < sizeof loads / sizeof loads[0]; i++)
    for (double a = -10; a <= 10; a += 5)
      {
        MmmMf61Output o = mmm_test_eval (tyre, loads[i], 0.1, a * DEG, 2 * DEG, NULL);
        MMM_CHECK_MSG (mmm_test_output_zero (&o), "Fz = %g, alpha = %g deg: not all zero", loads[i],
                       a);
        MmmMf61Options lim = { .use_limits = true };
        o = mmm_test_eval (tyre, loads[i], 0.1, a * DEG, 2 * DEG, &lim);
        MMM_CHECK_MSG (mmm_test_output_zero (&o), "Fz = %g (limits): not all zero", loads[i]);
      }
  /* Approaching 0 every output shrinks toward 0. Not always linearly: My goes
   * as Fz^QSY7 (0.85 in the shared files), and below ~1e-6 N the epsilons of
   * 4.E16/4.E26 take over; a square-root bound covers both. */
  MmmMf61Output at100 = mmm_test_eval (tyre, 100, 0.1, 4 * DEG, 2 * DEG, NULL);
  for (double fz = 10; fz >= 1e-12; fz /= 10)
    {
      MmmMf61Output o = mmm_test_eval (tyre, fz, 0.1, 4 * DEG, 2 * DEG, NULL);
      MMM_CHECK_MSG (mmm_test_output_finite (&o), "Fz = %g: non-finite output", fz);
      double scale = 4 * sqrt (fz / 100);
      MMM_CHECK_MSG (fabs (o.fx_n) <= scale * fabs (at100.fx_n), "Fz = %g: Fx %g", fz, o.fx_n);
      MMM_CHECK_MSG (fabs (o.fy_n) <= scale * fabs (at100.fy_n), "Fz = %g: Fy %g", fz, o.fy_n);
      MMM_CHECK_MSG (fabs (o.mz_nm) <= scale * fabs (at100.mz_nm), "Fz = %g: Mz %g", fz, o.mz_nm);
      MMM_CHECK_MSG (fabs (o.mx_nm) <= scale * fabs (at100.mx_nm), "Fz = %g: Mx %g", fz, o.mx_nm);
      MMM_CHECK_MSG (fabs (o.my_nm) <= scale * fabs (at100.my_nm), "Fz = %g: My %g", fz, o.my_nm);
      MMM_CHECK_MSG (fabs (o.mzr_nm) <= scale * fabs (at100.mzr_nm), "Fz = %g: Mzr %g", fz,
                     o.mzr_nm);
      MMM_CHECK_MSG (fabs (o.kya_n_per_rad) <= scale * fabs (at100.kya_n_per_rad), "Fz = %g: Kya",
                     fz);
    }
  /* With alpha = 0 as well (0/0 candidates in By, SHy, SHf and alpha_eq). */
  MmmMf61Output o = mmm_test_eval (tyre, 1e-300, 0, 0, 0, NULL);
  MMM_CHECK (mmm_test_output_finite (&o));
  o = mmm_test_eval (tyre, 1e-300, 0.2, 0, 0, NULL);
  MMM_CHECK (mmm_test_output_finite (&o));
}

/* A tyre used on the side opposite its TYRESIDE: Fy(alpha, gamma) of the mirrored
 * tyre is -Fy(-alpha, -gamma) of the original, and so on for Mx and Mz. */
static void
mmm_test_mirror (const MmmMf61Tyre *tyre)
{
  MmmMf61Options mirror = { .mirror = true };
  for (double a = -12; a <= 12; a += 3)
    for (double g = -4; g <= 4; g += 2)
      for (double k = -0.1; k <= 0.1; k += 0.1)
        {
          MmmMf61Output m = mmm_test_eval (tyre, 800, k, a * DEG, g * DEG, &mirror);
          MmmMf61Output o = mmm_test_eval (tyre, 800, k, -a * DEG, -g * DEG, NULL);
          MMM_CHECK (m.fy_n == -o.fy_n);
          MMM_CHECK (m.mx_nm == -o.mx_nm);
          MMM_CHECK (m.mz_nm == -o.mz_nm);
          MMM_CHECK (m.mzr_nm == -o.mzr_nm);
          MMM_CHECK (m.fx_n == o.fx_n);
          MMM_CHECK (m.my_nm == o.my_nm);
          MMM_CHECK (m.trail_m == o.trail_m);
          MMM_CHECK (m.kya_n_per_rad == o.kya_n_per_rad);
        }
  /* The bundled tyre has ply steer and conicity, so mirroring is not a no-op. */
  MmmMf61Output m = mmm_test_eval (tyre, 800, 0, 0, 0, &mirror);
  MmmMf61Output o = mmm_test_eval (tyre, 800, 0, 0, 0, NULL);
  MMM_CHECK (m.fy_n == -o.fy_n && o.fy_n != 0);
}

static void
mmm_test_same_forces (const MmmMf61Output *a, const MmmMf61Output *b)
{
  MMM_CHECK (a->fx_n == b->fx_n);
  MMM_CHECK (a->fy_n == b->fy_n);
  MMM_CHECK (a->mz_nm == b->mz_nm);
  MMM_CHECK (a->mx_nm == b->mx_nm);
}

/* Limits off: out-of-range inputs are evaluated as given and flagged. Limits on:
 * clamped as MF-Tool does, still flagged. */
static void
mmm_test_limits (const MmmMf61Tyre *tyre)
{
  const MmmTirParams *p = &tyre->params;
  MmmMf61Options lim = { .use_limits = true };
  MmmMf61Input in = {
    .fz_n = 700, .kappa = 0.05, .alpha_rad = 0.08, .gamma_rad = 0.02, .vx_mps = 15, .pressure_pa = 0
  };
  MmmMf61Output a, b, c;

  /* In range: no flags, and limits make no difference at all. */
  mmm_mf61_eval (tyre, &in, NULL, &a);
  mmm_mf61_eval (tyre, &in, &lim, &b);
  MMM_CHECK (a.flags == 0 && b.flags == 0);
  MMM_CHECK (mmm_test_output_same (&a, &b));

  /* Load above FZMAX */
  MmmMf61Input hi = in;
  hi.fz_n = p->FZMAX + 700;
  MmmMf61Input at = in;
  at.fz_n = p->FZMAX;
  mmm_mf61_eval (tyre, &hi, NULL, &a);
  mmm_mf61_eval (tyre, &hi, &lim, &b);
  mmm_mf61_eval (tyre, &at, NULL, &c);
  MMM_CHECK (a.flags == MMM_MF61_OUT_OF_RANGE_FZ && b.flags == MMM_MF61_OUT_OF_RANGE_FZ);
  MMM_CHECK (c.flags == 0);
  MMM_CHECK (fabs (a.fy_n) > fabs (c.fy_n)); /* extrapolated */
  mmm_test_same_forces (&b, &c);             /* clamped */

  /* Load below FZMIN is flagged but not clamped for the forces (MFeval) */
  MmmMf61Input lo = in;
  lo.fz_n = p->FZMIN / 2;
  mmm_mf61_eval (tyre, &lo, NULL, &a);
  mmm_mf61_eval (tyre, &lo, &lim, &b);
  MMM_CHECK (a.flags == MMM_MF61_OUT_OF_RANGE_FZ && b.flags == MMM_MF61_OUT_OF_RANGE_FZ);
  MMM_CHECK (a.fy_n == b.fy_n && a.fx_n == b.fx_n);

  /* Slip angle, inclination, slip ratio, pressure: one at a time */
  struct
  {
    unsigned flag;
    double *field;
    double out_value, clamp_value;
  } cases[4];
  MmmMf61Input v = in, w = in;
  cases[0].flag = MMM_MF61_OUT_OF_RANGE_ALPHA;
  cases[0].out_value = p->ALPMAX + 0.1;
  cases[0].clamp_value = p->ALPMAX;
  cases[1].flag = MMM_MF61_OUT_OF_RANGE_GAMMA;
  cases[1].out_value = p->CAMMIN - 0.05;
  cases[1].clamp_value = p->CAMMIN;
  cases[2].flag = MMM_MF61_OUT_OF_RANGE_KAPPA;
  cases[2].out_value = p->KPUMAX + 0.2;
  cases[2].clamp_value = p->KPUMAX;
  cases[3].flag = MMM_MF61_OUT_OF_RANGE_PRESSURE;
  cases[3].out_value = p->PRESMAX + 20000;
  cases[3].clamp_value = p->PRESMAX;
  for (int i = 0; i < 4; i++)
    {
      v = in;
      w = in;
      double *fv = i == 0   ? &v.alpha_rad
                   : i == 1 ? &v.gamma_rad
                   : i == 2 ? &v.kappa
                            : &v.pressure_pa;
      double *fw = i == 0   ? &w.alpha_rad
                   : i == 1 ? &w.gamma_rad
                   : i == 2 ? &w.kappa
                            : &w.pressure_pa;
      *fv = cases[i].out_value;
      *fw = cases[i].clamp_value;
      mmm_mf61_eval (tyre, &v, NULL, &a);
      mmm_mf61_eval (tyre, &v, &lim, &b);
      mmm_mf61_eval (tyre, &w, NULL, &c);
      MMM_CHECK_MSG (a.flags == cases[i].flag && b.flags == cases[i].flag, "case %d: flags %u %u",
                     i, a.flags, b.flags);
      MMM_CHECK_MSG (c.flags == 0, "case %d: clamp value flagged", i);
      MMM_CHECK_MSG (a.fx_n != c.fx_n || a.fy_n != c.fy_n, "case %d: not extrapolated", i);
      mmm_test_same_forces (&b, &c);
      MMM_CHECK (b.my_nm == c.my_nm);
    }

  /* Mirroring: the ranges apply in the tyre's own frame */
  MmmMf61Options mirror = { .mirror = true };
  v = in;
  v.alpha_rad = -(p->ALPMAX + 0.1);
  mmm_mf61_eval (tyre, &v, &mirror, &a);
  MMM_CHECK (a.flags == MMM_MF61_OUT_OF_RANGE_ALPHA);

  /* Turn slip is ignored, and says so */
  v = in;
  v.phit_per_m = 0.11;
  mmm_mf61_eval (tyre, &v, NULL, &a);
  mmm_mf61_eval (tyre, &in, NULL, &c);
  MMM_CHECK (a.flags == MMM_MF61_TURN_SLIP_IGNORED);
  mmm_test_same_forces (&a, &c);

  /* Below VXLOW with limits on: MFeval's low-speed mode fades the forces */
  v = in;
  v.vx_mps = 0.3 * p->VXLOW;
  mmm_mf61_eval (tyre, &v, &lim, &a);
  mmm_mf61_eval (tyre, &in, &lim, &c);
  MMM_CHECK (mmm_test_output_finite (&a));
  MMM_CHECK (fabs (a.fx_n) < fabs (c.fx_n));
  v.vx_mps = 0;
  mmm_mf61_eval (tyre, &v, &lim, &a);
  MMM_CHECK (mmm_test_output_finite (&a));
  mmm_mf61_eval (tyre, &v, NULL, &a);
  MMM_CHECK (mmm_test_output_finite (&a));
  MMM_CHECK (a.my_nm == 0);
}

/* mmm_mf61_eval_forces gives bit for bit what mmm_mf61_eval gives. */
static void
mmm_test_forces_equal (const MmmMf61Tyre *tyre)
{
  unsigned state = 12345;
  MmmMf61Options options[4]
      = { { false, false }, { true, false }, { false, true }, { true, true } };
  for (int i = 0; i < 4000; i++)
    {
      double r[6];
      for (int j = 0; j < 6; j++)
        {
          state = state * 1103515245u + 12345u;
          r[j] = (state >> 8) / 16777216.0;
        }
      MmmMf61Input in = { .fz_n = -200 + 2600 * r[0],
                          .kappa = (r[1] - 0.5) * 0.8,
                          .alpha_rad = (r[2] - 0.5) * 0.8,
                          .gamma_rad = (r[3] - 0.5) * 0.2,
                          .vx_mps = i % 50 == 0 ? 0.4 : 2 + 25 * r[4],
                          .pressure_pa = i % 3 == 0 ? 0 : 50000 + 60000 * r[5] };
      const MmmMf61Options *opt = i % 5 == 4 ? NULL : &options[i % 4];
      MmmMf61Output full;
      MmmMf61Forces forces;
      mmm_mf61_eval (tyre, &in, opt, &full);
      mmm_mf61_eval_forces (tyre, &in, opt, &forces);
      MMM_CHECK (memcmp (&full.fx_n, &forces.fx_n, sizeof (double)) == 0);
      MMM_CHECK (memcmp (&full.fy_n, &forces.fy_n, sizeof (double)) == 0);
      MMM_CHECK (memcmp (&full.mz_nm, &forces.mz_nm, sizeof (double)) == 0);
      MMM_CHECK (memcmp (&full.my_nm, &forces.my_nm, sizeof (double)) == 0);
      MMM_CHECK (full.flags == forces.flags);
      MMM_CHECK (mmm_test_output_finite (&full));
    }
}

/* Defaults: NULL options are limits off, no mirror; pressure <= 0 is INFLPRES. */
static void
mmm_test_defaults (const MmmMf61Tyre *tyre)
{
  MmmMf61Options defaults = { false, false };
  MmmMf61Input in
      = { .fz_n = 900, .kappa = -0.03, .alpha_rad = 0.05, .gamma_rad = -0.01, .vx_mps = 20 };
  MmmMf61Output a, b;
  mmm_mf61_eval (tyre, &in, NULL, &a);
  mmm_mf61_eval (tyre, &in, &defaults, &b);
  MMM_CHECK (mmm_test_output_same (&a, &b));
  in.pressure_pa = tyre->params.INFLPRES;
  mmm_mf61_eval (tyre, &in, NULL, &b);
  MMM_CHECK (mmm_test_output_same (&a, &b));
  in.pressure_pa = -1;
  mmm_mf61_eval (tyre, &in, NULL, &b);
  MMM_CHECK (mmm_test_output_same (&a, &b));
  in.pressure_pa = 0.8 * tyre->params.INFLPRES;
  mmm_mf61_eval (tyre, &in, NULL, &b);
  MMM_CHECK (a.fy_n != b.fy_n);
}

/* The bundled tyre's advertised figures (data/tyres/README.md). */
static void
mmm_test_bundled_figures (const MmmMf61Tyre *tyre)
{
  double mu400 = mmm_test_peak_muy (tyre, 400, 0);
  double mu700 = mmm_test_peak_muy (tyre, 700, 0);
  double mu1000 = mmm_test_peak_muy (tyre, 1000, 0);
  double mu1500 = mmm_test_peak_muy (tyre, 1500, 0);
  printf ("bundled tyre peak mu_y: %.3f (400 N) %.3f (700 N) %.3f (1000 N) %.3f (1500 N)\n", mu400,
          mu700, mu1000, mu1500);
  MMM_CHECK_MSG (mu700 >= 1.5 && mu700 <= 1.7, "peak mu_y at 700 N = %g", mu700);
  MMM_CHECK (mu400 > mu700 && mu700 > mu1000 && mu1000 > mu1500);
  double kya = mmm_test_eval (tyre, 700, 0, 0, 0, NULL).kya_n_per_rad;
  MMM_CHECK_MSG (kya < -25000 && kya > -35000, "Kya at 700 N = %g", kya);
  double thrust = (mmm_test_eval (tyre, 700, 0, 0, 1 * DEG, NULL).fy_n
                   - mmm_test_eval (tyre, 700, 0, 0, -1 * DEG, NULL).fy_n)
                  / 2;
  MMM_CHECK_MSG (thrust < -8 && thrust > -16, "camber thrust at 700 N = %g N/deg", thrust);
}

int
main (void)
{
  const char *datadir = getenv ("MMM_DATADIR");
  char path[2048];
  snprintf (path, sizeof path, "%s/tyres/fsae-10in-slick.tir", datadir ? datadir : "data");
  MmmTirParams params;
  if (!mmm_test_load (path, &params))
    {
      MMM_CHECK_MSG (0, "cannot load the bundled tyre %s", path);
      return mmm_test_finish ();
    }
  static MmmMf61Tyre tyre;
  mmm_mf61_prepare (&tyre, &params);

  mmm_test_scaling (&params);
  mmm_test_signs (&tyre, "fsae-10in-slick");
  mmm_test_zero_load (&tyre);
  mmm_test_mirror (&tyre);
  mmm_test_limits (&tyre);
  mmm_test_forces_equal (&tyre);
  mmm_test_defaults (&tyre);
  mmm_test_bundled_figures (&tyre);

  /* The shared files, when present, for the sign conventions and the zero-load
   * and eval_forces checks on tyres with every coefficient set. */
  const char *refdir = getenv ("MMM_TIR_REFERENCE_DIR");
  static const char *stems[] = { "FSAE_Defaults", "MagicFormula61_Parameters" };
  for (size_t i = 0; refdir != NULL && i < sizeof stems / sizeof stems[0]; i++)
    {
      snprintf (path, sizeof path, "%s/%s.tir", refdir, stems[i]);
      FILE *f = fopen (path, "r");
      if (f == NULL)
        {
          printf ("note: %s absent, its checks skipped\n", path);
          continue;
        }
      fclose (f);
      static MmmMf61Tyre other;
      MmmTirParams p;
      if (!mmm_test_load (path, &p))
        {
          MMM_CHECK_MSG (0, "cannot load %s", path);
          continue;
        }
      mmm_mf61_prepare (&other, &p);
      mmm_test_signs (&other, stems[i]);
      mmm_test_zero_load (&other);
      mmm_test_forces_equal (&other);
    }
  return mmm_test_finish ();
}
