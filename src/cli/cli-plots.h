/* The plot files of mmm-cli run and compare: the --plots and --size options, and the four
 * plots of a diagram (mmd, stability_index, delta_ay, beta_ay) written into a folder. */
#pragma once

#include <stdbool.h>

#include "mmm-plot.h"

#define MMM_CLI_PLOT_WIDTH 1280
#define MMM_CLI_PLOT_HEIGHT 800

typedef struct
{
  bool formats[MMM_PLOT_FORMAT_COUNT]; /* which formats to write; none: no plots */
  int width, height;                   /* px (PNG, SVG) or pt (PDF) */
} MmmCliPlotOptions;

/* No formats, 1280 × 800. */
void mmm_cli_plot_options_init (MmmCliPlotOptions *options);

bool mmm_cli_plot_options_any (const MmmCliPlotOptions *options);

/* Reads "--plots FORMATS" or "--size WxH" at argv[*i] (advancing *i past its value).
 * Returns 1 when consumed, 0 when argv[*i] is neither, -1 after printing a message
 * prefixed with command ("mmm-cli run") to stderr for a bad or missing value. */
int mmm_cli_plot_option (const char *command, int argc, char **argv, int *i,
                         MmmCliPlotOptions *options);

/* "png,svg" → formats; "WxH" → size. Return false (printing why, after command) on error. */
bool mmm_cli_plot_parse_formats (const char *command, const char *text, MmmCliPlotOptions *options);
bool mmm_cli_plot_parse_size (const char *command, const char *text, int *width, int *height);

/* The style for a page of width × height: lengths scaled with the page, so a 2560 × 1600
 * export looks like 1280 × 800, only sharper. */
void mmm_cli_plot_style_for_size (MmmPlotStyle *style, int width, int height);

/* Frees the process-wide font caches (Pango's font map, cairo's static data, fontconfig) that
 * plotting filled, so a run under LeakSanitizer reports only real leaks. Call once, at exit,
 * after the last plot; harmless when nothing was plotted. */
void mmm_cli_plot_release_fonts (void);

/* The four plots' kinds and file stems, in the order they are written and printed. */
#define MMM_CLI_PLOT_COUNT 4
MmmPlotKind mmm_cli_plot_kind (int index);
const char *mmm_cli_plot_stem (int index); /* "mmd", "stability_index", "delta_ay", "beta_ay" */

/* Writes dir/<stem>.<format> for the four plots of d in every chosen format. subject, when not
 * NULL, replaces the setup name in each plot's title ("Yaw moment diagram — A vs B"); d->title
 * is ignored then. Prints the first error (after command) and returns -1 on failure, 0 on
 * success. */
int mmm_cli_plot_write_all (const char *command, const char *dir, const MmmPlotDiagram *d,
                            const char *subject, const MmmCliPlotOptions *options);
