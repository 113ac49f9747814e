/* Reading a study file into the Study window's inputs (the study.open
 * action). The core reads and checks the file; the window takes its first
 * sweep's parameters and values, its KPIs and its base setup. There is no
 * study writer in the core yet, so the window opens studies but does not
 * save them. */
#include <glib/gi18n.h>
#include <math.h>

#include "mmm-gerror.h"
#include "mmm-grid.h"
#include "mmm-study-names.h"
#include "mmm-study-window-private.h"

/* Evenly spaced values, as min + i step exactly, show as a range. */
static gboolean
mmm_study_window_open_is_range (const double *values, int n, double *step)
{
  if (n < 2)
    return FALSE;
  *step = values[1] - values[0];
  if (!(*step > 0))
    return FALSE;
  for (int i = 0; i < n; i++)
    if (values[i] != values[0] + i * *step)
      return FALSE;
  return mmm_grid_axis_count (values[0], *step, values[n - 1]) == n;
}

static void
mmm_study_window_open_parameter (MmmStudyWindow *self, MmmStudyParam *row,
                                 const MmmStudyParameter *p)
{
  g_autofree double *values = g_new (double, p->n_values);
  double step = 0;

  /* The window has no offsets: base + offset is the value the variant gets. */
  for (int i = 0; i < p->n_values; i++)
    values[i] = p->offset ? p->base + p->values[i] : p->values[i];
  mmm_study_param_set_path (row, p->path);
  if (mmm_study_window_open_is_range (values, p->n_values, &step))
    mmm_study_param_set_range (row, values[0], step, values[p->n_values - 1]);
  else
    mmm_study_param_set_values (row, values, p->n_values);
}

static gboolean
mmm_study_window_open_file (MmmStudyWindow *self, const char *path)
{
  MmmError core_error = { 0 };
  g_autoptr (GString) notes = g_string_new (NULL);
  MmmStudy study;

  if (mmm_study_load_file (path, &study, &core_error) != MMM_OK)
    {
      g_autoptr (GError) error = NULL;
      mmm_gerror_from_core (&error, &core_error);
      gtk_label_set_text (self->status_label, error->message);
      gtk_widget_set_tooltip_text (GTK_WIDGET (self->status_label), error->message);
      return FALSE;
    }
  const MmmStudySweep *sw = &study.sweeps[0];
  g_free (self->study_name);
  self->study_name = g_strdup (study.name);
  mmm_study_window_set_base (self, &study.base);
  for (int p = 0; p < sw->n_parameters; p++)
    mmm_study_window_open_parameter (self, mmm_study_window_get_param (self, p),
                                     &sw->parameters[p]);
  mmm_study_window_set_second (self, sw->n_parameters > 1);
  if (study.n_kpis > 0)
    for (int k = 0; mmm_study_kpi_names ()[k].name != NULL; k++)
      mmm_study_window_set_kpi (self, mmm_study_kpi_names ()[k].name, FALSE);
  for (int k = 0; k < study.n_kpis; k++)
    if (mmm_study_kpi_name_find (study.kpis[k]) != NULL)
      mmm_study_window_set_kpi (self, study.kpis[k], TRUE);
    else
      g_string_append_printf (notes, _ (" KPI %s is not offered here."), study.kpis[k]);
  if (study.n_sweeps > 1)
    g_string_append_printf (notes, _ (" The study has %d sweeps: the first is shown."),
                            study.n_sweeps);
  g_autofree char *text = g_strdup_printf (_ ("Opened “%s”.%s"), study.name, notes->str);
  gtk_label_set_text (self->status_label, text);
  gtk_widget_set_tooltip_text (GTK_WIDGET (self->status_label), text);
  mmm_study_clear (&study);
  mmm_study_window_update (self);
  return TRUE;
}

static void
mmm_study_window_open_response_cb (GtkNativeDialog *dialog, int response, MmmStudyWindow *self)
{
  if (response == GTK_RESPONSE_ACCEPT)
    {
      g_autofree char *path = gtk_file_chooser_get_filename (GTK_FILE_CHOOSER (dialog));
      if (path != NULL)
        mmm_study_window_open_file (self, path);
    }
  g_object_unref (dialog);
}

void
mmm_study_window_open_cb (GSimpleAction *action, GVariant *param, gpointer user_data)
{
  MmmStudyWindow *self = MMM_STUDY_WINDOW (user_data);
  GtkFileChooserNative *dialog
      = gtk_file_chooser_native_new (_ ("Open Study"), GTK_WINDOW (self),
                                     GTK_FILE_CHOOSER_ACTION_OPEN, _ ("_Open"), _ ("_Cancel"));
  GtkFileFilter *filter = gtk_file_filter_new ();

  gtk_file_filter_set_name (filter, _ ("Study files (YAML)"));
  gtk_file_filter_add_pattern (filter, "*.yaml");
  gtk_file_filter_add_pattern (filter, "*.yml");
  gtk_file_chooser_add_filter (GTK_FILE_CHOOSER (dialog), filter);
  gtk_native_dialog_set_modal (GTK_NATIVE_DIALOG (dialog), TRUE);
  g_signal_connect (dialog, "response", G_CALLBACK (mmm_study_window_open_response_cb), self);
  gtk_native_dialog_show (GTK_NATIVE_DIALOG (dialog));
}

gboolean
mmm_study_window_open (MmmStudyWindow *self, const char *path)
{
  g_return_val_if_fail (MMM_IS_STUDY_WINDOW (self), FALSE);
  return mmm_study_window_open_file (self, path);
}
