/* The vehicle-to-tyre adapter, MODEL.md §7. */
#include "mmm-tyre-adapter.h"

#include <math.h>
#include <string.h>

MmmStatus
mmm_tyre_adapter_init (MmmTyreAdapter *adapter, const MmmTyreSpec *spec, bool wheel_left, int share,
                       bool use_limits, const char *field, MmmError *error)
{
  memset (adapter, 0, sizeof *adapter);
  adapter->kind = spec->model;
  adapter->wheel_left = wheel_left;
  if (share < 1)
    share = 1;

  if (spec->model == MMM_TYRE_MODEL_LINEAR)
    {
      if (!(spec->cornering_stiffness_n_per_rad > 0))
        return mmm_error_set (error, MMM_ERROR_RANGE, NULL, 0, 0, field,
                              "the linear tyre's cornering stiffness must be positive");
      adapter->c_alpha_n_per_rad = spec->cornering_stiffness_n_per_rad / share;
      adapter->c_gamma_n_per_rad = spec->camber_stiffness_n_per_rad / share;
      adapter->c_kappa_n = spec->slip_stiffness_n / share;
      adapter->c_rr = spec->rolling_resistance_coefficient;
      /* No friction limit: bound the force by the stiffness at 90° of slip. */
      adapter->mu_estimate = 0.0;
      return MMM_OK;
    }
  if (spec->model != MMM_TYRE_MODEL_MF61)
    return mmm_error_set (error, MMM_ERROR_UNSUPPORTED, NULL, 0, 0, field, "unknown tyre model");

  const MmmTirParams *p = &spec->tir;
  if (!(p->FNOMIN > 0))
    return mmm_error_set (error, MMM_ERROR_RANGE, NULL, 0, 0, field,
                          "the tyre has no nominal load (FNOMIN); was its .tir file read?");
  if (!(spec->friction_scale >= 0))
    return mmm_error_set (error, MMM_ERROR_RANGE, NULL, 0, 0, field,
                          "the friction scale must not be negative");

  /* The rig-to-track scale acts on the file's own friction scales, so every
   * place MF6.1 uses LMU* (peak, SVy, Bt, Br, Dr) sees it consistently. */
  MmmTirParams scaled = *p;
  scaled.LMUX *= spec->friction_scale;
  scaled.LMUY *= spec->friction_scale;
  mmm_mf61_prepare (&adapter->mf61, &scaled);

  bool mirror;
  switch (spec->mirror)
    {
    case MMM_TYRE_MIRROR_ON: mirror = true; break;
    case MMM_TYRE_MIRROR_OFF: mirror = false; break;
    case MMM_TYRE_MIRROR_AUTO:
    default: mirror = wheel_left != (p->tyre_side == MMM_TYRE_SIDE_LEFT); break;
    }
  adapter->options.mirror = mirror;
  adapter->options.use_limits = use_limits;
  adapter->pressure_pa = spec->pressure_pa;

  /* Peak friction grows at light load (PDY2 < 0): allow for it generously. */
  double mu_y = (fabs (p->PDY1) + fabs (p->PDY2)) * fabs (scaled.LMUY);
  double mu_x = (fabs (p->PDX1) + fabs (p->PDX2)) * fabs (scaled.LMUX);
  adapter->mu_estimate = fmax (mu_x, mu_y);
  return MMM_OK;
}

double
mmm_tyre_adapter_inclination (const MmmTyreAdapter *adapter, double gamma_v_rad)
{
  /* Negative camber on a left wheel leans its top to the right: ISO γ > 0. */
  return adapter->wheel_left ? -gamma_v_rad : gamma_v_rad;
}

void
mmm_tyre_adapter_eval (const MmmTyreAdapter *adapter, double fz_n, double alpha_v_rad,
                       double gamma_v_rad, double vcx_mps, MmmTyreForces *forces)
{
  mmm_tyre_adapter_eval_slip (adapter, fz_n, 0.0, alpha_v_rad, gamma_v_rad, vcx_mps, forces);
}

static void
mmm_tyre_adapter_input (const MmmTyreAdapter *adapter, double fz_n, double kappa,
                        double alpha_v_rad, double gamma_v_rad, double vcx_mps, MmmMf61Input *in)
{
  *in = (MmmMf61Input){
    .fz_n = fz_n,
    .kappa = kappa,
    .alpha_rad = -alpha_v_rad,
    .gamma_rad = mmm_tyre_adapter_inclination (adapter, gamma_v_rad),
    .phit_per_m = 0.0,
    .vx_mps = vcx_mps,
    .pressure_pa = adapter->pressure_pa,
  };
}

double
mmm_tyre_adapter_rolling_resistance (const MmmTyreAdapter *adapter, double fz_n,
                                     const MmmTyreForces *forces)
{
  if (!(fz_n > 0))
    return 0.0;
  if (adapter->kind == MMM_TYRE_MODEL_LINEAR)
    return -adapter->c_rr * fz_n;
  return forces->my_nm / adapter->mf61.r0_m;
}

double
mmm_tyre_adapter_slip_stiffness (const MmmTyreAdapter *adapter, double fz_n, double alpha_v_rad,
                                 double gamma_v_rad, double vcx_mps)
{
  if (adapter->kind == MMM_TYRE_MODEL_LINEAR)
    return adapter->c_kappa_n;
  MmmMf61Input in;
  mmm_tyre_adapter_input (adapter, fz_n, 0.0, alpha_v_rad, gamma_v_rad, vcx_mps, &in);
  MmmMf61Output out;
  mmm_mf61_eval (&adapter->mf61, &in, &adapter->options, &out);
  return out.kxk_n;
}

void
mmm_tyre_adapter_eval_slip (const MmmTyreAdapter *adapter, double fz_n, double kappa,
                            double alpha_v_rad, double gamma_v_rad, double vcx_mps,
                            MmmTyreForces *forces)
{
  double gamma_iso = mmm_tyre_adapter_inclination (adapter, gamma_v_rad);
  if (adapter->kind == MMM_TYRE_MODEL_LINEAR)
    {
      forces->out_of_range = 0;
      forces->my_nm = 0;
      forces->mz_nm = 0;
      if (fz_n <= 0)
        {
          forces->fx_n = 0;
          forces->fy_n = 0;
          return;
        }
      forces->fx_n = kappa != 0 ? adapter->c_kappa_n * kappa : 0.0; /* exactly 0 free rolling */
      /* ISO-W: Fy = -C α - Cγ γ with α = -α_v */
      forces->fy_n
          = adapter->c_alpha_n_per_rad * alpha_v_rad - adapter->c_gamma_n_per_rad * gamma_iso;
      return;
    }

  MmmMf61Input in;
  mmm_tyre_adapter_input (adapter, fz_n, kappa, alpha_v_rad, gamma_v_rad, vcx_mps, &in);
  MmmMf61Forces out;
  mmm_mf61_eval_forces (&adapter->mf61, &in, &adapter->options, &out);
  forces->fx_n = out.fx_n;
  forces->fy_n = out.fy_n;
  forces->mz_nm = out.mz_nm;
  forces->my_nm = out.my_nm;
  forces->out_of_range
      = out.flags
        & (MMM_MF61_OUT_OF_RANGE_FZ | MMM_MF61_OUT_OF_RANGE_KAPPA | MMM_MF61_OUT_OF_RANGE_ALPHA
           | MMM_MF61_OUT_OF_RANGE_GAMMA | MMM_MF61_OUT_OF_RANGE_PRESSURE);
}
