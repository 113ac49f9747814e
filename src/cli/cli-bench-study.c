/* mmm-cli bench: a study's throughput — 100 variants of the bundled car at
 * its default grid, each the whole pipeline (grid, steady-state line, KPIs),
 * on every processor (the target: under a second on two cores). */
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "mmm-parallel.h"
#include "mmm-study-runner.h"
#include "mmm-cli.h"
#include "mmm-data-path.h"

#define MMM_CLI_BENCH_STUDY_VARIANTS 100

static double
mmm_cli_bench_study_now (void)
{
  struct timespec t;
  clock_gettime (CLOCK_MONOTONIC, &t);
  return t.tv_sec + 1e-9 * t.tv_nsec;
}

int
mmm_cli_bench_study (FILE *out)
{
  char path[4096];
  mmm_data_path ("setups/fsae.yaml", path, sizeof path);
  /* The study in memory: the front roll stiffness share over 100 values. */
  char text[5000];
  snprintf (text, sizeof text,
            "mmm_study: 1\nname: bench\nsetup: %s\nparameters:\n"
            "  - path: derived.roll_stiffness_front_share_pct\n"
            "    range: {min: 40, step: 0.15, max: 54.85}\n",
            path);
  MmmStudy *study = calloc (1, sizeof *study);
  MmmError error;
  mmm_error_clear (&error);
  if (study == NULL
      || mmm_study_load_string (text, strlen (text), "bench.yaml", ".", study, &error) != MMM_OK)
    {
      char buf[2048];
      fprintf (out, "study: cannot set up the benchmark: %s\n",
               mmm_error_format (&error, buf, sizeof buf));
      free (study);
      return 1;
    }
  int threads = mmm_parallel_online_cpus ();
  MmmStudyRunnerResult result;
  double start = mmm_cli_bench_study_now ();
  clock_t cpu_start = clock ();
  int status = mmm_study_runner_run (study, &study->sweeps[0], threads, false, NULL, NULL, &result);
  double seconds = mmm_cli_bench_study_now () - start;
  /* Processor time too: on a loaded machine the wall time says little. */
  double cpu = (double)(clock () - cpu_start) / CLOCKS_PER_SEC;
  int ok = 0;
  for (int v = 0; status == 0 && v < result.n_variants; v++)
    ok += result.variants[v].ok;
  fprintf (out,
           "study (%s, default grid, grid + steady-state line + KPIs per variant):\n"
           "  %d variants on %d thread%s     %.3f s   %.1f ms per variant   (%d ran; %.3f s "
           "of processor time, %.3f s on %d idle cores)\n",
           study->base.name, result.n_variants, threads, threads == 1 ? "" : "s", seconds,
           1e3 * seconds / (result.n_variants > 0 ? result.n_variants : 1), ok, cpu, cpu / threads,
           threads);
  if (status == 0)
    mmm_study_runner_result_clear (&result);
  mmm_study_clear (study);
  free (study);
  return status != 0 || ok != MMM_CLI_BENCH_STUDY_VARIANTS;
}
