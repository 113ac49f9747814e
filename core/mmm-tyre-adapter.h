/* The vehicle-to-tyre adapter (MODEL.md §7): the one place where the vehicle's
 * signs meet the tyre's ISO-W axes.
 *
 * The vehicle model works with the vehicle-sense slip angle α_i (positive
 * pushes the car left) and the vehicle camber γ_v (negative = top toward the
 * centreline). The tyre sees α = −α_i and the ISO inclination γ = −γ_v on a
 * left wheel, +γ_v on a right wheel; an MF6.1 file fitted for the other side is
 * mirrored. Forces come back in wheel axes (x forward, y left, z up), which are
 * the vehicle's own: no flip on the way out.
 *
 * An adapter is a plain value prepared once per run; evaluation is pure and
 * thread-safe. */
#pragma once

#include <stdbool.h>

#include "mmm-error.h"
#include "mmm-mf61.h"
#include "mmm-setup.h"

typedef struct
{
  MmmTyreModelKind kind;
  bool wheel_left; /* the wheel is on the vehicle's left (y >= 0) */

  /* MF6.1 */
  MmmMf61Tyre mf61;       /* prepared from the file with LMUX, LMUY times friction_scale */
  MmmMf61Options options; /* use_limits from the simulation; mirror from side vs TYRESIDE */
  double pressure_pa;     /* <= 0: the file's INFLPRES */

  /* Linear, per wheel (a car's per-axle values already split). */
  double c_alpha_n_per_rad; /* cornering stiffness C > 0 */
  double c_gamma_n_per_rad; /* camber stiffness C_gamma */
  double c_kappa_n;         /* longitudinal slip stiffness */
  double c_rr;              /* rolling resistance coefficient */

  double mu_estimate; /* a generous bound on |F|/Fz, for the solver's bracket */
} MmmTyreAdapter;

/* Forces of one wheel in its own axes (x along the wheel heading, y left). */
typedef struct
{
  double fx_n;
  double fy_n;
  double mz_nm;
  double my_nm;          /* rolling resistance moment (MF6.1), 0 for linear */
  unsigned out_of_range; /* MMM_MF61_OUT_OF_RANGE_* bits (MF6.1 only) */
} MmmTyreForces;

/* Prepares the adapter for one wheel. share = number of wheels sharing spec's
 * linear stiffnesses (2 for a car axle, 1 for a sidecar wheel). use_limits
 * clamps MF6.1 inputs to the file's ranges. Returns MMM_ERROR_RANGE with a
 * message naming `field` for unusable values. */
MmmStatus mmm_tyre_adapter_init (MmmTyreAdapter *adapter, const MmmTyreSpec *spec, bool wheel_left,
                                 int share, bool use_limits, const char *field, MmmError *error);

/* Evaluates the tyre at vertical load fz_n (N; <= 0 gives zero forces),
 * vehicle-sense slip angle alpha_v_rad, vehicle camber gamma_v_rad and wheel
 * longitudinal speed vcx_mps, free rolling (κ = 0). */
void mmm_tyre_adapter_eval (const MmmTyreAdapter *adapter, double fz_n, double alpha_v_rad,
                            double gamma_v_rad, double vcx_mps, MmmTyreForces *forces);

/* The same at longitudinal slip kappa (-, positive drives; MF6.1 combined
 * slip lowers Fy, a linear tyre's Fy = -C α - C_γ γ does not depend on it and
 * its Fx = C_κ κ). kappa = 0 is bit for bit mmm_tyre_adapter_eval. */
void mmm_tyre_adapter_eval_slip (const MmmTyreAdapter *adapter, double fz_n, double kappa,
                                 double alpha_v_rad, double gamma_v_rad, double vcx_mps,
                                 MmmTyreForces *forces);

/* Rolling resistance (MODEL.md §8) along the wheel's x for forces evaluated
 * at load fz_n: My / R0 from MF6.1 (negative rolling forwards), -c_rr Fz for
 * the linear tyre, 0 when fz_n <= 0. N. */
double mmm_tyre_adapter_rolling_resistance (const MmmTyreAdapter *adapter, double fz_n,
                                            const MmmTyreForces *forces);

/* Longitudinal slip stiffness dFx/dκ at κ = 0 (N, > 0 for a usable tyre) at
 * this load, slip angle, camber and speed: C_κ for the linear tyre, K_x,κ
 * from MF6.1. For a driven wheel's first slip step. */
double mmm_tyre_adapter_slip_stiffness (const MmmTyreAdapter *adapter, double fz_n,
                                        double alpha_v_rad, double gamma_v_rad, double vcx_mps);

/* ISO-W inclination the tyre sees for vehicle camber gamma_v_rad on this wheel. */
double mmm_tyre_adapter_inclination (const MmmTyreAdapter *adapter, double gamma_v_rad);
