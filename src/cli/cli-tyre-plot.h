/* The plots of `mmm-cli tyre curve --plot FILE.ext`: three files next to each other,
 * FILE-fy.ext (Fy–α), FILE-mz.ext (Mz–α) and FILE-fx.ext (Fx–κ), one curve per load. */
#pragma once

typedef struct
{
  const char *tir_path; /* shown in the subtitle */
  double camber_deg;
  double pressure_kpa;
  int n_loads;
  const double *fz_n;      /* n_loads loads, N */
  int n_points;            /* points per sweep */
  const double *alpha_deg; /* n_points slip angles of the lateral sweep, deg */
  const double *kappa;     /* n_points slip ratios of the longitudinal sweep */
  /* n_loads * n_points values, load-major: [l * n_points + i] */
  const double *fy_n;  /* lateral sweep */
  const double *mz_nm; /* lateral sweep */
  const double *fx_n;  /* longitudinal sweep */
} MmmCliTyreCurves;

/* Writes the three files for path ("curves.png" → curves-fy.png, ...; the format from its
 * extension: png, svg or pdf) at width × height. Prints why and returns -1 on failure. */
int mmm_cli_tyre_plot_write (const char *path, int width, int height, const MmmCliTyreCurves *c);

/* Whether path ends in an extension mmm can plot to (png, svg, pdf). */
int mmm_cli_tyre_plot_path_ok (const char *path);
