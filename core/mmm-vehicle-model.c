/* The layout switch between the solver and the vehicle types. */
#include "mmm-vehicle-model.h"

#include <math.h>
#include <stdio.h>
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
      w->driven = p->rear_axle_driven && !w->steered;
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
  model->drive = p->rear_axle_driven;
  if (model->drive && !(p->drag_cda_m2 >= 0))
    return mmm_error_set (error, MMM_ERROR_RANGE, NULL, 0, 0, "drag_cda",
                          "the drag area must not be negative");
  if (model->drive && p->tyre_rear.model == MMM_TYRE_MODEL_LINEAR
      && !(p->tyre_rear.slip_stiffness_n > 0))
    return mmm_error_set (error, MMM_ERROR_RANGE, NULL, 0, 0, "tyre_rear",
                          "a driven linear tyre needs a positive longitudinal slip stiffness");
  return MMM_OK;
}

/* MODEL.md §10: three wheels, each on its own tyre, sides from the static CG. */
static MmmStatus
mmm_vehicle_model_init_sidecar (MmmVehicleModel *model, const MmmSetup *setup, MmmError *error)
{
  MmmSidecarModel *sc = &model->sidecar;
  MmmStatus status = mmm_sidecar_model_init (sc, &setup->sidecar, error);
  if (status != MMM_OK)
    return status;
  const MmmSidecarParams *p = &sc->params;
  const MmmSidecarWheel *w[MMM_SIDECAR_N_WHEELS] = { &p->front, &p->rear, &p->side };
  static const char *const fields[MMM_SIDECAR_N_WHEELS]
      = { "vehicle.wheels.front.tyre", "vehicle.wheels.rear.tyre", "vehicle.wheels.side.tyre" };
  model->n_wheels = MMM_SIDECAR_N_WHEELS;
  for (int i = 0; i < MMM_SIDECAR_N_WHEELS; i++)
    {
      MmmWheel *wheel = &model->wheels[i];
      snprintf (wheel->name, sizeof wheel->name, "%s", mmm_sidecar_wheel_name (i));
      wheel->left = sc->left[i];
      wheel->steered = i == MMM_SIDECAR_FRONT;
      /* MODEL.md §8, §10: the rear wheel alone drives, off the CG's line. */
      wheel->driven = p->rear_wheel_driven && i == MMM_SIDECAR_REAR;
      if (wheel->driven && w[i]->tyre.model == MMM_TYRE_MODEL_LINEAR
          && !(w[i]->tyre.slip_stiffness_n > 0))
        return mmm_error_set (error, MMM_ERROR_RANGE, NULL, 0, 0,
                              "vehicle.wheels.rear.tyre.slip_stiffness_n",
                              "a driven linear tyre needs a positive longitudinal slip stiffness");
      status = mmm_tyre_adapter_init (&wheel->tyre, &w[i]->tyre, wheel->left, 1,
                                      setup->simulation.use_tyre_limits, fields[i], error);
      if (status != MMM_OK)
        return status;
    }
  model->mass_kg = sc->mass_kg;
  model->wheelbase_m = sc->wheelbase_m;
  model->yaw_inertia_kgm2 = p->yaw_inertia_kgm2 > 0 ? p->yaw_inertia_kgm2 : 0;
  model->steer_slope = p->handlebar_ratio;
  model->drive = p->rear_wheel_driven;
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
    case MMM_VEHICLE_SIDECAR: return mmm_vehicle_model_init_sidecar (model, setup, error);
    default:
      return mmm_error_set (error, MMM_ERROR_UNSUPPORTED, NULL, 0, 0, "vehicle.type",
                            "unknown vehicle type %d", (int)setup->vehicle_type);
    }
}

void
mmm_vehicle_model_speed_terms (const MmmVehicleModel *model, double speed_mps,
                               MmmVehicleSpeedTerms *terms)
{
  memset (terms, 0, sizeof *terms);
  terms->speed_mps = speed_mps;
  if (model->type == MMM_VEHICLE_SIDECAR)
    {
      const MmmSidecarModel *sc = &model->sidecar;
      terms->downforce_n = mmm_sidecar_model_downforce (sc, speed_mps);
      if (model->drive)
        terms->drag_n = mmm_sidecar_model_drag (sc, speed_mps);
      MmmSidecarLoads loads;
      mmm_sidecar_model_loads (sc, terms->downforce_n, 0.0, &loads);
      for (int i = 0; i < MMM_SIDECAR_N_WHEELS; i++)
        terms->fz_static_n[i] = loads.fz_n[i];
      return;
    }
  const MmmCarParams *p = &model->car.params;
  terms->downforce_n = 0.5 * p->air_density_kg_per_m3 * p->downforce_cla_m2 * speed_mps * speed_mps;
  /* Free rolling has no drag (MODEL.md §2): an unmodelled force keeps the speed. */
  if (model->drive)
    terms->drag_n = 0.5 * p->air_density_kg_per_m3 * p->drag_cda_m2 * speed_mps * speed_mps;
  mmm_car_model_static_loads (&model->car, speed_mps, terms->fz_static_n);
}

/* The sidecar's handlebar turns the front wheel by its ratio; toe-in points a
 * wheel on the left of the CG to the right. */
static void
mmm_vehicle_model_steer_sidecar (const MmmVehicleModel *model, double delta_deg,
                                 MmmVehicleSteer *steer)
{
  const MmmSidecarModel *sc = &model->sidecar;
  const MmmSidecarParams *p = &sc->params;
  const MmmSidecarWheel *w[MMM_SIDECAR_N_WHEELS] = { &p->front, &p->rear, &p->side };
  memset (steer, 0, sizeof *steer);
  steer->delta_deg = delta_deg;
  steer->road_rad[MMM_SIDECAR_FRONT] = p->handlebar_ratio * delta_deg * M_PI / 180.0;
  steer->road_wheel_mean_rad = steer->road_rad[MMM_SIDECAR_FRONT];
  for (int i = 0; i < MMM_SIDECAR_N_WHEELS; i++)
    {
      double toe = sc->left[i] ? -w[i]->static_toe_rad : w[i]->static_toe_rad;
      steer->delta_rad[i] = steer->road_rad[i] + toe;
      steer->cos_delta[i] = cos (steer->delta_rad[i]);
      steer->sin_delta[i] = sin (steer->delta_rad[i]);
    }
  steer->camber_cached = true; /* no steer camber: the front fork's is not modelled */
}

void
mmm_vehicle_model_steer (const MmmVehicleModel *model, double delta_deg, MmmVehicleSteer *steer)
{
  if (model->type == MMM_VEHICLE_SIDECAR)
    {
      mmm_vehicle_model_steer_sidecar (model, delta_deg, steer);
      return;
    }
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
  /* A layout with its centre of pressure off the CG's line sets it below. */
  state->cp_y_m = 0;
  if (model->type == MMM_VEHICLE_SIDECAR)
    {
      /* The CG moves with the passenger: positions relative to it are new at
       * every Ay. A lifted wheel is a tip-over, invalid like a rollover. */
      const MmmSidecarModel *sc = &model->sidecar;
      MmmSidecarLoads loads;
      mmm_sidecar_model_loads (sc, terms->downforce_n, ay_mps2, &loads);
      for (int i = 0; i < MMM_SIDECAR_N_WHEELS; i++)
        {
          state->x_m[i] = loads.x_m[i];
          state->y_m[i] = loads.y_m[i];
          state->fz_n[i] = loads.fz_n[i];
          state->lifted[i] = loads.lifted[i];
        }
      state->rollover = loads.tipped;
      state->roll_rad = mmm_sidecar_model_roll (sc, ay_mps2);
      state->transfer_front_n = state->transfer_rear_n = 0;
      state->cp_y_m = sc->params.cp_y_m - loads.masses.cg_y_m;
      mmm_sidecar_model_camber (sc, state->roll_rad, state->gamma_v_rad);
      return;
    }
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

int
mmm_vehicle_model_ay_breaks (const MmmVehicleModel *model, const MmmVehicleSpeedTerms *terms,
                             double ay_mps2[MMM_VEHICLE_MAX_AY_BREAKS])
{
  if (model->type == MMM_VEHICLE_SIDECAR)
    {
      /* MODEL.md §10: the loads change form where a wheel lifts (tip-over). */
      int n = 0, wheel;
      double ay;
      for (int sign = -1; sign <= 1; sign += 2)
        if (mmm_sidecar_model_tip_limit (&model->sidecar, terms->downforce_n, sign, &ay, &wheel)
            && ay != 0)
          ay_mps2[n++] = ay;
      return n;
    }
  /* MODEL.md §5: each axle's transfer is linear in Ay until its inside wheel
   * lifts (transfer = static load); the car rolls over when the whole roll
   * moment exceeds what both axles' inside wheels can carry. */
  const MmmCarModel *car = &model->car;
  const MmmCarParams *p = &car->params;
  double gf, gr;
  mmm_car_model_transfer_gradients (car, &gf, &gr);
  double sf = terms->fz_static_n[MMM_CAR_FL], sr = terms->fz_static_n[MMM_CAR_RL];
  double tf = p->track_front_m, tr = p->track_rear_m;
  double breaks[3] = { gf > 0 ? sf / gf : INFINITY, gr > 0 ? sr / gr : INFINITY,
                       (sf * tf + sr * tr) / (gf * tf + gr * tr) };
  int n = 0;
  for (int i = 0; i < 3; i++)
    if (isfinite (breaks[i]) && breaks[i] > 0)
      {
        ay_mps2[n++] = breaks[i];
        ay_mps2[n++] = -breaks[i];
      }
  return n;
}
