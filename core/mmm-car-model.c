/* The four-wheel car's steering, camber and vertical loads, MODEL.md §4-§6. */
#include "mmm-car-model.h"

#include <math.h>
#include <string.h>

#define MMM_DEG (M_PI / 180.0)

static MmmStatus
mmm_car_model_range (MmmError *error, const char *field, const char *message)
{
  return mmm_error_set (error, MMM_ERROR_RANGE, NULL, 0, 0, field, "%s", message);
}

MmmStatus
mmm_car_model_init (MmmCarModel *car, const MmmCarParams *params, MmmError *error)
{
  memset (car, 0, sizeof *car);
  const MmmCarParams *p = params;
  if (!(p->mass_kg > 0))
    return mmm_car_model_range (error, "mass", "the mass must be positive");
  if (!(p->front_weight_fraction > 0 && p->front_weight_fraction < 1))
    return mmm_car_model_range (error, "front_weight_fraction",
                                "the front weight fraction must lie strictly between 0 and 1");
  if (!(p->wheelbase_m > 0))
    return mmm_car_model_range (error, "wheelbase", "the wheelbase must be positive");
  if (!(p->track_front_m > 0) || !(p->track_rear_m > 0))
    return mmm_car_model_range (error, p->track_front_m > 0 ? "track_rear" : "track_front",
                                "the tracks must be positive");
  if (!(p->cg_height_m >= 0))
    return mmm_car_model_range (error, "cg_height", "the CG height must not be negative");
  if (!(p->unsprung_mass_front_kg >= 0) || !(p->unsprung_mass_rear_kg >= 0))
    return mmm_car_model_range (error, "unsprung_mass", "unsprung masses must not be negative");
  if (!(p->roll_stiffness_front_nm_per_rad >= 0) || !(p->roll_stiffness_rear_nm_per_rad >= 0))
    return mmm_car_model_range (error, "roll_stiffness", "roll stiffnesses must not be negative");
  if (!(p->aero_balance_front >= 0 && p->aero_balance_front <= 1))
    return mmm_car_model_range (error, "aero_balance_front", "the aero balance must lie in [0, 1]");
  if (!(p->air_density_kg_per_m3 >= 0))
    return mmm_car_model_range (error, "air_density", "the air density must not be negative");

  car->params = *p;
  double m = p->mass_kg, l = p->wheelbase_m;
  car->a_m = l * (1 - p->front_weight_fraction);
  car->b_m = l * p->front_weight_fraction;
  double ms = m - p->unsprung_mass_front_kg - p->unsprung_mass_rear_kg;
  if (!(ms > 0))
    return mmm_car_model_range (error, "unsprung_mass",
                                "the unsprung masses must leave a positive sprung mass");
  car->sprung_mass_kg = ms;
  car->a_s_m = (m * car->a_m - p->unsprung_mass_rear_kg * l) / ms;
  car->b_s_m = l - car->a_s_m;
  car->h_s_m = (m * p->cg_height_m - p->unsprung_mass_front_kg * p->unsprung_cg_height_front_m
                - p->unsprung_mass_rear_kg * p->unsprung_cg_height_rear_m)
               / ms;
  car->roll_axis_height_m
      = p->roll_centre_height_front_m
        + (p->roll_centre_height_rear_m - p->roll_centre_height_front_m) * car->a_s_m / l;
  car->h2_m = car->h_s_m - car->roll_axis_height_m;
  car->roll_stiffness_nm_per_rad
      = p->roll_stiffness_front_nm_per_rad + p->roll_stiffness_rear_nm_per_rad;
  if (!(car->roll_stiffness_nm_per_rad > ms * MMM_GRAVITY_MPS2 * car->h2_m))
    return mmm_car_model_range (error, "roll_stiffness",
                                "the total roll stiffness must exceed m_s g h2 (the sprung mass "
                                "would roll over under its own weight)");

  car->x_m[MMM_CAR_FL] = car->x_m[MMM_CAR_FR] = car->a_m;
  car->x_m[MMM_CAR_RL] = car->x_m[MMM_CAR_RR] = -car->b_m;
  car->y_m[MMM_CAR_FL] = 0.5 * p->track_front_m;
  car->y_m[MMM_CAR_FR] = -0.5 * p->track_front_m;
  car->y_m[MMM_CAR_RL] = 0.5 * p->track_rear_m;
  car->y_m[MMM_CAR_RR] = -0.5 * p->track_rear_m;
  car->steer_camber_rolls = p->kpi_front_c1 != 0 || p->kpi_front_c2 != 0 || p->caster_front_c1 != 0;
  return MMM_OK;
}

void
mmm_car_model_static_loads (const MmmCarModel *car, double speed_mps,
                            double fz_static_n[MMM_CAR_N_WHEELS])
{
  const MmmCarParams *p = &car->params;
  double w = p->mass_kg * MMM_GRAVITY_MPS2;
  double down = 0.5 * p->air_density_kg_per_m3 * p->downforce_cla_m2 * speed_mps * speed_mps;
  double front = 0.5 * (w * p->front_weight_fraction + down * p->aero_balance_front);
  double rear = 0.5 * (w * (1 - p->front_weight_fraction) + down * (1 - p->aero_balance_front));
  fz_static_n[MMM_CAR_FL] = fz_static_n[MMM_CAR_FR] = front;
  fz_static_n[MMM_CAR_RL] = fz_static_n[MMM_CAR_RR] = rear;
}

double
mmm_car_model_roll_gradient (const MmmCarModel *car)
{
  double msh2 = car->sprung_mass_kg * car->h2_m;
  return msh2 / (car->roll_stiffness_nm_per_rad - msh2 * MMM_GRAVITY_MPS2);
}

void
mmm_car_model_transfer_gradients (const MmmCarModel *car, double *front_n_per_mps2,
                                  double *rear_n_per_mps2)
{
  const MmmCarParams *p = &car->params;
  double l = p->wheelbase_m, ms = car->sprung_mass_kg;
  double phi = mmm_car_model_roll_gradient (car);
  *front_n_per_mps2 = (p->unsprung_mass_front_kg * p->unsprung_cg_height_front_m
                       + ms * (car->b_s_m / l) * p->roll_centre_height_front_m
                       + p->roll_stiffness_front_nm_per_rad * phi)
                      / p->track_front_m;
  *rear_n_per_mps2 = (p->unsprung_mass_rear_kg * p->unsprung_cg_height_rear_m
                      + ms * (car->a_s_m / l) * p->roll_centre_height_rear_m
                      + p->roll_stiffness_rear_nm_per_rad * phi)
                     / p->track_rear_m;
}

/* Clamps one axle's transfer to what its inside wheel can give (its static
 * load); returns the excess roll moment (N·m) it could not take. */
static double
mmm_car_model_clamp_axle (double *transfer, double capacity, double track, bool *lifted)
{
  if (fabs (*transfer) <= capacity)
    return 0.0;
  double clamped = copysign (capacity, *transfer);
  double excess = (*transfer - clamped) * track;
  *transfer = clamped;
  *lifted = true;
  return excess;
}

void
mmm_car_model_loads (const MmmCarModel *car, const double fz_static_n[MMM_CAR_N_WHEELS],
                     double ay_mps2, MmmCarLoads *loads)
{
  const MmmCarParams *p = &car->params;
  double tf = p->track_front_m, tr = p->track_rear_m;
  double gf, gr;
  mmm_car_model_transfer_gradients (car, &gf, &gr);
  double dff = gf * ay_mps2, dfr = gr * ay_mps2;
  double sf = fz_static_n[MMM_CAR_FL], sr = fz_static_n[MMM_CAR_RL];

  /* A lifted inside wheel cannot pull the axle down: the roll moment that
   * axle cannot carry is taken by the other one. */
  bool front_lifted = false, rear_lifted = false, rollover = false;
  double excess = mmm_car_model_clamp_axle (&dff, sf, tf, &front_lifted);
  dfr += excess / tr;
  excess = mmm_car_model_clamp_axle (&dfr, sr, tr, &rear_lifted);
  if (excess != 0)
    {
      if (front_lifted)
        rollover = true;
      else
        {
          dff += excess / tf;
          if (mmm_car_model_clamp_axle (&dff, sf, tf, &front_lifted) != 0)
            rollover = true;
        }
    }

  loads->fz_n[MMM_CAR_FL] = sf - dff;
  loads->fz_n[MMM_CAR_FR] = sf + dff;
  loads->fz_n[MMM_CAR_RL] = sr - dfr;
  loads->fz_n[MMM_CAR_RR] = sr + dfr;
  for (int i = 0; i < MMM_CAR_N_WHEELS; i++)
    {
      /* The clamp leaves exactly zero on the lifted wheel; rounding may not. */
      if (loads->fz_n[i] < 0)
        loads->fz_n[i] = 0;
      loads->lifted[i] = false;
    }
  if (front_lifted)
    loads->lifted[dff > 0 ? MMM_CAR_FL : MMM_CAR_FR] = true;
  if (rear_lifted)
    loads->lifted[dfr > 0 ? MMM_CAR_RL : MMM_CAR_RR] = true;
  if (front_lifted)
    loads->fz_n[dff > 0 ? MMM_CAR_FL : MMM_CAR_FR] = 0;
  if (rear_lifted)
    loads->fz_n[dfr > 0 ? MMM_CAR_RL : MMM_CAR_RR] = 0;
  loads->rollover = rollover;
  loads->roll_rad = mmm_car_model_roll_gradient (car) * ay_mps2;
  loads->transfer_front_n = dff;
  loads->transfer_rear_n = dfr;
}

void
mmm_car_model_steer (const MmmCarModel *car, double delta_deg, double *left_rad, double *right_rad)
{
  const MmmCarParams *p = &car->params;
  if (p->steering_mode == MMM_STEERING_RATIO_ACKERMANN)
    {
      double theta = p->steering_ratio * delta_deg * MMM_DEG;
      double ack = p->ackermann_factor * p->track_front_m / (2 * p->wheelbase_m) * theta * theta;
      *left_rad = theta + ack;
      *right_rad = theta - ack;
      return;
    }
  double d2 = delta_deg * delta_deg;
  *left_rad = (p->steer_left_c1 * delta_deg + p->steer_left_c2 * d2) * MMM_DEG;
  *right_rad = (p->steer_right_c1 * delta_deg + p->steer_right_c2 * d2) * MMM_DEG;
}

double
mmm_car_model_steer_slope (const MmmCarModel *car)
{
  const MmmCarParams *p = &car->params;
  if (p->steering_mode == MMM_STEERING_RATIO_ACKERMANN)
    return p->steering_ratio;
  return 0.5 * (p->steer_left_c1 + p->steer_right_c1);
}

double
mmm_car_roll_camber_deg (double c1, double c2, double phi_deg, bool right)
{
  double phi = right ? -phi_deg : phi_deg;
  return c1 * phi + c2 * phi * phi;
}

double
mmm_car_steer_camber_deg (double kpi_deg, double caster_deg, double delta_ti_deg)
{
  double kpi = kpi_deg * MMM_DEG, caster = caster_deg * MMM_DEG, dti = delta_ti_deg * MMM_DEG;
  double d_kpi = kpi + acos (sin (kpi) * cos (dti)) - M_PI_2;
  double d_caster = acos (sin (caster) * sin (dti)) - M_PI_2;
  return (d_kpi + d_caster) / MMM_DEG;
}

void
mmm_car_model_steer_camber (const MmmCarModel *car, double roll_rad, double road_left_rad,
                            double road_right_rad, double *left_rad, double *right_rad)
{
  const MmmCarParams *p = &car->params;
  double phi = roll_rad / MMM_DEG;
  double kpi_l = p->kpi_front_c0_deg + p->kpi_front_c1 * phi + p->kpi_front_c2 * phi * phi;
  double kpi_r = p->kpi_front_c0_deg - p->kpi_front_c1 * phi + p->kpi_front_c2 * phi * phi;
  double caster_l = p->caster_front_c0_deg + p->caster_front_c1 * phi;
  double caster_r = p->caster_front_c0_deg - p->caster_front_c1 * phi;
  /* Toe-in sense: a left wheel steered left (δ_L > 0) toes out. */
  *left_rad = mmm_car_steer_camber_deg (kpi_l, caster_l, -road_left_rad / MMM_DEG) * MMM_DEG;
  *right_rad = mmm_car_steer_camber_deg (kpi_r, caster_r, road_right_rad / MMM_DEG) * MMM_DEG;
}

void
mmm_car_model_roll_camber (const MmmCarModel *car, double roll_rad,
                           double gamma_v_rad[MMM_CAR_N_WHEELS])
{
  const MmmCarParams *p = &car->params;
  double phi = roll_rad / MMM_DEG;
  gamma_v_rad[MMM_CAR_FL]
      = p->static_camber_front_rad
        + mmm_car_roll_camber_deg (p->roll_camber_front_c1, p->roll_camber_front_c2, phi, false)
              * MMM_DEG;
  gamma_v_rad[MMM_CAR_FR]
      = p->static_camber_front_rad
        + mmm_car_roll_camber_deg (p->roll_camber_front_c1, p->roll_camber_front_c2, phi, true)
              * MMM_DEG;
  gamma_v_rad[MMM_CAR_RL]
      = p->static_camber_rear_rad
        + mmm_car_roll_camber_deg (p->roll_camber_rear_c1, p->roll_camber_rear_c2, phi, false)
              * MMM_DEG;
  gamma_v_rad[MMM_CAR_RR]
      = p->static_camber_rear_rad
        + mmm_car_roll_camber_deg (p->roll_camber_rear_c1, p->roll_camber_rear_c2, phi, true)
              * MMM_DEG;
}

void
mmm_car_model_camber (const MmmCarModel *car, double roll_rad, double road_left_rad,
                      double road_right_rad, double gamma_v_rad[MMM_CAR_N_WHEELS])
{
  double steer_l, steer_r;
  mmm_car_model_steer_camber (car, roll_rad, road_left_rad, road_right_rad, &steer_l, &steer_r);
  mmm_car_model_roll_camber (car, roll_rad, gamma_v_rad);
  gamma_v_rad[MMM_CAR_FL] += steer_l;
  gamma_v_rad[MMM_CAR_FR] += steer_r;
}
