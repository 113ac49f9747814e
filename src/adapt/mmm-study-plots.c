/* The plots of a study (mmm-study-runner.h): each named KPI against the first
 * parameter (a line per value of the second, and per side of a sidecar), a
 * heat map per KPI for two parameters, and the variants' stability-index and
 * N–Ay diagrams overlaid. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mmm-study-runner.h"
#include "mmm-plot-heatmap.h"

#define MMM_STUDY_RUNNER_PLOT_WIDTH 1280
#define MMM_STUDY_RUNNER_PLOT_HEIGHT 800

/* The value of key in variant v, NaN when it is missing or unavailable. */
static double
mmm_study_runner_value (const MmmStudyRunnerResult *r, int v, const char *key,
                        const MmmKpiItem **item)
{
  const MmmStudyRunnerVariant *var = &r->variants[v];
  if (!var->ok)
    return NAN;
  int i = mmm_kpi_list_find (var->items, var->n_items, key);
  if (i < 0)
    return NAN;
  if (item != NULL)
    *item = &var->items[i];
  return var->items[i].value.available ? var->items[i].value.value : NAN;
}

static int
mmm_study_runner_fail (const char *path, const MmmError *error)
{
  char buf[2048];
  fprintf (stderr, "mmm-cli study: %s: %s\n", path, mmm_error_format (error, buf, sizeof buf));
  return -1;
}

/* One KPI (keys: one, or a sidecar's two sides) against the first parameter. */
static int
mmm_study_runner_plot_kpi (const char *dir, const MmmStudyRunnerResult *r, const char *name,
                           char keys[2][64], int n_keys, const MmmPlotStyle *style, FILE *out)
{
  const MmmStudySweep *sw = r->sweep;
  const MmmStudyParameter *p0 = &sw->parameters[0];
  int n0 = p0->n_values, n1 = sw->n_parameters > 1 ? sw->parameters[1].n_values : 1;
  int n_series = n1 * n_keys;
  double *x = calloc ((size_t)n0, sizeof *x);
  double *y = calloc ((size_t)n0 * (size_t)n_series, sizeof *y);
  MmmPlotSeries *series = calloc ((size_t)n_series, sizeof *series);
  char (*labels)[96] = calloc ((size_t)n_series, sizeof *labels);
  if (x == NULL || y == NULL || series == NULL || labels == NULL)
    {
      free (x), free (y), free (series), free (labels);
      fprintf (stderr, "mmm-cli study: out of memory\n");
      return -1;
    }
  const MmmKpiItem *item = NULL;
  for (int i = 0; i < n0; i++)
    x[i] = p0->values[i];
  for (int j = 0; j < n1; j++)
    for (int k = 0; k < n_keys; k++)
      {
        int s = j * n_keys + k;
        for (int i = 0; i < n0; i++)
          y[s * n0 + i] = mmm_study_runner_value (r, i * n1 + j, keys[k], item ? NULL : &item);
        if (sw->n_parameters > 1)
          snprintf (labels[s], sizeof labels[s], "%.60s %s %g%s%s", sw->parameters[1].label,
                    sw->parameters[1].offset ? "+" : "=", sw->parameters[1].values[j],
                    n_keys > 1 ? (k == 0 ? ", left turns" : ", right turns") : "", "");
        else
          snprintf (labels[s], sizeof labels[s], "%s",
                    n_keys > 1 ? (k == 0 ? "left turns" : "right turns") : name);
        series[s] = (MmmPlotSeries){ labels[s], x, &y[s * n0], n0 };
      }
  char title[256], x_label[160], y_label[160], path[4096];
  const char *kpi_label = item != NULL ? item->label : name;
  const char *unit = item != NULL ? item->unit : "";
  /* A sidecar's labels start with the side: the plot shows both. */
  if (n_keys > 1 && strncmp (kpi_label, "left ", 5) == 0)
    kpi_label += 5;
  snprintf (title, sizeof title, "%s vs %s", kpi_label, p0->label);
  snprintf (x_label, sizeof x_label, "%s%s", p0->label, p0->offset ? " (offset)" : "");
  snprintf (y_label, sizeof y_label, "%s (%s)", kpi_label, unit);
  MmmPlotCurves curves = { title, r->study->name, x_label, y_label, series, n_series, NULL };
  MmmPlotSource src = { .kind = MMM_PLOT_KIND_CURVES, .curves = &curves, .style = style };
  snprintf (path, sizeof path, "%s/kpi_%s.png", dir, name);
  MmmError error;
  mmm_error_clear (&error);
  int status = 0;
  if (mmm_plot_export (&src, MMM_PLOT_FORMAT_PNG, path, MMM_STUDY_RUNNER_PLOT_WIDTH,
                       MMM_STUDY_RUNNER_PLOT_HEIGHT, &error)
      != MMM_OK)
    status = mmm_study_runner_fail (path, &error);
  else if (out != NULL)
    fprintf (out, "  %s\n", path);

  /* Two parameters: a heat map per side too. */
  for (int k = 0; k < n_keys && sw->n_parameters > 1 && status == 0; k++)
    {
      double *cells = calloc ((size_t)n0 * (size_t)n1, sizeof *cells);
      if (cells == NULL)
        break;
      for (int v = 0; v < n0 * n1; v++)
        cells[v] = mmm_study_runner_value (r, v, keys[k], NULL);
      char htitle[300];
      snprintf (htitle, sizeof htitle, "%s%s", title,
                n_keys > 1 ? (k == 0 ? " (left turns)" : " (right turns)") : "");
      MmmPlotHeatmap map = {
        htitle,     r->study->name,           x_label, sw->parameters[1].label, y_label, n0, n1,
        p0->values, sw->parameters[1].values, cells
      };
      snprintf (path, sizeof path, "%s/heatmap_%s%s.png", dir, name,
                n_keys > 1 ? (k == 0 ? "_left" : "_right") : "");
      if (mmm_plot_heatmap_export_png (&map, style, path, MMM_STUDY_RUNNER_PLOT_WIDTH,
                                       MMM_STUDY_RUNNER_PLOT_HEIGHT, &error)
          != MMM_OK)
        status = mmm_study_runner_fail (path, &error);
      else if (out != NULL)
        fprintf (out, "  %s\n", path);
      free (cells);
    }
  free (x), free (y), free (series), free (labels);
  return status;
}

/* The stability index and the N–Ay diagram of every variant that ran. */
static int
mmm_study_runner_plot_overlays (const char *dir, const MmmStudyRunnerResult *r,
                                const MmmPlotStyle *style, FILE *out)
{
  MmmPlotRun *runs = calloc ((size_t)r->n_variants, sizeof *runs);
  if (runs == NULL)
    return -1;
  int n = 0;
  for (int v = 0; v < r->n_variants; v++)
    if (r->variants[v].ok && r->variants[v].run.nodes != NULL)
      runs[n++] = r->variants[v].run;
  /* Past a handful of runs a diagram is a tangle: evenly spaced variants,
     the first and last always among them. */
  static const struct
  {
    MmmPlotKind kind;
    const char *stem, *what;
    int max_runs;
  } plots[] = { { MMM_PLOT_KIND_SI, "stability_index", "Stability index", 16 },
                { MMM_PLOT_KIND_MMD, "mmd", "Yaw moment diagram", 6 } };
  MmmPlotRun *shown = calloc ((size_t)(n > 0 ? n : 1), sizeof *shown);
  int status = shown != NULL ? 0 : -1;
  for (size_t p = 0; p < sizeof plots / sizeof plots[0] && n > 0 && status == 0; p++)
    {
      int m = n < plots[p].max_runs ? n : plots[p].max_runs;
      for (int i = 0; i < m; i++)
        shown[i] = runs[m > 1 ? (int)((long)i * (n - 1) / (m - 1)) : 0];
      char title[400], path[4096], count[64];
      if (m < n)
        snprintf (count, sizeof count, "%d of %d variants", m, n);
      else
        snprintf (count, sizeof count, "%d variants", n);
      snprintf (title, sizeof title, "%s — %s (%s)", plots[p].what, r->study->name, count);
      MmmPlotDiagram diagram = { shown, m, NULL, title };
      MmmPlotSource src = { .kind = plots[p].kind, .diagram = &diagram, .style = style };
      snprintf (path, sizeof path, "%s/%s.png", dir, plots[p].stem);
      MmmError error;
      mmm_error_clear (&error);
      if (mmm_plot_export (&src, MMM_PLOT_FORMAT_PNG, path, MMM_STUDY_RUNNER_PLOT_WIDTH,
                           MMM_STUDY_RUNNER_PLOT_HEIGHT, &error)
          != MMM_OK)
        status = mmm_study_runner_fail (path, &error);
      else if (out != NULL)
        fprintf (out, "  %s\n", path);
    }
  free (shown);
  free (runs);
  return status;
}

int
mmm_study_runner_write_plots (const char *dir, const MmmStudyRunnerResult *r, FILE *out)
{
  MmmPlotStyle style;
  mmm_plot_style_init (&style); /* scale 1 is the look of a 1280 x 800 page */
  for (int k = 0; k < r->study->n_kpis; k++)
    {
      char keys[2][64];
      const char *suggestion;
      int n_keys = mmm_study_runner_kpi_resolve (r->study->kpis[k], r->sidecar, keys, &suggestion);
      if (n_keys > 0
          && mmm_study_runner_plot_kpi (dir, r, r->study->kpis[k], keys, n_keys, &style, out) != 0)
        return -1;
    }
  return mmm_study_runner_plot_overlays (dir, r, &style, out);
}
