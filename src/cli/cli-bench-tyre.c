/* mmm-cli bench, tyre part: nanoseconds per MF6.1 evaluation on the bundled tyre.
 *
 * The points vary load, slip ratio, slip angle, inclination and speed from one
 * call to the next (a fixed pseudo-random set), so branch prediction cannot
 * learn a repeating path; every output feeds a checksum that is printed, so the
 * compiler cannot drop the work. Timing is CLOCK_MONOTONIC on the calling
 * thread; the best of several rounds is reported with the median, since other
 * processes on the machine only ever add time. */
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "mmm-cli.h"
#include "mmm-data-path.h"
#include "mmm-mf61.h"

#define MMM_BENCH_TYRE_POINTS 4096
#define MMM_BENCH_TYRE_ROUNDS 31

static double
mmm_cli_bench_tyre_now (void)
{
  struct timespec ts;
  clock_gettime (CLOCK_MONOTONIC, &ts);
  return ts.tv_sec + 1e-9 * ts.tv_nsec;
}

static int
mmm_cli_bench_tyre_compare (const void *a, const void *b)
{
  double x = *(const double *)a, y = *(const double *)b;
  return (x > y) - (x < y);
}

/* A uniform number in [0, 1) from a small LCG: reproducible, no libc state. */
static double
mmm_cli_bench_tyre_random (unsigned *state)
{
  *state = *state * 1103515245u + 12345u;
  return (*state >> 8) / 16777216.0;
}

int
mmm_cli_bench_tyre (FILE *out)
{
  char path[4096];
  mmm_data_path ("tyres/fsae-10in-slick.tir", path, sizeof path);
  MmmTirParams params;
  MmmError error;
  if (mmm_tir_load_file (path, &params, &error) != MMM_OK)
    {
      char buf[2048];
      fprintf (stderr, "mmm-cli: %s\n", mmm_error_format (&error, buf, sizeof buf));
      return 1;
    }
  MmmMf61Tyre *tyre = malloc (sizeof *tyre);
  MmmMf61Input *points = malloc (sizeof *points * MMM_BENCH_TYRE_POINTS);
  if (tyre == NULL || points == NULL)
    {
      free (tyre);
      free (points);
      fprintf (stderr, "mmm-cli: out of memory\n");
      return 1;
    }
  mmm_mf61_prepare (tyre, &params);

  /* Combined slip everywhere: loads 0.3-1.8 FNOMIN, kappa +-0.15, alpha +-12 deg,
   * gamma +-4 deg, 8-25 m/s, the file's inflation pressure (an MMM run uses one). */
  unsigned state = 20240611u;
  for (int i = 0; i < MMM_BENCH_TYRE_POINTS; i++)
    {
      points[i].fz_n = params.FNOMIN * (0.3 + 1.5 * mmm_cli_bench_tyre_random (&state));
      points[i].kappa = 0.3 * (mmm_cli_bench_tyre_random (&state) - 0.5);
      points[i].alpha_rad = 0.4189 * (mmm_cli_bench_tyre_random (&state) - 0.5);
      points[i].gamma_rad = 0.1396 * (mmm_cli_bench_tyre_random (&state) - 0.5);
      points[i].vx_mps = 8 + 17 * mmm_cli_bench_tyre_random (&state);
      points[i].phit_per_m = 0;
      points[i].pressure_pa = 0;
    }

  double full_ns[MMM_BENCH_TYRE_ROUNDS], forces_ns[MMM_BENCH_TYRE_ROUNDS];
  double checksum = 0;
  for (int round = 0; round < MMM_BENCH_TYRE_ROUNDS; round++)
    {
      double t0 = mmm_cli_bench_tyre_now ();
      for (int i = 0; i < MMM_BENCH_TYRE_POINTS; i++)
        {
          MmmMf61Output o;
          mmm_mf61_eval (tyre, &points[i], NULL, &o);
          checksum += o.fx_n + o.fy_n + o.mx_nm + o.my_nm + o.mz_nm + o.trail_m + o.mzr_nm + o.mu_x
                      + o.mu_y + 1e-3 * (o.kya_n_per_rad + o.kxk_n) + o.flags;
        }
      double t1 = mmm_cli_bench_tyre_now ();
      for (int i = 0; i < MMM_BENCH_TYRE_POINTS; i++)
        {
          MmmMf61Forces f;
          mmm_mf61_eval_forces (tyre, &points[i], NULL, &f);
          checksum += f.fx_n + f.fy_n + f.mz_nm + f.my_nm + f.flags;
        }
      double t2 = mmm_cli_bench_tyre_now ();
      full_ns[round] = (t1 - t0) * 1e9 / MMM_BENCH_TYRE_POINTS;
      forces_ns[round] = (t2 - t1) * 1e9 / MMM_BENCH_TYRE_POINTS;
    }
  qsort (full_ns, MMM_BENCH_TYRE_ROUNDS, sizeof full_ns[0], mmm_cli_bench_tyre_compare);
  qsort (forces_ns, MMM_BENCH_TYRE_ROUNDS, sizeof forces_ns[0], mmm_cli_bench_tyre_compare);

  fprintf (out, "Tyre model: MF6.1 steady state, %s\n", path);
  fprintf (out, "  %d varied combined-slip points x %d rounds, one thread; best (median):\n",
           MMM_BENCH_TYRE_POINTS, MMM_BENCH_TYRE_ROUNDS);
  fprintf (out, "  full evaluation, every output  %8.1f ns  (%.1f ns)\n", full_ns[0],
           full_ns[MMM_BENCH_TYRE_ROUNDS / 2]);
  fprintf (out, "  forces only (Fx, Fy, Mz, My)   %8.1f ns  (%.1f ns)\n", forces_ns[0],
           forces_ns[MMM_BENCH_TYRE_ROUNDS / 2]);
  fprintf (out, "  checksum %.10e\n", checksum);
  free (points);
  free (tyre);
  return 0;
}
