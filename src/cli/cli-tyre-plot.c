/* Tyre curves as plot files (cli-tyre-plot.h). */
#include "cli-tyre-plot.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli-plots.h"
#include "mmm-plot.h"

#define MMM_CLI_TYRE_PLOT_MAX_LOADS 64

int
mmm_cli_tyre_plot_path_ok (const char *path)
{
  const char *dot = strrchr (path, '.');
  const char *slash = strrchr (path, '/');
  MmmPlotFormat format;
  return dot != NULL && dot != path && (slash == NULL || dot > slash + 1)
         && mmm_plot_format_from_name (dot + 1, &format, NULL) == MMM_OK;
}

int
mmm_cli_tyre_plot_write (const char *path, int width, int height, const MmmCliTyreCurves *c)
{
  MmmPlotFormat format;
  MmmError error;
  mmm_error_clear (&error);
  if (!mmm_cli_tyre_plot_path_ok (path)
      || mmm_plot_format_from_name (strrchr (path, '.') + 1, &format, &error) != MMM_OK)
    {
      fprintf (stderr, "mmm-cli: --plot %s: the file must end in .png, .svg or .pdf\n", path);
      return -1;
    }
  int n_loads = c->n_loads < MMM_CLI_TYRE_PLOT_MAX_LOADS ? c->n_loads : MMM_CLI_TYRE_PLOT_MAX_LOADS;
  char labels[MMM_CLI_TYRE_PLOT_MAX_LOADS][48];
  MmmPlotSeries series[MMM_CLI_TYRE_PLOT_MAX_LOADS];
  static const struct
  {
    const char *suffix, *title, *x_label, *y_label;
    int lateral; /* 1: against α */
  } plots[] = {
    { "fy", "Lateral force Fy vs slip angle α", "Slip angle α (deg)", "Lateral force Fy (N)", 1 },
    { "mz", "Aligning moment Mz vs slip angle α", "Slip angle α (deg)", "Aligning moment Mz (N·m)",
      1 },
    { "fx", "Longitudinal force Fx vs slip ratio κ", "Slip ratio κ (-)",
      "Longitudinal force Fx (N)", 0 },
  };
  char subtitle[1200];
  const char *base = strrchr (c->tir_path, '/');
  snprintf (subtitle, sizeof subtitle, "%s · camber %g° · %.0f kPa · ISO-W axes",
            base ? base + 1 : c->tir_path, c->camber_deg, c->pressure_kpa);

  MmmPlotStyle style;
  mmm_cli_plot_style_for_size (&style, width, height);
  size_t stem = (size_t)(strrchr (path, '.') - path);
  for (size_t p = 0; p < sizeof plots / sizeof plots[0]; p++)
    {
      const double *y = p == 0 ? c->fy_n : p == 1 ? c->mz_nm : c->fx_n;
      for (int l = 0; l < n_loads; l++)
        {
          snprintf (labels[l], sizeof labels[l], "Fz = %.0f N", c->fz_n[l]);
          series[l] = (MmmPlotSeries){ labels[l], plots[p].lateral ? c->alpha_deg : c->kappa,
                                       y + (size_t)l * c->n_points, c->n_points };
        }
      MmmPlotCurves curves
          = { plots[p].title, subtitle, plots[p].x_label, plots[p].y_label, series, n_loads, NULL };
      MmmPlotSource src = { MMM_PLOT_KIND_CURVES, NULL, &curves, NULL, &style };
      char file[4096];
      snprintf (file, sizeof file, "%.*s-%s%s", (int)stem, path, plots[p].suffix, path + stem);
      if (mmm_plot_export (&src, format, file, width, height, &error) != MMM_OK)
        {
          char buf[2048];
          fprintf (stderr, "mmm-cli: %s\n", mmm_error_format (&error, buf, sizeof buf));
          return -1;
        }
    }
  return 0;
}
