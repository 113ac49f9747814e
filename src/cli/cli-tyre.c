/* mmm-cli tyre: inspect a .tir file and evaluate its MF6.1 model from the shell.
 *
 *   tyre info FILE.tir                      what the file describes
 *   tyre eval FILE.tir --in P.csv --out R.csv   every row of a CSV of operating points
 *   tyre curve FILE.tir [...]               Fy/Mz(alpha) and Fx(kappa) sweeps as tidy CSV */
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli-csv.h"
#include "cli-plots.h"
#include "cli-tyre-plot.h"
#include "mmm-cli.h"
#include "mmm-mf61.h"

#define MMM_CLI_DEG (M_PI / 180.0)
#define MMM_CLI_PSI_PA 6894.757293168

static const char mmm_cli_tyre_usage[]
    = "Usage: mmm-cli tyre info FILE.tir\n"
      "       mmm-cli tyre eval FILE.tir --in POINTS.csv [--out RESULTS.csv] [--limits] "
      "[--mirror]\n"
      "       mmm-cli tyre curve FILE.tir [--fz N,N,...] [--camber DEG] [--pressure KPA]\n"
      "                          [--out FILE.csv] [--limits] [--mirror]\n"
      "                          [--plot FILE.png|svg|pdf] [--size WxH]\n"
      "Run 'mmm-cli tyre COMMAND --help' for details.\n";

static const char mmm_cli_tyre_info_help[]
    = "Usage: mmm-cli tyre info FILE.tir\n\n"
      "Prints the model (FITTYP), the side the tyre was fitted for, its dimensions,\n"
      "nominal load and pressure, the valid ranges of load, slip, inclination and\n"
      "pressure, the scaling factors that are not 1, and every key the file left\n"
      "out together with the default mmm used for it.\n";

static const char mmm_cli_tyre_eval_help[]
    = "Usage: mmm-cli tyre eval FILE.tir --in POINTS.csv [--out RESULTS.csv] [--limits] "
      "[--mirror]\n\n"
      "Evaluates the steady-state MF6.1 model at every row of POINTS.csv ('-' reads\n"
      "standard input). The header must name at least the columns\n"
      "  Fz (N), kappa (-), alpha_rad, gamma_rad, Vx (m/s), P (Pa; 0 = the file's INFLPRES)\n"
      "in any order; phit (1/m) is optional and must be 0 (turn slip is not modelled).\n"
      "Axes are ISO-W as in the .tir file: alpha > 0 gives Fy < 0.\n\n"
      "RESULTS.csv ('-' or no --out: standard output) repeats every input column, in\n"
      "order, and adds Fx,Fy,Mx,My,Mz,t,Mzr,mux,muy,Kya,Kxk with 17 significant\n"
      "digits. An input column with one of those names is replaced in place by mmm's\n"
      "value; any other column (Re, omega, ...) is copied through unchanged, so the\n"
      "reference CSVs of MFeval can be fed straight in.\n\n"
      "  --limits   clamp inputs to the file's ranges as MF-Tool does (default: evaluate\n"
      "             as given); either way rows outside the ranges are counted on stderr\n"
      "  --mirror   use the tyre on the side opposite its TYRESIDE\n";

static const char mmm_cli_tyre_curve_help[]
    = "Usage: mmm-cli tyre curve FILE.tir [--fz N,N,...] [--camber DEG] [--pressure KPA]\n"
      "                          [--out FILE.csv] [--limits] [--mirror]\n"
      "                          [--plot FILE.png|svg|pdf] [--size WxH]\n\n"
      "Writes tidy CSV with the columns\n"
      "  sweep,fz_n,camber_deg,pressure_kpa,alpha_deg,kappa,fx_n,fy_n,mz_nm\n"
      "for two sweeps at every load: sweep=lateral, alpha from -15 to 15 deg in 0.5 deg\n"
      "steps at kappa = 0; sweep=longitudinal, kappa from -0.3 to 0.3 in 0.01 steps at\n"
      "alpha = 0. Speed is the file's LONGVL.\n\n"
      "  --fz N,N,...     loads in N (default: 0.5, 1 and 1.5 times FNOMIN)\n"
      "  --camber DEG     inclination, ISO-W (default 0)\n"
      "  --pressure KPA   inflation pressure (default: the file's INFLPRES)\n"
      "  --out FILE.csv   write there instead of standard output\n"
      "  --limits, --mirror   as for 'tyre eval'\n"
      "  --plot FILE.EXT  also plot the sweeps, one curve per load, into three files:\n"
      "                   FILE-fy.EXT (Fy vs alpha), FILE-mz.EXT (Mz vs alpha) and\n"
      "                   FILE-fx.EXT (Fx vs kappa); EXT is png, svg or pdf. Without\n"
      "                   --out no CSV is written then.\n"
      "  --size WxH       plot size, px for PNG and SVG, pt for PDF (default 1280x800)\n";

static int
mmm_cli_tyre_bad_usage (const char *message, const char *arg)
{
  if (message != NULL)
    fprintf (stderr, "mmm-cli tyre: %s%s%s\n", message, arg ? " " : "", arg ? arg : "");
  fputs (mmm_cli_tyre_usage, stderr);
  return 2;
}

static int
mmm_cli_tyre_is_help (const char *arg)
{
  return strcmp (arg, "--help") == 0 || strcmp (arg, "-h") == 0;
}

static int
mmm_cli_tyre_load (const char *path, MmmTirParams *params)
{
  MmmError error;
  if (mmm_tir_load_file (path, params, &error) != MMM_OK)
    {
      char buf[2048];
      fprintf (stderr, "mmm-cli: %s\n", mmm_error_format (&error, buf, sizeof buf));
      return 0;
    }
  return 1;
}

/* Opens FILE for writing, "-" being standard output. */
static FILE *
mmm_cli_tyre_open_out (const char *path)
{
  if (path == NULL || strcmp (path, "-") == 0)
    return stdout;
  FILE *out = fopen (path, "w");
  if (out == NULL)
    fprintf (stderr, "mmm-cli: %s: cannot write: %s\n", path, strerror (errno));
  return out;
}

/* Closes what mmm_cli_tyre_open_out opened; 0 when a write failed somewhere. */
static int
mmm_cli_tyre_close_out (FILE *out, const char *path)
{
  int ok = !ferror (out);
  if (out == stdout)
    ok = fflush (out) == 0 && ok;
  else
    ok = fclose (out) == 0 && ok;
  if (!ok)
    fprintf (stderr, "mmm-cli: %s: write error\n", path != NULL ? path : "standard output");
  return ok;
}

/* ---- tyre info ---------------------------------------------------------- */

/* The arguments eval and curve share: --limits, --mirror and the .tir file.
 * Returns 1 when a was one of them; 0 with *status set for bad usage. */
static int
mmm_cli_tyre_common_arg (const char *a, MmmMf61Options *options, const char **tir, int *status)
{
  if (strcmp (a, "--limits") == 0)
    options->use_limits = true;
  else if (strcmp (a, "--mirror") == 0)
    options->mirror = true;
  else if (a[0] == '-' && a[1] != '\0')
    {
      *status = mmm_cli_tyre_bad_usage ("unknown option", a);
      return 0;
    }
  else if (*tir == NULL)
    *tir = a;
  else
    {
      *status = mmm_cli_tyre_bad_usage ("unexpected argument", a);
      return 0;
    }
  return 1;
}

static int
mmm_cli_tyre_info (int argc, char **argv)
{
  const char *path = NULL;
  for (int i = 1; i < argc; i++)
    {
      if (mmm_cli_tyre_is_help (argv[i]))
        {
          fputs (mmm_cli_tyre_info_help, stdout);
          return 0;
        }
      if (argv[i][0] == '-' && argv[i][1] != '\0')
        return mmm_cli_tyre_bad_usage ("unknown option", argv[i]);
      if (path != NULL)
        return mmm_cli_tyre_bad_usage ("one .tir file only, got another:", argv[i]);
      path = argv[i];
    }
  if (path == NULL)
    return mmm_cli_tyre_bad_usage ("info needs a .tir file", NULL);

  MmmTirParams p;
  if (!mmm_cli_tyre_load (path, &p))
    return 1;
  MmmMf61Tyre tyre;
  mmm_mf61_prepare (&tyre, &p);

  printf ("File:          %s\n", path);
  printf ("Model:         Magic Formula %s (FITTYP %d)%s\n", p.fittyp == 62 ? "6.2" : "6.1",
          p.fittyp, p.fittyp == 62 ? ", evaluated with the 6.1 force equations" : "");
  printf ("Tyre side:     %s (coefficients fitted for a %s-side wheel)\n",
          p.tyre_side == MMM_TYRE_SIDE_RIGHT ? "RIGHT" : "LEFT",
          p.tyre_side == MMM_TYRE_SIDE_RIGHT ? "right" : "left");
  printf ("Dimensions:    unloaded radius %.4g m (%.1f in diameter), width %.4g m (%.1f in)\n",
          p.UNLOADED_RADIUS, 2 * p.UNLOADED_RADIUS / 0.0254, p.WIDTH, p.WIDTH / 0.0254);
  printf ("               rim radius %.4g m (%.1f in rim), rim width %.4g m, aspect ratio %.3g\n",
          p.RIM_RADIUS, 2 * p.RIM_RADIUS / 0.0254, p.RIM_WIDTH, p.ASPECT_RATIO);
  printf ("Nominal load:  FNOMIN %.6g N", p.FNOMIN);
  if (p.LFZO != 1)
    printf (" (LFZO %.4g: Fz0' = %.6g N)", p.LFZO, tyre.fz0_scaled_n);
  printf ("\n");
  printf ("Pressure:      NOMPRES %.6g kPa (%.1f psi), INFLPRES %.6g kPa (%.1f psi)\n",
          p.NOMPRES / 1000, p.NOMPRES / MMM_CLI_PSI_PA, p.INFLPRES / 1000,
          p.INFLPRES / MMM_CLI_PSI_PA);
  printf ("Speed:         LONGVL %.4g m/s, VXLOW %.4g m/s\n", p.LONGVL, p.VXLOW);
  printf ("Ranges:        Fz        %10.6g .. %-10.6g N\n", p.FZMIN, p.FZMAX);
  printf ("               kappa     %10.4g .. %-10.4g\n", p.KPUMIN, p.KPUMAX);
  printf ("               alpha     %10.4g .. %-10.4g rad (%.1f .. %.1f deg)\n", p.ALPMIN, p.ALPMAX,
          p.ALPMIN / MMM_CLI_DEG, p.ALPMAX / MMM_CLI_DEG);
  printf ("               gamma     %10.4g .. %-10.4g rad (%.1f .. %.1f deg)\n", p.CAMMIN, p.CAMMAX,
          p.CAMMIN / MMM_CLI_DEG, p.CAMMAX / MMM_CLI_DEG);
  printf ("               pressure  %10.6g .. %-10.6g kPa\n", p.PRESMIN / 1000, p.PRESMAX / 1000);

  /* What the model gives at the nominal point, as a sanity check of the file */
  MmmMf61Input in = { .fz_n = tyre.fz0_scaled_n, .vx_mps = p.LONGVL > 0 ? p.LONGVL : 16.7 };
  MmmMf61Output o;
  mmm_mf61_eval (&tyre, &in, NULL, &o);
  printf ("At Fz0':       mu_y %.4g, mu_x %.4g, Kya %.6g N/rad (%.4g N/deg), Kxk %.6g N,\n"
          "               trail %.4g mm (straight running, INFLPRES)\n",
          o.mu_y, o.mu_x, o.kya_n_per_rad, o.kya_n_per_rad * MMM_CLI_DEG, o.kxk_n,
          o.trail_m * 1000);

  int n_scaled = 0;
  for (int i = 0; i < MMM_TIR_KEY_COUNT; i++)
    {
      const MmmTirKeyInfo *info = mmm_tir_key_info (i);
      double value = mmm_tir_params_get (&p, i);
      /* LMUV defaults to 0, the other scales to 1 */
      double neutral = strcmp (info->name, "LMUV") == 0 ? 0 : 1;
      if (info->kind == MMM_TIR_SCALE && value != neutral)
        {
          printf ("%s%s = %g", n_scaled == 0 ? "Scaling:       " : ", ", info->name, value);
          n_scaled++;
        }
    }
  printf ("%s\n", n_scaled == 0 ? "Scaling:       every factor neutral (1; LMUV 0)" : "");

  printf ("Defaults:      %d key%s absent from the file, default applied:\n", p.n_defaulted,
          p.n_defaulted == 1 ? "" : "s");
  for (int i = 0; i < MMM_TIR_KEY_COUNT; i++)
    if (p.defaulted[i])
      {
        const MmmTirKeyInfo *info = mmm_tir_key_info (i);
        printf ("                 %-22s = %-12g [%s]\n", info->name, mmm_tir_params_get (&p, i),
                info->section);
      }
  if (p.n_unknown_keys > 0)
    printf ("Unknown keys:  %d (not used by mmm): %s\n", p.n_unknown_keys, p.unknown_keys);
  printf ("Not modelled:  turn slip; rolling radius, deflection and relaxation lengths\n");
  return 0;
}

/* ---- tyre eval ---------------------------------------------------------- */

enum
{
  MMM_CLI_N_INPUTS = 7,
  MMM_CLI_N_OUTPUTS = 11
};

static const char *const mmm_cli_input_names[MMM_CLI_N_INPUTS]
    = { "Fz", "kappa", "alpha_rad", "gamma_rad", "Vx", "P", "phit" };

static const char *const mmm_cli_output_names[MMM_CLI_N_OUTPUTS]
    = { "Fx", "Fy", "Mx", "My", "Mz", "t", "Mzr", "mux", "muy", "Kya", "Kxk" };

static void
mmm_cli_output_values (const MmmMf61Output *o, double v[MMM_CLI_N_OUTPUTS])
{
  v[0] = o->fx_n;
  v[1] = o->fy_n;
  v[2] = o->mx_nm;
  v[3] = o->my_nm;
  v[4] = o->mz_nm;
  v[5] = o->trail_m;
  v[6] = o->mzr_nm;
  v[7] = o->mu_x;
  v[8] = o->mu_y;
  v[9] = o->kya_n_per_rad;
  v[10] = o->kxk_n;
}

static int
mmm_cli_tyre_eval (int argc, char **argv)
{
  const char *tir = NULL, *in_path = NULL, *out_path = NULL;
  int usage_status = 0;
  MmmMf61Options options = { false, false };
  for (int i = 1; i < argc; i++)
    {
      const char *a = argv[i];
      if (mmm_cli_tyre_is_help (a))
        {
          fputs (mmm_cli_tyre_eval_help, stdout);
          return 0;
        }
      if (strcmp (a, "--in") == 0 || strcmp (a, "--out") == 0)
        {
          if (i + 1 >= argc)
            return mmm_cli_tyre_bad_usage ("missing file after", a);
          if (a[2] == 'i')
            in_path = argv[++i];
          else
            out_path = argv[++i];
        }
      else if (!mmm_cli_tyre_common_arg (a, &options, &tir, &usage_status))
        return usage_status;
    }
  if (tir == NULL)
    return mmm_cli_tyre_bad_usage ("eval needs a .tir file", NULL);
  if (in_path == NULL)
    return mmm_cli_tyre_bad_usage ("eval needs --in POINTS.csv", NULL);

  MmmTirParams params;
  if (!mmm_cli_tyre_load (tir, &params))
    return 1;
  MmmMf61Tyre tyre;
  mmm_mf61_prepare (&tyre, &params);

  MmmCliCsv csv;
  MmmError error;
  char buf[2048];
  if (mmm_cli_csv_read (in_path, &csv, &error) != MMM_OK)
    {
      fprintf (stderr, "mmm-cli: %s\n", mmm_error_format (&error, buf, sizeof buf));
      return 1;
    }
  int status = 0;
  int in_col[MMM_CLI_N_INPUTS], out_col[MMM_CLI_N_OUTPUTS];
  for (int k = 0; k < MMM_CLI_N_INPUTS; k++)
    {
      in_col[k] = mmm_cli_csv_column (&csv, mmm_cli_input_names[k]);
      if (in_col[k] < 0 && strcmp (mmm_cli_input_names[k], "phit") != 0)
        {
          mmm_error_set (&error, MMM_ERROR_MISSING, in_path, csv.header_line, 0,
                         mmm_cli_input_names[k],
                         "required column missing (the header needs "
                         "Fz,kappa,alpha_rad,gamma_rad,Vx,P)");
          fprintf (stderr, "mmm-cli: %s\n", mmm_error_format (&error, buf, sizeof buf));
          status = 1;
        }
    }
  for (int k = 0; k < MMM_CLI_N_OUTPUTS; k++)
    out_col[k] = mmm_cli_csv_column (&csv, mmm_cli_output_names[k]);

  /* Parse and evaluate everything before writing, so a bad cell leaves no
   * half-written results behind. */
  double *results = NULL;
  if (status == 0)
    {
      results = malloc (sizeof *results * MMM_CLI_N_OUTPUTS
                        * (size_t)(csv.n_rows > 0 ? csv.n_rows : 1));
      if (results == NULL)
        {
          fprintf (stderr, "mmm-cli: out of memory\n");
          status = 1;
        }
    }
  long n_flagged = 0, n_turn_slip = 0;
  for (int r = 0; status == 0 && r < csv.n_rows; r++)
    {
      double v[MMM_CLI_N_INPUTS] = { 0 };
      for (int k = 0; k < MMM_CLI_N_INPUTS && status == 0; k++)
        {
          if (in_col[k] < 0)
            continue;
          const char *cell = mmm_cli_csv_cell (&csv, r, in_col[k]);
          if (!mmm_cli_csv_parse_double (cell, &v[k]))
            {
              mmm_error_set (&error, MMM_ERROR_TYPE, in_path, csv.row_line[r], 0,
                             mmm_cli_input_names[k], "not a number: '%s'", cell);
              fprintf (stderr, "mmm-cli: %s\n", mmm_error_format (&error, buf, sizeof buf));
              status = 1;
            }
        }
      if (status != 0)
        break;
      MmmMf61Input in = { .fz_n = v[0],
                          .kappa = v[1],
                          .alpha_rad = v[2],
                          .gamma_rad = v[3],
                          .vx_mps = v[4],
                          .pressure_pa = v[5],
                          .phit_per_m = v[6] };
      MmmMf61Output o;
      mmm_mf61_eval (&tyre, &in, &options, &o);
      if (o.flags & ~(unsigned)MMM_MF61_TURN_SLIP_IGNORED)
        n_flagged++;
      if (o.flags & MMM_MF61_TURN_SLIP_IGNORED)
        n_turn_slip++;
      mmm_cli_output_values (&o, results + (size_t)r * MMM_CLI_N_OUTPUTS);
    }

  FILE *out = NULL;
  if (status == 0 && (out = mmm_cli_tyre_open_out (out_path)) == NULL)
    status = 1;
  if (status == 0)
    {
      /* Header: the input's columns, mmm's outputs in place where named, the
       * rest appended in the fixed order */
      for (int c = 0; c < csv.n_columns; c++)
        {
          if (c > 0)
            fputc (',', out);
          mmm_cli_csv_write_cell (out, csv.header[c]);
        }
      for (int k = 0; k < MMM_CLI_N_OUTPUTS; k++)
        if (out_col[k] < 0)
          fprintf (out, "%s%s", csv.n_columns > 0 ? "," : "", mmm_cli_output_names[k]);
      fputc ('\n', out);
      for (int r = 0; r < csv.n_rows; r++)
        {
          const double *res = results + (size_t)r * MMM_CLI_N_OUTPUTS;
          for (int c = 0; c < csv.n_columns; c++)
            {
              if (c > 0)
                fputc (',', out);
              int k = 0;
              while (k < MMM_CLI_N_OUTPUTS && out_col[k] != c)
                k++;
              if (k < MMM_CLI_N_OUTPUTS)
                fprintf (out, "%.17g", res[k]);
              else
                mmm_cli_csv_write_cell (out, mmm_cli_csv_cell (&csv, r, c));
            }
          for (int k = 0; k < MMM_CLI_N_OUTPUTS; k++)
            if (out_col[k] < 0)
              fprintf (out, ",%.17g", res[k]);
          fputc ('\n', out);
        }
      if (!mmm_cli_tyre_close_out (out, out_path))
        status = 1;
      if (n_flagged > 0)
        fprintf (stderr, "mmm-cli: %ld of %d rows outside the ranges of %s (%s)\n", n_flagged,
                 csv.n_rows, tir,
                 options.use_limits ? "clamped" : "evaluated as given; --limits clamps them");
      if (n_turn_slip > 0)
        fprintf (stderr,
                 "mmm-cli: %ld of %d rows have phit != 0: turn slip is not modelled, "
                 "evaluated with phit = 0\n",
                 n_turn_slip, csv.n_rows);
    }
  free (results);
  mmm_cli_csv_clear (&csv);
  return status;
}

/* ---- tyre curve --------------------------------------------------------- */

#define MMM_CLI_MAX_LOADS 64

static int
mmm_cli_tyre_parse_number (const char *text, double *value)
{
  char *end;
  errno = 0;
  *value = strtod (text, &end);
  return end != text && *end == '\0' && errno == 0 && isfinite (*value);
}

static int
mmm_cli_tyre_curve (int argc, char **argv)
{
  const char *tir = NULL, *out_path = NULL, *fz_list = NULL, *plot_path = NULL;
  int usage_status = 0;
  int plot_width = MMM_CLI_PLOT_WIDTH, plot_height = MMM_CLI_PLOT_HEIGHT;
  double camber_deg = 0, pressure_kpa = 0;
  int have_pressure = 0;
  MmmMf61Options options = { false, false };
  for (int i = 1; i < argc; i++)
    {
      const char *a = argv[i];
      if (mmm_cli_tyre_is_help (a))
        {
          fputs (mmm_cli_tyre_curve_help, stdout);
          return 0;
        }
      int takes_value = strcmp (a, "--fz") == 0 || strcmp (a, "--camber") == 0
                        || strcmp (a, "--pressure") == 0 || strcmp (a, "--out") == 0
                        || strcmp (a, "--plot") == 0 || strcmp (a, "--size") == 0;
      if (takes_value && i + 1 >= argc)
        return mmm_cli_tyre_bad_usage ("missing value after", a);
      if (strcmp (a, "--fz") == 0)
        fz_list = argv[++i];
      else if (strcmp (a, "--out") == 0)
        out_path = argv[++i];
      else if (strcmp (a, "--plot") == 0)
        {
          plot_path = argv[++i];
          if (!mmm_cli_tyre_plot_path_ok (plot_path))
            return mmm_cli_tyre_bad_usage ("--plot needs a file ending in .png, .svg or .pdf, not",
                                           plot_path);
        }
      else if (strcmp (a, "--size") == 0)
        {
          if (!mmm_cli_plot_parse_size ("mmm-cli tyre curve", argv[++i], &plot_width, &plot_height))
            return 2;
        }
      else if (strcmp (a, "--camber") == 0)
        {
          if (!mmm_cli_tyre_parse_number (argv[++i], &camber_deg))
            return mmm_cli_tyre_bad_usage ("--camber needs a number of degrees, not", argv[i]);
        }
      else if (strcmp (a, "--pressure") == 0)
        {
          if (!mmm_cli_tyre_parse_number (argv[++i], &pressure_kpa) || pressure_kpa <= 0)
            return mmm_cli_tyre_bad_usage ("--pressure needs a positive number of kPa, not",
                                           argv[i]);
          have_pressure = 1;
        }
      else if (!mmm_cli_tyre_common_arg (a, &options, &tir, &usage_status))
        return usage_status;
    }
  if (tir == NULL)
    return mmm_cli_tyre_bad_usage ("curve needs a .tir file", NULL);

  double loads[MMM_CLI_MAX_LOADS];
  int n_loads = 0;
  if (fz_list != NULL)
    {
      char list[1024];
      snprintf (list, sizeof list, "%s", fz_list);
      for (char *save = NULL, *tok = strtok_r (list, ",", &save); tok != NULL;
           tok = strtok_r (NULL, ",", &save))
        {
          double fz;
          if (n_loads == MMM_CLI_MAX_LOADS)
            return mmm_cli_tyre_bad_usage ("--fz: too many loads (at most 64)", NULL);
          if (!mmm_cli_tyre_parse_number (tok, &fz) || fz <= 0)
            return mmm_cli_tyre_bad_usage (
                "--fz needs positive loads in N separated by commas, not", tok);
          loads[n_loads++] = fz;
        }
      if (n_loads == 0)
        return mmm_cli_tyre_bad_usage ("--fz needs at least one load", NULL);
    }

  MmmTirParams params;
  if (!mmm_cli_tyre_load (tir, &params))
    return 1;
  MmmMf61Tyre tyre;
  mmm_mf61_prepare (&tyre, &params);
  if (fz_list == NULL)
    {
      loads[0] = 0.5 * params.FNOMIN;
      loads[1] = params.FNOMIN;
      loads[2] = 1.5 * params.FNOMIN;
      n_loads = 3;
    }
  double pressure_pa = have_pressure ? pressure_kpa * 1000 : tyre.default_pressure_pa;
  double vx = params.LONGVL > 0 ? params.LONGVL : 16.7;

  /* The sweeps' values for --plot: [l * 61 + i] per quantity. */
  double alpha_axis[61], kappa_axis[61];
  double *plotted = plot_path ? malloc (3 * sizeof *plotted * 61 * (size_t)n_loads) : NULL;
  if (plot_path != NULL && plotted == NULL)
    {
      fprintf (stderr, "mmm-cli: out of memory\n");
      return 1;
    }
  FILE *out = NULL;
  if ((plot_path == NULL || out_path != NULL) && (out = mmm_cli_tyre_open_out (out_path)) == NULL)
    {
      free (plotted);
      return 1;
    }
  if (out != NULL)
    fprintf (out, "sweep,fz_n,camber_deg,pressure_kpa,alpha_deg,kappa,fx_n,fy_n,mz_nm\n");
  unsigned flags = 0;
  for (int l = 0; l < n_loads; l++)
    for (int sweep = 0; sweep < 2; sweep++)
      for (int i = 0; i <= 60; i++)
        {
          /* from the integer step, so the grid has no accumulated rounding */
          double alpha_deg = sweep == 0 ? -15 + 0.5 * i : 0;
          double kappa = sweep == 1 ? (i - 30) / 100.0 : 0;
          MmmMf61Input in = { .fz_n = loads[l],
                              .kappa = kappa,
                              .alpha_rad = alpha_deg * MMM_CLI_DEG,
                              .gamma_rad = camber_deg * MMM_CLI_DEG,
                              .vx_mps = vx,
                              .pressure_pa = pressure_pa };
          MmmMf61Forces f;
          mmm_mf61_eval_forces (&tyre, &in, &options, &f);
          flags |= f.flags;
          if (plotted != NULL)
            {
              size_t at = (size_t)l * 61 + (size_t)i, per = 61 * (size_t)n_loads;
              if (sweep == 0)
                alpha_axis[i] = alpha_deg, plotted[at] = f.fy_n, plotted[per + at] = f.mz_nm;
              else
                kappa_axis[i] = kappa, plotted[2 * per + at] = f.fx_n;
            }
          if (out != NULL)
            fprintf (out, "%s,%.10g,%.10g,%.10g,%.10g,%.10g,%.12g,%.12g,%.12g\n",
                     sweep == 0 ? "lateral" : "longitudinal", loads[l], camber_deg,
                     pressure_pa / 1000, alpha_deg, kappa, f.fx_n, f.fy_n, f.mz_nm);
        }
  if (out != NULL && !mmm_cli_tyre_close_out (out, out_path))
    {
      free (plotted);
      return 1;
    }
  if (plotted != NULL)
    {
      size_t per = 61 * (size_t)n_loads;
      MmmCliTyreCurves curves = { .tir_path = tir,
                                  .camber_deg = camber_deg,
                                  .pressure_kpa = pressure_pa / 1000,
                                  .n_loads = n_loads,
                                  .fz_n = loads,
                                  .n_points = 61,
                                  .alpha_deg = alpha_axis,
                                  .kappa = kappa_axis,
                                  .fy_n = plotted,
                                  .mz_nm = plotted + per,
                                  .fx_n = plotted + 2 * per };
      int written = mmm_cli_tyre_plot_write (plot_path, plot_width, plot_height, &curves);
      free (plotted);
      if (written != 0)
        return 1;
    }
  if (flags & ~(unsigned)MMM_MF61_TURN_SLIP_IGNORED)
    fprintf (stderr, "mmm-cli: some points lie outside the ranges of %s (%s)\n", tir,
             options.use_limits ? "clamped" : "evaluated as given; --limits clamps them");
  return 0;
}

int
mmm_cli_tyre_main (int argc, char **argv)
{
  if (argc < 2)
    return mmm_cli_tyre_bad_usage (NULL, NULL);
  const char *command = argv[1];
  if (mmm_cli_tyre_is_help (command))
    {
      fputs (mmm_cli_tyre_usage, stdout);
      return 0;
    }
  if (strcmp (command, "info") == 0)
    return mmm_cli_tyre_info (argc - 1, argv + 1);
  if (strcmp (command, "eval") == 0)
    return mmm_cli_tyre_eval (argc - 1, argv + 1);
  if (strcmp (command, "curve") == 0)
    return mmm_cli_tyre_curve (argc - 1, argv + 1);
  return mmm_cli_tyre_bad_usage ("unknown command", command);
}
