/* Steady-state Magic Formula 6.1 (Pacejka, "Tyre and Vehicle Dynamics", 3rd ed.,
 * with the equation choices of MFeval 4.3 / TNO MF-Tyre 6.1.2.1; see
 * ../shared/tir/MF61-NOTES.md).
 *
 * Axes are ISO-W (TYDEX W) as in the .tir file: x forward, y left, z up, Fz > 0.
 * Positive slip angle (contact point sliding to the left) gives Fy < 0; positive
 * inclination leans the wheel top to the right (-y).
 *
 * Steady state only, with combined slip, inflation pressure and camber, and every
 * scaling factor. Not modelled: turn slip (phit must be 0), MFeval's alpha* =
 * tan(alpha) option (TNO does not use it either), transients, and the radii,
 * deflection, contact patch and relaxation lengths.
 *
 * Pure functions over plain structs: no globals, no allocation, thread-safe. A
 * prepared MmmMf61Tyre is read-only and may be shared between threads. */
#pragma once

#include <stdbool.h>

#include "mmm-tir.h"

/* Which shape factors C have the algebraic forms sin/cos(C atan w) of C = 1, 2. */
enum
{
  MMM_MF61_C_CX, /* PCX1 LCX */
  MMM_MF61_C_CY, /* PCY1 LCY */
  MMM_MF61_C_RCX1,
  MMM_MF61_C_RCY1,
  MMM_MF61_C_QCZ1,
  MMM_MF61_C_PKY4,
  MMM_MF61_C_RVY5,
  MMM_MF61_N_SHAPES
};
/* GENERAL: any C; ONE, TWO: C = 1, 2 (algebraic forms); FOLD: 0 < |C| < 2, so that
 * |C atan w| < pi and sin/cos need no general argument reduction. */
enum
{
  MMM_MF61_SHAPE_GENERAL = 0,
  MMM_MF61_SHAPE_ONE,
  MMM_MF61_SHAPE_TWO,
  MMM_MF61_SHAPE_FOLD
};

/* A tyre ready for evaluation: the file's parameters plus load- and
 * speed-independent quantities computed once by mmm_mf61_prepare(). */
typedef struct
{
  MmmTirParams params;
  /* Derived constants (filled by mmm_mf61_prepare, read-only afterwards). */
  double fz0_scaled_n;   /* Fz0' = FNOMIN * LFZO (4.E1), N */
  double inv_fz0_scaled; /* 1 / Fz0' (0 when Fz0' <= 0, so nothing divides by zero) */
  double fnomin_n;       /* Fz0 = FNOMIN, unscaled: Mx, My and s use it (TNO, paper A48/A56) */
  double inv_fnomin;
  double r0_m;       /* UNLOADED_RADIUS */
  double nompres_pa; /* NOMPRES: dpi = (P - NOMPRES) / NOMPRES (4.E2b) */
  double inv_nompres;
  double default_pressure_pa; /* INFLPRES, or NOMPRES when INFLPRES is 0 */
  double inv_longvl;          /* 1 / LONGVL for My's speed terms (0 when LONGVL <= 0) */
  double lmux_star;           /* LMUX with LMUV = 0 speed decay applied (MFeval: LMUV = 0) */
  double lmuy_star;
  double lmux_prime; /* LMU' with A_mu = 1 (MFeval/TNO) */
  double lmuy_prime;
  double cx; /* shape factors PCX1 LCX (4.E11) and PCY1 LCY (4.E21) */
  double cy;
  double bt_scale;            /* LKY / LMUY* in Bt (paper A58) */
  double br_scale;            /* QBZ9 LKY / LMUY* in Br (4.E45) */
  double my_pressure_default; /* (P/NOMPRES)^QSY8 of My (A48) at default_pressure_pa */
  unsigned char shape_kind[MMM_MF61_N_SHAPES]; /* MMM_MF61_SHAPE_* of each shape factor */
} MmmMf61Tyre;

typedef struct
{
  double fz_n;        /* vertical load, N; <= 0 gives zero forces */
  double kappa;       /* longitudinal slip, - */
  double alpha_rad;   /* slip angle, ISO-W */
  double gamma_rad;   /* inclination, ISO-W */
  double phit_per_m;  /* turn slip 1/m; must be 0: turn slip is not modelled, a non-zero
                         value is ignored and flagged MMM_MF61_TURN_SLIP_IGNORED */
  double vx_mps;      /* longitudinal speed of the wheel centre, m/s */
  double pressure_pa; /* inflation pressure; <= 0 means the file's INFLPRES (or NOMPRES) */
} MmmMf61Input;

/* NULL options mean every field false. */
typedef struct
{
  /* Clamp as MF-Tool / MFeval useMode 1xx do (default off): alpha, gamma, kappa
   * and P saturate at the file's ranges, Fz at FZMAX (and at least FZMIN in the
   * trail and residual torque), the curvature factors E at 1, and below VXLOW
   * the low-speed mode fades slips and shifts. Off, every input is evaluated
   * as given. Either way out-of-range inputs are flagged. */
  bool use_limits;
  /* The tyre is fitted on the side opposite its TYRESIDE: alpha and gamma are
   * negated on input; Fy, Mx, Mz and Mzr on output. Range checks then apply to
   * the negated inputs, in the tyre's own frame. Kya, trail, Fx, My unchanged. */
  bool mirror;
} MmmMf61Options;

/* Bits in MmmMf61Output.flags: the input was outside the file's range (evaluated
 * as given when limits are off, clamped when they are on). Fz <= 0 is not
 * flagged: it is the wheel-lift case, with exactly zero outputs. */
enum
{
  MMM_MF61_OUT_OF_RANGE_FZ = 1u << 0,
  MMM_MF61_OUT_OF_RANGE_KAPPA = 1u << 1,
  MMM_MF61_OUT_OF_RANGE_ALPHA = 1u << 2,
  MMM_MF61_OUT_OF_RANGE_GAMMA = 1u << 3,
  MMM_MF61_OUT_OF_RANGE_PRESSURE = 1u << 4,
  /* phit was not 0: turn slip is not modelled and the input was ignored. */
  MMM_MF61_TURN_SLIP_IGNORED = 1u << 5,
};

typedef struct
{
  double fx_n, fy_n;          /* forces, N */
  double mx_nm, my_nm, mz_nm; /* moments, N m */
  double trail_m;             /* pneumatic trail t, m (combined slip, 4.E73 times LFZO) */
  double mzr_nm;              /* residual torque Mzr, N m (4.E75) */
  double mu_x, mu_y;          /* friction coefficients (4.E13, 4.E23) at the point's load,
                                 pressure and camber; mu_y made positive with limits on */
  double kya_n_per_rad;       /* cornering stiffness K_y,alpha (negative in ISO-W, as MFeval) */
  double kxk_n;               /* longitudinal slip stiffness K_x,kappa, N (4.E15) */
  unsigned flags;             /* MMM_MF61_OUT_OF_RANGE_*, MMM_MF61_TURN_SLIP_IGNORED */
} MmmMf61Output;

/* Forces and aligning moment only: what a cornering vehicle model needs. */
typedef struct
{
  double fx_n, fy_n, mz_nm;
  double my_nm; /* rolling resistance moment (for drive balance) */
  unsigned flags;
} MmmMf61Forces;

/* Copies *params into *tyre and precomputes what does not depend on the
 * operating point. params as read by mmm_tir_load_file() (FNOMIN, NOMPRES and
 * UNLOADED_RADIUS positive); tyre is then self-contained. */
void mmm_mf61_prepare (MmmMf61Tyre *tyre, const MmmTirParams *params);

/* Full steady-state evaluation, every output. Fz <= 0 gives exactly 0 in every
 * output (MFeval sets negative loads to 0), so a lifted wheel needs no special
 * case and produces no NaN. options may be NULL. output is written entirely. */
void mmm_mf61_eval (const MmmMf61Tyre *tyre, const MmmMf61Input *input,
                    const MmmMf61Options *options, MmmMf61Output *output);

/* Fx, Fy, Mz, My and flags only: bit for bit what mmm_mf61_eval gives, without
 * the overturning moment. */
void mmm_mf61_eval_forces (const MmmMf61Tyre *tyre, const MmmMf61Input *input,
                           const MmmMf61Options *options, MmmMf61Forces *forces);
