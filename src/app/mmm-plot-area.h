/* One plot of the results: a thin GtkDrawingArea over the src/plot renderers.
 * Scroll zooms about the pointer, drag pans, double-click resets; hovering
 * reports the nearest point through the "readout" property. */
#pragma once

#include <gtk/gtk.h>

#include "mmm-plot.h"
#include "mmm-result.h"

G_BEGIN_DECLS

#define MMM_TYPE_PLOT_AREA (mmm_plot_area_get_type ())
G_DECLARE_FINAL_TYPE (MmmPlotArea, mmm_plot_area, MMM, PLOT_AREA, GtkDrawingArea)

GtkWidget *mmm_plot_area_new (MmmPlotKind kind);

MmmPlotKind mmm_plot_area_get_kind (MmmPlotArea *self);

/* Shows result (may be NULL: empty plot) with baseline overlaid (may be NULL). */
void mmm_plot_area_set_results (MmmPlotArea *self, MmmResult *result, MmmResult *baseline);

/* Back to the autoscaled view. */
void mmm_plot_area_reset_view (MmmPlotArea *self);

/* Text describing the point under the pointer ("" when none). */
const char *mmm_plot_area_get_readout (MmmPlotArea *self);

/* Writes the visible plot (current zoom) to path at the widget's size. */
gboolean mmm_plot_area_export (MmmPlotArea *self, const char *path, MmmPlotFormat format,
                               GError **error);

G_END_DECLS
