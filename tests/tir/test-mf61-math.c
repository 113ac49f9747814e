/* The MF6.1 evaluation's own atan, sin, cos and tan against libm. */
#include <float.h>
#include <stdio.h>

#include "mmm-mf61-math.h"
#include "mmm-test.h"

typedef struct
{
  const char *name;
  double worst;
  double at;
} MmmMathError;

static void
mmm_math_note (MmmMathError *e, double err, double x)
{
  if (!(err <= e->worst)) /* NaN errors are recorded too */
    {
      e->worst = err;
      e->at = x;
    }
}

int
main (void)
{
  MmmMathError atan_rel = { "atan (relative)", 0, 0 };
  MmmMathError sin_abs = { "sin (absolute)", 0, 0 };
  MmmMathError cos_abs = { "cos (absolute)", 0, 0 };
  MmmMathError tan_rel = { "tan (relative)", 0, 0 };

  /* atan over every magnitude, both signs: relative error */
  for (double m = 1e-300; m < 1e300; m *= 1.0007)
    for (int s = -1; s <= 1; s += 2)
      {
        double x = s * m;
        mmm_math_note (&atan_rel, fabs (mmm_mf61_atan (x) - atan (x)) / fabs (atan (x)), x);
      }
  /* and densely where the Magic Formula lives */
  for (double x = -60; x <= 60; x += 1.7e-5)
    if (x != 0)
      mmm_math_note (&atan_rel, fabs (mmm_mf61_atan (x) - atan (x)) / fabs (atan (x)), x);

  /* sin, cos: absolute error (the forces need absolute accuracy). tan: relative
   * error, less the part that comes from rounding the reduced argument, which
   * grows as 1/|cos x| toward the poles. */
  for (double x = -40; x <= 40; x += 1.3e-5)
    {
      mmm_math_note (&sin_abs, fabs (mmm_mf61_sin (x) - sin (x)), x);
      mmm_math_note (&cos_abs, fabs (mmm_mf61_cos (x) - cos (x)), x);
      if (fabs (cos (x)) > 1e-6 && x != 0)
        mmm_math_note (
            &tan_rel, fabs (mmm_mf61_tan (x) - tan (x)) / fabs (tan (x)) - 2.3e-16 / fabs (cos (x)),
            x);
    }
  for (double x = 40; x < 2e6; x *= 1.001)
    for (int s = -1; s <= 1; s += 2)
      {
        mmm_math_note (&sin_abs, fabs (mmm_mf61_sin (s * x) - sin (s * x)), s * x);
        mmm_math_note (&cos_abs, fabs (mmm_mf61_cos (s * x) - cos (s * x)), s * x);
      }

  MmmMathError *all[] = { &atan_rel, &sin_abs, &cos_abs, &tan_rel };
  for (size_t i = 0; i < sizeof all / sizeof all[0]; i++)
    printf ("%-16s worst %.3g at %.17g\n", all[i]->name, all[i]->worst, all[i]->at);
  /* Two units in the last place of a result near 1 (2 * 2^-52 = 4.4e-16) */
  MMM_CHECK (atan_rel.worst <= 4.5e-16);
  MMM_CHECK (sin_abs.worst <= 4.5e-16);
  MMM_CHECK (cos_abs.worst <= 4.5e-16);
  MMM_CHECK (tan_rel.worst <= 4.5e-16);

  /* exp, log, pow (My's load and pressure exponents) and the folded sin/cos
   * of shape factors |C| < 2, over the ranges the evaluation feeds them. */
  MmmMathError exp_rel = { "exp (relative)", 0, 0 };
  MmmMathError log_abs = { "log (absolute)", 0, 0 };
  MmmMathError pow_rel = { "pow (relative)", 0, 0 };
  MmmMathError sinpi_abs = { "sin_pi (abs)", 0, 0 };
  MmmMathError cospi_abs = { "cos_pi (abs)", 0, 0 };
  for (int i = -200000; i <= 200000; i++)
    {
      double x = i * 3.4e-3 + 1e-7 * (i % 7); /* -680 ... 680 */
      mmm_math_note (&exp_rel, fabs (mmm_mf61_exp (x) - exp (x)) / exp (x), x);
      double y = pow (10.0, i * 2e-5); /* 1e-4 ... 1e4 */
      mmm_math_note (&log_abs, fabs (mmm_mf61_log (y) - log (y)), y);
      double base = 0.01 + (i + 200000) * 2.5e-4;        /* 0.01 ... 100 */
      double expo = -1.5 + ((i + 200000) % 3001) * 1e-3; /* -1.5 ... 1.5 */
      double p_ref = pow (base, expo);
      mmm_math_note (&pow_rel, fabs (mmm_mf61_pow (base, expo) - p_ref) / p_ref, base);
      double a = i * (M_PI / 200000); /* -pi ... pi */
      mmm_math_note (&sinpi_abs, fabs (mmm_mf61_sin_pi (a) - sin (a)), a);
      mmm_math_note (&cospi_abs, fabs (mmm_mf61_cos_pi (a) - cos (a)), a);
    }
  MmmMathError *more[] = { &exp_rel, &log_abs, &pow_rel, &sinpi_abs, &cospi_abs };
  for (size_t i = 0; i < sizeof more / sizeof more[0]; i++)
    printf ("%-16s worst %.3g at %.17g\n", more[i]->name, more[i]->worst, more[i]->at);
  MMM_CHECK (exp_rel.worst <= 2.3e-16); /* 1 ulp */
  MMM_CHECK (log_abs.worst <= 2e-15);   /* a few ulp of |log| <= 9.2 */
  MMM_CHECK (pow_rel.worst <= 1.4e-15); /* 6 ulp */
  MMM_CHECK (sinpi_abs.worst <= 4.5e-16);
  MMM_CHECK (cospi_abs.worst <= 4.5e-16);
  MMM_CHECK (mmm_mf61_pow (0.0, 0.5) == pow (0.0, 0.5));
  MMM_CHECK (mmm_mf61_exp (-800.0) == exp (-800.0) && isinf (mmm_mf61_exp (800.0)));
  MMM_CHECK (isnan (mmm_mf61_log (-1.0)) && isnan (mmm_mf61_exp (NAN)));

  /* Special values */
  MMM_CHECK (mmm_mf61_atan (0.0) == 0.0 && !signbit (mmm_mf61_atan (0.0)));
  MMM_CHECK (mmm_mf61_atan (-0.0) == 0.0 && signbit (mmm_mf61_atan (-0.0)));
  MMM_CHECK (mmm_mf61_atan (INFINITY) == atan (INFINITY));
  MMM_CHECK (mmm_mf61_atan (-INFINITY) == atan (-INFINITY));
  MMM_CHECK (isnan (mmm_mf61_atan (NAN)));
  MMM_CHECK (mmm_mf61_atan (DBL_MAX) == atan (DBL_MAX));
  MMM_CHECK (mmm_mf61_atan (DBL_MIN) == DBL_MIN);
  MMM_CHECK (mmm_mf61_sin (0.0) == 0.0 && mmm_mf61_cos (0.0) == 1.0 && mmm_mf61_tan (0.0) == 0.0);
  MMM_CHECK (isnan (mmm_mf61_sin (NAN)) && isnan (mmm_mf61_cos (INFINITY)));
  MMM_CHECK (isnan (mmm_mf61_tan (-INFINITY)));
  MMM_CHECK (mmm_mf61_sin (1e300) == sin (1e300));
  return mmm_test_finish ();
}
