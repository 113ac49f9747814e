/* Roll stiffness from springs, bars and tyres (mmm-roll-springs.h) against
 * hand calculations, and `roll_stiffness_from: springs` through the setup
 * file: loaded, saved without the derived K_phi, loaded back the same. */
#include <math.h>

#include "mmm-roll-springs.h"
#include "mmm-setup-path.h"
#include "mmm-setup-yaml.h"
#include "test-study-common.h"

static void
test_hand_calculation (void)
{
  MmmRollSprings s = { 0 };
  s.spring_rate_n_per_m = 30e3; /* 30 N/mm */
  s.spring_motion_ratio = 0.8;
  s.arb_motion_ratio = 0.5;
  s.arb_shear_modulus_pa = 79.3e9;
  MmmRollSpringsAxle a;
  /* Springs alone, t = 1.2 m: k_w = 30000 * 0.64 = 19200 N/m, K = 19200 * 1.44 / 2. */
  mmm_roll_springs_axle (&s, 1.2, &a);
  MMM_CHECK_CLOSE (a.wheel_rate_n_per_m, 19200, 1e-14, 0);
  MMM_CHECK_CLOSE (a.roll_stiffness_nm_per_rad, 13824, 1e-14, 0);
  /* A bar by its rate: 100 N/mm at the links, MR 0.5: 100000 * 0.25 * 0.72 = 18000. */
  s.arb_rate_n_per_m = 100e3;
  mmm_roll_springs_axle (&s, 1.2, &a);
  MMM_CHECK_CLOSE (a.arb_roll_nm_per_rad, 18000, 1e-14, 0);
  MMM_CHECK_CLOSE (a.roll_stiffness_nm_per_rad, 31824, 1e-14, 0);
  /* By geometry: a solid 16 mm steel bar, 400 mm long, 80 mm arms:
     J = pi d^4 / 32 = 6.4340e-9 m^4, k_theta = G J / L = 1275.5 N·m/rad,
     k_bar = 2 k_theta / r^2 = 398 600 N/m, K_bar = k_bar 0.25 * 0.72. */
  s.arb_rate_n_per_m = 0;
  s.arb_diameter_m = 0.016;
  s.arb_length_m = 0.4;
  s.arb_arm_length_m = 0.08;
  mmm_roll_springs_axle (&s, 1.2, &a);
  double j = M_PI * pow (0.016, 4) / 32, k_theta = 79.3e9 * j / 0.4;
  MMM_CHECK_CLOSE (mmm_roll_springs_bar_torsion (&s), k_theta, 1e-14, 0);
  MMM_CHECK_CLOSE (k_theta, 1275.53, 1e-5, 0);
  MMM_CHECK_CLOSE (a.arb_rate_n_per_m, 2 * k_theta / 0.0064, 1e-14, 0);
  double k_bar_roll = 2 * k_theta / 0.0064 * 0.25 * 0.72;
  MMM_CHECK_CLOSE (a.arb_roll_nm_per_rad, k_bar_roll, 1e-14, 0);
  /* A 16/12 mm tube: J = pi (d^4 - di^4) / 32. */
  s.arb_inner_diameter_m = 0.012;
  MMM_CHECK_CLOSE (mmm_roll_springs_bar_torsion (&s),
                   79.3e9 * M_PI * (pow (0.016, 4) - pow (0.012, 4)) / 32 / 0.4, 1e-14, 0);
  s.arb_inner_diameter_m = 0;
  /* Tyres in series: 150 N/mm each, K_t = 150000 * 0.72 = 108000;
     1/K = 1/(K_s + K_bar) + 1/K_t. */
  s.tyre_vertical_stiffness_n_per_m = 150e3;
  mmm_roll_springs_axle (&s, 1.2, &a);
  double susp = 13824 + k_bar_roll;
  MMM_CHECK_CLOSE (a.tyre_roll_nm_per_rad, 108000, 1e-14, 0);
  MMM_CHECK_CLOSE (a.roll_stiffness_nm_per_rad, 1 / (1 / susp + 1 / 108000.0), 1e-14, 0);
  MMM_CHECK_CLOSE (a.roll_stiffness_nm_per_rad, 47743.6, 1e-5, 0);
}

static void
test_setup_file (const char *fsae_path)
{
  char *text = study_test_read (fsae_path);
  MMM_CHECK (text != NULL);
  if (text == NULL)
    return;
  /* The bundled car with springs in place of its K_phi values. */
  char *springs = study_test_replace (
      text,
      "    roll_stiffness_front_nm_per_deg: 480  # springs + anti-roll bar, at the wheels\n"
      "    roll_stiffness_rear_nm_per_deg: 400   # -> ~0.69 deg/g, TLLTD ~51 % (MODEL.md §5)\n",
      "    roll_stiffness_from: springs\n"
      "    springs:\n"
      "      front: {spring_rate_n_per_mm: 35, spring_motion_ratio: 1.0, arb_diameter_mm: 16,\n"
      "              arb_length_mm: 400, arb_arm_length_mm: 80, arb_motion_ratio: 0.5,\n"
      "              tyre_vertical_stiffness_n_per_mm: 120}\n"
      "      rear: {spring_rate_n_per_mm: 40, arb_rate_n_per_mm: 20,\n"
      "             tyre_vertical_stiffness_n_per_mm: 120}\n");
  MMM_CHECK (springs != NULL);
  char dir[4096];
  snprintf (dir, sizeof dir, "%s", fsae_path);
  *strrchr (dir, '/') = '\0';
  MmmSetup s, back;
  MmmError error;
  MmmStatus status
      = mmm_setup_load_string (springs, strlen (springs), "springs.yaml", dir, &s, &error);
  char buf[2048];
  MMM_CHECK_MSG (status == MMM_OK, "%s", mmm_error_format (&error, buf, sizeof buf));
  if (status == MMM_OK)
    {
      MmmRollSpringsAxle f, r;
      mmm_roll_springs_axle (&s.car.springs_front, 1.22, &f);
      mmm_roll_springs_axle (&s.car.springs_rear, 1.18, &r);
      MMM_CHECK (s.car.roll_stiffness_from == MMM_ROLL_STIFFNESS_SPRINGS);
      MMM_CHECK (s.car.roll_stiffness_front_nm_per_rad == f.roll_stiffness_nm_per_rad);
      MMM_CHECK (s.car.roll_stiffness_rear_nm_per_rad == r.roll_stiffness_nm_per_rad);
      /* rear by hand: (40000 * 1.18^2/2 + 20000 * 1.18^2/2) in series with 120000 * 1.18^2/2 */
      double h = 1.18 * 1.18 / 2, susp = 60000 * h, tyre = 120000 * h;
      MMM_CHECK_CLOSE (s.car.roll_stiffness_rear_nm_per_rad, 1 / (1 / susp + 1 / tyre), 1e-14, 0);
      /* A spring rate set by path recomputes K_phi. */
      MMM_CHECK (mmm_setup_set_by_path (&s, "vehicle.suspension.springs.rear.spring_rate_n_per_mm",
                                        50, &error)
                 == MMM_OK);
      susp = 70000 * h;
      MMM_CHECK_CLOSE (s.car.roll_stiffness_rear_nm_per_rad, 1 / (1 / susp + 1 / tyre), 1e-14, 0);
      char *saved = NULL;
      MMM_CHECK (mmm_setup_save_string (&s, &saved, &error) == MMM_OK);
      MMM_CHECK (saved != NULL && strstr (saved, "roll_stiffness_front_nm_per_deg") == NULL);
      MMM_CHECK (saved != NULL && strstr (saved, "roll_stiffness_from: springs") != NULL);
      if (saved != NULL
          && mmm_setup_load_string (saved, strlen (saved), "back.yaml", dir, &back, &error)
                 == MMM_OK)
        {
          MMM_CHECK (back.car.roll_stiffness_rear_nm_per_rad
                     == s.car.roll_stiffness_rear_nm_per_rad);
          MMM_CHECK (
              memcmp (&back.car.springs_front, &s.car.springs_front, sizeof s.car.springs_front)
              == 0);
          mmm_setup_clear (&back);
        }
      else
        MMM_CHECK_MSG (false, "%s", mmm_error_format (&error, buf, sizeof buf));
      free (saved);
      mmm_setup_clear (&s);
    }
  /* Both a K_phi and springs: refused at the K_phi's line. */
  char *both = study_test_replace (springs, "    roll_stiffness_from: springs\n",
                                   "    roll_stiffness_from: springs\n"
                                   "    roll_stiffness_front_nm_per_deg: 480\n");
  MMM_CHECK (mmm_setup_load_string (both, strlen (both), "both.yaml", dir, &s, &error)
             == MMM_ERROR_RANGE);
  MMM_CHECK (strstr (error.field, "roll_stiffness_front_nm_per_deg") != NULL);
  /* A bar by geometry without its length. */
  char *no_length = study_test_replace (springs, "arb_length_mm: 400, ", "");
  MMM_CHECK (mmm_setup_load_string (no_length, strlen (no_length), "bar.yaml", dir, &s, &error)
             == MMM_ERROR_RANGE);
  MMM_CHECK_MSG (strstr (error.field, "arb_length_mm") != NULL, "%s", error.field);
  /* Direct (the default) still needs its K_phi. */
  char *none = study_test_replace (text, "    roll_stiffness_front_nm_per_deg: 480", "    #");
  MMM_CHECK (mmm_setup_load_string (none, strlen (none), "none.yaml", dir, &s, &error)
             == MMM_ERROR_MISSING);
  free (none), free (no_length), free (both), free (springs), free (text);
}

int
main (void)
{
  char path[4096];
  study_test_data ("setups/fsae.yaml", path, sizeof path);
  test_hand_calculation ();
  test_setup_file (path);
  return mmm_test_finish ();
}
