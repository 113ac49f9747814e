/* Roll stiffness from springs, bars and tyres (mmm-roll-springs.h). */
#include "mmm-roll-springs.h"

#include <math.h>

double
mmm_roll_springs_bar_torsion (const MmmRollSprings *s)
{
  if (!(s->arb_diameter_m > 0) || !(s->arb_length_m > 0))
    return 0;
  double d = s->arb_diameter_m, di = s->arb_inner_diameter_m;
  double polar = M_PI * (d * d * d * d - di * di * di * di) / 32.0; /* J, m^4 */
  return s->arb_shear_modulus_pa * polar / s->arb_length_m;
}

void
mmm_roll_springs_axle (const MmmRollSprings *s, double track_m, MmmRollSpringsAxle *out)
{
  double half_t2 = track_m * track_m / 2.0;
  out->wheel_rate_n_per_m
      = s->spring_rate_n_per_m * s->spring_motion_ratio * s->spring_motion_ratio;
  out->spring_roll_nm_per_rad = out->wheel_rate_n_per_m * half_t2;
  out->arb_rate_n_per_m = s->arb_rate_n_per_m;
  if (s->arb_diameter_m > 0 && s->arb_arm_length_m > 0)
    out->arb_rate_n_per_m
        = 2.0 * mmm_roll_springs_bar_torsion (s) / (s->arb_arm_length_m * s->arb_arm_length_m);
  out->arb_roll_nm_per_rad
      = out->arb_rate_n_per_m * s->arb_motion_ratio * s->arb_motion_ratio * half_t2;
  out->tyre_roll_nm_per_rad = s->tyre_vertical_stiffness_n_per_m * half_t2;
  double suspension = out->spring_roll_nm_per_rad + out->arb_roll_nm_per_rad;
  /* Springs in series: 1/K = 1/K_susp + 1/K_t; a rigid tyre adds nothing. */
  if (out->tyre_roll_nm_per_rad > 0 && suspension > 0)
    out->roll_stiffness_nm_per_rad = 1.0 / (1.0 / suspension + 1.0 / out->tyre_roll_nm_per_rad);
  else
    out->roll_stiffness_nm_per_rad = suspension;
}

void
mmm_roll_springs_update (MmmSetup *setup)
{
  MmmCarParams *car = &setup->car;
  if (setup->vehicle_type != MMM_VEHICLE_CAR
      || car->roll_stiffness_from != MMM_ROLL_STIFFNESS_SPRINGS)
    return;
  MmmRollSpringsAxle front, rear;
  mmm_roll_springs_axle (&car->springs_front, car->track_front_m, &front);
  mmm_roll_springs_axle (&car->springs_rear, car->track_rear_m, &rear);
  car->roll_stiffness_front_nm_per_rad = front.roll_stiffness_nm_per_rad;
  car->roll_stiffness_rear_nm_per_rad = rear.roll_stiffness_nm_per_rad;
}
