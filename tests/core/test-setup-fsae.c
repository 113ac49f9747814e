/* The bundled data/setups/fsae.yaml is what data/setups/README.md says it is:
 * a typical Formula SAE car of about 2025 on the bundled tyre, with the seed
 * tool's grid. The derived figures (roll gradient, TLLTD, sprung mass) are
 * computed here from MODEL.md §5 independently of the vehicle model. */
#include <math.h>

#include "test-setup-common.h"

#define IN_RANGE(x, lo, hi)                                                                        \
  MMM_CHECK_MSG ((x) >= (lo) && (x) <= (hi), "%s = %g, expected %g..%g", #x, (double)(x),          \
                 (double)(lo), (double)(hi))

int
main (void)
{
  const char *datadir = getenv ("MMM_DATADIR");
  if (datadir == NULL)
    MMM_TEST_SKIP ("MMM_DATADIR is not set (run through meson test)");
  char path[1024], buf[1200];
  snprintf (path, sizeof path, "%s/setups/fsae.yaml", datadir);
  MmmSetup s;
  MmmError error;
  MmmStatus status = mmm_setup_load_file (path, &s, &error);
  MMM_CHECK_MSG (status == MMM_OK, "%s", mmm_error_format (&error, buf, sizeof buf));
  if (status != MMM_OK)
    return mmm_test_finish ();
  const MmmCarParams *c = &s.car;
  const double deg = M_PI / 180, g = 9.80665;

  /* Mass, geometry, CG. */
  IN_RANGE (c->mass_kg, 270, 290);
  IN_RANGE (c->front_weight_fraction, 0.45, 0.49);
  IN_RANGE (c->cg_height_m, 0.26, 0.30);
  IN_RANGE (c->wheelbase_m, 1.525, 1.60); /* FSAE rules: at least 1525 mm */
  IN_RANGE (c->track_front_m, 1.15, 1.25);
  IN_RANGE (c->track_rear_m, 1.12, 1.22);
  IN_RANGE (c->unsprung_mass_front_kg, 16, 20);
  IN_RANGE (c->unsprung_mass_rear_kg, 16, 20);
  IN_RANGE (c->yaw_inertia_kgm2, 80, 130);

  /* MODEL.md §5 from the setup's numbers. */
  double m = c->mass_kg, l = c->wheelbase_m;
  double m_uf = c->unsprung_mass_front_kg, m_ur = c->unsprung_mass_rear_kg;
  double m_s = m - m_uf - m_ur;
  double a = l * (1 - c->front_weight_fraction);
  double a_s = (m * a - m_ur * l) / m_s, b_s = l - a_s;
  double h_s = (m * c->cg_height_m - m_uf * c->unsprung_cg_height_front_m
                - m_ur * c->unsprung_cg_height_rear_m)
               / m_s;
  double z_rf = c->roll_centre_height_front_m, z_rr = c->roll_centre_height_rear_m;
  double h2 = h_s - (z_rf + (z_rr - z_rf) * a_s / l);
  double k_f = c->roll_stiffness_front_nm_per_rad, k_r = c->roll_stiffness_rear_nm_per_rad;
  double phi_per_ay = m_s * h2 / (k_f + k_r - m_s * g * h2);
  double roll_gradient_deg_per_g = phi_per_ay * g / deg;
  double ay = g, phi = phi_per_ay * ay;
  double df = (m_uf * ay * c->unsprung_cg_height_front_m + m_s * ay * (b_s / l) * z_rf + k_f * phi)
              / c->track_front_m;
  double dr = (m_ur * ay * c->unsprung_cg_height_rear_m + m_s * ay * (a_s / l) * z_rr + k_r * phi)
              / c->track_rear_m;
  double tlltd = 100 * df / (df + dr);
  IN_RANGE (roll_gradient_deg_per_g, 0.5, 1.0);
  IN_RANGE (tlltd, 47, 55);
  IN_RANGE (z_rf, 0.02, 0.04);
  IN_RANGE (z_rr, 0.04, 0.06);
  /* What the notes and the README promise. */
  MMM_CHECK_CLOSE (roll_gradient_deg_per_g, 0.69, 0, 0.01);
  MMM_CHECK_CLOSE (tlltd, 50.8, 0, 0.1);

  /* Steering: ~0.22 road-wheel deg per handwheel deg, slight pro-Ackermann,
     right wheel the mirror of the left (MODEL.md §4). */
  MMM_CHECK (c->steering_mode == MMM_STEERING_QUADRATIC);
  IN_RANGE (c->steer_left_c1, 0.2, 0.25);
  MMM_CHECK (c->steer_right_c1 == c->steer_left_c1 && c->steer_right_c2 == -c->steer_left_c2);
  double ackermann_at_80 = 2 * c->steer_left_c2 * 80 * 80; /* inside minus outside, deg */
  IN_RANGE (ackermann_at_80, 0.2, 2.0);
  /* The ratio/Ackermann pair describes the same map to 5 %. */
  double c2_from_ratio = c->ackermann_factor * (c->track_front_m / (2 * l)) * c->steering_ratio
                         * c->steering_ratio * deg;
  MMM_CHECK_CLOSE (c2_from_ratio, c->steer_left_c2, 0.05, 0);
  MMM_CHECK (c->steering_ratio == c->steer_left_c1);

  /* Alignment and camber kinematics. */
  IN_RANGE (c->static_camber_front_rad / deg, -2.0, -1.0);
  IN_RANGE (c->static_camber_rear_rad / deg, -1.5, -0.5);
  IN_RANGE (fabs (c->static_toe_front_rad / deg), 0, 0.3);
  IN_RANGE (fabs (c->static_toe_rear_rad / deg), 0, 0.3);
  IN_RANGE (c->roll_camber_front_c1, -0.8, -0.6);
  IN_RANGE (c->roll_camber_rear_c1, -0.8, -0.6);
  IN_RANGE (c->kpi_front_c0_deg, 5, 8);
  IN_RANGE (c->caster_front_c0_deg, 4, 6);

  /* Aero. */
  IN_RANGE (c->downforce_cla_m2, 2.5, 3.5);
  IN_RANGE (c->aero_balance_front, 0.40, 0.50);
  IN_RANGE (c->drag_cda_m2, 1.2, 1.6);
  MMM_CHECK (!c->rear_axle_driven);

  /* Tyres: the bundled slick on every corner. */
  const MmmTyreSpec *tyres[2] = { &c->tyre_front, &c->tyre_rear };
  for (int i = 0; i < 2; i++)
    {
      MMM_CHECK (tyres[i]->model == MMM_TYRE_MODEL_MF61);
      MMM_CHECK (strcmp (tyres[i]->tir_file, "../tyres/fsae-10in-slick.tir") == 0);
      MMM_CHECK (tyres[i]->tir.fittyp == 61);
      IN_RANGE (tyres[i]->pressure_pa, 80000, 86000);
      IN_RANGE (tyres[i]->friction_scale, 1.0, 1.0);
      MMM_CHECK (tyres[i]->mirror == MMM_TYRE_MIRROR_AUTO);
      /* The pressure is within the file's valid range. */
      MMM_CHECK (tyres[i]->pressure_pa >= tyres[i]->tir.PRESMIN
                 && tyres[i]->pressure_pa <= tyres[i]->tir.PRESMAX);
    }

  /* The seed tool's grid. */
  const MmmSimulation *sim = &s.simulation;
  MMM_CHECK_CLOSE (sim->speed_mps * 3.6, 70, 1e-12, 0);
  MMM_CHECK (sim->delta_min_deg == -80 && sim->delta_step_deg == 5 && sim->delta_max_deg == 80);
  MMM_CHECK (sim->beta_min_deg == -6 && sim->beta_step_deg == 0.5 && sim->beta_max_deg == 6);
  MMM_CHECK (sim->tolerance_mps2 == 1e-6 && sim->max_iterations == 200);
  MMM_CHECK (!sim->use_tyre_limits);

  MMM_CHECK (strstr (s.name, "FSAE") != NULL);
  MMM_CHECK (s.notes != NULL && strstr (s.notes, "Not a specific team's car") != NULL);
  mmm_setup_clear (&s);
  return mmm_test_finish ();
}
