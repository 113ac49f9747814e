/* The plain input of mmm's plots: one or more MMD runs, their steady-state lines and KPI
 * markers, and generic (x, y) curve sets for tyre plots.
 *
 * These structs do not depend on core/: the caller (an adapter from the solver's results)
 * fills them. Every pointer in them is borrowed: the plot functions read the data during
 * the call and keep nothing, so the caller owns and frees it. Units are the ones the user
 * sees (deg, g, N·m), as the plots show them. */
#pragma once

#include <stdbool.h>

/* Why a grid node has no usable (Ay, N). Only MMM_PLOT_NODE_VALID nodes are joined into
 * iso-lines; the others are marked as such (at their (Ay, N) when those are finite). */
typedef enum
{
  MMM_PLOT_NODE_VALID = 0,
  MMM_PLOT_NODE_NOT_CONVERGED, /* the solver gave up: Ay, N may be NaN or meaningless */
  MMM_PLOT_NODE_WHEEL_LIFTED,  /* a wheel's load reached zero */
  MMM_PLOT_NODE_ROLLOVER,      /* the car tips over */
  MMM_PLOT_NODE_STATUS_COUNT,
} MmmPlotNodeStatus;

typedef struct
{
  double delta_deg; /* steer input δ, deg (handwheel or handlebar, as the user entered it) */
  double beta_deg;  /* body slip β, deg */
  double ay_g;      /* lateral acceleration Ay, g (ISO 8855: > 0 to the left) */
  double n_nm;      /* yaw moment N, N·m (> 0 turns the car left) */
  double cn;        /* yaw moment coefficient C_N = N / (m g l), dimensionless */
  MmmPlotNodeStatus status;
} MmmPlotNode;

/* One point of the solved steady-state line (N = 0). */
typedef struct
{
  double delta_deg; /* steer input, deg */
  double beta_deg;  /* β_ss, deg */
  double ay_g;      /* Ay_ss, g */
  double si_per_g;  /* stability index SI = ∂C_N/∂(Ay/g) at constant δ; < 0 is stable */
} MmmPlotSteadyPoint;

/* The KPI points drawn as markers on the N–Ay diagram (MODEL.md §11). */
typedef enum
{
  MMM_PLOT_KPI_ORIGIN = 0, /* δ = β = 0 */
  MMM_PLOT_KPI_LIMIT,      /* the largest Ay over valid points */
  MMM_PLOT_KPI_MAX_STEADY, /* the largest Ay along the steady-state line */
  MMM_PLOT_KPI_MAX_N,      /* the largest yaw moment */
  MMM_PLOT_KPI_MIN_N,      /* the smallest yaw moment */
  MMM_PLOT_KPI_COUNT,
} MmmPlotKpi;

typedef struct
{
  bool available;    /* false: not drawn (KPI not computed, or not meaningful) */
  double ay_g;       /* g */
  double n_nm;       /* N·m */
  const char *label; /* UTF-8 plain text, borrowed; NULL: the KPI's short English name */
} MmmPlotMarker;

/* One MMD run at one speed. */
typedef struct
{
  const char *name; /* legend label among overlays ("baseline", "120 km/h"); NULL: setup_name */
  const char *setup_name; /* shown in the title block; may be NULL */
  const char *date;       /* free text shown in the title block ("2024-05-01"); may be NULL */
  double speed_mps;       /* constant speed of the run, m/s (shown in km/h) */

  int n_delta;             /* number of δ values of the grid (≥ 0) */
  int n_beta;              /* number of β values of the grid (≥ 0) */
  const double *delta_deg; /* n_delta values, ascending; NULL: read from the nodes */
  const double *beta_deg;  /* n_beta values, ascending; NULL: read from the nodes */
  /* n_delta * n_beta nodes, δ-major: nodes[j * n_beta + k] is (delta_deg[j], beta_deg[k]).
   * An iso-δ line is the row j across k, an iso-β line the column k across j. */
  const MmmPlotNode *nodes;

  /* C_N per N·m, 1 / (m g l) in 1/(N·m); > 0 draws a secondary C_N axis, 0 none. */
  double cn_per_nm;

  const MmmPlotSteadyPoint *steady; /* n_steady points in order along the line; may be NULL */
  int n_steady;

  MmmPlotMarker markers[MMM_PLOT_KPI_COUNT]; /* indexed by MmmPlotKpi */
} MmmPlotRun;

/* Dash patterns that tell overlaid runs apart without relying on hue. */
typedef enum
{
  MMM_PLOT_DASH_SOLID = 0,
  MMM_PLOT_DASH_DASHED,
  MMM_PLOT_DASH_DASH_DOT,
  MMM_PLOT_DASH_DOTTED,
  MMM_PLOT_DASH_LONG_DASH,
  MMM_PLOT_DASH_DASH_DOT_DOT,
  MMM_PLOT_DASH_COUNT,
} MmmPlotDash;

typedef struct
{
  double r, g, b; /* each 0..1, sRGB */
} MmmPlotRgb;

typedef struct
{
  MmmPlotRgb colour;
  MmmPlotDash dash;
} MmmPlotRunStyle;

/* What the N–Ay and steady-state plots draw: one run, or several overlaid. */
typedef struct
{
  const MmmPlotRun *runs; /* n_runs runs, borrowed; runs[0] is the baseline */
  int n_runs;
  /* n_runs styles, borrowed; NULL: mmm_plot_run_style_default (i) for run i */
  const MmmPlotRunStyle *run_styles;
  const char *title; /* UTF-8 plain text; NULL: "<kind> — <setup of runs[0]>" */
} MmmPlotDiagram;

/* One (x, y) series of a curve plot: x[i], y[i] for i < n. Non-finite points break the line. */
typedef struct
{
  const char *label; /* legend text ("Fz = 4000 N"), borrowed; may be NULL (no legend entry) */
  const double *x;   /* n values in the x axis' unit, borrowed */
  const double *y;   /* n values in the y axis' unit, borrowed */
  int n;
} MmmPlotSeries;

/* A set of curves on one pair of axes, e.g. Fy–α of a tyre at several loads. */
typedef struct
{
  const char *title;    /* UTF-8 plain text ("Lateral force Fy vs slip angle α"); may be NULL */
  const char *subtitle; /* second title line (tyre file, pressure); may be NULL */
  const char *x_label;  /* with its unit, "Slip angle α (deg)" */
  const char *y_label;  /* "Lateral force Fy (N)" */
  const MmmPlotSeries *series; /* n_series series, borrowed */
  int n_series;
  const MmmPlotRunStyle *series_styles; /* n_series styles or NULL: the default palette */
} MmmPlotCurves;

/* δ of row j and β of column k of a run's grid (from the value arrays or the nodes). */
double mmm_plot_run_delta (const MmmPlotRun *run, int j);
double mmm_plot_run_beta (const MmmPlotRun *run, int k);

/* Whether node (j, k) can be drawn in a line: valid and with finite Ay and N. */
bool mmm_plot_run_node_usable (const MmmPlotRun *run, int j, int k);

/* Number of usable nodes over every run of d. */
long mmm_plot_diagram_count_usable (const MmmPlotDiagram *d);

/* The style of run i of d: d->run_styles[i] or the default palette's. */
MmmPlotRunStyle mmm_plot_diagram_run_style (const MmmPlotDiagram *d, int i);
