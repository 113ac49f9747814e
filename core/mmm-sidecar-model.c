/* The racing sidecar's masses, loads and camber, MODEL.md §10. */
#include "mmm-sidecar-model.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "mmm-car-model.h" /* MMM_GRAVITY_MPS2 */

#define MMM_DEG (M_PI / 180.0)

static const char *const mmm_sidecar_wheel_names[MMM_SIDECAR_N_WHEELS]
    = { "front", "rear", "side" };

const char *
mmm_sidecar_wheel_name (int wheel)
{
  return wheel >= 0 && wheel < MMM_SIDECAR_N_WHEELS ? mmm_sidecar_wheel_names[wheel] : "?";
}

static MmmStatus mmm_sidecar_range (MmmError *error, const char *field, const char *format, ...)
    __attribute__ ((format (printf, 3, 4)));

static MmmStatus
mmm_sidecar_range (MmmError *error, const char *field, const char *format, ...)
{
  char message[MMM_ERROR_MESSAGE_MAX];
  va_list args;
  va_start (args, format);
  vsnprintf (message, sizeof message, format, args);
  va_end (args);
  return mmm_error_set (error, MMM_ERROR_RANGE, NULL, 0, 0, field, "%s", message);
}

MmmStatus
mmm_sidecar_cg_from_corner_weights (const double x_m[MMM_SIDECAR_N_WHEELS],
                                    const double y_m[MMM_SIDECAR_N_WHEELS],
                                    const double kg[MMM_SIDECAR_N_WHEELS], double *mass_kg,
                                    double *x_cg_m, double *y_cg_m, MmmError *error)
{
  static const char *const keys[MMM_SIDECAR_N_WHEELS]
      = { "vehicle.masses.corner_weights.front_kg", "vehicle.masses.corner_weights.rear_kg",
          "vehicle.masses.corner_weights.side_kg" };
  double m = 0, mx = 0, my = 0;
  for (int i = 0; i < MMM_SIDECAR_N_WHEELS; i++)
    {
      if (!(kg[i] >= 0) || !isfinite (kg[i]))
        return mmm_error_set (error, MMM_ERROR_RANGE, NULL, 0, 0, keys[i],
                              "a corner weight must be 0 or more (is %g kg)", kg[i]);
      m += kg[i];
      mx += kg[i] * x_m[i];
      my += kg[i] * y_m[i];
    }
  if (!(m > 0))
    return mmm_error_set (error, MMM_ERROR_RANGE, NULL, 0, 0, keys[0],
                          "the corner weights add up to nothing");
  *mass_kg = m;
  *x_cg_m = mx / m;
  *y_cg_m = my / m;
  return MMM_OK;
}

/* The sidecar with the driver (m_v, x_v, y_v) from the setup's mass input. */
static MmmStatus
mmm_sidecar_model_vehicle_mass (MmmSidecarModel *sc, MmmError *error)
{
  const MmmSidecarParams *p = &sc->params;
  if (p->mass_input == MMM_SIDECAR_MASS_CG)
    {
      sc->vehicle_mass_kg = p->vehicle_mass_kg;
      sc->vehicle_x_m = p->vehicle_cg_x_m;
      sc->vehicle_y_m = p->vehicle_cg_y_m;
      if (!(sc->vehicle_mass_kg > 0))
        return mmm_sidecar_range (error, "vehicle.masses.vehicle_mass_kg",
                                  "the vehicle's mass with the driver must be positive (is %g "
                                  "kg)",
                                  sc->vehicle_mass_kg);
      return MMM_OK;
    }
  const double kg[MMM_SIDECAR_N_WHEELS]
      = { p->corner_front_kg, p->corner_rear_kg, p->corner_side_kg };
  double m_w, x_w, y_w;
  MmmStatus status = mmm_sidecar_cg_from_corner_weights (sc->wheel_x_m, sc->wheel_y_m, kg, &m_w,
                                                         &x_w, &y_w, error);
  if (status != MMM_OK)
    return status;
  if (p->corner_crew_on_board)
    {
      /* The scales carried the passenger at rest: take them out. */
      double m_v = m_w - p->passenger_mass_kg;
      if (!(m_v > 0))
        return mmm_sidecar_range (error, "vehicle.masses.passenger.mass_kg",
                                  "the passenger (%g kg) weighs at least as much as the whole "
                                  "weighed sidecar (%g kg)",
                                  p->passenger_mass_kg, m_w);
      sc->vehicle_mass_kg = m_v;
      sc->vehicle_x_m = (m_w * x_w - p->passenger_mass_kg * p->passenger_x_m) / m_v;
      sc->vehicle_y_m = (m_w * y_w - p->passenger_mass_kg * p->passenger_rest_y_m) / m_v;
    }
  else
    {
      if (!(p->driver_mass_kg >= 0))
        return mmm_sidecar_range (error, "vehicle.masses.corner_weights.driver_mass_kg",
                                  "the driver's mass must be 0 or more (is %g kg)",
                                  p->driver_mass_kg);
      double m_v = m_w + p->driver_mass_kg;
      sc->vehicle_mass_kg = m_v;
      sc->vehicle_x_m = (m_w * x_w + p->driver_mass_kg * p->driver_x_m) / m_v;
      sc->vehicle_y_m = (m_w * y_w + p->driver_mass_kg * p->driver_y_m) / m_v;
    }
  return MMM_OK;
}

/* Which side of the directed edge a -> b the point p lies on (> 0: left). */
static double
mmm_sidecar_cross (double ax, double ay, double bx, double by, double px, double py)
{
  return (bx - ax) * (py - ay) - (by - ay) * (px - ax);
}

static MmmStatus
mmm_sidecar_model_geometry (MmmSidecarModel *sc, MmmError *error)
{
  const double *x = sc->wheel_x_m, *y = sc->wheel_y_m;
  double area2 = mmm_sidecar_cross (x[0], y[0], x[1], y[1], x[2], y[2]);
  double longest = 0;
  for (int i = 0; i < 3; i++)
    longest = fmax (longest, hypot (x[(i + 1) % 3] - x[i], y[(i + 1) % 3] - y[i]));
  if (!(longest > 0) || !(fabs (area2) / longest >= MMM_SIDECAR_MIN_TRIANGLE_HEIGHT_M))
    return mmm_sidecar_range (error, "vehicle.wheels.side.y_m",
                              "the three wheels are in a line (the triangle they span is %.3g m "
                              "high, less than %.2g m): the loads would not be determinate; "
                              "move the side wheel away from the front-rear line",
                              longest > 0 ? fabs (area2) / longest : 0,
                              MMM_SIDECAR_MIN_TRIANGLE_HEIGHT_M);

  /* The inverse of A = [1 1 1; y1 y2 y3; x1 x2 x3] (cofactors / det), so the
   * loads are one matrix-vector product per evaluation. det(A) = area2. */
  double a[3][3] = { { 1, 1, 1 }, { y[0], y[1], y[2] }, { x[0], x[1], x[2] } };
  double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1])
               - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0])
               + a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  for (int i = 0; i < 3; i++)
    for (int j = 0; j < 3; j++)
      {
        /* inverse[i][j] = cofactor[j][i] / det */
        int r0 = (j + 1) % 3, r1 = (j + 2) % 3, c0 = (i + 1) % 3, c1 = (i + 2) % 3;
        sc->load_inverse[i][j] = (a[r0][c0] * a[r1][c1] - a[r0][c1] * a[r1][c0]) / det;
      }
  return MMM_OK;
}

/* The static CG (passenger at rest) must lie inside the wheel triangle, or
 * the sidecar falls over standing still. */
static MmmStatus
mmm_sidecar_model_check_cg (const MmmSidecarModel *sc, MmmError *error)
{
  const double *x = sc->wheel_x_m, *y = sc->wheel_y_m;
  double orient = mmm_sidecar_cross (x[0], y[0], x[1], y[1], x[2], y[2]) > 0 ? 1.0 : -1.0;
  for (int i = 0; i < 3; i++)
    {
      int j = (i + 1) % 3;
      double c = orient
                 * mmm_sidecar_cross (x[i], y[i], x[j], y[j], sc->static_cg_x_m, sc->static_cg_y_m);
      if (c < 0)
        {
          /* The front-rear edge is crossed sideways, the others mostly fore-aft. */
          bool lateral = (i == MMM_SIDECAR_FRONT && j == MMM_SIDECAR_REAR);
          const char *key
              = sc->params.mass_input == MMM_SIDECAR_MASS_CG
                    ? (lateral ? "vehicle.masses.vehicle_cg_y_m" : "vehicle.masses.vehicle_cg_x_m")
                    : "vehicle.masses.passenger.rest.y_m";
          return mmm_error_set (error, MMM_ERROR_RANGE, NULL, 0, 0, key,
                                "the CG with the passenger at rest, (x %.4g m, y %.4g m), lies "
                                "outside the triangle of the three wheels (beyond the %s-%s "
                                "edge): the sidecar would tip over standing still",
                                sc->static_cg_x_m, sc->static_cg_y_m, mmm_sidecar_wheel_name (i),
                                mmm_sidecar_wheel_name (j));
        }
    }
  return MMM_OK;
}

static MmmStatus
mmm_sidecar_model_check_passenger (const MmmSidecarModel *sc, MmmError *error)
{
  const MmmSidecarParams *p = &sc->params;
  double y_lo = INFINITY, y_hi = -INFINITY, x_lo = INFINITY, x_hi = -INFINITY;
  for (int i = 0; i < 3; i++)
    {
      y_lo = fmin (y_lo, sc->wheel_y_m[i]);
      y_hi = fmax (y_hi, sc->wheel_y_m[i]);
      x_lo = fmin (x_lo, sc->wheel_x_m[i]);
      x_hi = fmax (x_hi, sc->wheel_x_m[i]);
    }
  const double margin = MMM_SIDECAR_PASSENGER_MARGIN_M;
  if (!(p->passenger_mass_kg >= 0))
    return mmm_sidecar_range (error, "vehicle.masses.passenger.mass_kg",
                              "the passenger's mass must be 0 or more (is %g kg)",
                              p->passenger_mass_kg);
  if (!(p->passenger_x_m >= x_lo - margin && p->passenger_x_m <= x_hi + margin))
    return mmm_sidecar_range (error, "vehicle.masses.passenger.x_m",
                              "the passenger at x = %g m is outside the vehicle (more than %g m "
                              "beyond the wheels fore or aft)",
                              p->passenger_x_m, margin);
  struct
  {
    const char *y_key, *z_key;
    double y, z;
  } pos[3] = {
    { "vehicle.masses.passenger.rest.y_m", "vehicle.masses.passenger.rest.z_m",
      p->passenger_rest_y_m, p->passenger_rest_z_m },
    { "vehicle.masses.passenger.left_turn.y_m", "vehicle.masses.passenger.left_turn.z_m",
      p->passenger_left_y_m, p->passenger_left_z_m },
    { "vehicle.masses.passenger.right_turn.y_m", "vehicle.masses.passenger.right_turn.z_m",
      p->passenger_right_y_m, p->passenger_right_z_m },
  };
  for (int i = 0; i < 3; i++)
    {
      if (!(pos[i].y >= y_lo - margin && pos[i].y <= y_hi + margin))
        return mmm_error_set (error, MMM_ERROR_RANGE, NULL, 0, 0, pos[i].y_key,
                              "the passenger at y = %g m is outside the vehicle: the wheels span "
                              "y = %g to %g m, and a passenger may hang out at most %g m beyond",
                              pos[i].y, y_lo, y_hi, margin);
      if (!(pos[i].z >= 0 && pos[i].z <= 3.0))
        return mmm_sidecar_range (error, pos[i].z_key,
                                  "the passenger's height must lie between 0 and 3 m (is %g "
                                  "m)",
                                  pos[i].z);
    }
  if (!p->passenger_fixed && !(p->passenger_shift_g > 0))
    return mmm_sidecar_range (error, "vehicle.masses.passenger.ay_shift_g",
                              "the lateral acceleration of the passenger's full shift must be "
                              "positive (is %g g)",
                              p->passenger_shift_g);
  return MMM_OK;
}

MmmStatus
mmm_sidecar_model_init (MmmSidecarModel *sc, const MmmSidecarParams *params, MmmError *error)
{
  memset (sc, 0, sizeof *sc);
  sc->params = *params;
  const MmmSidecarParams *p = &sc->params;
  const MmmSidecarWheel *w[MMM_SIDECAR_N_WHEELS] = { &p->front, &p->rear, &p->side };
  for (int i = 0; i < MMM_SIDECAR_N_WHEELS; i++)
    {
      sc->wheel_x_m[i] = w[i]->x_m;
      sc->wheel_y_m[i] = w[i]->y_m;
      if (!isfinite (w[i]->x_m) || !isfinite (w[i]->y_m))
        return mmm_error_set (error, MMM_ERROR_RANGE, NULL, 0, 0, "vehicle.wheels",
                              "the %s wheel's position is not a finite number",
                              mmm_sidecar_wheel_name (i));
    }
  if (!(p->handlebar_ratio > 0))
    return mmm_sidecar_range (error, "vehicle.chassis.handlebar_ratio",
                              "the handlebar ratio must be positive (is %g)", p->handlebar_ratio);
  if (!(p->vehicle_cg_height_m > 0))
    return mmm_sidecar_range (error, "vehicle.masses.vehicle_cg_height_m",
                              "the CG height must be positive (is %g m)", p->vehicle_cg_height_m);
  if (!(p->air_density_kg_per_m3 >= 0))
    return mmm_sidecar_range (error, "vehicle.aerodynamics.air_density_kg_per_m3",
                              "the air density must not be negative (is %g)",
                              p->air_density_kg_per_m3);
  if (!isfinite (p->roll_gradient_deg_per_g))
    return mmm_sidecar_range (error, "vehicle.chassis.roll_gradient_deg_per_g",
                              "the roll gradient must be a finite number");
  MmmStatus status = mmm_sidecar_model_geometry (sc, error);
  if (status == MMM_OK)
    status = mmm_sidecar_model_check_passenger (sc, error);
  if (status == MMM_OK)
    status = mmm_sidecar_model_vehicle_mass (sc, error);
  if (status != MMM_OK)
    return status;
  sc->vehicle_h_m = p->vehicle_cg_height_m;
  sc->mass_kg = sc->vehicle_mass_kg + p->passenger_mass_kg;

  MmmSidecarMasses rest;
  mmm_sidecar_model_masses (sc, 0.0, &rest);
  sc->static_cg_x_m = rest.cg_x_m;
  sc->static_cg_y_m = rest.cg_y_m;
  sc->static_cg_h_m = rest.cg_h_m;
  status = mmm_sidecar_model_check_cg (sc, error);
  if (status != MMM_OK)
    return status;
  for (int i = 0; i < MMM_SIDECAR_N_WHEELS; i++)
    sc->left[i] = sc->wheel_y_m[i] - sc->static_cg_y_m >= 0;
  sc->wheelbase_m = fabs (sc->wheel_x_m[MMM_SIDECAR_FRONT] - sc->wheel_x_m[MMM_SIDECAR_REAR]);
  if (!(sc->wheelbase_m > 0))
    return mmm_sidecar_range (error, "vehicle.wheels.front.x_m",
                              "the front wheel must be ahead of the rear one (wheelbase %g m)",
                              sc->wheelbase_m);
  return MMM_OK;
}

void
mmm_sidecar_model_masses (const MmmSidecarModel *sc, double ay_mps2, MmmSidecarMasses *m)
{
  const MmmSidecarParams *p = &sc->params;
  double s = 0;
  if (!p->passenger_fixed && p->passenger_shift_g > 0)
    s = fmin (1.0, fabs (ay_mps2) / (p->passenger_shift_g * MMM_GRAVITY_MPS2));
  /* Left turns (Ay > 0) move the passenger towards the left-turn position. */
  double ty = ay_mps2 >= 0 ? p->passenger_left_y_m : p->passenger_right_y_m;
  double tz = ay_mps2 >= 0 ? p->passenger_left_z_m : p->passenger_right_z_m;
  m->passenger_y_m = p->passenger_rest_y_m + s * (ty - p->passenger_rest_y_m);
  m->passenger_z_m = p->passenger_rest_z_m + s * (tz - p->passenger_rest_z_m);
  double mv = sc->vehicle_mass_kg, mp = p->passenger_mass_kg, mt = mv + mp;
  m->cg_x_m = (mv * sc->vehicle_x_m + mp * p->passenger_x_m) / mt;
  m->cg_y_m = (mv * sc->vehicle_y_m + mp * m->passenger_y_m) / mt;
  m->cg_h_m = (mv * sc->vehicle_h_m + mp * m->passenger_z_m) / mt;
}

double
mmm_sidecar_model_downforce (const MmmSidecarModel *sc, double speed_mps)
{
  const MmmSidecarParams *p = &sc->params;
  return 0.5 * p->air_density_kg_per_m3 * p->downforce_cla_m2 * speed_mps * speed_mps;
}

double
mmm_sidecar_model_drag (const MmmSidecarModel *sc, double speed_mps)
{
  const MmmSidecarParams *p = &sc->params;
  return 0.5 * p->air_density_kg_per_m3 * p->drag_cda_m2 * speed_mps * speed_mps;
}

void
mmm_sidecar_model_loads (const MmmSidecarModel *sc, double downforce_n, double ay_mps2,
                         MmmSidecarLoads *loads)
{
  const MmmSidecarParams *p = &sc->params;
  MmmSidecarMasses *m = &loads->masses;
  mmm_sidecar_model_masses (sc, ay_mps2, m);
  double w = sc->mass_kg * MMM_GRAVITY_MPS2, d = downforce_n;
  /* The moment equations about the CG, rewritten in the chassis frame so the
   * matrix (wheel positions) stays constant while the CG moves. */
  double b[3] = { w + d, w * m->cg_y_m - sc->mass_kg * ay_mps2 * m->cg_h_m + d * p->cp_y_m,
                  w * m->cg_x_m + d * p->cp_x_m };
  loads->tipped = false;
  for (int i = 0; i < MMM_SIDECAR_N_WHEELS; i++)
    {
      double fz = sc->load_inverse[i][0] * b[0] + sc->load_inverse[i][1] * b[1]
                  + sc->load_inverse[i][2] * b[2];
      loads->fz_raw_n[i] = fz;
      loads->lifted[i] = fz < 0;
      loads->fz_n[i] = fz < 0 ? 0 : fz;
      loads->tipped = loads->tipped || fz < 0;
      loads->x_m[i] = sc->wheel_x_m[i] - m->cg_x_m;
      loads->y_m[i] = sc->wheel_y_m[i] - m->cg_y_m;
    }
}

double
mmm_sidecar_model_roll (const MmmSidecarModel *sc, double ay_mps2)
{
  return sc->params.roll_gradient_deg_per_g * MMM_DEG * ay_mps2 / MMM_GRAVITY_MPS2;
}

void
mmm_sidecar_model_camber (const MmmSidecarModel *sc, double roll_rad,
                          double gamma_v_rad[MMM_SIDECAR_N_WHEELS])
{
  const MmmSidecarParams *p = &sc->params;
  const MmmSidecarWheel *w[MMM_SIDECAR_N_WHEELS] = { &p->front, &p->rear, &p->side };
  double phi = roll_rad / MMM_DEG;
  for (int i = 0; i < MMM_SIDECAR_N_WHEELS; i++)
    gamma_v_rad[i] = w[i]->static_camber_rad
                     + (w[i]->roll_camber_c1 * phi + w[i]->roll_camber_c2 * phi * phi) * MMM_DEG;
}

/* The smallest raw load of the three at ay, and which wheel carries it. */
static double
mmm_sidecar_min_load (const MmmSidecarModel *sc, double downforce_n, double ay, int *wheel)
{
  MmmSidecarLoads loads;
  mmm_sidecar_model_loads (sc, downforce_n, ay, &loads);
  int k = 0;
  for (int i = 1; i < MMM_SIDECAR_N_WHEELS; i++)
    if (loads.fz_raw_n[i] < loads.fz_raw_n[k])
      k = i;
  if (wheel != NULL)
    *wheel = k;
  return loads.fz_raw_n[k];
}

bool
mmm_sidecar_model_tip_limit (const MmmSidecarModel *sc, double downforce_n, int sign,
                             double *ay_mps2, int *wheel)
{
  /* The loads are piecewise quadratic in Ay (the passenger's shift moves the
   * CG linearly up to Ay_shift): scan finely, then bisect the first crossing. */
  const double g = MMM_GRAVITY_MPS2, step = 0.005 * g, top = 5 * g;
  double s = sign >= 0 ? 1.0 : -1.0;
  double lo = 0;
  if (mmm_sidecar_min_load (sc, downforce_n, 0.0, wheel) < 0)
    {
      *ay_mps2 = 0;
      return true;
    }
  for (double hi = step; hi <= top + 1e-9; hi += step)
    {
      if (mmm_sidecar_min_load (sc, downforce_n, s * hi, NULL) < 0)
        {
          for (int it = 0; it < 60; it++)
            {
              double mid = 0.5 * (lo + hi);
              if (mmm_sidecar_min_load (sc, downforce_n, s * mid, NULL) < 0)
                hi = mid;
              else
                lo = mid;
            }
          *ay_mps2 = s * hi;
          mmm_sidecar_min_load (sc, downforce_n, s * hi, wheel);
          return true;
        }
      lo = hi;
    }
  return false;
}
