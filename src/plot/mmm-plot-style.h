/* How plots look: sizes in points scaled by a device factor, colours, and which layers show.
 *
 * Every length is in points times `scale`. A point is one cairo user unit at scale 1: a pixel
 * on an image surface at 1280×800, a PostScript point in PDF and SVG. A 4K export at
 * 2560×1600 with scale 2 looks the same as 1280×800 at scale 1; a GTK widget with a device
 * scale of 2 keeps scale 1 (cairo doubles the pixels itself). */
#pragma once

#include <stdbool.h>

#include "mmm-plot-data.h"

/* How the iso-lines of the N–Ay diagram are coloured. */
typedef enum
{
  MMM_PLOT_COLOURING_AUTO = 0, /* gradients for one run, the runs' colours for overlays */
  MMM_PLOT_COLOURING_GRADIENT, /* iso-δ pink → red, iso-β green → blue (runs[0]'s values) */
  MMM_PLOT_COLOURING_RUN,      /* each run in its own colour and dash, iso-β lighter */
} MmmPlotColouring;

/* Every user-visible text the renderers draw, so a GUI can pass its
 * translations (the plot library has no gettext). All borrowed, never NULL;
 * Pango markup where said. No field is a printf format: numbers are placed
 * by the renderer, so a translation cannot break a format string. */
typedef struct
{
  /* N–Ay diagram */
  const char *mmd_title;               /* "Yaw moment diagram"; " — <setup>" is appended */
  const char *mmd_x_label;             /* markup */
  const char *mmd_y_label;             /* markup */
  const char *mmd_y2_label;            /* markup: the C_N axis */
  const char *mmd_subtitle;            /* "constant speed", after the speed */
  const char *overlay;                 /* "overlay", appended when runs are overlaid */
  const char *runs;                    /* "runs", after their count when speeds differ */
  const char *speed_unit;              /* "km/h" */
  const char *colourbar_delta;         /* "δ (°)" */
  const char *colourbar_beta;          /* "β (°)" */
  const char *legend_iso_delta;        /* "iso-δ (steer)" */
  const char *legend_iso_beta;         /* "iso-β (body slip)" */
  const char *legend_iso_beta_lighter; /* overlays: "iso-β (body slip), lighter" */
  const char *legend_bold_every;       /* "bold every", before the step in degrees */
  const char *legend_steady_state;     /* markup: "<i>N</i> = 0: steady state" */
  const char *legend_run;              /* a run without a name */
  const char *status_names[MMM_PLOT_NODE_STATUS_COUNT]; /* "valid", "not converged", ... */
  const char *kpi_names[MMM_PLOT_KPI_COUNT];            /* "Origin", "Limit", ... */
  const char *mmd_empty;                                /* "No valid points to plot" */
  const char *mmd_empty_one_point;                      /* why: a single converged point */
  const char *mmd_empty_no_point;                       /* why: none converged */

  /* Steady-state plots, indexed SI, steer δ, body slip β */
  const char *steady_titles[3];   /* "Stability index vs steady-state Ay" ... */
  const char *steady_y_labels[3]; /* markup */
  const char *steady_x_label;     /* markup */
  const char *steady_subtitle;    /* "steady state (N = 0)", after the speed */
  const char *si_negative_is_stable;
  const char *si_unstable; /* shading label "unstable (SI > 0)" */
  const char *si_stable;
  const char *steady_empty;
  const char *steady_empty_detail;

  /* Tyre and other curves */
  const char *curves_empty;
  const char *curves_empty_detail;
  const char *nothing_to_plot;
} MmmPlotStrings;

/* The English texts (static storage). */
const MmmPlotStrings *mmm_plot_strings_english (void);

typedef struct
{
  double scale;            /* device factor on every length below (> 0; 1 for 1280×800) */
  const char *font_family; /* Pango family, borrowed ("Sans") */
  double tick_font_pt;     /* tick labels and legend text */
  double label_font_pt;    /* axis titles */
  double title_font_pt;    /* title block, first line */
  double iso_line_pt;      /* iso-δ and iso-β lines (thinned automatically for fine grids) */
  double curve_line_pt;    /* steady-state and tyre curves */
  double zero_line_pt;     /* the emphasised N = 0 / SI = 0 line */
  double marker_pt;        /* KPI marker size (diameter) */

  MmmPlotRgb background; /* page and plot area */
  MmmPlotRgb foreground; /* text, axes, ticks */
  MmmPlotRgb grid;       /* grid lines */
  MmmPlotRgb zero_line;  /* N = 0 line */
  MmmPlotRgb invalid;    /* marks of nodes that are not valid */
  MmmPlotRgb unstable;   /* shading of SI > 0 */

  MmmPlotColouring colouring;
  bool show_title;      /* title block above the plot */
  bool show_grid;       /* grid lines at the ticks */
  bool show_legend;     /* legend box inside the plot area */
  bool show_colourbars; /* δ and β colour bars right of the MMD (gradient colouring only) */
  bool show_iso_delta;  /* iso-δ lines */
  bool show_iso_beta;   /* iso-β lines */
  bool show_invalid;    /* marks of invalid nodes */
  bool show_markers;    /* KPI markers and their labels */

  MmmPlotStrings strings; /* texts drawn; English by default */
} MmmPlotStyle;

/* The defaults (scale 1, Sans, everything shown, automatic colouring). */
void mmm_plot_style_init (MmmPlotStyle *style);

/* Colour of the iso-δ line at t = (δ − δ_min)/(δ_max − δ_min) in [0, 1]: pink → red. */
MmmPlotRgb mmm_plot_colour_iso_delta (double t);

/* Colour of the iso-β line at t = (β − β_min)/(β_max − β_min) in [0, 1]: green → blue. */
MmmPlotRgb mmm_plot_colour_iso_beta (double t);

/* Style of overlay i (≥ 0): the Okabe–Ito colour-blind-safe palette, each entry with its own
 * dash pattern so runs also differ in grey scale and print. Cycles after the palette's end. */
MmmPlotRunStyle mmm_plot_run_style_default (int index);

/* Whether the N–Ay diagram of n_runs runs is drawn with the iso-line gradients. */
bool mmm_plot_style_uses_gradient (const MmmPlotStyle *style, int n_runs);
