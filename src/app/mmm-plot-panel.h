/* "Result plots": the N–Ay diagram, stability index, δ–Ay and β–Ay in a
 * notebook, with the hover read-out, view reset and export of the visible plot. */
#pragma once

#include <gtk/gtk.h>

#include "mmm-plot-area.h"

G_BEGIN_DECLS

#define MMM_TYPE_PLOT_PANEL (mmm_plot_panel_get_type ())
G_DECLARE_FINAL_TYPE (MmmPlotPanel, mmm_plot_panel, MMM, PLOT_PANEL, GtkBox)

GtkWidget *mmm_plot_panel_new (void);

void mmm_plot_panel_set_results (MmmPlotPanel *self, MmmResult *result, MmmResult *baseline);

/* The plot on the visible page. */
MmmPlotArea *mmm_plot_panel_get_current (MmmPlotPanel *self);

MmmPlotArea *mmm_plot_panel_get_area (MmmPlotPanel *self, MmmPlotKind kind);

void mmm_plot_panel_set_page (MmmPlotPanel *self, MmmPlotKind kind);

G_END_DECLS
