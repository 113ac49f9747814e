/* The Study window's plot: one KPI against the first parameter, a line per
 * value of the second (and per turn direction on a sidecar), or a heat map
 * over both parameters. A thin GtkDrawingArea over the src/plot renderers;
 * a click near a point emits "variant-clicked" with the variant's number. */
#pragma once

#include <gtk/gtk.h>

#include "mmm-study-job.h"

G_BEGIN_DECLS

#define MMM_TYPE_STUDY_PLOT (mmm_study_plot_get_type ())
G_DECLARE_FINAL_TYPE (MmmStudyPlot, mmm_study_plot, MMM, STUDY_PLOT, GtkDrawingArea)

GtkWidget *mmm_study_plot_new (void);

/* Shows kpi (a study KPI name, "grip_g") of result (NULL: an empty plot). */
void mmm_study_plot_set_result (MmmStudyPlot *self, MmmStudyResult *result, const char *kpi);

/* A heat map instead of lines (two-parameter studies only). */
void mmm_study_plot_set_heatmap (MmmStudyPlot *self, gboolean heatmap);

/* The variant marked on the plot, -1 for none. */
void mmm_study_plot_set_selected (MmmStudyPlot *self, int variant);

G_END_DECLS
