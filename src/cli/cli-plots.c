/* --plots / --size and the four plot files (cli-plots.h). */
#include "cli-plots.h"

#include <errno.h>
#include <fontconfig/fontconfig.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <pango/pangocairo.h>

/* Largest side accepted by --size: beyond it cairo refuses the image surface anyway. */
#define MMM_CLI_PLOT_MAX_SIDE 16384

static const struct
{
  MmmPlotKind kind;
  const char *stem;
  const char *title; /* as the renderers title it, before " — <setup>" */
} mmm_cli_plots[MMM_CLI_PLOT_COUNT] = {
  { MMM_PLOT_KIND_MMD, "mmd", "Yaw moment diagram" },
  { MMM_PLOT_KIND_SI, "stability_index", "Stability index vs steady-state Ay" },
  { MMM_PLOT_KIND_DELTA, "delta_ay", "Steer vs steady-state Ay" },
  { MMM_PLOT_KIND_BETA, "beta_ay", "Body slip vs steady-state Ay" },
};

MmmPlotKind
mmm_cli_plot_kind (int index)
{
  return mmm_cli_plots[index].kind;
}

const char *
mmm_cli_plot_stem (int index)
{
  return mmm_cli_plots[index].stem;
}

void
mmm_cli_plot_options_init (MmmCliPlotOptions *options)
{
  memset (options, 0, sizeof *options);
  options->width = MMM_CLI_PLOT_WIDTH;
  options->height = MMM_CLI_PLOT_HEIGHT;
}

bool
mmm_cli_plot_options_any (const MmmCliPlotOptions *options)
{
  for (int f = 0; f < MMM_PLOT_FORMAT_COUNT; f++)
    if (options->formats[f])
      return true;
  return false;
}

bool
mmm_cli_plot_parse_formats (const char *command, const char *text, MmmCliPlotOptions *options)
{
  char list[256];
  if (snprintf (list, sizeof list, "%s", text) >= (int)sizeof list)
    {
      fprintf (stderr, "%s: --plots: list too long\n", command);
      return false;
    }
  bool any = false;
  for (char *save = NULL, *tok = strtok_r (list, ",", &save); tok != NULL;
       tok = strtok_r (NULL, ",", &save))
    {
      MmmPlotFormat format;
      /* A word with a dot would be taken as a file name's extension: not a format. */
      if (strchr (tok, '.') != NULL || mmm_plot_format_from_name (tok, &format, NULL) != MMM_OK)
        {
          fprintf (stderr, "%s: --plots: unknown format '%s' (expected png, svg or pdf)\n", command,
                   tok);
          return false;
        }
      options->formats[format] = true;
      any = true;
    }
  if (!any)
    fprintf (stderr, "%s: --plots needs a list of formats such as png,svg,pdf\n", command);
  return any;
}

bool
mmm_cli_plot_parse_size (const char *command, const char *text, int *width, int *height)
{
  char *end;
  errno = 0;
  long w = strtol (text, &end, 10);
  bool ok = end != text && (*end == 'x' || *end == 'X') && errno == 0;
  long h = 0;
  if (ok)
    {
      const char *s = end + 1;
      h = strtol (s, &end, 10);
      ok = end != s && *end == '\0' && errno == 0;
    }
  if (!ok || w < 16 || h < 16 || w > MMM_CLI_PLOT_MAX_SIDE || h > MMM_CLI_PLOT_MAX_SIDE)
    {
      fprintf (stderr, "%s: --size needs WIDTHxHEIGHT, each 16 … %d (e.g. 1280x800), not '%s'\n",
               command, MMM_CLI_PLOT_MAX_SIDE, text);
      return false;
    }
  *width = (int)w;
  *height = (int)h;
  return true;
}

int
mmm_cli_plot_option (const char *command, int argc, char **argv, int *i, MmmCliPlotOptions *options)
{
  const char *a = argv[*i];
  bool plots = strcmp (a, "--plots") == 0, size = strcmp (a, "--size") == 0;
  if (!plots && !size)
    return 0;
  if (*i + 1 >= argc)
    {
      fprintf (stderr, "%s: %s needs a value\n", command, a);
      return -1;
    }
  const char *value = argv[++*i];
  bool ok = plots ? mmm_cli_plot_parse_formats (command, value, options)
                  : mmm_cli_plot_parse_size (command, value, &options->width, &options->height);
  return ok ? 1 : -1;
}

void
mmm_cli_plot_style_for_size (MmmPlotStyle *style, int width, int height)
{
  mmm_plot_style_init (style);
  /* The smaller ratio, so text never outgrows the narrow side; small pages keep readable
   * text rather than shrinking it to nothing. */
  double s = fmin (width / (double)MMM_CLI_PLOT_WIDTH, height / (double)MMM_CLI_PLOT_HEIGHT);
  style->scale = fmax (0.75, s);
}

int
mmm_cli_plot_write_all (const char *command, const char *dir, const MmmPlotDiagram *d,
                        const char *subject, const MmmCliPlotOptions *options)
{
  MmmPlotStyle style;
  mmm_cli_plot_style_for_size (&style, options->width, options->height);
  for (int f = 0; f < MMM_PLOT_FORMAT_COUNT; f++)
    {
      if (!options->formats[f])
        continue;
      for (int p = 0; p < MMM_CLI_PLOT_COUNT; p++)
        {
          char path[4096];
          snprintf (path, sizeof path, "%s/%s.%s", dir, mmm_cli_plots[p].stem,
                    mmm_plot_format_name ((MmmPlotFormat)f));
          MmmPlotDiagram titled = *d;
          char title[768];
          if (subject != NULL)
            {
              snprintf (title, sizeof title, "%s — %s", mmm_cli_plots[p].title, subject);
              titled.title = title;
            }
          MmmPlotSource src = { mmm_cli_plots[p].kind, &titled, NULL, NULL, &style };
          MmmError error;
          mmm_error_clear (&error);
          if (mmm_plot_export (&src, (MmmPlotFormat)f, path, options->width, options->height,
                               &error)
              != MMM_OK)
            {
              char buf[2048];
              fprintf (stderr, "%s: %s\n", command, mmm_error_format (&error, buf, sizeof buf));
              return -1;
            }
        }
    }
  return 0;
}

void
mmm_cli_plot_release_fonts (void)
{
  pango_cairo_font_map_set_default (NULL);
  cairo_debug_reset_static_data ();
  FcFini ();
}
