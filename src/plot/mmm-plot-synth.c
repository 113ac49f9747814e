/* Synthetic MMD data: a saturating bicycle model. */
#include "mmm-plot-synth.h"

#include <math.h>
#include <stdlib.h>

#define MMM_PLOT_SYNTH_MASS 1000.0
#define MMM_PLOT_SYNTH_G 9.80665
#define MMM_PLOT_SYNTH_A 1.2 /* CG to front axle, m */
#define MMM_PLOT_SYNTH_B 1.4 /* CG to rear axle, m */

void
mmm_plot_synth_eval (double delta_deg, double beta_deg, double speed_mps, double rear_grip,
                     double *ay_g, double *n_nm)
{
  double a = MMM_PLOT_SYNTH_A, b = MMM_PLOT_SYNTH_B, l = a + b;
  double w = MMM_PLOT_SYNTH_MASS * MMM_PLOT_SYNTH_G;
  double sat_f = 5.0, sat_r = 4.0; /* slip angle scale of each axle, deg */
  double alpha_f = delta_deg - beta_deg, alpha_r = -beta_deg;
  double muf = 1.45 * w * b / l, mur = 1.45 * rear_grip * w * a / l;
  double yf = muf * tanh (alpha_f / sat_f);
  double yr = mur * tanh (alpha_r / sat_r);
  *ay_g = (yf + yr) / w;
  /* Yaw damping, linearised about the slip angles: the yaw rate r = Ay/V of the turn changes
   * the front slip by −a r/V and the rear by +b r/V; the axles' local cornering stiffness
   * (N/rad) fades as they saturate, so the car's stability fades towards the limit. */
  double v = speed_mps > 1.0 ? speed_mps : 1.0;
  double r_over_v = *ay_g * MMM_PLOT_SYNTH_G / (v * v);
  double cf = muf / (sat_f * M_PI / 180.0) / pow (cosh (alpha_f / sat_f), 2.0);
  double cr = mur / (sat_r * M_PI / 180.0) / pow (cosh (alpha_r / sat_r), 2.0);
  *n_nm = a * yf - b * yr - (a * a * cf + b * b * cr) * r_over_v;
}

void
mmm_plot_synth_clear (MmmPlotSynth *s)
{
  free (s->nodes);
  free (s->delta_deg);
  free (s->beta_deg);
  free (s->steady);
  *s = (MmmPlotSynth){ 0 };
}

/* β of N = 0 at steer delta by bisection in [−20°, 20°] (N falls with β here). */
static bool
mmm_plot_synth_steady_beta (double delta, double speed, double rear_grip, double *beta)
{
  double lo = -20.0, hi = 20.0, ay, n_lo, n_hi, n_mid;
  mmm_plot_synth_eval (delta, lo, speed, rear_grip, &ay, &n_lo);
  mmm_plot_synth_eval (delta, hi, speed, rear_grip, &ay, &n_hi);
  if (n_lo * n_hi > 0.0)
    return false;
  for (int i = 0; i < 80; i++)
    {
      double mid = 0.5 * (lo + hi);
      mmm_plot_synth_eval (delta, mid, speed, rear_grip, &ay, &n_mid);
      if ((n_mid > 0.0) == (n_lo > 0.0))
        lo = mid, n_lo = n_mid;
      else
        hi = mid;
    }
  *beta = 0.5 * (lo + hi);
  return true;
}

bool
mmm_plot_synth_init (MmmPlotSynth *s, int n_delta, int n_beta, double speed_mps, double rear_grip)
{
  *s = (MmmPlotSynth){ 0 };
  if (n_delta < 1 || n_beta < 1)
    return false;
  int n_steady = 81;
  s->nodes = malloc ((size_t)n_delta * n_beta * sizeof *s->nodes);
  s->delta_deg = malloc ((size_t)n_delta * sizeof *s->delta_deg);
  s->beta_deg = malloc ((size_t)n_beta * sizeof *s->beta_deg);
  s->steady = malloc ((size_t)n_steady * sizeof *s->steady);
  if (!s->nodes || !s->delta_deg || !s->beta_deg || !s->steady)
    {
      mmm_plot_synth_clear (s);
      return false;
    }
  double cn_per_nm
      = 1.0 / (MMM_PLOT_SYNTH_MASS * MMM_PLOT_SYNTH_G * (MMM_PLOT_SYNTH_A + MMM_PLOT_SYNTH_B));
  for (int j = 0; j < n_delta; j++)
    s->delta_deg[j] = n_delta > 1 ? -10.0 + 20.0 * j / (n_delta - 1) : 0.0;
  for (int k = 0; k < n_beta; k++)
    s->beta_deg[k] = n_beta > 1 ? -8.0 + 16.0 * k / (n_beta - 1) : 0.0;

  MmmPlotRun *run = &s->run;
  *run = (MmmPlotRun){
    .name = "synthetic",
    .setup_name = "Synthetic saloon",
    .date = "2024-05-01",
    .speed_mps = speed_mps,
    .n_delta = n_delta,
    .n_beta = n_beta,
    .delta_deg = s->delta_deg,
    .beta_deg = s->beta_deg,
    .nodes = s->nodes,
    .cn_per_nm = cn_per_nm,
    .steady = s->steady,
  };
  int best_ay = -1, best_n = -1, worst_n = -1;
  for (int j = 0; j < n_delta; j++)
    for (int k = 0; k < n_beta; k++)
      {
        long i = (long)j * n_beta + k;
        MmmPlotNode *node = &s->nodes[i];
        double d = s->delta_deg[j], b = s->beta_deg[k];
        node->delta_deg = d;
        node->beta_deg = b;
        mmm_plot_synth_eval (d, b, speed_mps, rear_grip, &node->ay_g, &node->n_nm);
        node->cn = node->n_nm * cn_per_nm;
        node->status = MMM_PLOT_NODE_VALID;
        /* A corner that "fails to converge" (no numbers), a strip with a lifted wheel, and one
         * rollover: every status appears, at grid positions independent of the resolution. */
        if (d - b > 16.5)
          {
            node->status = MMM_PLOT_NODE_NOT_CONVERGED;
            node->ay_g = node->n_nm = node->cn = NAN;
          }
        else if (d < -9.0 && b > 7.5)
          node->status = MMM_PLOT_NODE_WHEEL_LIFTED;
        else if (n_delta > 4 && n_beta > 4 && j == n_delta / 4 && k == n_beta / 5)
          node->status = MMM_PLOT_NODE_ROLLOVER;
        if (node->status != MMM_PLOT_NODE_VALID)
          continue;
        if (best_ay < 0 || node->ay_g > s->nodes[best_ay].ay_g)
          best_ay = (int)i;
        if (best_n < 0 || node->n_nm > s->nodes[best_n].n_nm)
          best_n = (int)i;
        if (worst_n < 0 || node->n_nm < s->nodes[worst_n].n_nm)
          worst_n = (int)i;
      }

  /* The steady-state line from straight running outwards, δ in 0.25° steps. */
  int n = 0, best_ss = -1;
  for (int i = 0; i < n_steady; i++)
    {
      double d = -10.0 + 20.0 * i / (n_steady - 1), beta, ay, nn, ay2, nn2;
      if (!mmm_plot_synth_steady_beta (d, speed_mps, rear_grip, &beta))
        continue;
      mmm_plot_synth_eval (d, beta, speed_mps, rear_grip, &ay, &nn);
      /* SI = ∂C_N/∂(Ay/g) at constant δ, by a central difference in β. */
      double h = 0.05;
      mmm_plot_synth_eval (d, beta + h, speed_mps, rear_grip, &ay2, &nn2);
      double ay1, nn1;
      mmm_plot_synth_eval (d, beta - h, speed_mps, rear_grip, &ay1, &nn1);
      s->steady[n] = (MmmPlotSteadyPoint){ d, beta, ay, (nn2 - nn1) * cn_per_nm / (ay2 - ay1) };
      if (best_ss < 0 || ay > s->steady[best_ss].ay_g)
        best_ss = n;
      n++;
    }
  run->n_steady = n;

  run->markers[MMM_PLOT_KPI_ORIGIN] = (MmmPlotMarker){ true, 0.0, 0.0, NULL };
  if (best_ay >= 0)
    {
      run->markers[MMM_PLOT_KPI_LIMIT]
          = (MmmPlotMarker){ true, s->nodes[best_ay].ay_g, s->nodes[best_ay].n_nm, NULL };
      run->markers[MMM_PLOT_KPI_MAX_N]
          = (MmmPlotMarker){ true, s->nodes[best_n].ay_g, s->nodes[best_n].n_nm, NULL };
      run->markers[MMM_PLOT_KPI_MIN_N]
          = (MmmPlotMarker){ true, s->nodes[worst_n].ay_g, s->nodes[worst_n].n_nm, NULL };
    }
  if (best_ss >= 0)
    run->markers[MMM_PLOT_KPI_MAX_STEADY]
        = (MmmPlotMarker){ true, s->steady[best_ss].ay_g, 0.0, NULL };
  return true;
}
