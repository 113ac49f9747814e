/* A vehicle ready for the solver: its wheels (positions, sides, tyres) and the
 * layout that turns (steer, Ay) into each wheel's road-wheel angle, camber and
 * load (MODEL.md §3-§7).
 *
 * The solver only sees wheels as an array and asks the layout through the two
 * functions below; the four-wheel car is one layout (mmm-car-model.h), the
 * sidecar (§10: three wheels, moving passenger, determinate loads,
 * mmm-sidecar-model.h) is another behind the same switch.
 *
 * A model is a plain value without owned memory: initialise it once, share it
 * read-only between threads. */
#pragma once

#include <stdbool.h>

#include "mmm-car-model.h"
#include "mmm-error.h"
#include "mmm-setup.h"
#include "mmm-sidecar-model.h"
#include "mmm-tyre-adapter.h"

#define MMM_MAX_WHEELS 4

typedef struct
{
  char name[8]; /* short name for columns: "fl", "fr", "rl", "rr"; "front", "rear", "side" */
  bool left;    /* on the left (y >= 0 at the static CG), decided once */
  bool steered; /* follows the steering map */
  bool driven;  /* closes the body-x balance when the model drives (MODEL.md §8) */
  MmmTyreAdapter tyre;
} MmmWheel;

typedef struct
{
  MmmVehicleType type;
  int n_wheels;
  MmmWheel wheels[MMM_MAX_WHEELS];
  double mass_kg;          /* m, total */
  double wheelbase_m;      /* l, the length in C_N = N / (m g l) */
  double yaw_inertia_kgm2; /* I_zz, 0 when not given */
  double steer_slope;      /* d(mean steered road-wheel angle)/d(steer input) at 0, - */
  /* MODEL.md §8: drag, rolling resistance and the driven wheels (mmm-drive.h);
   * false = free rolling (κ = 0 everywhere, no drag, no rolling resistance). */
  bool drive;
  MmmCarModel car;         /* layout constants (type MMM_VEHICLE_CAR) */
  MmmSidecarModel sidecar; /* layout constants (type MMM_VEHICLE_SIDECAR) */
} MmmVehicleModel;

/* Constants of one speed (static and aerodynamic loads). */
typedef struct
{
  double speed_mps;
  double downforce_n;
  double drag_n; /* D = ½ρ C_dA V² along body −x when the model drives, else 0 */
  double fz_static_n[MMM_MAX_WHEELS];
} MmmVehicleSpeedTerms;

/* What depends on the steer input only: fixed while the solver iterates on Ay. */
typedef struct
{
  double delta_deg;                 /* steer input (handwheel / handlebar) */
  double road_rad[MMM_MAX_WHEELS];  /* steering map, static toe excluded (0 unsteered) */
  double delta_rad[MMM_MAX_WHEELS]; /* road-wheel angle with toe, positive left */
  double cos_delta[MMM_MAX_WHEELS];
  double sin_delta[MMM_MAX_WHEELS];
  double road_wheel_mean_rad;              /* mean of the steered wheels' road_rad */
  bool camber_cached;                      /* steer camber does not depend on roll */
  double steer_camber_rad[MMM_MAX_WHEELS]; /* valid when camber_cached */
} MmmVehicleSteer;

/* Where the wheels are and what they carry at one (steer, Ay). */
typedef struct
{
  double x_m[MMM_MAX_WHEELS]; /* contact patch relative to the CG */
  double y_m[MMM_MAX_WHEELS];
  double gamma_v_rad[MMM_MAX_WHEELS]; /* vehicle camber, negative = top in */
  double fz_n[MMM_MAX_WHEELS];        /* >= 0 */
  bool lifted[MMM_MAX_WHEELS];
  bool rollover; /* the loads cannot balance the roll moment */
  double roll_rad;
  double transfer_front_n; /* car: ΔF_f, ΔF_r after lift redistribution */
  double transfer_rear_n;
  double cp_y_m; /* centre of pressure relative to the CG, lateral: drag's arm in N (car: 0) */
} MmmVehicleState;

/* Validates setup (vehicle and tyres; the simulation's use_tyre_limits is
 * taken here) and fills *model. */
MmmStatus mmm_vehicle_model_init (MmmVehicleModel *model, const MmmSetup *setup, MmmError *error);

void mmm_vehicle_model_speed_terms (const MmmVehicleModel *model, double speed_mps,
                                    MmmVehicleSpeedTerms *terms);

void mmm_vehicle_model_steer (const MmmVehicleModel *model, double delta_deg,
                              MmmVehicleSteer *steer);

void mmm_vehicle_model_state (const MmmVehicleModel *model, const MmmVehicleSpeedTerms *terms,
                              const MmmVehicleSteer *steer, double ay_mps2, MmmVehicleState *state);

/* Most values mmm_vehicle_model_ay_breaks returns. */
#define MMM_VEHICLE_MAX_AY_BREAKS 8

/* Lateral accelerations (m/s², both signs) at which the loads change form,
 * where a wheel lifts or the car rolls over: a linear tyre's force drops to
 * zero there, so h(Ay) jumps and a scan must sample both sides of each.
 * Fills ay_mps2[0..n) and returns n <= MMM_VEHICLE_MAX_AY_BREAKS. */
int mmm_vehicle_model_ay_breaks (const MmmVehicleModel *model, const MmmVehicleSpeedTerms *terms,
                                 double ay_mps2[MMM_VEHICLE_MAX_AY_BREAKS]);

/* Generous bound on |Ay| any state can produce (m/s²), for bracketing. */
double mmm_vehicle_model_ay_bound (const MmmVehicleModel *model, const MmmVehicleSpeedTerms *terms);
