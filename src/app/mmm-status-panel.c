#include "mmm-status-panel.h"

#include <glib/gi18n.h>

struct _MmmStatusPanel
{
  GtkBox parent_instance;

  GtkLabel *state_label;
  GtkProgressBar *progress_bar;
  GtkLabel *points_label;
  GtkLabel *elapsed_label;
  GtkLabel *failed_label;
  GtkButton *cancel_button;
};

G_DEFINE_FINAL_TYPE (MmmStatusPanel, mmm_status_panel, GTK_TYPE_BOX)

static void
mmm_status_panel_set_elapsed (MmmStatusPanel *self, double elapsed_s)
{
  /* TRANSLATORS: elapsed time of a run in seconds, e.g. "1.25 s" */
  g_autofree char *text = g_strdup_printf (_ ("%.2f s"), elapsed_s);
  gtk_label_set_text (self->elapsed_label, text);
}

static void
mmm_status_panel_set_failed (MmmStatusPanel *self, const char *text, const char *tooltip,
                             gboolean warning)
{
  GtkStyleContext *style = gtk_widget_get_style_context (GTK_WIDGET (self->failed_label));

  gtk_label_set_text (self->failed_label, text);
  gtk_widget_set_tooltip_text (GTK_WIDGET (self->failed_label), tooltip);
  if (warning)
    gtk_style_context_add_class (style, "mmm-warning");
  else
    gtk_style_context_remove_class (style, "mmm-warning");
}

void
mmm_status_panel_show_idle (MmmStatusPanel *self, const char *state)
{
  g_return_if_fail (MMM_IS_STATUS_PANEL (self));
  gtk_label_set_text (self->state_label, state);
  gtk_progress_bar_set_fraction (self->progress_bar, 0.0);
  gtk_label_set_text (self->points_label, "");
  gtk_label_set_text (self->elapsed_label, "");
  mmm_status_panel_set_failed (self, "", NULL, FALSE);
}

void
mmm_status_panel_show_progress (MmmStatusPanel *self, double fraction, int total_points,
                                double elapsed_s)
{
  g_return_if_fail (MMM_IS_STATUS_PANEL (self));
  int done = (int)(CLAMP (fraction, 0.0, 1.0) * total_points + 0.5);
  /* TRANSLATORS: grid points solved so far of the total, e.g. "412 / 825 points" */
  g_autofree char *points = g_strdup_printf (_ ("%d / %d points"), done, total_points);

  gtk_label_set_text (self->state_label, _ ("Solving…"));
  gtk_progress_bar_set_fraction (self->progress_bar, CLAMP (fraction, 0.0, 1.0));
  gtk_label_set_text (self->points_label, points);
  mmm_status_panel_set_elapsed (self, elapsed_s);
  mmm_status_panel_set_failed (self, "", NULL, FALSE);
}

void
mmm_status_panel_show_finished (MmmStatusPanel *self, int total_points, int n_failed,
                                double elapsed_s, const char *detail)
{
  g_return_if_fail (MMM_IS_STATUS_PANEL (self));
  g_autofree char *points = g_strdup_printf (_ ("%d / %d points"), total_points, total_points);

  gtk_label_set_text (self->state_label, _ ("Done"));
  gtk_progress_bar_set_fraction (self->progress_bar, 1.0);
  gtk_label_set_text (self->points_label, points);
  mmm_status_panel_set_elapsed (self, elapsed_s);
  if (n_failed == 0)
    mmm_status_panel_set_failed (self, _ ("All points converged"), NULL, FALSE);
  else
    {
      g_autofree char *text
          = g_strdup_printf (g_dngettext (GETTEXT_PACKAGE, "%d point not converged or invalid",
                                          "%d points not converged or invalid", n_failed),
                             n_failed);
      mmm_status_panel_set_failed (self, text, detail, TRUE);
    }
}

void
mmm_status_panel_show_error (MmmStatusPanel *self, const char *state, const char *message)
{
  g_return_if_fail (MMM_IS_STATUS_PANEL (self));
  gtk_label_set_text (self->state_label, state);
  gtk_progress_bar_set_fraction (self->progress_bar, 0.0);
  gtk_label_set_text (self->points_label, "");
  gtk_label_set_text (self->elapsed_label, "");
  mmm_status_panel_set_failed (self, message, message, TRUE);
}

const char *
mmm_status_panel_get_state (MmmStatusPanel *self)
{
  g_return_val_if_fail (MMM_IS_STATUS_PANEL (self), NULL);
  return gtk_label_get_text (self->state_label);
}

static void
mmm_status_panel_class_init (MmmStatusPanelClass *klass)
{
  GtkWidgetClass *widget_class = GTK_WIDGET_CLASS (klass);

  gtk_widget_class_set_template_from_resource (widget_class, "/org/mmm/Mmm/ui/status-panel.ui");
  gtk_widget_class_bind_template_child (widget_class, MmmStatusPanel, state_label);
  gtk_widget_class_bind_template_child (widget_class, MmmStatusPanel, progress_bar);
  gtk_widget_class_bind_template_child (widget_class, MmmStatusPanel, points_label);
  gtk_widget_class_bind_template_child (widget_class, MmmStatusPanel, elapsed_label);
  gtk_widget_class_bind_template_child (widget_class, MmmStatusPanel, failed_label);
  gtk_widget_class_bind_template_child (widget_class, MmmStatusPanel, cancel_button);
}

static void
mmm_status_panel_init (MmmStatusPanel *self)
{
  gtk_widget_init_template (GTK_WIDGET (self));
}

GtkWidget *
mmm_status_panel_new (void)
{
  return g_object_new (MMM_TYPE_STATUS_PANEL, NULL);
}
