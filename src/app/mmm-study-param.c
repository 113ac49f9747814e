#include "mmm-study-param.h"

#include <glib/gi18n.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mmm-field.h"
#include "mmm-gerror.h"
#include "mmm-grid.h"
#include "mmm-plot.h"
#include "mmm-setup-path.h"
#include "mmm-study-names.h"

/* The combo's id for a path typed by hand. */
#define MMM_STUDY_PARAM_OTHER "other"

struct _MmmStudyParam
{
  GtkGrid parent_instance;

  GtkComboBoxText *path_combo;
  GtkEntry *path_entry;
  GtkLabel *path_message;
  GtkComboBoxText *mode_combo;
  GtkStack *mode_stack;
  GtkSpinButton *min_spin;
  GtkSpinButton *step_spin;
  GtkSpinButton *max_spin;
  GtkEntry *values_entry;
  GtkLabel *count_label;

  const MmmSetup *base;
  gboolean path_ok;
  double base_value;
  gboolean syncing; /* the combo and the entry follow each other */
};

G_DEFINE_FINAL_TYPE (MmmStudyParam, mmm_study_param, GTK_TYPE_GRID)

enum
{
  SIGNAL_CHANGED,
  N_SIGNALS
};
static guint mmm_study_param_signals[N_SIGNALS];

const char *
mmm_study_param_path_label (const char *path)
{
  for (const MmmStudyParamName *p = mmm_study_param_names (); p->path != NULL; p++)
    if (g_strcmp0 (p->path, path) == 0)
      return _ (p->label);
  return path;
}

/* The values of the list entry: separated by semicolons or blanks; a comma is
 * taken as a decimal separator, as Dutch users type it. n_out < 0: invalid. */
static double *
mmm_study_param_parse_values (const char *text, int *n_out)
{
  g_auto (GStrv) tokens = g_strsplit_set (text, "; \t", -1);
  double *values = malloc ((g_strv_length (tokens) + 1) * sizeof *values);
  int n = 0;

  for (int i = 0; tokens[i] != NULL; i++)
    {
      if (tokens[i][0] == '\0')
        continue;
      g_strdelimit (tokens[i], ",", '.');
      char *end = NULL;
      double x = g_ascii_strtod (tokens[i], &end);
      if (end == tokens[i] || *end != '\0' || !isfinite (x))
        {
          free (values);
          *n_out = -1;
          return NULL;
        }
      values[n++] = x;
    }
  *n_out = n;
  return values;
}

/* The values as the study reader would make them (min + i step). */
static double *
mmm_study_param_values (MmmStudyParam *self, int *n)
{
  if (g_strcmp0 (gtk_combo_box_get_active_id (GTK_COMBO_BOX (self->mode_combo)), "values") == 0)
    return mmm_study_param_parse_values (gtk_entry_get_text (self->values_entry), n);
  double min = gtk_spin_button_get_value (self->min_spin);
  double step = gtk_spin_button_get_value (self->step_spin);
  double max = gtk_spin_button_get_value (self->max_spin);
  *n = mmm_grid_axis_count (min, step, max);
  if (*n < 1 || *n > MMM_STUDY_MAX_VARIANTS)
    {
      *n = -1;
      return NULL;
    }
  double *values = malloc ((size_t)*n * sizeof *values);
  for (int i = 0; i < *n; i++)
    values[i] = min + i * step;
  return values;
}

int
mmm_study_param_count (MmmStudyParam *self)
{
  int n = 0;

  g_return_val_if_fail (MMM_IS_STUDY_PARAM (self), 0);
  free (mmm_study_param_values (self, &n));
  return self->path_ok && n > 0 ? n : 0;
}

static void
mmm_study_param_update_count (MmmStudyParam *self)
{
  int n = 0;
  free (mmm_study_param_values (self, &n));
  g_autofree char *text = NULL;

  if (n > 0)
    text = g_strdup_printf (ngettext ("%d value", "%d values", n), n);
  else
    text = g_strdup (_ ("No values: check the range or the list"));
  gtk_label_set_text (self->count_label, text);
  mmm_field_set_widget_invalid (GTK_WIDGET (self->mode_stack),
                                n > 0 ? NULL : _ ("No values: check the range or the list"));
}

/* Checks the path against the base setup and shows its value or the error
 * with the reader's suggestion. */
static void
mmm_study_param_check_path (MmmStudyParam *self)
{
  const char *path = gtk_entry_get_text (self->path_entry);
  MmmError core_error = { 0 };
  g_autofree char *message = NULL;

  self->path_ok = FALSE;
  if (self->base == NULL)
    message = g_strdup ("");
  else if (path[0] == '\0')
    message = g_strdup (_ ("Choose a parameter or type a key path"));
  else if (mmm_setup_get_by_path (self->base, path, &self->base_value, &core_error) != MMM_OK)
    message = g_strdup (core_error.message);
  else
    {
      self->path_ok = TRUE;
      g_autofree char *unit = g_strstrip (g_strdup (mmm_setup_path_unit (path)));
      /* Four significant figures, as the KPI panel: "54.55 %", not "54.5455 %". */
      message = g_strdup_printf (_ ("Base value: %.4g %s"), self->base_value, unit);
    }
  gtk_label_set_text (self->path_message, message);
  mmm_field_set_widget_invalid (GTK_WIDGET (self->path_entry),
                                self->path_ok || self->base == NULL ? NULL : message);
}

static void
mmm_study_param_fill_combo (MmmStudyParam *self)
{
  MmmVehicleType type = self->base != NULL ? self->base->vehicle_type : MMM_VEHICLE_CAR;

  self->syncing = TRUE;
  gtk_combo_box_text_remove_all (self->path_combo);
  for (const MmmStudyParamName *p = mmm_study_param_names (); p->path != NULL; p++)
    if (mmm_study_param_name_applies (p->path, type))
      gtk_combo_box_text_append (self->path_combo, p->path, _ (p->label));
  gtk_combo_box_text_append (self->path_combo, MMM_STUDY_PARAM_OTHER, _ ("Other key path"));
  if (!gtk_combo_box_set_active_id (GTK_COMBO_BOX (self->path_combo),
                                    gtk_entry_get_text (self->path_entry)))
    gtk_combo_box_set_active_id (GTK_COMBO_BOX (self->path_combo), MMM_STUDY_PARAM_OTHER);
  self->syncing = FALSE;
}

void
mmm_study_param_set_base (MmmStudyParam *self, const MmmSetup *base)
{
  g_return_if_fail (MMM_IS_STUDY_PARAM (self));
  self->base = base;
  mmm_study_param_fill_combo (self);
  mmm_study_param_check_path (self);
  g_signal_emit (self, mmm_study_param_signals[SIGNAL_CHANGED], 0);
}

void
mmm_study_param_set_range (MmmStudyParam *self, double min, double step, double max)
{
  g_return_if_fail (MMM_IS_STUDY_PARAM (self));
  gtk_spin_button_set_value (self->min_spin, min);
  gtk_spin_button_set_value (self->step_spin, step);
  gtk_spin_button_set_value (self->max_spin, max);
  gtk_combo_box_set_active_id (GTK_COMBO_BOX (self->mode_combo), "range");
}

void
mmm_study_param_set_values (MmmStudyParam *self, const double *values, int n)
{
  g_autoptr (GString) text = g_string_new (NULL);

  g_return_if_fail (MMM_IS_STUDY_PARAM (self));
  for (int i = 0; i < n; i++)
    {
      char buf[G_ASCII_DTOSTR_BUF_SIZE];
      g_string_append_printf (text, "%s%s", i ? "; " : "",
                              g_ascii_dtostr (buf, sizeof buf, values[i]));
    }
  gtk_entry_set_text (self->values_entry, text->str);
  gtk_combo_box_set_active_id (GTK_COMBO_BOX (self->mode_combo), "values");
}

/* A range a few steps either side of the base value, on round numbers. */
static void
mmm_study_param_default_range (MmmStudyParam *self, const char *path)
{
  for (const MmmStudyParamName *p = mmm_study_param_names (); p->path != NULL; p++)
    if (g_strcmp0 (p->path, path) == 0 && !isnan (p->min))
      {
        mmm_study_param_set_range (self, p->min, p->step, p->max);
        return;
      }
  if (!self->path_ok)
    return;
  double x = self->base_value;
  double span = x != 0 ? 0.4 * fabs (x) : 2;
  double step = mmm_plot_nice_step (span, 4);
  double mid = round (x / step) * step;
  mmm_study_param_set_range (self, mid - 2 * step, step, mid + 2 * step);
}

void
mmm_study_param_set_path (MmmStudyParam *self, const char *path)
{
  g_return_if_fail (MMM_IS_STUDY_PARAM (self));
  gtk_entry_set_text (self->path_entry, path);
  mmm_study_param_default_range (self, path);
}

const char *
mmm_study_param_get_path (MmmStudyParam *self)
{
  g_return_val_if_fail (MMM_IS_STUDY_PARAM (self), NULL);
  return gtk_entry_get_text (self->path_entry);
}

gboolean
mmm_study_param_get (MmmStudyParam *self, MmmStudyParameter *param, GError **error)
{
  const char *path = gtk_entry_get_text (self->path_entry);
  int n = 0;

  g_return_val_if_fail (MMM_IS_STUDY_PARAM (self), FALSE);
  memset (param, 0, sizeof *param);
  if (!self->path_ok)
    {
      g_set_error (error, MMM_GERROR, MMM_ERROR_UNKNOWN_KEY, "%s: %s", path,
                   gtk_label_get_text (self->path_message));
      return FALSE;
    }
  double *values = mmm_study_param_values (self, &n);
  if (n < 1)
    {
      free (values);
      g_set_error (error, MMM_GERROR, MMM_ERROR_RANGE,
                   _ ("%s: no values: check the range or the list"), path);
      return FALSE;
    }
  g_strlcpy (param->path, path, sizeof param->path);
  g_autofree char *unit = g_strstrip (g_strdup (mmm_setup_path_unit (path)));
  if (unit[0] != '\0')
    g_snprintf (param->label, sizeof param->label, "%s (%s)", mmm_study_param_path_label (path),
                unit);
  else
    g_strlcpy (param->label, mmm_study_param_path_label (path), sizeof param->label);
  param->base = self->base_value;
  param->values = values;
  param->n_values = n;
  return TRUE;
}

static void
mmm_study_param_combo_changed_cb (GtkComboBox *combo, MmmStudyParam *self)
{
  const char *id = gtk_combo_box_get_active_id (combo);

  if (self->syncing || id == NULL)
    return;
  if (strcmp (id, MMM_STUDY_PARAM_OTHER) == 0)
    {
      gtk_widget_grab_focus (GTK_WIDGET (self->path_entry));
      return;
    }
  self->syncing = TRUE;
  mmm_study_param_set_path (self, id);
  self->syncing = FALSE;
}

static void
mmm_study_param_entry_changed_cb (GtkEntry *entry, MmmStudyParam *self)
{
  mmm_study_param_check_path (self);
  if (!self->syncing)
    {
      self->syncing = TRUE;
      if (!gtk_combo_box_set_active_id (GTK_COMBO_BOX (self->path_combo),
                                        gtk_entry_get_text (entry)))
        gtk_combo_box_set_active_id (GTK_COMBO_BOX (self->path_combo), MMM_STUDY_PARAM_OTHER);
      self->syncing = FALSE;
    }
  g_signal_emit (self, mmm_study_param_signals[SIGNAL_CHANGED], 0);
}

static void
mmm_study_param_mode_changed_cb (GtkComboBox *combo, MmmStudyParam *self)
{
  gtk_stack_set_visible_child_name (self->mode_stack, gtk_combo_box_get_active_id (combo));
  mmm_study_param_update_count (self);
  g_signal_emit (self, mmm_study_param_signals[SIGNAL_CHANGED], 0);
}

static void
mmm_study_param_values_changed_cb (GtkWidget *widget, MmmStudyParam *self)
{
  mmm_study_param_update_count (self);
  g_signal_emit (self, mmm_study_param_signals[SIGNAL_CHANGED], 0);
}

static void
mmm_study_param_class_init (MmmStudyParamClass *klass)
{
  GtkWidgetClass *widget_class = GTK_WIDGET_CLASS (klass);

  mmm_study_param_signals[SIGNAL_CHANGED] = g_signal_new (
      "changed", G_TYPE_FROM_CLASS (klass), G_SIGNAL_RUN_LAST, 0, NULL, NULL, NULL, G_TYPE_NONE, 0);
  gtk_widget_class_set_template_from_resource (widget_class, "/org/mmm/Mmm/ui/study-param.ui");
  gtk_widget_class_bind_template_child (widget_class, MmmStudyParam, path_combo);
  gtk_widget_class_bind_template_child (widget_class, MmmStudyParam, path_entry);
  gtk_widget_class_bind_template_child (widget_class, MmmStudyParam, path_message);
  gtk_widget_class_bind_template_child (widget_class, MmmStudyParam, mode_combo);
  gtk_widget_class_bind_template_child (widget_class, MmmStudyParam, mode_stack);
  gtk_widget_class_bind_template_child (widget_class, MmmStudyParam, min_spin);
  gtk_widget_class_bind_template_child (widget_class, MmmStudyParam, step_spin);
  gtk_widget_class_bind_template_child (widget_class, MmmStudyParam, max_spin);
  gtk_widget_class_bind_template_child (widget_class, MmmStudyParam, values_entry);
  gtk_widget_class_bind_template_child (widget_class, MmmStudyParam, count_label);
  gtk_widget_class_bind_template_callback (widget_class, mmm_study_param_combo_changed_cb);
  gtk_widget_class_bind_template_callback (widget_class, mmm_study_param_entry_changed_cb);
  gtk_widget_class_bind_template_callback (widget_class, mmm_study_param_mode_changed_cb);
  gtk_widget_class_bind_template_callback (widget_class, mmm_study_param_values_changed_cb);
}

static void
mmm_study_param_init (MmmStudyParam *self)
{
  gtk_widget_init_template (GTK_WIDGET (self));
  mmm_study_param_fill_combo (self);
  mmm_study_param_update_count (self);
}

GtkWidget *
mmm_study_param_new (void)
{
  return g_object_new (MMM_TYPE_STUDY_PARAM, NULL);
}
