/* The Study window's state, shared by its two source files:
 * mmm-study-window.c (layout, run, plot, load), mmm-study-window-table.c
 * (the results table) and mmm-study-window-open.c (reading a study file). Not for
 * other classes. */
#pragma once

#include "mmm-study-plot.h"
#include "mmm-study-window.h"

struct _MmmStudyWindow
{
  GtkWindow parent_instance;

  /* Template children */
  GtkHeaderBar *header_bar;
  GtkLabel *base_label;
  GtkBox *param1_box;
  GtkCheckButton *second_check;
  GtkBox *param2_box;
  GtkFlowBox *kpi_flow;
  GtkLabel *variants_label;
  GtkComboBoxText *kpi_combo;
  GtkCheckButton *heatmap_check;
  GtkBox *plot_box;
  GtkTreeView *results_view;
  GtkLabel *status_label;
  GtkProgressBar *progress_bar;

  MmmStudyParam *params[MMM_STUDY_MAX_PARAMETERS];
  GtkToggleButton **kpi_checks; /* one per mmm_study_kpi_names entry */
  MmmStudyPlot *plot;
  GSimpleActionGroup *actions;

  MmmWindow *main;  /* weak: the window outlives us (destroy-with-parent) */
  MmmSetup base;    /* what the variants change */
  char *study_name; /* of an opened study file; NULL: the main window's setup */
  GCancellable *cancellable;
  MmmStudyResult *result;
  GPtrArray *kpi_keys;   /* KPI list keys of the table's KPI columns, in order */
  GPtrArray *kpi_titles; /* their translated short headings */
};

/* mmm-study-window.c */
void mmm_study_window_update (MmmStudyWindow *self);
void mmm_study_window_update_base_label (MmmStudyWindow *self);
void mmm_study_window_set_base (MmmStudyWindow *self, const MmmSetup *base);

/* mmm-study-window-table.c: the results table of self->result */
void mmm_study_window_show_table (MmmStudyWindow *self);

/* mmm-study-window-open.c: the study.open action */
void mmm_study_window_open_cb (GSimpleAction *action, GVariant *param, gpointer user_data);
