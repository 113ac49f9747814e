/* The layout switch between the solver and the vehicle types. */
#include "mmm-vehicle-model.h"

#include <math.h>
#include <string.h>

static MmmStatus
mmm_vehicle_model_init_car (MmmVehicleModel *model, const MmmSetup *setup, MmmError *error)
{
  const MmmCarParams *p = &setup->car;
  MmmStatus status = mmm_car_model_init (&model->car, p, error);
  if (status != MMM_OK)
    return status;
  static const char *const names[MMM_CAR_N_WHEELS] = { "fl", "fr", "rl", "rr" };
  model->n_wheels = MMM_CAR_N_WHEELS;
  for (int i = 0; i < MMM_CAR_N_WHEELS; i++)
    {
      MmmWheel *w = &model->wheels[i];
      strcpy (w->name, names[i]);
      w->left = model->car.y_m[i] >= 0;
      w->steered = i == MMM_CAR_FL || i == MMM_CAR_FR;
      const MmmTyreSpec *spec = w->steered ? &p->tyre_front : &p->tyre_rear;
      status = mmm_tyre_adapter_init (&w->tyre, spec, w->left, 2, setup->simulation.use_tyre_limits,
                                      w->steered ? "tyre_front" : "tyre_rear", error);
      if (status != MMM_OK)
        return status;
    }
  model->mass_kg = p->mass_kg;
  model->wheelbase_m = p->wheelbase_m;
  model->yaw_inertia_kgm2 = p->yaw_inertia_kgm2 > 0 ? p->yaw_inertia_kgm2 : 0;
  model->steer_slope = mmm_car_model_steer_slope (&model->car);
  return MMM_OK;
}

MmmStatus
mmm_vehicle_model_init (MmmVehicleModel *model, const MmmSetup *setup, MmmError *error)
{
  memset (model, 0, sizeof *model);
  model->type = setup->vehicle_type;
  switch (setup->vehicle_type)
    {
    case MMM_VEHICLE_CAR: return mmm_vehicle_model_init_car (model, setup, error);
    case MMM_VEHICLE_SIDECAR:
    default:
      return mmm_error_set (error, MMM_ERROR_UNSUPPORTED, NULL, 0, 0, "vehicle",
                            "the sidecar's model is not implemented yet");
    }
}

void
mmm_vehicle_model_speed_terms (const MmmVehicleModel *model, double speed_mps,
                               MmmVehicleSpeedTerms *terms)
{
  memset (terms, 0, sizeof *terms);
  terms->speed_mps = speed_mps;
  const MmmCarParams *p = &model->car.params;
  terms->downforce_n = 0.5 * p->air_density_kg_per_m3 * p->downforce_cla_m2 * speed_mps * speed_mps;
  mmm_car_model_static_loads (&model->car, speed_mps, terms->fz_static_n);
}

void
mmm_vehicle_model_steer (const MmmVehicleModel *model, double delta_deg, MmmVehicleSteer *steer)
{
  const MmmCarModel *car = &model->car;
  const MmmCarParams *p = &car->params;
  memset (steer, 0, sizeof *steer);
  steer->delta_deg = delta_deg;
  mmm_car_model_steer (car, delta_deg, &steer->road_rad[MMM_CAR_FL], &steer->road_rad[MMM_CAR_FR]);
  steer->road_wheel_mean_rad = 0.5 * (steer->road_rad[MMM_CAR_FL] + steer->road_rad[MMM_CAR_FR]);
  /* Toe-in points a left wheel to the right. */
  steer->delta_rad[MMM_CAR_FL] = steer->road_rad[MMM_CAR_FL] - p->static_toe_front_rad;
  steer->delta_rad[MMM_CAR_FR] = steer->road_rad[MMM_CAR_FR] + p->static_toe_front_rad;
  steer->delta_rad[MMM_CAR_RL] = -p->static_toe_rear_rad;
  steer->delta_rad[MMM_CAR_RR] = p->static_toe_rear_rad;
  for (int i = 0; i < MMM_CAR_N_WHEELS; i++)
    {
      steer->cos_delta[i] = cos (steer->delta_rad[i]);
      steer->sin_delta[i] = sin (steer->delta_rad[i]);
    }
  if (!car->steer_camber_rolls)
    {
      steer->camber_cached = true;
      mmm_car_model_steer_camber (car, 0.0, steer->road_rad[MMM_CAR_FL],
                                  steer->road_rad[MMM_CAR_FR], &steer->steer_camber_rad[MMM_CAR_FL],
                                  &steer->steer_camber_rad[MMM_CAR_FR]);
    }
}

void
mmm_vehicle_model_state (const MmmVehicleModel *model, const MmmVehicleSpeedTerms *terms,
                         const MmmVehicleSteer *steer, double ay_mps2, MmmVehicleState *state)
{
  const MmmCarModel *car = &model->car;
  MmmCarLoads loads;
  mmm_car_model_loads (car, terms->fz_static_n, ay_mps2, &loads);
  for (int i = 0; i < MMM_CAR_N_WHEELS; i++)
    {
      state->x_m[i] = car->x_m[i];
      state->y_m[i] = car->y_m[i];
      state->fz_n[i] = loads.fz_n[i];
      state->lifted[i] = loads.lifted[i];
    }
  state->rollover = loads.rollover;
  state->roll_rad = loads.roll_rad;
  state->transfer_front_n = loads.transfer_front_n;
  state->transfer_rear_n = loads.transfer_rear_n;

  mmm_car_model_roll_camber (car, loads.roll_rad, state->gamma_v_rad);
  double steer_l, steer_r;
  if (steer->camber_cached)
    {
      steer_l = steer->steer_camber_rad[MMM_CAR_FL];
      steer_r = steer->steer_camber_rad[MMM_CAR_FR];
    }
  else
    mmm_car_model_steer_camber (car, loads.roll_rad, steer->road_rad[MMM_CAR_FL],
                                steer->road_rad[MMM_CAR_FR], &steer_l, &steer_r);
  state->gamma_v_rad[MMM_CAR_FL] += steer_l;
  state->gamma_v_rad[MMM_CAR_FR] += steer_r;
}

double
mmm_vehicle_model_ay_bound (const MmmVehicleModel *model, const MmmVehicleSpeedTerms *terms)
{
  double linear = 0, mu = 0;
  for (int i = 0; i < model->n_wheels; i++)
    {
      const MmmTyreAdapter *t = &model->wheels[i].tyre;
      if (t->kind == MMM_TYRE_MODEL_LINEAR)
        /* slip angles stay within ±π, camber within ±π/2 */
        linear += t->c_alpha_n_per_rad * M_PI + fabs (t->c_gamma_n_per_rad) * M_PI_2;
      else
        mu = fmax (mu, t->mu_estimate);
    }
  /* Whatever the distribution, the MF6.1 wheels together carry at most the
   * weight plus the downforce. */
  double fz = model->mass_kg * MMM_GRAVITY_MPS2 + fabs (terms->downforce_n);
  return 1.25 * (linear + mu * fz) / model->mass_kg + 1.0;
}
