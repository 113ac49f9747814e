/* src/adapt's grid.csv and steady_state.csv writers on a synthetic grid: a non-finite number
 * (a failed point's best estimate) is an empty field, never "nan" or "inf", and the row keeps
 * its columns; finite numbers keep their %.10g. */
#define _POSIX_C_SOURCE 200809L
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mmm-results-csv.h"
#include "mmm-test.h"

/* out's text after writer; malloc'd. */
static char *
test_results_text (const MmmGrid *grid, const MmmSteadyStateLine *line)
{
  char *buffer = NULL;
  size_t size = 0;
  FILE *out = open_memstream (&buffer, &size);
  MMM_CHECK (out != NULL);
  if (out == NULL)
    return NULL;
  MMM_CHECK ((grid != NULL ? mmm_results_write_grid_csv (out, grid)
                           : mmm_results_write_steady_state_csv (out, line))
             == 0);
  MMM_CHECK (fclose (out) == 0);
  return buffer;
}

static int
test_results_commas (const char *line)
{
  int n = 0;
  for (const char *p = line; *p != '\0' && *p != '\n'; p++)
    n += *p == ',';
  return n;
}

static void
test_results_grid (void)
{
  MmmGrid *grid = mmm_grid_new (1, 2);
  MMM_CHECK (grid != NULL);
  if (grid == NULL)
    return;
  grid->n_wheels = 1;
  strcpy (grid->wheel_names[0], "fl");
  MmmPoint *good = &grid->points[0], *failed = &grid->points[1];
  good->delta_deg = 1.5;
  good->beta_deg = -0.25;
  good->ay_mps2 = 9.80665;
  good->ay_g = 1;
  good->converged = true;
  good->wheels[0].fz_n = 700;
  failed->delta_deg = 1.5;
  failed->beta_deg = 0.25;
  failed->ay_mps2 = NAN;
  failed->ay_g = NAN;
  failed->n_nm = INFINITY;
  failed->cn = -NAN;
  failed->wheels[0].fy_n = NAN;
  failed->iterations = 50;

  char *text = test_results_text (grid, NULL);
  if (text != NULL)
    {
      MMM_CHECK_MSG (strstr (text, "nan") == NULL && strstr (text, "inf") == NULL, "%s", text);
      const char *row1 = strchr (text, '\n') + 1, *row2 = strchr (row1, '\n') + 1;
      MMM_CHECK (test_results_commas (text) == 14);
      MMM_CHECK (test_results_commas (row1) == 14 && test_results_commas (row2) == 14);
      MMM_CHECK_MSG (strncmp (row1, "1.5,-0.25,9.80665,1,0,0,1,0,0,700,0,0,0,0,0\n", 44) == 0, "%s",
                     row1);
      MMM_CHECK_MSG (strcmp (row2, "1.5,0.25,,,,,0,50,0,0,0,0,0,,0\n") == 0, "%s", row2);
    }
  free (text);
  mmm_grid_free (grid);
}

static void
test_results_steady_state (void)
{
  MmmSteadyStatePoint points[1] = { {
      .delta_deg = 2,
      .ay_mps2 = NAN,
      .beta_deg = 0.5,
      .si_available = true,
      .stability_index_per_g = NAN,
      .ay_g = NAN,
      .radius_available = true,
      .radius_m = INFINITY,
      .n_residual_nm = NAN,
      .dn_dbeta_nm_per_deg = 12.5,
      .flags = 4,
  } };
  MmmSteadyStateLine line = { .n_points = 1, .points = points };
  char *text = test_results_text (NULL, &line);
  if (text != NULL)
    {
      const char *row = strchr (text, '\n') + 1;
      MMM_CHECK_MSG (strcmp (row, "2,,0.5,,,0,0,,,12.5,4\n") == 0, "%s", row);
    }
  free (text);
}

int
main (void)
{
  test_results_grid ();
  test_results_steady_state ();
  return mmm_test_finish ();
}
