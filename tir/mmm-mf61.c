/* Steady-state Magic Formula 6.1: forces and moments of a tyre from its .tir
 * coefficients.
 *
 * Equation numbers are from Pacejka, "Tyre and Vehicle Dynamics" (3rd ed.),
 * appendix 4 ("4.E25"), and from Besselink, Schmeitz and Pacejka, "An improved
 * Magic Formula/Swift tyre model that can handle inflation pressure changes"
 * (2010), appendix ("A58"). Where MFeval 4.3 (tuned against TNO MF-Tyre 6.1.2.1)
 * departs from the book, MFeval is followed and the comment says "MFeval:";
 * ../shared/tir/MF61-NOTES.md lists those places.
 *
 * Not modelled: turn slip (phit must be 0: MFeval useMode ..1), the alpha* /
 * gamma* = tan/sin forms (useMode .1., as TNO), transients, and the radii,
 * contact patch and relaxation lengths (not needed for forces). */
#include "mmm-mf61.h"

#include <math.h>
#include <string.h>

#include "mmm-mf61-math.h"

/* MFeval: one epsilon, 1e-6, guards every division (its documentation says 1e-4)
 * and always takes the sign of the quantity it protects, with sign(0) = +1. */
#define MMM_MF61_EPS 1e-6

/* sign() with 0 taken as +1, for the epsilons (MFeval's signX(signX == 0) = 1).
 * copysign() is branch-free; it differs only for -0, where every use is
 * multiplied by a zero anyway. */
static MMM_MF61_INLINE double
mmm_mf61_sign1 (double x)
{
  return copysign (1.0, x);
}

/* MMM_MF61_EPS * sign1(x), exactly */
static MMM_MF61_INLINE double
mmm_mf61_eps (double x)
{
  return copysign (MMM_MF61_EPS, x);
}

/* MATLAB's sign(): -1, 0 or +1. MFeval uses it unguarded in alpha_eq (A54/A55),
 * Dr (4.E47) and Ex (4.E14). Written with comparisons, not branches: the slip
 * signs are random from one call to the next in a diagram sweep. */
static MMM_MF61_INLINE double
mmm_mf61_sign0 (double x)
{
  return (double)((x > 0) - (x < 0));
}

/* The argument of the Magic Formula's outer atan: Bx - E (Bx - atan(Bx)).
 * Many fits have no curvature factor (E = 0 at every load): one atan less. */
static MMM_MF61_INLINE double
mmm_mf61_curve_arg (double b, double e, double x)
{
  double bx = b * x;
  if (e == 0)
    return bx;
  return bx - e * (bx - mmm_mf61_atan (bx));
}

/* sin(C atan(w)) and cos(C atan(w)), the Magic Formula's outer shape. Shape
 * factors of exactly 1 or 2 are common in fits (RCX1, RCY1, PKY4 = 2) and have
 * algebraic forms that need neither atan nor sin; mmm_mf61_prepare() records
 * which ones are (MMM_MF61_SHAPE_*), so the test is an integer compare that
 * never mispredicts. Beyond |w| = 1e150 (w^2 overflows) and for NaN the general
 * form takes over. Most other shape factors (PCX1, PCY1, QCZ1 of 1.1-1.7) are
 * below 2 in magnitude, so |C atan w| < pi and sin/cos only fold about pi/2
 * (MMM_MF61_SHAPE_FOLD) instead of a full argument reduction. */
static MMM_MF61_INLINE double
mmm_mf61_sin_c_atan (const MmmMf61Tyre *tyre, int which, double c, double w)
{
  int kind = tyre->shape_kind[which];
  if ((kind == MMM_MF61_SHAPE_ONE || kind == MMM_MF61_SHAPE_TWO) && fabs (w) < 1e150)
    return kind == MMM_MF61_SHAPE_ONE ? w / sqrt (1 + w * w) : 2 * w / (1 + w * w);
  if (kind == MMM_MF61_SHAPE_FOLD)
    return mmm_mf61_sin_pi (c * mmm_mf61_atan (w));
  return mmm_mf61_sin (c * mmm_mf61_atan (w));
}

static MMM_MF61_INLINE double
mmm_mf61_cos_c_atan (const MmmMf61Tyre *tyre, int which, double c, double w)
{
  int kind = tyre->shape_kind[which];
  if ((kind == MMM_MF61_SHAPE_ONE || kind == MMM_MF61_SHAPE_TWO) && fabs (w) < 1e150)
    return kind == MMM_MF61_SHAPE_ONE ? 1 / sqrt (1 + w * w) : (1 - w * w) / (1 + w * w);
  if (kind == MMM_MF61_SHAPE_FOLD)
    return mmm_mf61_cos_pi (c * mmm_mf61_atan (w));
  return mmm_mf61_cos (c * mmm_mf61_atan (w));
}

/* The combined-slip weight cos(C atan(B x - E (B x - atan(B x)))) of 4.E51 and
 * 4.E59, with B = b0 / sqrt(q) (4.E54, 4.E62). Without curvature (E = 0) and
 * for C = 1 or 2 it is algebraic in w^2 = (b0 x)^2 / q: sqrt(q / (q + (b0 x)^2))
 * or (q - (b0 x)^2) / (q + (b0 x)^2), one division where B and w take two and
 * a square root more. */
static MMM_MF61_INLINE double
mmm_mf61_weight (const MmmMf61Tyre *tyre, int which, double c, double b0, double q, double e,
                 double x)
{
  int kind = tyre->shape_kind[which];
  double u = b0 * x;
  double u2 = u * u;
  if (e == 0 && (kind == MMM_MF61_SHAPE_ONE || kind == MMM_MF61_SHAPE_TWO) && u2 < 1e300
      && q < 1e300)
    return kind == MMM_MF61_SHAPE_ONE ? sqrt (q / (q + u2)) : (q - u2) / (q + u2);
  double w = mmm_mf61_curve_arg (b0 / sqrt (q), e, x);
  return mmm_mf61_cos_c_atan (tyre, which, c, w);
}

static unsigned char
mmm_mf61_shape_kind (double c)
{
  if (c == 1)
    return MMM_MF61_SHAPE_ONE;
  if (c == 2)
    return MMM_MF61_SHAPE_TWO;
  return fabs (c) < 2 && c != 0 ? MMM_MF61_SHAPE_FOLD : MMM_MF61_SHAPE_GENERAL;
}

void
mmm_mf61_prepare (MmmMf61Tyre *tyre, const MmmTirParams *params)
{
  memset (tyre, 0, sizeof *tyre);
  tyre->params = *params;
  const MmmTirParams *p = &tyre->params;

  tyre->fz0_scaled_n = p->FNOMIN * p->LFZO;
  tyre->inv_fz0_scaled = tyre->fz0_scaled_n > 0 ? 1.0 / tyre->fz0_scaled_n : 0.0;
  tyre->fnomin_n = p->FNOMIN;
  tyre->inv_fnomin = p->FNOMIN > 0 ? 1.0 / p->FNOMIN : 0.0;
  tyre->r0_m = p->UNLOADED_RADIUS;
  tyre->nompres_pa = p->NOMPRES;
  tyre->inv_nompres = p->NOMPRES > 0 ? 1.0 / p->NOMPRES : 0.0;
  tyre->default_pressure_pa = p->INFLPRES > 0 ? p->INFLPRES : p->NOMPRES;
  tyre->inv_longvl = p->LONGVL > 0 ? 1.0 / p->LONGVL : 0.0;

  /* 4.E7 with MFeval's LMUV = 0: no decay of friction with slip speed, so the
   * star factors are the file's. 4.E8 with A_mu = 1 (MFeval/TNO; the book
   * suggests 10): LMU' = LMU*, kept in the book's form so a change of A_mu
   * stays a one-line edit. */
  const double a_mu = 1.0;
  tyre->lmux_star = p->LMUX;
  tyre->lmuy_star = p->LMUY;
  tyre->lmux_prime = a_mu * tyre->lmux_star / (1 + (a_mu - 1) * tyre->lmux_star);
  tyre->lmuy_prime = a_mu * tyre->lmuy_star / (1 + (a_mu - 1) * tyre->lmuy_star);

  tyre->cx = p->PCX1 * p->LCX;
  tyre->cy = p->PCY1 * p->LCY;
  tyre->shape_kind[MMM_MF61_C_CX] = mmm_mf61_shape_kind (tyre->cx);
  tyre->shape_kind[MMM_MF61_C_CY] = mmm_mf61_shape_kind (tyre->cy);
  tyre->shape_kind[MMM_MF61_C_RCX1] = mmm_mf61_shape_kind (p->RCX1);
  tyre->shape_kind[MMM_MF61_C_RCY1] = mmm_mf61_shape_kind (p->RCY1);
  tyre->shape_kind[MMM_MF61_C_QCZ1] = mmm_mf61_shape_kind (p->QCZ1);
  tyre->shape_kind[MMM_MF61_C_PKY4] = mmm_mf61_shape_kind (p->PKY4);
  tyre->shape_kind[MMM_MF61_C_RVY5] = mmm_mf61_shape_kind (p->RVY5);
  /* Bt and Br divide by LMUY*; a zero friction scale would make them infinite
   * (and the force zero anyway), so treat 1/0 as 0 rather than poison Mz. */
  double inv_lmuy_star = tyre->lmuy_star != 0 ? 1.0 / tyre->lmuy_star : 0.0;
  tyre->bt_scale = p->LKY * inv_lmuy_star;
  tyre->br_scale = p->QBZ9 * p->LKY * inv_lmuy_star;
  /* The pressure factor of My for the default pressure, which most calls use */
  tyre->my_pressure_default = mmm_mf61_pow (tyre->default_pressure_pa * tyre->inv_nompres, p->QSY8);
}

/* The operating point as the equations see it, after options and limits. */
typedef struct
{
  double fz;      /* load for the forces: clamped to FZMAX with limits on */
  double fz_mz;   /* load in Dt and Dr: at least FZMIN with limits on (MFeval Fz_lowLimit) */
  double fz_u;    /* load as given (MFeval uFz): My uses it even with limits on */
  double kappa;   /* slip for the forces: low-speed reduced and clamped with limits on */
  double kappa_u; /* slip as given: My's low-speed blend uses it */
  double alpha;
  double gamma;
  double p; /* inflation pressure, Pa */
  double vx;
  double smooth; /* low-speed reduction of the shifts (1 = none) */
  bool limits;
  double dfz; /* 4.E2a */
  double dpi; /* 4.E2b */
} MmmMf61Point;

/* The parts of 4.E22-E30 that depend on load and pressure but not on camber,
 * computed once for the two lateral evaluations (real camber and zero camber). */
typedef struct
{
  double kya_scale;  /* PKY1 Fz0' (1 + PPY1 dpi) LKY */
  double kya_num;    /* Fz/Fz0'; 4.E25's atan argument is kya_num / (kya_den (PKY2 + PKY5 g^2)) */
  double kya_den;    /* 1 + PPY2 dpi */
  double kyg0;       /* 4.E30 */
  double shy0;       /* (PHY1 + PHY2 dfz) LHY */
  double svy0;       /* Fz (PVY1 + PVY2 dfz) LVY LMUY' */
  double svyg_per_g; /* 4.E28 divided by gamma */
  double muy0;       /* 4.E23 without the camber factor */
  double ey0;        /* (PEY1 + PEY2 dfz) LEY */
} MmmMf61LateralLoad;

/* Pure lateral slip at one camber, up to the Magic Formula's arguments: the
 * curve itself (4.E19) is evaluated in mmm_mf61_eval_core, beside the others. */
typedef struct
{
  double muy, kya, shy, svy, by;
  double alphay, dy, ey; /* 4.E20, 4.E22, 4.E24 */
} MmmMf61Lateral;

static MMM_MF61_INLINE void
mmm_mf61_lateral_load (const MmmMf61Tyre *tyre, const MmmMf61Point *pt, MmmMf61LateralLoad *l)
{
  const MmmTirParams *p = &tyre->params;
  double fz = pt->fz, dfz = pt->dfz, dpi = pt->dpi;
  l->kya_scale = p->PKY1 * tyre->fz0_scaled_n * (1 + p->PPY1 * dpi) * p->LKY;
  l->kya_num = fz * tyre->inv_fz0_scaled;
  l->kya_den = 1 + p->PPY2 * dpi;
  /* 4.E30, MFeval: (1 + PPY5 dpi) */
  l->kyg0 = fz * (p->PKY6 + p->PKY7 * dfz) * (1 + p->PPY5 * dpi) * p->LKYC;
  l->shy0 = (p->PHY1 + p->PHY2 * dfz) * p->LHY;
  l->svy0 = fz * (p->PVY1 + p->PVY2 * dfz) * p->LVY * tyre->lmuy_prime;
  l->svyg_per_g = fz * (p->PVY3 + p->PVY4 * dfz) * p->LKYC * tyre->lmuy_prime;
  l->muy0 = (p->PDY1 + p->PDY2 * dfz) * (1 + p->PPY3 * dpi + p->PPY4 * dpi * dpi) * tyre->lmuy_star;
  l->ey0 = (p->PEY1 + p->PEY2 * dfz) * p->LEY;
}

/* sin(PKY4 atan(n / d)) in 4.E25: the load dependence of the cornering
 * stiffness. For PKY4 = 1 or 2 the algebraic forms take the fraction as it is,
 * one division instead of two (n / sqrt(n^2 + d^2) and 2 n d / (n^2 + d^2)). */
static MMM_MF61_INLINE double
mmm_mf61_kya_shape (const MmmMf61Tyre *tyre, const MmmMf61LateralLoad *l, double g2)
{
  const MmmTirParams *p = &tyre->params;
  double n = l->kya_num;
  double d = l->kya_den * (p->PKY2 + p->PKY5 * g2);
  double q = n * n + d * d;
  int kind = tyre->shape_kind[MMM_MF61_C_PKY4];
  if ((kind == MMM_MF61_SHAPE_ONE || kind == MMM_MF61_SHAPE_TWO) && q > 1e-300 && q < 1e300)
    return kind == MMM_MF61_SHAPE_ONE ? copysign (n, d) / sqrt (q) : 2 * n * d / q;
  return mmm_mf61_sin_c_atan (tyre, MMM_MF61_C_PKY4, p->PKY4, n / d);
}

/* Pure lateral force Fy0 (4.E20-E29) at camber gamma, all but the curve of
 * 4.E19. MFeval: gamma* = gamma and alpha* = alpha (TNO does not use sin and
 * tan). zero_camber (a constant at each call) drops the camber terms for Mz's
 * Fy0(gamma = 0): the result is the same to the bit, without the division of
 * 4.E27's camber shift. */
static MMM_MF61_INLINE void
mmm_mf61_lateral (const MmmMf61Tyre *tyre, const MmmMf61Point *pt, const MmmMf61LateralLoad *l,
                  bool zero_camber, double gamma, double kya_shape, MmmMf61Lateral *r)
{
  const MmmTirParams *p = &tyre->params;
  double kya, shy, svy, muy, ey_camber;
  if (zero_camber)
    {
      kya = l->kya_scale * kya_shape;
      shy = l->shy0;
      svy = l->svy0;
      muy = l->muy0;
      ey_camber = p->PEY3;
    }
  else
    {
      double g2 = gamma * gamma;
      kya = l->kya_scale * (1 - p->PKY3 * fabs (gamma)) * kya_shape;         /* 4.E25 */
      double svyg = l->svyg_per_g * gamma;                                   /* 4.E28 */
      shy = l->shy0 + (l->kyg0 * gamma - svyg) / (kya + mmm_mf61_eps (kya)); /* 4.E27 */
      svy = l->svy0 + svyg;                                                  /* 4.E29 */
      muy = l->muy0 * (1 - p->PDY3 * g2);                                    /* 4.E23 */
      ey_camber = p->PEY3 + p->PEY4 * gamma;
    }
  shy *= pt->smooth;
  svy *= pt->smooth;

  double alphay = pt->alpha + shy; /* 4.E20 */
  double dy = muy * pt->fz;        /* 4.E22 */
  /* 4.E24, MFeval: sign(alpha_y) with sign(0) = +1 */
  double ey_base = zero_camber ? 1.0 : 1 + p->PEY5 * gamma * gamma;
  double ey = l->ey0 * (ey_base - ey_camber * mmm_mf61_sign1 (alphay));
  if (pt->limits && ey > 1)
    ey = 1;
  /* 4.E26: epsilon with the sign of Dy keeps By finite (and 0) when Dy is 0 */
  r->by = kya / (tyre->cy * dy + mmm_mf61_eps (dy));
  r->muy = muy;
  r->kya = kya;
  r->shy = shy;
  r->svy = svy;
  r->alphay = alphay;
  r->dy = dy;
  r->ey = ey;
}

/* Applies the options and, with limits on, MFeval's useMode 1xx input handling:
 * the low-speed reductions below VXLOW, then saturation to the file's ranges.
 * Returns the range flags of the input as given (after mirroring, so in the
 * tyre's own frame, where the file's ranges apply). */
static MMM_MF61_INLINE unsigned
mmm_mf61_point_init (const MmmMf61Tyre *tyre, const MmmMf61Input *in, bool limits, bool mirror,
                     MmmMf61Point *pt)
{
  const MmmTirParams *p = &tyre->params;
  double fz = in->fz_n, kappa = in->kappa, vx = in->vx_mps;
  double alpha = mirror ? -in->alpha_rad : in->alpha_rad;
  double gamma = mirror ? -in->gamma_rad : in->gamma_rad;
  double pres = in->pressure_pa > 0 ? in->pressure_pa : tyre->default_pressure_pa;

  unsigned flags = 0;
  if (fz > 0 && (fz < p->FZMIN || fz > p->FZMAX))
    flags |= MMM_MF61_OUT_OF_RANGE_FZ;
  if (kappa < p->KPUMIN || kappa > p->KPUMAX)
    flags |= MMM_MF61_OUT_OF_RANGE_KAPPA;
  if (alpha < p->ALPMIN || alpha > p->ALPMAX)
    flags |= MMM_MF61_OUT_OF_RANGE_ALPHA;
  if (gamma < p->CAMMIN || gamma > p->CAMMAX)
    flags |= MMM_MF61_OUT_OF_RANGE_GAMMA;
  if (pres < p->PRESMIN || pres > p->PRESMAX)
    flags |= MMM_MF61_OUT_OF_RANGE_PRESSURE;
  if (in->phit_per_m != 0)
    flags |= MMM_MF61_TURN_SLIP_IGNORED;

  pt->fz_u = fz;
  pt->kappa_u = kappa;
  pt->vx = vx;
  pt->smooth = 1.0;
  pt->limits = limits;
  double fz_mz = fz;
  if (limits)
    {
      double vxlow = p->VXLOW;
      if (vxlow > 0 && fabs (vx) <= vxlow)
        {
          /* MFeval low-speed mode: shifts fade out with a cosine, kappa linearly */
          pt->smooth = 1 - 0.5 * (1 + cos (M_PI * vx / vxlow));
          kappa *= fabs (vx / vxlow);
        }
      if (vxlow > 0 && fabs (vx) < vxlow)
        {
          /* MFeval: alpha fades linearly when |Vx| + |Vsy| < VXLOW */
          double speed = fabs (vx) + fabs (tan (alpha) * vx);
          if (speed < vxlow)
            alpha *= speed / vxlow;
        }
      alpha = fmin (fmax (alpha, p->ALPMIN), p->ALPMAX);
      gamma = fmin (fmax (gamma, p->CAMMIN), p->CAMMAX);
      fz = fmin (fz, p->FZMAX);
      fz_mz = fmax (fz, p->FZMIN);
      pres = fmin (fmax (pres, p->PRESMIN), p->PRESMAX);
      kappa = fmin (fmax (kappa, p->KPUMIN), p->KPUMAX);
    }
  pt->fz = fz;
  pt->fz_mz = fz_mz;
  pt->kappa = kappa;
  pt->alpha = alpha;
  pt->gamma = gamma;
  pt->p = pres;
  pt->dfz = (fz - tyre->fz0_scaled_n) * tyre->inv_fz0_scaled; /* 4.E2a */
  pt->dpi = (pres - tyre->nompres_pa) * tyre->inv_nompres;    /* 4.E2b */
  return flags;
}

/* Overturning moment Mx: the TNO equation manual's form of 4.E69, which adds
 * QSX12-14. MFeval switches to the draft paper's eq. 49 when both QSX1-11 and
 * QSX12-14 are non-zero; expanded, eq. 49 is this same expression, so one form
 * serves both cases. */
static MMM_MF61_INLINE double
mmm_mf61_mx (const MmmMf61Tyre *tyre, const MmmMf61Point *pt, double fy)
{
  const MmmTirParams *p = &tyre->params;
  double fz = pt->fz, gamma = pt->gamma;
  /* MFeval: below FZMIN the load is reduced as Fz (Fz/FZMIN)^2, in every mode */
  if (fz < p->FZMIN)
    fz = fz * (fz / p->FZMIN) * (fz / p->FZMIN);
  double fzn = fz * tyre->inv_fnomin, fyn = fy * tyre->inv_fnomin;
  double r0 = tyre->r0_m;
  double shape = p->QSX1 * p->LVMX - p->QSX2 * gamma * (1 + p->PPMX1 * pt->dpi) + p->QSX3 * fyn;
  if (p->QSX4 != 0)
    shape += p->QSX4 * mmm_mf61_cos (p->QSX5 * mmm_mf61_atan ((p->QSX6 * fzn) * (p->QSX6 * fzn)))
             * mmm_mf61_sin (p->QSX7 * gamma + p->QSX8 * mmm_mf61_atan (p->QSX9 * fyn));
  if (p->QSX10 != 0)
    shape += p->QSX10 * mmm_mf61_atan (p->QSX11 * fzn) * gamma;
  return r0 * fz * p->LMX * shape
         + r0 * p->LMX
               * (fy * (p->QSX13 + p->QSX14 * fabs (gamma)) - fz * p->QSX12 * gamma * fabs (gamma));
}

/* Rolling resistance moment My: paper A48 (MFeval: the book's 4.E70 has the
 * wrong sign for ISO and Fz where Fz0 belongs), with MFeval's empirical
 * low-load and low-speed handling. */
static MMM_MF61_INLINE double
mmm_mf61_my_load (const MmmMf61Tyre *tyre, const MmmMf61Point *pt)
{
  const MmmTirParams *p = &tyre->params;
  double fz = pt->fz_u;
  if (fz < p->FZMIN)
    fz = fz * (fz / p->FZMIN); /* MFeval: low-load reduction */
  return fz;
}

/* (Fz/Fz0)^QSY7 (p/p0)^QSY8 of A48, apart so that its exp and log run beside
 * the slip curves; the pressure factor is precomputed for the default
 * pressure. */
static MMM_MF61_INLINE double
mmm_mf61_my_powers (const MmmMf61Tyre *tyre, const MmmMf61Point *pt)
{
  const MmmTirParams *p = &tyre->params;
  double fzn = mmm_mf61_my_load (tyre, pt) * tyre->inv_fnomin;
  double pressure_factor = pt->p == tyre->default_pressure_pa
                               ? tyre->my_pressure_default
                               : mmm_mf61_pow (pt->p * tyre->inv_nompres, p->QSY8);
  return (p->QSY7 != 0 ? mmm_mf61_pow (fzn, p->QSY7) : 1.0) * pressure_factor;
}

static MMM_MF61_INLINE double
mmm_mf61_my (const MmmMf61Tyre *tyre, const MmmMf61Point *pt, double fx, double powers)
{
  const MmmTirParams *p = &tyre->params;
  double vx = pt->vx;
  if (vx == 0)
    return 0; /* MFeval: zero speed, zero moment */
  double fzn = mmm_mf61_my_load (tyre, pt) * tyre->inv_fnomin;
  double vn = vx * tyre->inv_longvl;
  double vn2 = vn * vn;
  double g2 = pt->gamma * pt->gamma;
  double my = -tyre->r0_m * tyre->fnomin_n * p->LMY
              * (p->QSY1 + p->QSY2 * fx * tyre->inv_fnomin + p->QSY3 * fabs (vn)
                 + p->QSY4 * vn2 * vn2 + (p->QSY5 + p->QSY6 * fzn) * g2)
              * powers;
  if (vx < 0)
    my = -my;
  /* MFeval: near kappa = -1 (wheel spinning backwards relative to the road) My
   * is blended through zero with sin(), and flips sign beyond. */
  double high = p->VXLOW / fabs (vx) - 1;
  double low = -1 - p->VXLOW - high;
  double kappa = pt->kappa_u;
  if (kappa >= low && kappa <= high)
    my *= sin (M_PI_2 * (kappa + 1) / (high + 1));
  else if (kappa < low)
    my = -my;
  return my;
}

/* Everything at once; want_mx = false skips the overturning moment, which the
 * vehicle model does not need. One function for both entry points, so their
 * shared outputs are bit-identical. */
static void
mmm_mf61_eval_core (const MmmMf61Tyre *tyre, const MmmMf61Input *input,
                    const MmmMf61Options *options, bool want_mx, MmmMf61Output *out)
{
  const MmmTirParams *p = &tyre->params;
  bool limits = options != NULL && options->use_limits;
  bool mirror = options != NULL && options->mirror;
  MmmMf61Point pt;
  unsigned flags = mmm_mf61_point_init (tyre, input, limits, mirror, &pt);

  /* MFeval sets Fz < 0 to 0 and every output is then 0; returning here also keeps
   * 0/0 out of By, Bx and the trail. NaN loads fall through and stay NaN. */
  if (pt.fz <= 0)
    {
      memset (out, 0, sizeof *out);
      out->flags = flags;
      return;
    }

  double fz = pt.fz, dfz = pt.dfz, dpi = pt.dpi;
  double alpha = pt.alpha, gamma = pt.gamma, kappa = pt.kappa, vx = pt.vx;
  double g2 = gamma * gamma;

  /* Two parts. First the arithmetic up to the arguments of the atan/sin/cos
   * chains: cheap and mostly independent. Then the chains of Fx0, Fy0,
   * Fy0(gamma = 0), the trail and the residual torque, link by link and side
   * by side. Each link (tan, atan, sin) has 40-60 cycles of latency and the
   * out-of-order window spans only a few links, so chains written one after
   * the other would run one after the other; interleaved they overlap (this
   * order took a third off the evaluation time). Keep it when editing. */

  /* Velocities: 4.E5, 2.12 (ISO: no minus sign), 4.E6 and 4.E6a. cos(alpha') is
   * Vcx / (Vc + eps) with Vc = |Vx| / |cos alpha|, written with one division;
   * MFeval: eps = 1e-6 (0.1 m/s as Pacejka suggests would move Mz by ~0.6 %).
   * Dr takes cos(alpha) itself. */
  double cos_alpha = mmm_mf61_cos (alpha);
  double abs_cos_alpha = fabs (cos_alpha);
  double cos_alpha_prime = vx * abs_cos_alpha / (fabs (vx) + MMM_MF61_EPS * abs_cos_alpha);

  /* Pure longitudinal force Fx0, 4.E10-E18 */
  double mux = (p->PDX1 + p->PDX2 * dfz) * (1 + p->PPX3 * dpi + p->PPX4 * dpi * dpi)
               * (1 - p->PDX3 * g2) * tyre->lmux_star; /* 4.E13 */
  double dx = mux * fz;                                /* 4.E12 */
  double kxk = fz * (p->PKX1 + p->PKX2 * dfz) * (p->PKX3 != 0 ? mmm_mf61_exp (p->PKX3 * dfz) : 1.0)
               * (1 + p->PPX1 * dpi + p->PPX2 * dpi * dpi) * p->LKX;                   /* 4.E15 */
  double bx = kxk / (tyre->cx * dx + mmm_mf61_eps (dx));                               /* 4.E16 */
  double shx = (p->PHX1 + p->PHX2 * dfz) * p->LHX * pt.smooth;                         /* 4.E17 */
  double svx = fz * (p->PVX1 + p->PVX2 * dfz) * p->LVX * tyre->lmux_prime * pt.smooth; /* 4.E18 */
  double kappax = kappa + shx;                                                         /* 4.E10 */
  double ex = (p->PEX1 + p->PEX2 * dfz + p->PEX3 * dfz * dfz)
              * (1 - p->PEX4 * mmm_mf61_sign0 (kappax)) * p->LEX; /* 4.E14 */
  if (limits && ex > 1)
    ex = 1;

  /* Pure lateral force Fy0, and again at zero camber for Mz (MFeval: Fy' of
   * 4.E74 is built on Fy0(gamma = 0, phit = 0)). */
  MmmMf61LateralLoad load;
  MmmMf61Lateral lat, lat0;
  mmm_mf61_lateral_load (tyre, &pt, &load);
  double shape0 = mmm_mf61_kya_shape (tyre, &load, 0.0);
  double shape = p->PKY5 == 0 || gamma == 0 ? shape0 : mmm_mf61_kya_shape (tyre, &load, g2);
  mmm_mf61_lateral (tyre, &pt, &load, false, gamma, shape, &lat);
  if (gamma == 0)
    lat0 = lat;
  else
    mmm_mf61_lateral (tyre, &pt, &load, true, 0.0, shape0, &lat0);

  /* Aligning moment: trail and residual torque (4.E31-E47), combined (4.E71-E78) */
  double inv_kya_prime = 1 / (lat.kya + mmm_mf61_eps (lat.kya));            /* 4.E39 */
  double alphar = alpha + lat.shy + lat.svy * inv_kya_prime;                /* 4.E37, 4.E38 */
  double sht = p->QHZ1 + p->QHZ2 * dfz + (p->QHZ3 + p->QHZ4 * dfz) * gamma; /* 4.E35 */
  double alphat = alpha + sht;                                              /* 4.E34 */
  /* A60: MFeval uses the paper's (1 + QDZ3 gamma + QDZ4 gamma^2), not |gamma| */
  double dt = (p->QDZ1 + p->QDZ2 * dfz) * (1 - p->PPZ1 * dpi) * (1 + p->QDZ3 * gamma + p->QDZ4 * g2)
              * pt.fz_mz * (tyre->r0_m * tyre->inv_fz0_scaled) * p->LTR;
  /* A58: the book's QBZ6 does not exist in MF6.1 files */
  double bt = (p->QBZ1 + p->QBZ2 * dfz + p->QBZ3 * dfz * dfz)
              * (1 + p->QBZ4 * gamma + p->QBZ5 * fabs (gamma)) * tyre->bt_scale;
  double ct = p->QCZ1; /* 4.E41 */
  double et_sign = p->QEZ4 + p->QEZ5 * gamma;
  double et0 = p->QEZ1 + p->QEZ2 * dfz + p->QEZ3 * dfz * dfz;
  /* 4.E47: one cos(alpha), and sign(Vx) = 0 at standstill as in MFeval */
  double dr = pt.fz_mz * tyre->r0_m
              * ((p->QDZ6 + p->QDZ7 * dfz) * p->LRES
                 + ((p->QDZ8 + p->QDZ9 * dfz) * (1 + p->PPZ2 * dpi)
                    + (p->QDZ10 + p->QDZ11 * dfz) * fabs (gamma))
                       * gamma * p->LKZC)
              * tyre->lmuy_star * mmm_mf61_sign0 (vx) * cos_alpha;
  double br = tyre->br_scale + p->QBZ10 * lat.by * tyre->cy; /* 4.E45 */
  /* A54/A55 (MFeval: the paper's atan/tan form, not 4.E77/78). Without
   * longitudinal slip alpha_eq is alpha itself (for |alpha| < 90 deg). */
  double kk = (kxk * inv_kya_prime) * kappa;
  kk *= kk;
  bool t_eq = kk != 0 || fabs (alphat) >= M_PI_2;
  bool r_eq = kk != 0 || fabs (alphar) >= M_PI_2;

  /* The chains, first links: the tangents for alpha_eq, Et's atan (4.E44 with
   * 2/pi; ports that write pi/2 here are wrong) and the inner atans of the
   * three pure-slip curves (4.E9, 4.E19). */
  double tt = t_eq ? mmm_mf61_tan (alphat) : 0.0;
  double tr = r_eq ? mmm_mf61_tan (alphar) : 0.0;
  double et = et0 * (et_sign != 0 ? 1 + et_sign * M_2_PI * mmm_mf61_atan (bt * ct * alphat) : 1.0);
  if (limits && et > 1)
    et = 1;
  double wx = mmm_mf61_curve_arg (bx, ex, kappax);
  double wy = mmm_mf61_curve_arg (lat.by, lat.ey, lat.alphay);
  double wy0 = gamma == 0 ? wy : mmm_mf61_curve_arg (lat0.by, lat0.ey, lat0.alphay);

  /* Second links: alpha_eq and the outer sines: Fx0 (4.E9), Fy0 (4.E19) */
  double alphat_eq = t_eq ? mmm_mf61_atan (sqrt (tt * tt + kk)) * mmm_mf61_sign0 (alphat) : alphat;
  double alphar_eq = r_eq ? mmm_mf61_atan (sqrt (tr * tr + kk)) * mmm_mf61_sign0 (alphar) : alphar;
  double fx0 = dx * mmm_mf61_sin_c_atan (tyre, MMM_MF61_C_CX, tyre->cx, wx) + svx;
  if (vx < 0)
    fx0 = -fx0; /* MFeval: driving backwards */
  double fy0 = lat.dy * mmm_mf61_sin_c_atan (tyre, MMM_MF61_C_CY, tyre->cy, wy) + lat.svy;
  double fy0_zero_camber
      = gamma == 0 ? fy0
                   : lat0.dy * mmm_mf61_sin_c_atan (tyre, MMM_MF61_C_CY, tyre->cy, wy0) + lat0.svy;

  /* Third links: the trail's inner atan (4.E43) and the residual torque
   * (4.E75 with Cr = 1, no turn slip: cos(atan(x)) = 1/sqrt(1 + x^2)) */
  double wt = mmm_mf61_curve_arg (bt, et, alphat_eq);
  double br_a = br * alphar_eq;
  double mzr = dr / sqrt (1 + br_a * br_a);

  /* Combined Fx, 4.E50-E57 */
  double exa = p->REX1 + p->REX2 * dfz; /* 4.E56 */
  if (limits && exa > 1)
    exa = 1;
  double shxa = p->RHX1; /* 4.E57 */
  /* 4.E54, cos(atan(x)) = 1/sqrt(1 + x^2) */
  double bxa0 = (p->RBX1 + p->RBX3 * g2) * p->LXAL;
  double bxa_q = 1 + (p->RBX2 * kappa) * (p->RBX2 * kappa);
  double gxa = mmm_mf61_weight (tyre, MMM_MF61_C_RCX1, p->RCX1, bxa0, bxa_q, exa, alpha + shxa);
  if (shxa != 0)
    gxa /= mmm_mf61_weight (tyre, MMM_MF61_C_RCX1, p->RCX1, bxa0, bxa_q, exa, shxa); /* 4.E52 */

  /* Combined Fy, 4.E58-E67. At kappa = 0, Gyk is exactly 1 and SVyk exactly 0. */
  double gyk = 1.0, svyk = 0.0;
  if (kappa != 0)
    {
      double shyk = p->RHY1 + p->RHY2 * dfz; /* 4.E65 */
      double eyk = p->REY1 + p->REY2 * dfz;  /* 4.E64 */
      if (limits && eyk > 1)
        eyk = 1;
      double byk_arg = p->RBY2 * (alpha - p->RBY3);
      double byk0 = (p->RBY1 + p->RBY4 * g2) * p->LYKA; /* 4.E62 */
      double byk_q = 1 + byk_arg * byk_arg;
      gyk = mmm_mf61_weight (tyre, MMM_MF61_C_RCY1, p->RCY1, byk0, byk_q, eyk, kappa + shyk);
      if (shyk != 0)
        gyk /= mmm_mf61_weight (tyre, MMM_MF61_C_RCY1, p->RCY1, byk0, byk_q, eyk, shyk); /* 4.E60 */
      double dvyk_factor = p->RVY1 + p->RVY2 * dfz + p->RVY3 * gamma;
      if (dvyk_factor != 0)
        {
          double dvyk = lat.muy * fz * dvyk_factor
                        / sqrt (1 + (p->RVY4 * alpha) * (p->RVY4 * alpha)); /* 4.E67 */
          svyk = dvyk * mmm_mf61_sin_c_atan (tyre, MMM_MF61_C_RVY5, p->RVY5, p->RVY6 * kappa)
                 * p->LVYKA * pt.smooth; /* 4.E66 */
        }
    }
  double my_powers = mmm_mf61_my_powers (tyre, &pt);

  /* Last link: the trail, 4.E73 (the weights and My's powers above run beside
   * the trail's inner atan). MFeval: times LFZO, as TNO's dteval does */
  double t = dt * mmm_mf61_cos_c_atan (tyre, MMM_MF61_C_QCZ1, ct, wt) * cos_alpha_prime * p->LFZO;

  double fx = gxa * fx0;        /* 4.E50 */
  double fy = gyk * fy0 + svyk; /* 4.E58 */
  /* A56: MFeval uses Fz0, not Fz0' */
  double s = tyre->r0_m
             * (p->SSZ1 + p->SSZ2 * fy * tyre->inv_fnomin + (p->SSZ3 + p->SSZ4 * dfz) * gamma)
             * p->LS;
  /* 4.E74. MFeval: Gyk with the real camber, "to match TNO" */
  double fy_prime = gyk * fy0_zero_camber;
  t *= pt.smooth;
  mzr *= pt.smooth;
  double mz = -t * fy_prime + mzr + s * fx; /* 4.E71, 4.E72 */

  double my = mmm_mf61_my (tyre, &pt, fx, my_powers);
  double mx = want_mx ? mmm_mf61_mx (tyre, &pt, fy) : 0.0;

  double side = mirror ? -1.0 : 1.0;
  out->flags = flags;
  out->fx_n = fx;
  out->fy_n = side * fy;
  out->mx_nm = side * mx;
  out->my_nm = my;
  out->mz_nm = side * mz;
  out->trail_m = t;
  out->mzr_nm = side * mzr;
  out->mu_x = mux;
  /* MFeval: with limit checks a negative mu_y is reported positive (Fy is not affected) */
  out->mu_y = limits ? fabs (lat.muy) : lat.muy;
  out->kya_n_per_rad = lat.kya;
  out->kxk_n = kxk;
}

void
mmm_mf61_eval (const MmmMf61Tyre *tyre, const MmmMf61Input *input, const MmmMf61Options *options,
               MmmMf61Output *output)
{
  mmm_mf61_eval_core (tyre, input, options, true, output);
}

void
mmm_mf61_eval_forces (const MmmMf61Tyre *tyre, const MmmMf61Input *input,
                      const MmmMf61Options *options, MmmMf61Forces *forces)
{
  MmmMf61Output out;
  mmm_mf61_eval_core (tyre, input, options, false, &out);
  forces->fx_n = out.fx_n;
  forces->fy_n = out.fy_n;
  forces->mz_nm = out.mz_nm;
  forces->my_nm = out.my_nm;
  forces->flags = out.flags;
}
