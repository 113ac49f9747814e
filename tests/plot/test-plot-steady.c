/* Steady-state plots (SI, δ, β vs Ay_ss) and tyre curves into image surfaces: the zero line
 * and the unstable shading where the view puts them, curves where the data says, overlays in
 * their colours, messages for empty lines. */
#include "mmm-test.h"

#include "mmm-plot.h"
#include "plot-test-util.h"

#define W 1280
#define H 800

static bool
test_close_rgb (TestPixel p, MmmPlotRgb c, double tol)
{
  return p.a > 0.9 && fabs (p.r - c.r) < tol && fabs (p.g - c.g) < tol && fabs (p.b - c.b) < tol;
}

static MmmPlotView
test_steady_view (MmmPlotKind kind, const MmmPlotDiagram *d)
{
  MmmPlotView v;
  mmm_plot_view_init (&v);
  mmm_plot_steady_autoscale (kind, d, &v);
  return mmm_plot_layout_view (kind, d, NULL, &v, W, H);
}

static void
test_si (void)
{
  MmmPlotSynth synth;
  MMM_CHECK (mmm_plot_synth_init (&synth, 21, 17, 100.0 / 3.6, 1.0));
  MMM_CHECK (synth.run.n_steady > 10);
  MmmPlotDiagram d = { .runs = &synth.run, .n_runs = 1 };
  MmmPlotView v = test_steady_view (MMM_PLOT_KIND_SI, &d);
  /* The autoscaled window holds SI = 0 and every point of the line. */
  MMM_CHECK (v.y_min <= 0.0 && v.y_max >= 0.0);
  for (int i = 0; i < synth.run.n_steady; i++)
    MMM_CHECK (synth.run.steady[i].si_per_g >= v.y_min && synth.run.steady[i].si_per_g <= v.y_max);
  /* Room above zero to see the shading. */
  mmm_plot_view_set_window (&v, v.x_min, v.x_max, v.y_min,
                            fmax (v.y_max, 0.5 * (v.y_max - v.y_min)));
  cairo_surface_t *s = test_surface (W, H);
  cairo_t *cr = cairo_create (s);
  mmm_plot_draw_steady (MMM_PLOT_KIND_SI, &d, &v, NULL, cr, W, H);
  test_write_png (s, "steady-si.png");

  MmmPlotStyle style;
  mmm_plot_style_init (&style);
  double px, py;
  mmm_plot_view_to_pixel (&v, 0.0, 0.0, &px, &py);
  int row = (int)floor (py), x = (int)(v.area.x + 0.1 * v.area.width);
  TestPixel zero = test_pixel (s, x, row);
  MMM_CHECK_MSG (zero.r < 0.35 && zero.a > 0.9, "SI = 0 row %d: %.2f", row, zero.r);
  /* Above zero (unstable) shaded, below (stable) not. Sample clear of grid lines. */
  TestPixel above = test_pixel (s, x + 3, (int)(v.area.y + 0.5 * (py - v.area.y)) + 3);
  TestPixel below = test_pixel (s, x + 3, (int)(py + 0.5 * (v.area.y + v.area.height - py)) + 3);
  MMM_CHECK_MSG (above.r > 0.9 && above.g < 0.95 && above.b < above.r - 0.04,
                 "unstable shade %.2f %.2f %.2f", above.r, above.g, above.b);
  MMM_CHECK_MSG (below.r > 0.97 && below.g > 0.97 && below.b > 0.97, "stable side %.2f %.2f %.2f",
                 below.r, below.g, below.b);
  /* The line passes through the middle point of the data. */
  const MmmPlotSteadyPoint *mid = &synth.run.steady[synth.run.n_steady / 2];
  mmm_plot_view_to_pixel (&v, mid->ay_g, mid->si_per_g, &px, &py);
  MMM_CHECK (test_close_rgb (test_pixel (s, (int)floor (px), (int)floor (py)),
                             mmm_plot_run_style_default (0).colour, 0.2));
  cairo_destroy (cr);
  cairo_surface_destroy (s);
  mmm_plot_synth_clear (&synth);
}

/* δ and β vs Ay_ss, one run and three overlaid. */
static void
test_delta_beta_overlays (void)
{
  MmmPlotSynth synth[3];
  MmmPlotRun runs[3];
  const char *names[3] = { "baseline", "rear grip +15 %", "rear grip −15 %" };
  double grips[3] = { 1.0, 1.15, 0.85 };
  for (int i = 0; i < 3; i++)
    {
      MMM_CHECK (mmm_plot_synth_init (&synth[i], 21, 17, 100.0 / 3.6, grips[i]));
      runs[i] = synth[i].run;
      runs[i].name = names[i];
    }
  struct
  {
    MmmPlotKind kind;
    int n_runs;
    const char *name;
  } cases[] = {
    { MMM_PLOT_KIND_DELTA, 1, "steady-delta.png" },
    { MMM_PLOT_KIND_BETA, 1, "steady-beta.png" },
    { MMM_PLOT_KIND_SI, 3, "steady-si-overlay.png" },
    { MMM_PLOT_KIND_DELTA, 3, "steady-delta-overlay.png" },
    { MMM_PLOT_KIND_BETA, 3, "steady-beta-overlay.png" },
  };
  for (unsigned c = 0; c < sizeof cases / sizeof cases[0]; c++)
    {
      MmmPlotDiagram d = { .runs = runs, .n_runs = cases[c].n_runs };
      MmmPlotView v = test_steady_view (cases[c].kind, &d);
      cairo_surface_t *s = test_surface (W, H);
      cairo_t *cr = cairo_create (s);
      mmm_plot_draw_steady (cases[c].kind, &d, &v, NULL, cr, W, H);
      MMM_CHECK (cairo_status (cr) == CAIRO_STATUS_SUCCESS);
      test_write_png (s, cases[c].name);
      /* Every run's line is where its data is. */
      for (int r = 0; r < cases[c].n_runs; r++)
        {
          const MmmPlotSteadyPoint *p = &runs[r].steady[runs[r].n_steady / 3];
          double y = cases[c].kind == MMM_PLOT_KIND_DELTA
                         ? p->delta_deg
                         : (cases[c].kind == MMM_PLOT_KIND_BETA ? p->beta_deg : p->si_per_g);
          double px, py;
          mmm_plot_view_to_pixel (&v, p->ay_g, y, &px, &py);
          bool found = false;
          /* Dashes have gaps: look along a few pixels of the line. */
          for (int dx = -6; dx <= 6 && !found; dx++)
            for (int dy = -6; dy <= 6 && !found; dy++)
              found = test_close_rgb (test_pixel (s, (int)px + dx, (int)py + dy),
                                      mmm_plot_run_style_default (r).colour, 0.1);
          MMM_CHECK_MSG (found, "%s: run %d not at (%.0f, %.0f)", cases[c].name, r, px, py);
        }
      cairo_destroy (cr);
      cairo_surface_destroy (s);
    }
  for (int i = 0; i < 3; i++)
    mmm_plot_synth_clear (&synth[i]);
}

/* No steady-state line, or a single point: the message, no crash. */
static void
test_empty (void)
{
  MmmPlotSteadyPoint one = { 1.0, -0.5, 0.3, -0.1 };
  MmmPlotRun runs[2]
      = { { .setup_name = "empty", .speed_mps = 20.0 },
          { .setup_name = "one point", .speed_mps = 20.0, .steady = &one, .n_steady = 1 } };
  MmmPlotDiagram none = { 0 };
  const MmmPlotDiagram cases[]
      = { none, { .runs = &runs[0], .n_runs = 1 }, { .runs = &runs[1], .n_runs = 1 } };
  for (int c = 0; c < 3; c++)
    for (int kind = MMM_PLOT_KIND_SI; kind <= MMM_PLOT_KIND_BETA; kind++)
      {
        MmmPlotView v = test_steady_view (kind, &cases[c]);
        cairo_surface_t *s = test_surface (W, H);
        cairo_t *cr = cairo_create (s);
        mmm_plot_draw_steady (kind, &cases[c], &v, NULL, cr, W, H);
        MMM_CHECK (cairo_status (cr) == CAIRO_STATUS_SUCCESS);
        int cx = (int)(v.area.x + 0.5 * v.area.width), cy = (int)(v.area.y + 0.5 * v.area.height);
        long text = test_count_dark (s, cx - 150, cy - 30, cx + 150, cy + 5);
        MMM_CHECK_MSG (text > 200, "case %d kind %d: %ld dark pixels", c, kind, text);
        if (c == 2 && kind == MMM_PLOT_KIND_SI)
          test_write_png (s, "test-steady-empty.png");
        cairo_destroy (cr);
        cairo_surface_destroy (s);
      }
}

/* A Magic-Formula-shaped Fy(α) in ISO-W axes (positive α gives Fy < 0), for the pictures. */
static double
test_fy (double alpha_deg, double fz)
{
  double mu = 1.6 - 0.05 * fz / 1000.0, b = 0.16 * (1.0 + 0.5 * exp (-fz / 3000.0)), c = 1.4,
         e = -0.8;
  double x = b * alpha_deg;
  return -mu * fz * sin (c * atan (x - e * (x - atan (x))));
}

static void
test_tyre_curves (void)
{
  enum
  {
    N = 121,
    LOADS = 4
  };
  double alpha[N], fy[LOADS][N];
  char labels[LOADS][32];
  MmmPlotSeries series[LOADS];
  for (int i = 0; i < N; i++)
    alpha[i] = -15.0 + 30.0 * i / (N - 1);
  for (int l = 0; l < LOADS; l++)
    {
      double fz = 1000.0 + 1500.0 * l;
      for (int i = 0; i < N; i++)
        fy[l][i] = test_fy (alpha[i], fz);
      snprintf (labels[l], sizeof labels[l], "Fz = %.0f N", fz);
      series[l] = (MmmPlotSeries){ labels[l], alpha, fy[l], N };
    }
  fy[2][60] = NAN; /* a gap, not a crash */
  MmmPlotCurves curves = {
    .title = "Lateral force Fy vs slip angle α",
    .subtitle = "synthetic tyre · IA = 0° · 180 kPa · ISO-W axes",
    .x_label = "Slip angle α (deg)",
    .y_label = "Lateral force Fy (N)",
    .series = series,
    .n_series = LOADS,
  };
  MmmPlotView v;
  mmm_plot_view_init (&v);
  mmm_plot_curves_autoscale (&curves, &v);
  MMM_CHECK (v.y_min < -5000.0 && v.y_max > 5000.0 && v.x_min <= -15.0 && v.x_max >= 15.0);
  cairo_surface_t *s = test_surface (W, H);
  cairo_t *cr = cairo_create (s);
  mmm_plot_draw_curves (&curves, &v, NULL, cr, W, H);
  test_write_png (s, "tyre-fy.png");
  MmmPlotView lv = mmm_plot_layout_view (MMM_PLOT_KIND_CURVES, NULL, NULL, &v, W, H);
  for (int l = 0; l < LOADS; l++)
    {
      int i = 40 + 5 * l;
      double px, py;
      mmm_plot_view_to_pixel (&lv, alpha[i], fy[l][i], &px, &py);
      bool found = false;
      for (int dx = -5; dx <= 5 && !found; dx++)
        for (int dy = -5; dy <= 5 && !found; dy++)
          found = test_close_rgb (test_pixel (s, (int)px + dx, (int)py + dy),
                                  mmm_plot_run_style_default (l).colour, 0.1);
      MMM_CHECK_MSG (found, "load %d not at its curve", l);
    }
  cairo_destroy (cr);
  cairo_surface_destroy (s);

  MmmPlotCurves empty = { .title = "nothing" };
  s = test_surface (W, H);
  cr = cairo_create (s);
  mmm_plot_curves_autoscale (&empty, &v);
  mmm_plot_draw_curves (&empty, &v, NULL, cr, W, H);
  mmm_plot_draw_curves (NULL, &v, NULL, cr, W, H);
  MMM_CHECK (cairo_status (cr) == CAIRO_STATUS_SUCCESS);
  cairo_destroy (cr);
  cairo_surface_destroy (s);
}

int
main (void)
{
  test_si ();
  test_delta_beta_overlays ();
  test_empty ();
  test_tyre_curves ();
  test_release_fonts ();
  return mmm_test_finish ();
}
