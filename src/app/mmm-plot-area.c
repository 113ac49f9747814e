#include "mmm-plot-area.h"

#include <glib/gi18n.h>
#include <math.h>

#include "mmm-gerror.h"
#include "mmm-plot-strings.h"

/* Zoom factor of one scroll step. */
#define MMM_PLOT_AREA_ZOOM_STEP 1.2

struct _MmmPlotArea
{
  GtkDrawingArea parent_instance;

  MmmPlotKind kind;
  MmmResult *result;
  MmmResult *baseline;
  MmmPlotRun runs[2];
  MmmPlotDiagram diagram;
  MmmPlotStyle style;
  MmmPlotView view;
  gboolean have_view;
  MmmPlotCursor cursor;

  /* The frame and data layers of the diagram, drawn once per data, size and
   * view (STYLE.md: the many iso-lines are the expensive part). */
  cairo_surface_t *cache;
  gboolean cache_valid;

  gboolean dragging;
  double drag_x, drag_y;
  char *readout;
  char *title; /* translated; the renderers' own titles are English */
};

G_DEFINE_FINAL_TYPE (MmmPlotArea, mmm_plot_area, GTK_TYPE_DRAWING_AREA)

enum
{
  PROP_0,
  PROP_KIND,
  PROP_READOUT,
  N_PROPS
};

static GParamSpec *mmm_plot_area_props[N_PROPS];

static void
mmm_plot_area_invalidate (MmmPlotArea *self)
{
  self->cache_valid = FALSE;
  gtk_widget_queue_draw (GTK_WIDGET (self));
}

static void
mmm_plot_area_set_readout (MmmPlotArea *self, const char *text)
{
  if (g_strcmp0 (self->readout, text) == 0)
    return;
  g_free (self->readout);
  self->readout = g_strdup (text);
  g_object_notify_by_pspec (G_OBJECT (self), mmm_plot_area_props[PROP_READOUT]);
}

static void
mmm_plot_area_autoscale (MmmPlotArea *self, MmmPlotView *view)
{
  mmm_plot_view_init (view);
  if (self->kind == MMM_PLOT_KIND_MMD)
    mmm_plot_mmd_autoscale (&self->diagram, view);
  else
    mmm_plot_steady_autoscale (self->kind, &self->diagram, view);
}

static gboolean
mmm_plot_area_view_is_home (const MmmPlotView *view)
{
  return view->x_min == view->home_x_min && view->x_max == view->home_x_max
         && view->y_min == view->home_y_min && view->y_max == view->home_y_max;
}

void
mmm_plot_area_set_results (MmmPlotArea *self, MmmResult *result, MmmResult *baseline)
{
  g_return_if_fail (MMM_IS_PLOT_AREA (self));

  g_set_object (&self->result, result);
  g_set_object (&self->baseline, baseline);
  self->diagram = (MmmPlotDiagram){ 0 };
  self->diagram.runs = self->runs;
  /* runs[0] is the baseline, drawn first so the variant lies on top. */
  if (baseline != NULL)
    {
      self->runs[self->diagram.n_runs] = *mmm_result_get_plot_run (baseline);
      self->runs[self->diagram.n_runs].name = _ ("Baseline");
      self->diagram.n_runs++;
    }
  if (result != NULL)
    {
      self->runs[self->diagram.n_runs] = *mmm_result_get_plot_run (result);
      self->runs[self->diagram.n_runs].name = baseline != NULL ? _ ("Variant") : NULL;
      self->diagram.n_runs++;
    }
  g_clear_pointer (&self->title, g_free);
  if (self->diagram.n_runs > 0)
    {
      const char *name = self->runs[self->diagram.n_runs - 1].setup_name;
      name = name != NULL ? name : "";
      /* TRANSLATORS: plot titles, %s is the setup's name */
      switch (self->kind)
        {
        case MMM_PLOT_KIND_MMD:
          self->title = g_strdup_printf (_ ("Yaw moment diagram — %s"), name);
          break;
        case MMM_PLOT_KIND_SI:
          self->title = g_strdup_printf (_ ("Stability index vs steady-state Ay — %s"), name);
          break;
        case MMM_PLOT_KIND_DELTA:
          self->title = g_strdup_printf (_ ("Steer vs steady-state Ay — %s"), name);
          break;
        case MMM_PLOT_KIND_BETA:
        case MMM_PLOT_KIND_CURVES:
        case MMM_PLOT_KIND_COUNT:
        default:
          self->title = g_strdup_printf (_ ("Body slip vs steady-state Ay — %s"), name);
          break;
        }
      self->diagram.title = self->title;
    }

  /* Keep the user's zoom across live re-runs; follow the data when not zoomed. */
  MmmPlotView home;
  mmm_plot_area_autoscale (self, &home);
  if (!self->have_view || mmm_plot_area_view_is_home (&self->view))
    self->view = home;
  else
    {
      MmmPlotView keep = self->view;
      self->view = home;
      mmm_plot_view_set_window (&self->view, keep.x_min, keep.x_max, keep.y_min, keep.y_max);
    }
  self->have_view = TRUE;
  mmm_plot_area_invalidate (self);
}

void
mmm_plot_area_reset_view (MmmPlotArea *self)
{
  g_return_if_fail (MMM_IS_PLOT_AREA (self));
  mmm_plot_view_reset (&self->view);
  mmm_plot_area_invalidate (self);
}

static MmmPlotView
mmm_plot_area_laid_out_view (MmmPlotArea *self, int width, int height)
{
  return mmm_plot_layout_view (self->kind, &self->diagram, &self->style, &self->view, width,
                               height);
}

static void
mmm_plot_area_draw_layers (MmmPlotArea *self, cairo_t *cr, int width, int height)
{
  if (self->kind == MMM_PLOT_KIND_MMD)
    {
      mmm_plot_draw_mmd_frame (&self->diagram, &self->view, &self->style, cr, width, height);
      mmm_plot_draw_mmd_data (&self->diagram, &self->view, &self->style, cr, width, height);
    }
  else
    mmm_plot_draw_steady (self->kind, &self->diagram, &self->view, &self->style, cr, width, height);
}

static gboolean
mmm_plot_area_draw (GtkWidget *widget, cairo_t *cr)
{
  MmmPlotArea *self = MMM_PLOT_AREA (widget);
  int width = gtk_widget_get_allocated_width (widget);
  int height = gtk_widget_get_allocated_height (widget);
  int scale = gtk_widget_get_scale_factor (widget);

  if (self->cache != NULL
      && (cairo_image_surface_get_width (self->cache) != width * scale
          || cairo_image_surface_get_height (self->cache) != height * scale))
    g_clear_pointer (&self->cache, cairo_surface_destroy);
  if (self->cache == NULL)
    {
      self->cache = cairo_image_surface_create (CAIRO_FORMAT_RGB24, width * scale, height * scale);
      cairo_surface_set_device_scale (self->cache, scale, scale);
      self->cache_valid = FALSE;
    }
  if (!self->cache_valid)
    {
      cairo_t *cache_cr = cairo_create (self->cache);
      mmm_plot_area_draw_layers (self, cache_cr, width, height);
      cairo_destroy (cache_cr);
      self->cache_valid = TRUE;
    }
  cairo_set_source_surface (cr, self->cache, 0, 0);
  cairo_paint (cr);

  if (self->kind == MMM_PLOT_KIND_MMD)
    mmm_plot_draw_mmd_overlay (&self->diagram, &self->view, &self->style, &self->cursor, cr, width,
                               height);
  else
    mmm_plot_draw_crosshair (self->kind, &self->diagram, &self->view, &self->style, &self->cursor,
                             cr, width, height);
  return GDK_EVENT_STOP;
}

static gboolean
mmm_plot_area_scroll_event (GtkWidget *widget, GdkEventScroll *event)
{
  MmmPlotArea *self = MMM_PLOT_AREA (widget);
  MmmPlotView laid = mmm_plot_area_laid_out_view (self, gtk_widget_get_allocated_width (widget),
                                                  gtk_widget_get_allocated_height (widget));
  double factor;

  switch (event->direction)
    {
    case GDK_SCROLL_UP: factor = MMM_PLOT_AREA_ZOOM_STEP; break;
    case GDK_SCROLL_DOWN: factor = 1.0 / MMM_PLOT_AREA_ZOOM_STEP; break;
    case GDK_SCROLL_SMOOTH: factor = pow (MMM_PLOT_AREA_ZOOM_STEP, -event->delta_y); break;
    case GDK_SCROLL_LEFT:
    case GDK_SCROLL_RIGHT:
    default: return GDK_EVENT_PROPAGATE;
    }
  /* The view keeps its own area; zoom in the laid-out copy and take its window. */
  mmm_plot_view_zoom (&laid, event->x, event->y, factor, factor);
  mmm_plot_view_set_window (&self->view, laid.x_min, laid.x_max, laid.y_min, laid.y_max);
  mmm_plot_area_invalidate (self);
  return GDK_EVENT_STOP;
}

static gboolean
mmm_plot_area_button_press_event (GtkWidget *widget, GdkEventButton *event)
{
  MmmPlotArea *self = MMM_PLOT_AREA (widget);

  if (event->button != GDK_BUTTON_PRIMARY)
    return GDK_EVENT_PROPAGATE;
  if (event->type == GDK_2BUTTON_PRESS)
    {
      self->dragging = FALSE;
      mmm_plot_area_reset_view (self);
      return GDK_EVENT_STOP;
    }
  self->dragging = TRUE;
  self->drag_x = event->x;
  self->drag_y = event->y;
  return GDK_EVENT_STOP;
}

static gboolean
mmm_plot_area_button_release_event (GtkWidget *widget, GdkEventButton *event)
{
  MMM_PLOT_AREA (widget)->dragging = FALSE;
  return GDK_EVENT_PROPAGATE;
}

static void
mmm_plot_area_update_readout (MmmPlotArea *self, const MmmPlotView *laid, double px, double py)
{
  double x, y;

  if (self->result == NULL || !mmm_plot_view_contains (laid, px, py))
    {
      mmm_plot_area_set_readout (self, "");
      return;
    }
  mmm_plot_view_to_data (laid, px, py, &x, &y);
  if (self->kind == MMM_PLOT_KIND_MMD)
    {
      /* Nearest in pixels, so both axes count alike whatever their units. */
      double sx = laid->area.width / (laid->x_max - laid->x_min);
      double sy = laid->area.height / (laid->y_max - laid->y_min);
      const MmmPoint *p = mmm_result_find_nearest (self->result, x, y, sx, sy);
      if (p == NULL)
        {
          mmm_plot_area_set_readout (self, "");
          return;
        }
      g_autofree char *text = g_strdup_printf (
          _ ("δ %.2f°   β %.2f°   Ay %.3f g   N %.1f N·m   %s"), p->delta_deg, p->beta_deg, p->ay_g,
          p->n_nm, p->converged ? _ ("converged") : _ ("not converged"));
      mmm_plot_area_set_readout (self, text);
      return;
    }
  const MmmSteadyStateLine *line = mmm_result_get_steady_state (self->result);
  const MmmSteadyStatePoint *best = NULL;
  double best_d = INFINITY;
  for (int i = 0; line != NULL && i < line->n_points; i++)
    {
      double d = fabs (line->points[i].ay_g - x);
      if (d < best_d)
        {
          best_d = d;
          best = &line->points[i];
        }
    }
  if (best == NULL)
    {
      mmm_plot_area_set_readout (self, "");
      return;
    }
  g_autofree char *si
      = best->si_available ? g_strdup_printf ("%.4f", best->stability_index_per_g) : g_strdup ("—");
  g_autofree char *text = g_strdup_printf (
      _ ("δ %.2f°   β %.2f°   Ay %.3f g   SI %s   %s"), best->delta_deg, best->beta_deg, best->ay_g,
      si, best->point.converged ? _ ("converged") : _ ("not converged"));
  mmm_plot_area_set_readout (self, text);
}

static gboolean
mmm_plot_area_motion_notify_event (GtkWidget *widget, GdkEventMotion *event)
{
  MmmPlotArea *self = MMM_PLOT_AREA (widget);
  MmmPlotView laid = mmm_plot_area_laid_out_view (self, gtk_widget_get_allocated_width (widget),
                                                  gtk_widget_get_allocated_height (widget));

  if (self->dragging)
    {
      mmm_plot_view_pan (&laid, event->x - self->drag_x, event->y - self->drag_y);
      mmm_plot_view_set_window (&self->view, laid.x_min, laid.x_max, laid.y_min, laid.y_max);
      self->drag_x = event->x;
      self->drag_y = event->y;
      self->cache_valid = FALSE;
    }
  self->cursor.active = TRUE;
  self->cursor.x_px = event->x;
  self->cursor.y_px = event->y;
  mmm_plot_area_update_readout (self, &laid, event->x, event->y);
  gtk_widget_queue_draw (widget);
  return GDK_EVENT_STOP;
}

static gboolean
mmm_plot_area_leave_notify_event (GtkWidget *widget, GdkEventCrossing *event)
{
  MmmPlotArea *self = MMM_PLOT_AREA (widget);

  self->cursor.active = FALSE;
  mmm_plot_area_set_readout (self, "");
  gtk_widget_queue_draw (widget);
  return GDK_EVENT_PROPAGATE;
}

MmmPlotKind
mmm_plot_area_get_kind (MmmPlotArea *self)
{
  g_return_val_if_fail (MMM_IS_PLOT_AREA (self), MMM_PLOT_KIND_MMD);
  return self->kind;
}

const char *
mmm_plot_area_get_readout (MmmPlotArea *self)
{
  g_return_val_if_fail (MMM_IS_PLOT_AREA (self), "");
  return self->readout != NULL ? self->readout : "";
}

gboolean
mmm_plot_area_export (MmmPlotArea *self, const char *path, MmmPlotFormat format, GError **error)
{
  g_return_val_if_fail (MMM_IS_PLOT_AREA (self), FALSE);

  MmmPlotSource source = {
    .kind = self->kind,
    .diagram = &self->diagram,
    .view = &self->view,
    .style = &self->style,
  };
  MmmError core_error = { 0 };
  int width = MAX (gtk_widget_get_allocated_width (GTK_WIDGET (self)), 320);
  int height = MAX (gtk_widget_get_allocated_height (GTK_WIDGET (self)), 240);
  if (mmm_plot_export (&source, format, path, width, height, &core_error) != MMM_OK)
    {
      mmm_gerror_from_core (error, &core_error);
      return FALSE;
    }
  return TRUE;
}

static void
mmm_plot_area_get_property (GObject *object, guint prop_id, GValue *value, GParamSpec *pspec)
{
  MmmPlotArea *self = MMM_PLOT_AREA (object);

  switch (prop_id)
    {
    case PROP_KIND: g_value_set_int (value, (int)self->kind); break;
    case PROP_READOUT: g_value_set_string (value, mmm_plot_area_get_readout (self)); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
    }
}

static void
mmm_plot_area_set_property (GObject *object, guint prop_id, const GValue *value, GParamSpec *pspec)
{
  MmmPlotArea *self = MMM_PLOT_AREA (object);

  switch (prop_id)
    {
    case PROP_KIND: self->kind = (MmmPlotKind)g_value_get_int (value); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
    }
}

static void
mmm_plot_area_constructed (GObject *object)
{
  G_OBJECT_CLASS (mmm_plot_area_parent_class)->constructed (object);
  mmm_plot_area_set_results (MMM_PLOT_AREA (object), NULL, NULL);
}

static void
mmm_plot_area_finalize (GObject *object)
{
  MmmPlotArea *self = MMM_PLOT_AREA (object);

  g_clear_object (&self->result);
  g_clear_object (&self->baseline);
  g_clear_pointer (&self->cache, cairo_surface_destroy);
  g_free (self->readout);
  g_free (self->title);
  G_OBJECT_CLASS (mmm_plot_area_parent_class)->finalize (object);
}

static void
mmm_plot_area_class_init (MmmPlotAreaClass *klass)
{
  GObjectClass *object_class = G_OBJECT_CLASS (klass);
  GtkWidgetClass *widget_class = GTK_WIDGET_CLASS (klass);

  object_class->finalize = mmm_plot_area_finalize;
  object_class->constructed = mmm_plot_area_constructed;
  object_class->get_property = mmm_plot_area_get_property;
  object_class->set_property = mmm_plot_area_set_property;
  widget_class->draw = mmm_plot_area_draw;
  widget_class->scroll_event = mmm_plot_area_scroll_event;
  widget_class->button_press_event = mmm_plot_area_button_press_event;
  widget_class->button_release_event = mmm_plot_area_button_release_event;
  widget_class->motion_notify_event = mmm_plot_area_motion_notify_event;
  widget_class->leave_notify_event = mmm_plot_area_leave_notify_event;

  /* An MmmPlotKind (the plot library is GLib-free: no registered enum). */
  mmm_plot_area_props[PROP_KIND]
      = g_param_spec_int ("kind", NULL, NULL, 0, MMM_PLOT_KIND_COUNT - 1, MMM_PLOT_KIND_MMD,
                          G_PARAM_READWRITE | G_PARAM_CONSTRUCT_ONLY | G_PARAM_STATIC_STRINGS);
  mmm_plot_area_props[PROP_READOUT]
      = g_param_spec_string ("readout", NULL, NULL, "",
                             G_PARAM_READABLE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  g_object_class_install_properties (object_class, N_PROPS, mmm_plot_area_props);
}

static void
mmm_plot_area_init (MmmPlotArea *self)
{
  mmm_plot_style_init (&self->style);
  mmm_plot_strings_translate (&self->style.strings);
  mmm_plot_view_init (&self->view);
  gtk_widget_add_events (GTK_WIDGET (self), GDK_SCROLL_MASK | GDK_SMOOTH_SCROLL_MASK
                                                | GDK_BUTTON_PRESS_MASK | GDK_BUTTON_RELEASE_MASK
                                                | GDK_POINTER_MOTION_MASK | GDK_LEAVE_NOTIFY_MASK);
  gtk_widget_set_hexpand (GTK_WIDGET (self), TRUE);
  gtk_widget_set_vexpand (GTK_WIDGET (self), TRUE);
  gtk_widget_set_size_request (GTK_WIDGET (self), 320, 240);
}

GtkWidget *
mmm_plot_area_new (MmmPlotKind kind)
{
  return g_object_new (MMM_TYPE_PLOT_AREA, "kind", (int)kind, NULL);
}
