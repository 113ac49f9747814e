/* Stability index, steer and body slip against steady-state Ay, one line per run. */
#include "mmm-plot-steady.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "mmm-plot-xy.h"

/* The runs' steady-state lines as series: arrays owned here, freed by ..._clear. */
typedef struct
{
  MmmPlotSeries *series;
  MmmPlotRunStyle *styles;
  double *values; /* 2 × Σ n_steady: x then y of each run */
  int n;
} MmmPlotSteadySeries;

static void
mmm_plot_steady_series_clear (MmmPlotSteadySeries *ss)
{
  free (ss->series);
  free (ss->styles);
  free (ss->values);
  *ss = (MmmPlotSteadySeries){ 0 };
}

static double
mmm_plot_steady_value (MmmPlotKind kind, const MmmPlotSteadyPoint *p)
{
  switch (kind)
    {
    case MMM_PLOT_KIND_SI: return p->si_per_g;
    case MMM_PLOT_KIND_DELTA: return p->delta_deg;
    case MMM_PLOT_KIND_BETA: return p->beta_deg;
    case MMM_PLOT_KIND_MMD:
    case MMM_PLOT_KIND_CURVES:
    case MMM_PLOT_KIND_COUNT:
    default: return NAN;
    }
}

static bool
mmm_plot_steady_series_init (MmmPlotSteadySeries *ss, MmmPlotKind kind, const MmmPlotDiagram *d)
{
  *ss = (MmmPlotSteadySeries){ 0 };
  int n_runs = d && d->runs && d->n_runs > 0 ? d->n_runs : 0;
  long total = 0;
  for (int r = 0; r < n_runs; r++)
    total += d->runs[r].steady && d->runs[r].n_steady > 0 ? d->runs[r].n_steady : 0;
  if (n_runs == 0)
    return true;
  ss->series = calloc ((size_t)n_runs, sizeof *ss->series);
  ss->styles = calloc ((size_t)n_runs, sizeof *ss->styles);
  ss->values = malloc ((size_t)(2 * total + 1) * sizeof *ss->values);
  if (!ss->series || !ss->styles || !ss->values)
    {
      mmm_plot_steady_series_clear (ss);
      return false;
    }
  double *v = ss->values;
  for (int r = 0; r < n_runs; r++)
    {
      const MmmPlotRun *run = &d->runs[r];
      int n = run->steady && run->n_steady > 0 ? run->n_steady : 0;
      for (int i = 0; i < n; i++)
        {
          v[i] = run->steady[i].ay_g;
          v[n + i] = mmm_plot_steady_value (kind, &run->steady[i]);
        }
      ss->series[r] = (MmmPlotSeries){
        /* Name the lines only when there is something to tell apart. */
        .label
        = n_runs > 1 ? (run->name ? run->name : (run->setup_name ? run->setup_name : "run")) : NULL,
        .x = v,
        .y = v + n,
        .n = n,
      };
      ss->styles[r] = mmm_plot_diagram_run_style (d, r);
      v += 2 * n;
    }
  ss->n = n_runs;
  return true;
}

static MmmPlotXy
mmm_plot_steady_xy (MmmPlotKind kind, const MmmPlotDiagram *d, const MmmPlotSteadySeries *ss,
                    const MmmPlotStrings *t, char *title, char *detail, size_t size)
{
  int i = kind == MMM_PLOT_KIND_SI ? 0 : (kind == MMM_PLOT_KIND_DELTA ? 1 : 2);
  const MmmPlotRun *run0 = d && d->runs && d->n_runs > 0 ? &d->runs[0] : NULL;
  if (d && d->title)
    snprintf (title, size, "%s", d->title);
  else if (run0 && run0->setup_name)
    snprintf (title, size, "%s — %s", t->steady_titles[i], run0->setup_name);
  else
    snprintf (title, size, "%s", t->steady_titles[i]);
  bool same_speed = true;
  for (int r = 1; run0 && r < d->n_runs; r++)
    same_speed = same_speed && fabs (d->runs[r].speed_mps - run0->speed_mps) < 1e-6;
  if (run0 && same_speed && isfinite (run0->speed_mps))
    snprintf (detail, size, "%.0f %s%s%s · %s%s%s", run0->speed_mps * 3.6, t->speed_unit,
              run0->date ? " · " : "", run0->date ? run0->date : "", t->steady_subtitle,
              kind == MMM_PLOT_KIND_SI ? " · " : "",
              kind == MMM_PLOT_KIND_SI ? t->si_negative_is_stable : "");
  else
    snprintf (detail, size, "%d %s · %s%s%s", d ? d->n_runs : 0, t->runs, t->steady_subtitle,
              kind == MMM_PLOT_KIND_SI ? " · " : "",
              kind == MMM_PLOT_KIND_SI ? t->si_negative_is_stable : "");
  bool si = kind == MMM_PLOT_KIND_SI;
  return (MmmPlotXy){
    .series = ss->series,
    .n_series = ss->n,
    .styles = ss->styles,
    .axes = { .x_label = t->steady_x_label, .y_label = t->steady_y_labels[i] },
    .title = title,
    .detail = run0 ? detail : NULL,
    .include_zero = true,
    .shade_positive = si,
    .positive_label = si ? t->si_unstable : NULL,
    .negative_label = si ? t->si_stable : NULL,
    .end_marks = true,
    .empty_message = t->steady_empty,
    .empty_detail = t->steady_empty_detail,
  };
}

static bool
mmm_plot_steady_kind_ok (MmmPlotKind kind)
{
  return kind == MMM_PLOT_KIND_SI || kind == MMM_PLOT_KIND_DELTA || kind == MMM_PLOT_KIND_BETA;
}

void
mmm_plot_steady_autoscale (MmmPlotKind kind, const MmmPlotDiagram *d, MmmPlotView *view)
{
  MmmPlotSteadySeries ss;
  char title[256], detail[256];
  if (!mmm_plot_steady_kind_ok (kind) || !mmm_plot_steady_series_init (&ss, kind, d))
    {
      mmm_plot_view_autoscale (view, NAN, NAN, NAN, NAN, 0.0);
      return;
    }
  /* The scale does not depend on the texts. */
  MmmPlotXy xy
      = mmm_plot_steady_xy (kind, d, &ss, mmm_plot_strings_english (), title, detail, sizeof title);
  mmm_plot_xy_autoscale (&xy, view);
  mmm_plot_steady_series_clear (&ss);
}

void
mmm_plot_draw_steady (MmmPlotKind kind, const MmmPlotDiagram *d, const MmmPlotView *view,
                      const MmmPlotStyle *style, cairo_t *cr, int width, int height)
{
  MmmPlotStyle storage;
  MmmPlotCanvas c;
  mmm_plot_canvas_init (&c, cr, style, &storage);
  MmmPlotView v = mmm_plot_layout_view (kind, d, c.style, view, width, height);
  MmmPlotSteadySeries ss = { 0 };
  char title[256], detail[256];
  if (!mmm_plot_steady_kind_ok (kind) || !mmm_plot_steady_series_init (&ss, kind, d))
    kind = MMM_PLOT_KIND_SI, ss = (MmmPlotSteadySeries){ 0 };
  MmmPlotXy xy = mmm_plot_steady_xy (kind, d, &ss, &c.style->strings, title, detail, sizeof title);
  mmm_plot_xy_draw (&c, &v, &xy, width, height);
  mmm_plot_steady_series_clear (&ss);
  mmm_plot_canvas_clear (&c);
}
