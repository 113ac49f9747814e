/* One swept parameter of the Study window: a common parameter or any numeric
 * key path of the setup (checked against the base setup, the error and its
 * suggestion shown at the field), and its values as a range or a list.
 * Emits "changed" when the path or the values change. */
#pragma once

#include <gtk/gtk.h>

#include "mmm-study.h"

G_BEGIN_DECLS

#define MMM_TYPE_STUDY_PARAM (mmm_study_param_get_type ())
G_DECLARE_FINAL_TYPE (MmmStudyParam, mmm_study_param, MMM, STUDY_PARAM, GtkGrid)

GtkWidget *mmm_study_param_new (void);

/* The setup paths are checked against (borrowed: the caller keeps it alive
 * while the widget exists, or sets another). */
void mmm_study_param_set_base (MmmStudyParam *self, const MmmSetup *base);

/* Chooses path and its default range (around the base value when the path
 * has none). */
void mmm_study_param_set_path (MmmStudyParam *self, const char *path);
const char *mmm_study_param_get_path (MmmStudyParam *self);

/* Values as a range (min, step, max in file units) or as a list. */
void mmm_study_param_set_range (MmmStudyParam *self, double min, double step, double max);
void mmm_study_param_set_values (MmmStudyParam *self, const double *values, int n);

/* Number of values, 0 when the path or the values are invalid. */
int mmm_study_param_count (MmmStudyParam *self);

/* Fills *param (path, label, base value, values in malloc'ed memory as
 * mmm_study_clear frees them). FALSE with *error set when invalid. */
gboolean mmm_study_param_get (MmmStudyParam *self, MmmStudyParameter *param, GError **error);

/* The translated name of a path for labels: the common parameter's, or the
 * path itself. */
const char *mmm_study_param_path_label (const char *path);

G_END_DECLS
