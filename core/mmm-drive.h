/* Drive (MODEL.md §8): at constant speed the body-x balance
 *   Σ F_x,i − D = m Ax = −m Ay tan β
 * holds, with D = ½ρ C_dA V² the aerodynamic drag along body −x at the centre
 * of pressure and every wheel's rolling resistance (My/R0 from MF6.1, c_rr Fz
 * on a linear tyre) rearward along its own x. The driven wheels close it by
 * their longitudinal slip κ, the same tyre Fx on each (an open differential:
 * equal torque); MF6.1 combined slip then lowers their Fy.
 *
 * Which wheels are driven (MmmWheel.driven), the drag at this speed
 * (MmmVehicleSpeedTerms.drag_n) and the centre of pressure's lateral arm
 * (MmmVehicleState.cp_y_m) come from the layout, so the car's driven rear
 * axle and the sidecar's driven rear wheel share this code. Pure functions,
 * thread-safe. */
#pragma once

#include <stdbool.h>

#include "mmm-vehicle-model.h"

/* The balance is closed to this fraction of the weight m g (N / N). */
#define MMM_DRIVE_TOLERANCE 1e-10

/* Why a point cannot hold its speed. */
typedef enum
{
  MMM_DRIVE_OK = 0,
  MMM_DRIVE_UNLOADED,   /* a driven wheel carries no load (Fz <= 0) */
  MMM_DRIVE_GRIP_LIMIT, /* the driven tyres cannot deliver the force */
  MMM_DRIVE_NO_BALANCE, /* the balance did not close within the iterations */
} MmmDriveStatus;

/* Every wheel's forces at one evaluation of the solver, with drive.
 * alpha_rad, vcx_mps: each wheel's vehicle-sense slip angle and longitudinal
 * speed (MODEL.md §3). required_n = D − m Ay tan β (N), what Σ F_x,i must
 * equal. Fills forces[i] for every wheel, fx_n including the rolling
 * resistance (the wheel's whole longitudinal force on the car), and kappa[i]
 * (0 on the wheels that roll free). Whatever the status, forces[] is a
 * complete evaluation (at the last slip tried). */
MmmDriveStatus mmm_drive_forces (const MmmVehicleModel *model, const MmmVehicleSteer *steer,
                                 const MmmVehicleState *state,
                                 const double alpha_rad[MMM_MAX_WHEELS],
                                 const double vcx_mps[MMM_MAX_WHEELS], double required_n,
                                 MmmTyreForces forces[MMM_MAX_WHEELS],
                                 double kappa[MMM_MAX_WHEELS]);

/* Σ F_x,i (N, body x) of forces[] (fx_n including rolling resistance) at the
 * road-wheel angles of steer: the left side of the balance. */
double mmm_drive_body_fx (const MmmVehicleModel *model, const MmmVehicleSteer *steer,
                          const MmmTyreForces forces[MMM_MAX_WHEELS]);
