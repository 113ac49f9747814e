#include "mmm-study-plot.h"

#include <glib/gi18n.h>
#include <math.h>
#include <string.h>

#include "mmm-plot-heatmap.h"
#include "mmm-plot.h"
#include "mmm-study-names.h"

/* How near (pixels) a click must be to a point to pick its variant. */
#define MMM_STUDY_PLOT_PICK_PX 16.0

struct _MmmStudyPlot
{
  GtkDrawingArea parent_instance;

  MmmStudyResult *result;
  char *kpi;
  gboolean heatmap;
  int selected;
  MmmPlotStyle style;
};

G_DEFINE_FINAL_TYPE (MmmStudyPlot, mmm_study_plot, GTK_TYPE_DRAWING_AREA)

enum
{
  SIGNAL_VARIANT_CLICKED,
  N_SIGNALS
};
static guint mmm_study_plot_signals[N_SIGNALS];

/* The curves of the KPI: built for each draw and each click (a study has at
 * most a few thousand points), so nothing cached can go stale. */
typedef struct
{
  int n0, n1, n_keys, n_series;
  double *x, *y;
  MmmPlotSeries *series;
  char **labels;
  char *title, *x_label, *y_label;
  MmmPlotCurves curves;
  char keys[2][64];
} MmmStudyPlotData;

static void
mmm_study_plot_data_clear (MmmStudyPlotData *d)
{
  g_free (d->x);
  g_free (d->y);
  g_free (d->series);
  if (d->labels != NULL)
    for (int s = 0; s < d->n_series; s++)
      g_free (d->labels[s]);
  g_free (d->labels);
  g_free (d->title);
  g_free (d->x_label);
  g_free (d->y_label);
}

static gboolean
mmm_study_plot_data_build (MmmStudyPlot *self, MmmStudyPlotData *d)
{
  const char *suggestion = NULL;

  memset (d, 0, sizeof *d);
  if (self->result == NULL || self->kpi == NULL)
    return FALSE;
  const MmmStudySweep *sw = mmm_study_result_get_sweep (self->result);
  gboolean sidecar = mmm_study_result_get_sidecar (self->result);
  d->n_keys = mmm_study_runner_kpi_resolve (self->kpi, sidecar, d->keys, &suggestion);
  if (d->n_keys < 1)
    return FALSE;
  d->n0 = sw->parameters[0].n_values;
  d->n1 = sw->n_parameters > 1 ? sw->parameters[1].n_values : 1;
  d->n_series = d->n1 * d->n_keys;
  d->x = g_new0 (double, d->n0);
  d->y = g_new0 (double, (gsize)d->n0 * d->n_series);
  d->series = g_new0 (MmmPlotSeries, d->n_series);
  d->labels = g_new0 (char *, d->n_series);
  for (int i = 0; i < d->n0; i++)
    d->x[i] = sw->parameters[0].values[i];
  for (int j = 0; j < d->n1; j++)
    for (int k = 0; k < d->n_keys; k++)
      {
        int s = j * d->n_keys + k;
        const char *side = d->n_keys < 2 ? NULL : k == 0 ? _ ("left turns") : _ ("right turns");
        for (int i = 0; i < d->n0; i++)
          d->y[s * d->n0 + i]
              = mmm_study_result_get_value (self->result, i * d->n1 + j, d->keys[k]);
        if (sw->n_parameters > 1)
          d->labels[s] = side != NULL ? g_strdup_printf ("%s = %g, %s", sw->parameters[1].label,
                                                         sw->parameters[1].values[j], side)
                                      : g_strdup_printf ("%s = %g", sw->parameters[1].label,
                                                         sw->parameters[1].values[j]);
        else
          d->labels[s] = g_strdup (side);
        d->series[s] = (MmmPlotSeries){ d->labels[s], d->x, &d->y[s * d->n0], d->n0 };
      }
  const MmmStudyKpiName *name = mmm_study_kpi_name_find (self->kpi);
  const MmmKpiItem *item = mmm_study_result_find_item (self->result, d->keys[0]);
  const char *label = name != NULL ? _ (name->label) : self->kpi;
  d->title = g_strdup_printf (_ ("%s vs %s"), label, sw->parameters[0].label);
  d->x_label = g_strdup (sw->parameters[0].label);
  d->y_label = item != NULL && item->unit != NULL && item->unit[0] != '\0'
                   ? g_strdup_printf ("%s (%s)", label, _ (item->unit))
                   : g_strdup (label);
  d->curves = (MmmPlotCurves){ d->title,   mmm_study_result_get_study (self->result)->name,
                               d->x_label, d->y_label,
                               d->series,  d->n_series,
                               NULL };
  return TRUE;
}

static void
mmm_study_plot_draw_heatmap (MmmStudyPlot *self, MmmStudyPlotData *d, cairo_t *cr, int width,
                             int height)
{
  const MmmStudySweep *sw = mmm_study_result_get_sweep (self->result);
  g_autofree double *cells = g_new0 (double, (gsize)d->n0 * d->n1);

  /* A sidecar's map shows left turns: the right-turn lines mirror them. */
  for (int v = 0; v < d->n0 * d->n1; v++)
    cells[v] = mmm_study_result_get_value (self->result, v, d->keys[0]);
  MmmPlotHeatmap map = { d->title,
                         d->curves.subtitle,
                         d->x_label,
                         sw->parameters[1].label,
                         d->y_label,
                         d->n0,
                         d->n1,
                         sw->parameters[0].values,
                         sw->parameters[1].values,
                         cells };
  mmm_plot_draw_heatmap (&map, &self->style, cr, width, height);
}

/* The pixel of variant v's point (first key) on the lines plot. */
static gboolean
mmm_study_plot_point (MmmStudyPlot *self, MmmStudyPlotData *d, const MmmPlotView *view, int v,
                      double *px, double *py)
{
  int i = v / d->n1, j = v % d->n1;
  double y = d->y[(j * d->n_keys) * d->n0 + i];

  if (!isfinite (y))
    return FALSE;
  mmm_plot_view_to_pixel (view, d->x[i], y, px, py);
  return TRUE;
}

/* Around the KPI's own range: the curve plot's autoscale keeps zero in view,
 * which flattens a KPI that changes by a few per cent into a line. */
static void
mmm_study_plot_autoscale (MmmStudyPlotData *d, MmmPlotView *view)
{
  double y0 = INFINITY, y1 = -INFINITY;

  for (int i = 0; i < d->n0 * d->n_series; i++)
    if (isfinite (d->y[i]))
      y0 = fmin (y0, d->y[i]), y1 = fmax (y1, d->y[i]);
  mmm_plot_view_init (view);
  if (y0 > y1)
    y0 = 0, y1 = 1;
  mmm_plot_view_autoscale (view, d->x[0], d->x[d->n0 - 1], y0, y1, 0.05);
}

static MmmPlotView
mmm_study_plot_view (MmmStudyPlot *self, MmmStudyPlotData *d, int width, int height)
{
  MmmPlotView view;

  mmm_study_plot_autoscale (d, &view);
  return mmm_plot_layout_view (MMM_PLOT_KIND_CURVES, NULL, &self->style, &view, width, height);
}

static gboolean
mmm_study_plot_draw (GtkWidget *widget, cairo_t *cr)
{
  MmmStudyPlot *self = MMM_STUDY_PLOT (widget);
  int width = gtk_widget_get_allocated_width (widget);
  int height = gtk_widget_get_allocated_height (widget);
  MmmStudyPlotData d;

  if (!mmm_study_plot_data_build (self, &d))
    {
      /* One message, in the plot area: no title above it, no generic detail. */
      MmmPlotCurves empty = { NULL, NULL, "", "", NULL, 0, NULL };
      MmmPlotStyle style = self->style;
      style.strings.curves_empty = _ ("No study results yet");
      style.strings.curves_empty_detail = NULL;
      MmmPlotView view;
      mmm_plot_view_init (&view);
      mmm_plot_curves_autoscale (&empty, &view);
      mmm_plot_draw_curves (&empty, &view, &style, cr, width, height);
      mmm_study_plot_data_clear (&d);
      return GDK_EVENT_STOP;
    }
  if (self->heatmap && d.n1 > 1)
    mmm_study_plot_draw_heatmap (self, &d, cr, width, height);
  else
    {
      MmmPlotView view;
      mmm_study_plot_autoscale (&d, &view);
      mmm_plot_draw_curves (&d.curves, &view, &self->style, cr, width, height);
      MmmPlotView laid = mmm_study_plot_view (self, &d, width, height);
      double px, py;
      if (self->selected >= 0 && self->selected < d.n0 * d.n1
          && mmm_study_plot_point (self, &d, &laid, self->selected, &px, &py))
        {
          /* A ring, not a dot: the line's colour stays visible inside. */
          cairo_set_source_rgb (cr, 0.85, 0.1, 0.1);
          cairo_set_line_width (cr, 2.5);
          cairo_arc (cr, px, py, 7, 0, 2 * G_PI);
          cairo_stroke (cr);
        }
    }
  mmm_study_plot_data_clear (&d);
  return GDK_EVENT_STOP;
}

static gboolean
mmm_study_plot_button_press (GtkWidget *widget, GdkEventButton *event)
{
  MmmStudyPlot *self = MMM_STUDY_PLOT (widget);
  MmmStudyPlotData d;
  int best = -1;
  double best_d2 = MMM_STUDY_PLOT_PICK_PX * MMM_STUDY_PLOT_PICK_PX;

  if (event->button != GDK_BUTTON_PRIMARY || event->type != GDK_BUTTON_PRESS
      || !mmm_study_plot_data_build (self, &d))
    return GDK_EVENT_PROPAGATE;
  /* Picking on the heat map would need its cell layout; its table row does it. */
  if (!(self->heatmap && d.n1 > 1))
    {
      MmmPlotView view = mmm_study_plot_view (self, &d, gtk_widget_get_allocated_width (widget),
                                              gtk_widget_get_allocated_height (widget));
      for (int v = 0; v < d.n0 * d.n1; v++)
        {
          double px, py;
          if (!mmm_study_plot_point (self, &d, &view, v, &px, &py))
            continue;
          double d2 = (px - event->x) * (px - event->x) + (py - event->y) * (py - event->y);
          if (d2 < best_d2)
            best = v, best_d2 = d2;
        }
    }
  mmm_study_plot_data_clear (&d);
  if (best >= 0)
    g_signal_emit (self, mmm_study_plot_signals[SIGNAL_VARIANT_CLICKED], 0, best);
  return GDK_EVENT_STOP;
}

void
mmm_study_plot_set_result (MmmStudyPlot *self, MmmStudyResult *result, const char *kpi)
{
  g_return_if_fail (MMM_IS_STUDY_PLOT (self));
  g_set_object (&self->result, result);
  g_free (self->kpi);
  self->kpi = g_strdup (kpi);
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

void
mmm_study_plot_set_heatmap (MmmStudyPlot *self, gboolean heatmap)
{
  g_return_if_fail (MMM_IS_STUDY_PLOT (self));
  if (self->heatmap == heatmap)
    return;
  self->heatmap = heatmap;
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

void
mmm_study_plot_set_selected (MmmStudyPlot *self, int variant)
{
  g_return_if_fail (MMM_IS_STUDY_PLOT (self));
  if (self->selected == variant)
    return;
  self->selected = variant;
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

static void
mmm_study_plot_finalize (GObject *object)
{
  MmmStudyPlot *self = MMM_STUDY_PLOT (object);

  g_clear_object (&self->result);
  g_free (self->kpi);
  G_OBJECT_CLASS (mmm_study_plot_parent_class)->finalize (object);
}

static void
mmm_study_plot_class_init (MmmStudyPlotClass *klass)
{
  GTK_WIDGET_CLASS (klass)->draw = mmm_study_plot_draw;
  GTK_WIDGET_CLASS (klass)->button_press_event = mmm_study_plot_button_press;
  G_OBJECT_CLASS (klass)->finalize = mmm_study_plot_finalize;
  mmm_study_plot_signals[SIGNAL_VARIANT_CLICKED]
      = g_signal_new ("variant-clicked", G_TYPE_FROM_CLASS (klass), G_SIGNAL_RUN_LAST, 0, NULL,
                      NULL, NULL, G_TYPE_NONE, 1, G_TYPE_INT);
}

static void
mmm_study_plot_init (MmmStudyPlot *self)
{
  self->selected = -1;
  mmm_plot_style_init (&self->style);
  gtk_widget_add_events (GTK_WIDGET (self), GDK_BUTTON_PRESS_MASK);
  gtk_widget_set_size_request (GTK_WIDGET (self), 320, 220);
}

GtkWidget *
mmm_study_plot_new (void)
{
  return g_object_new (MMM_TYPE_STUDY_PLOT, NULL);
}
