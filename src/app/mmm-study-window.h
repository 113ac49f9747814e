/* The Study window: one or two parameters of the main window's setup swept
 * over ranges or lists, run in the background (progress, cancel), the KPIs
 * plotted and tabulated; a variant picked in the table or on the plot is
 * loaded into the main window as its setup, the old result as baseline. */
#pragma once

#include <gtk/gtk.h>

#include "mmm-study-job.h"
#include "mmm-study-param.h"
#include "mmm-window.h"

G_BEGIN_DECLS

#define MMM_TYPE_STUDY_WINDOW (mmm_study_window_get_type ())
G_DECLARE_FINAL_TYPE (MmmStudyWindow, mmm_study_window, MMM, STUDY_WINDOW, GtkWindow)

/* The results table's fixed columns; the KPI columns (G_TYPE_DOUBLE, NaN
 * when unavailable) follow. */
enum
{
  MMM_STUDY_COLUMN_VARIANT = 0, /* int, 0-based */
  MMM_STUDY_COLUMN_VALUE0,      /* double: the first parameter's value */
  MMM_STUDY_COLUMN_VALUE1,      /* double: the second's (NaN with one) */
  MMM_STUDY_COLUMN_STATUS,      /* string: "ok" or the variant's error */
  MMM_STUDY_N_FIXED_COLUMNS
};

/* A study window on a copy of main's current setup, transient for main. */
GtkWidget *mmm_study_window_new (MmmWindow *main);

/* Presents main's study window, made on first use. */
void mmm_study_window_present_for (MmmWindow *main);

MmmStudyParam *mmm_study_window_get_param (MmmStudyWindow *self, int index);
void mmm_study_window_set_second (MmmStudyWindow *self, gboolean enabled);

/* Shows the KPI (study short name) in the table and plot, or not. */
void mmm_study_window_set_kpi (MmmStudyWindow *self, const char *name, gboolean shown);

/* Reads a study file into the inputs (what study.open does after its file
 * chooser); FALSE when it could not be read (the status line says why). */
gboolean mmm_study_window_open (MmmStudyWindow *self, const char *path);

/* The last finished result, NULL before the first. */
MmmStudyResult *mmm_study_window_get_result (MmmStudyWindow *self);
GtkTreeView *mmm_study_window_get_results_view (MmmStudyWindow *self);

/* The table column of a KPI list key ("limit.ay_g"), -1 when not shown. */
int mmm_study_window_get_kpi_column (MmmStudyWindow *self, const char *key);

/* Selects the table row (and plot point) of variant v. */
void mmm_study_window_select_variant (MmmStudyWindow *self, int v);

G_END_DECLS
