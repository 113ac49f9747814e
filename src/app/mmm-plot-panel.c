#include "mmm-plot-panel.h"

#include <glib/gi18n.h>

/* The notebook's pages, in MmmPlotKind order. */
#define MMM_PLOT_PANEL_N_PAGES 4

struct _MmmPlotPanel
{
  GtkBox parent_instance;

  GtkNotebook *notebook;
  GtkBox *mmd_box;
  GtkBox *si_box;
  GtkBox *delta_box;
  GtkBox *beta_box;
  GtkLabel *readout_label;
  GtkImage *readout_hint; /* a mouse icon whose tooltip explains the read-out */

  MmmPlotArea *areas[MMM_PLOT_PANEL_N_PAGES];
};

G_DEFINE_FINAL_TYPE (MmmPlotPanel, mmm_plot_panel, GTK_TYPE_BOX)

void
mmm_plot_panel_set_results (MmmPlotPanel *self, MmmResult *result, MmmResult *baseline)
{
  g_return_if_fail (MMM_IS_PLOT_PANEL (self));
  for (int i = 0; i < MMM_PLOT_PANEL_N_PAGES; i++)
    mmm_plot_area_set_results (self->areas[i], result, baseline);
}

MmmPlotArea *
mmm_plot_panel_get_current (MmmPlotPanel *self)
{
  g_return_val_if_fail (MMM_IS_PLOT_PANEL (self), NULL);
  int page = gtk_notebook_get_current_page (self->notebook);
  return self->areas[CLAMP (page, 0, MMM_PLOT_PANEL_N_PAGES - 1)];
}

MmmPlotArea *
mmm_plot_panel_get_area (MmmPlotPanel *self, MmmPlotKind kind)
{
  g_return_val_if_fail (MMM_IS_PLOT_PANEL (self), NULL);
  g_return_val_if_fail ((int)kind < MMM_PLOT_PANEL_N_PAGES, NULL);
  return self->areas[kind];
}

void
mmm_plot_panel_set_page (MmmPlotPanel *self, MmmPlotKind kind)
{
  g_return_if_fail (MMM_IS_PLOT_PANEL (self));
  gtk_notebook_set_current_page (self->notebook, (int)kind);
}

static void
mmm_plot_panel_readout_cb (MmmPlotArea *area, GParamSpec *pspec, MmmPlotPanel *self)
{
  const char *text = mmm_plot_area_get_readout (area);

  /* Idle, the mouse icon's tooltip says what hovering does. */
  gtk_label_set_text (self->readout_label, text);
  gtk_widget_set_tooltip_text (GTK_WIDGET (self->readout_label), text[0] != '\0' ? text : NULL);
  gtk_widget_set_visible (GTK_WIDGET (self->readout_hint), text[0] == '\0');
}

static void
mmm_plot_panel_reset_clicked_cb (GtkButton *button, MmmPlotPanel *self)
{
  mmm_plot_area_reset_view (mmm_plot_panel_get_current (self));
}

static void
mmm_plot_panel_switch_page_cb (GtkNotebook *notebook, GtkWidget *page, guint page_num,
                               MmmPlotPanel *self)
{
  gtk_label_set_text (self->readout_label, "");
  gtk_widget_set_tooltip_text (GTK_WIDGET (self->readout_label), NULL);
  gtk_widget_set_visible (GTK_WIDGET (self->readout_hint), TRUE);
}

static void
mmm_plot_panel_class_init (MmmPlotPanelClass *klass)
{
  GtkWidgetClass *widget_class = GTK_WIDGET_CLASS (klass);

  gtk_widget_class_set_template_from_resource (widget_class, "/org/mmm/Mmm/ui/plot-panel.ui");
  gtk_widget_class_bind_template_child (widget_class, MmmPlotPanel, notebook);
  gtk_widget_class_bind_template_child (widget_class, MmmPlotPanel, mmd_box);
  gtk_widget_class_bind_template_child (widget_class, MmmPlotPanel, si_box);
  gtk_widget_class_bind_template_child (widget_class, MmmPlotPanel, delta_box);
  gtk_widget_class_bind_template_child (widget_class, MmmPlotPanel, beta_box);
  gtk_widget_class_bind_template_child (widget_class, MmmPlotPanel, readout_label);
  gtk_widget_class_bind_template_child (widget_class, MmmPlotPanel, readout_hint);
  gtk_widget_class_bind_template_callback (widget_class, mmm_plot_panel_reset_clicked_cb);
  gtk_widget_class_bind_template_callback (widget_class, mmm_plot_panel_switch_page_cb);
}

static void
mmm_plot_panel_init (MmmPlotPanel *self)
{
  gtk_widget_init_template (GTK_WIDGET (self));

  GtkBox *boxes[MMM_PLOT_PANEL_N_PAGES]
      = { self->mmd_box, self->si_box, self->delta_box, self->beta_box };
  static const MmmPlotKind kinds[MMM_PLOT_PANEL_N_PAGES] = {
    MMM_PLOT_KIND_MMD,
    MMM_PLOT_KIND_SI,
    MMM_PLOT_KIND_DELTA,
    MMM_PLOT_KIND_BETA,
  };
  for (int i = 0; i < MMM_PLOT_PANEL_N_PAGES; i++)
    {
      self->areas[i] = MMM_PLOT_AREA (mmm_plot_area_new (kinds[i]));
      gtk_box_pack_start (boxes[i], GTK_WIDGET (self->areas[i]), TRUE, TRUE, 0);
      gtk_widget_show (GTK_WIDGET (self->areas[i]));
      g_signal_connect (self->areas[i], "notify::readout", G_CALLBACK (mmm_plot_panel_readout_cb),
                        self);
    }
}

GtkWidget *
mmm_plot_panel_new (void)
{
  return g_object_new (MMM_TYPE_PLOT_PANEL, NULL);
}
