/* A car's roll stiffness from what teams set: spring rates, motion ratios,
 * anti-roll bars (by rate or by geometry) and tyre vertical stiffness in
 * series, per axle (docs/setup-format.md, `roll_stiffness_from: springs`).
 *
 * Small-angle roll φ of an axle of track t moves each wheel ±(t/2)φ, so a
 * per-wheel rate k (N/m, the two wheels moving equal and opposite) gives the
 * axle a roll stiffness k t²/2 (N·m/rad):
 *   wheel rate      k_w = k_s MR_s²                      (MR_s: spring per wheel travel)
 *   springs         K_s = k_w t²/2
 *   bar by geometry k_θ = G π (d⁴ - d_i⁴) / (32 L),  k_bar = 2 k_θ / r²
 *                   (r: the arm at the link; each link moving x twists the bar 2x/r)
 *   bar             K_bar = k_bar MR_bar² t²/2            (MR_bar: link per wheel travel)
 *   tyres           K_t = k_t t²/2, in series:  1/K_φ = 1/(K_s + K_bar) + 1/K_t
 * k_t = 0 means a rigid tyre (no series term). Plain numerics, SI. */
#pragma once

#include "mmm-setup.h"

typedef struct
{
  double wheel_rate_n_per_m;        /* k_w */
  double spring_roll_nm_per_rad;    /* K_s */
  double arb_rate_n_per_m;          /* k_bar at the link (given, or from the geometry) */
  double arb_roll_nm_per_rad;       /* K_bar */
  double tyre_roll_nm_per_rad;      /* K_t, 0 when the tyre is rigid */
  double roll_stiffness_nm_per_rad; /* K_φ of the axle, in series with the tyres */
} MmmRollSpringsAxle;

/* The bar's torsional rate k_θ (N·m/rad of twist) from its geometry; 0 when
 * the diameter or length is not positive. */
double mmm_roll_springs_bar_torsion (const MmmRollSprings *springs);

/* The terms above for one axle of track track_m (> 0). */
void mmm_roll_springs_axle (const MmmRollSprings *springs, double track_m, MmmRollSpringsAxle *out);

/* With roll_stiffness_from SPRINGS: sets the car's K_φf and K_φr from its
 * springs. Otherwise (or for a sidecar) does nothing. */
void mmm_roll_springs_update (MmmSetup *setup);
