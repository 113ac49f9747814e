/* MF6.1 against MFeval 4.3.1: every row of the shared reference CSVs.
 *
 * The folder comes from $MMM_TIR_REFERENCE_DIR (meson option tir_reference_dir);
 * when it or its files are absent the test is skipped, since the reference data
 * is not part of the project. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mmm-mf61.h"
#include "mmm-test.h"

#define MMM_REF_MAX_LINE 8192
#define MMM_REF_MAX_COLUMNS 64

typedef struct
{
  const char *name; /* column in the CSV */
  double rel_tol;
  double abs_tol; /* floor, in the column's unit */
  double max_abs; /* measured */
  double max_rel; /* measured, where |reference| > abs_tol */
  int index;
} MmmRefColumn;

static int
mmm_ref_split (char *line, char **cells, int max)
{
  int n = 0;
  line[strcspn (line, "\r\n")] = '\0';
  char *cursor = line;
  while (n < max)
    {
      cells[n++] = cursor;
      char *comma = strchr (cursor, ',');
      if (comma == NULL)
        break;
      *comma = '\0';
      cursor = comma + 1;
    }
  return n;
}

static int
mmm_ref_find (char **cells, int n, const char *name)
{
  for (int i = 0; i < n; i++)
    if (strcmp (cells[i], name) == 0)
      return i;
  return -1;
}

static double
mmm_ref_output (const MmmMf61Output *out, const char *name)
{
  if (strcmp (name, "Fx") == 0)
    return out->fx_n;
  if (strcmp (name, "Fy") == 0)
    return out->fy_n;
  if (strcmp (name, "Mx") == 0)
    return out->mx_nm;
  if (strcmp (name, "My") == 0)
    return out->my_nm;
  if (strcmp (name, "Mz") == 0)
    return out->mz_nm;
  if (strcmp (name, "t") == 0)
    return out->trail_m;
  if (strcmp (name, "Mzr") == 0)
    return out->mzr_nm;
  if (strcmp (name, "mux") == 0)
    return out->mu_x;
  if (strcmp (name, "muy") == 0)
    return out->mu_y;
  if (strcmp (name, "Kya") == 0)
    return out->kya_n_per_rad;
  if (strcmp (name, "Kxk") == 0)
    return out->kxk_n;
  return NAN;
}

static void
mmm_ref_check_file (const char *dir, const char *stem)
{
  char tir_path[2048], csv_path[2048];
  snprintf (tir_path, sizeof tir_path, "%s/%s.tir", dir, stem);
  snprintf (csv_path, sizeof csv_path, "%s/reference_%s.csv", dir, stem);

  MmmTirParams params;
  MmmError error;
  if (mmm_tir_load_file (tir_path, &params, &error) != MMM_OK)
    {
      char buf[2048];
      MMM_CHECK_MSG (0, "%s", mmm_error_format (&error, buf, sizeof buf));
      return;
    }
  static MmmMf61Tyre tyre;
  mmm_mf61_prepare (&tyre, &params);

  FILE *csv = fopen (csv_path, "r");
  MMM_CHECK_MSG (csv != NULL, "cannot open %s", csv_path);
  if (csv == NULL)
    return;

  /* Forces and moments: 1e-6 relative or 1e-3 N / N m, as the issue asks. The
   * other outputs get floors matched to their size (a trail is ~0.01 m). */
  MmmRefColumn cols[] = {
    { "Fx", 1e-6, 1e-3, 0, 0, -1 },  { "Fy", 1e-6, 1e-3, 0, 0, -1 },
    { "Mx", 1e-6, 1e-3, 0, 0, -1 },  { "My", 1e-6, 1e-3, 0, 0, -1 },
    { "Mz", 1e-6, 1e-3, 0, 0, -1 },  { "t", 1e-6, 1e-8, 0, 0, -1 },
    { "Mzr", 1e-6, 1e-5, 0, 0, -1 }, { "mux", 1e-6, 1e-9, 0, 0, -1 },
    { "muy", 1e-6, 1e-9, 0, 0, -1 }, { "Kya", 1e-6, 1e-3, 0, 0, -1 },
    { "Kxk", 1e-6, 1e-3, 0, 0, -1 },
  };
  const int n_cols = (int)(sizeof cols / sizeof cols[0]);
  static const char *input_names[] = { "Fz", "kappa", "alpha_rad", "gamma_rad", "phit", "Vx", "P" };
  int input_index[7];

  char line[MMM_REF_MAX_LINE];
  char *cells[MMM_REF_MAX_COLUMNS];
  if (fgets (line, sizeof line, csv) == NULL)
    {
      MMM_CHECK_MSG (0, "%s is empty", csv_path);
      fclose (csv);
      return;
    }
  int n_header = mmm_ref_split (line, cells, MMM_REF_MAX_COLUMNS);
  for (int i = 0; i < 7; i++)
    {
      input_index[i] = mmm_ref_find (cells, n_header, input_names[i]);
      MMM_CHECK_MSG (input_index[i] >= 0, "%s: no column %s", csv_path, input_names[i]);
    }
  for (int c = 0; c < n_cols; c++)
    {
      cols[c].index = mmm_ref_find (cells, n_header, cols[c].name);
      MMM_CHECK_MSG (cols[c].index >= 0, "%s: no column %s", csv_path, cols[c].name);
    }

  int rows = 0, line_no = 1;
  while (fgets (line, sizeof line, csv) != NULL)
    {
      line_no++;
      int n = mmm_ref_split (line, cells, MMM_REF_MAX_COLUMNS);
      if (n != n_header)
        {
          MMM_CHECK_MSG (0, "%s:%d: %d cells, header has %d", csv_path, line_no, n, n_header);
          continue;
        }
      double v[7];
      for (int i = 0; i < 7; i++)
        v[i] = strtod (cells[input_index[i]], NULL);
      MmmMf61Input in = { .fz_n = v[0],
                          .kappa = v[1],
                          .alpha_rad = v[2],
                          .gamma_rad = v[3],
                          .phit_per_m = v[4],
                          .vx_mps = v[5],
                          .pressure_pa = v[6] };
      MmmMf61Output out;
      mmm_mf61_eval (&tyre, &in, NULL, &out);
      rows++;
      for (int c = 0; c < n_cols; c++)
        {
          double ref = strtod (cells[cols[c].index], NULL);
          if (isnan (ref))
            continue;
          double got = mmm_ref_output (&out, cols[c].name);
          double err = fabs (got - ref);
          double tol = fmax (cols[c].abs_tol, cols[c].rel_tol * fabs (ref));
          MMM_CHECK_MSG (err <= tol, "%s:%d (%s): %s = %.17g, reference %.17g", csv_path, line_no,
                         cells[0], cols[c].name, got, ref);
          if (err > cols[c].max_abs)
            cols[c].max_abs = err;
          if (fabs (ref) > cols[c].abs_tol && err / fabs (ref) > cols[c].max_rel)
            cols[c].max_rel = err / fabs (ref);
        }
    }
  fclose (csv);
  MMM_CHECK_MSG (rows > 100, "%s: only %d rows", csv_path, rows);

  printf ("%s: %d rows; max error per column (absolute, relative):\n", stem, rows);
  for (int c = 0; c < n_cols; c++)
    printf ("  %-4s %10.3g %10.3g\n", cols[c].name, cols[c].max_abs, cols[c].max_rel);
}

int
main (void)
{
  const char *dir = getenv ("MMM_TIR_REFERENCE_DIR");
  if (dir == NULL || dir[0] == '\0')
    MMM_TEST_SKIP ("MMM_TIR_REFERENCE_DIR is not set");
  static const char *stems[] = { "FSAE_Defaults", "MagicFormula61_Parameters" };
  for (size_t i = 0; i < sizeof stems / sizeof stems[0]; i++)
    {
      char path[2048];
      FILE *f;
      snprintf (path, sizeof path, "%s/%s.tir", dir, stems[i]);
      if ((f = fopen (path, "r")) == NULL)
        MMM_TEST_SKIP ("reference file %s is absent", path);
      fclose (f);
      snprintf (path, sizeof path, "%s/reference_%s.csv", dir, stems[i]);
      if ((f = fopen (path, "r")) == NULL)
        MMM_TEST_SKIP ("reference file %s is absent", path);
      fclose (f);
    }
  for (size_t i = 0; i < sizeof stems / sizeof stems[0]; i++)
    mmm_ref_check_file (dir, stems[i]);
  return mmm_test_finish ();
}
