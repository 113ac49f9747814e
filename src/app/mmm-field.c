#include "mmm-field.h"

/* What a spin button's handler needs; freed with the handler. */
typedef struct
{
  const MmmFieldSpec *spec;
  MmmDocument *document; /* not owned: the panel owns it and outlives its children */
} MmmFieldClosure;

/* Tooltips set by marks are remembered so clearing restores the original help. */
#define MMM_FIELD_SAVED_TOOLTIP "mmm-field-saved-tooltip"

static GtkSpinButton *
mmm_field_spin (gpointer panel, const MmmFieldSpec *spec)
{
  return G_STRUCT_MEMBER (GtkSpinButton *, panel, spec->widget_offset);
}

static void
mmm_field_value_changed_cb (GtkSpinButton *spin, MmmFieldClosure *closure)
{
  MmmSetup *setup = mmm_document_edit (closure->document);
  const MmmFieldSpec *spec = closure->spec;
  double shown = gtk_spin_button_get_value (spin);

  if (spec->type == MMM_FIELD_INT)
    {
      int *target = &G_STRUCT_MEMBER (int, setup, spec->setup_offset);
      int value = (int)shown;
      if (*target == value)
        return;
      *target = value;
    }
  else
    {
      double *target = &G_STRUCT_MEMBER (double, setup, spec->setup_offset);
      double value = mmm_unit_from_display (spec->unit, shown);
      /* Loading a value and reading it back through the spin's digits must not
       * count as an edit. */
      if (mmm_unit_to_display (spec->unit, *target) == shown)
        return;
      *target = value;
    }
  mmm_document_changed (closure->document);
}

static void
mmm_field_closure_free (gpointer data, GClosure *closure)
{
  g_free (data);
}

void
mmm_field_connect (gpointer panel, const MmmFieldSpec *specs, guint n_specs, MmmDocument *document)
{
  for (guint i = 0; i < n_specs; i++)
    {
      MmmFieldClosure *closure = g_new0 (MmmFieldClosure, 1);
      closure->spec = &specs[i];
      closure->document = document;
      g_signal_connect_data (mmm_field_spin (panel, &specs[i]), "value-changed",
                             G_CALLBACK (mmm_field_value_changed_cb), closure,
                             mmm_field_closure_free, 0);
    }
}

void
mmm_field_load (gpointer panel, const MmmFieldSpec *specs, guint n_specs, const MmmSetup *setup)
{
  for (guint i = 0; i < n_specs; i++)
    {
      const MmmFieldSpec *spec = &specs[i];
      GtkSpinButton *spin = mmm_field_spin (panel, spec);
      double shown;

      if (spec->type == MMM_FIELD_INT)
        shown = G_STRUCT_MEMBER (int, setup, spec->setup_offset);
      else
        shown
            = mmm_unit_to_display (spec->unit, G_STRUCT_MEMBER (double, setup, spec->setup_offset));
      g_signal_handlers_block_matched (spin, G_SIGNAL_MATCH_FUNC, 0, 0, NULL,
                                       mmm_field_value_changed_cb, NULL);
      gtk_spin_button_set_value (spin, shown);
      g_signal_handlers_unblock_matched (spin, G_SIGNAL_MATCH_FUNC, 0, 0, NULL,
                                         mmm_field_value_changed_cb, NULL);
    }
}

void
mmm_field_set_widget_invalid (GtkWidget *widget, const char *reason)
{
  GtkStyleContext *style = gtk_widget_get_style_context (widget);

  if (reason != NULL)
    {
      if (!gtk_style_context_has_class (style, "error"))
        {
          g_object_set_data_full (G_OBJECT (widget), MMM_FIELD_SAVED_TOOLTIP,
                                  gtk_widget_get_tooltip_text (widget), g_free);
          gtk_style_context_add_class (style, "error");
        }
      gtk_widget_set_tooltip_text (widget, reason);
    }
  else if (gtk_style_context_has_class (style, "error"))
    {
      gtk_style_context_remove_class (style, "error");
      gtk_widget_set_tooltip_text (widget,
                                   g_object_get_data (G_OBJECT (widget), MMM_FIELD_SAVED_TOOLTIP));
      g_object_set_data (G_OBJECT (widget), MMM_FIELD_SAVED_TOOLTIP, NULL);
    }
}

gboolean
mmm_field_mark_invalid (gpointer panel, const MmmFieldSpec *specs, guint n_specs, const char *key,
                        const char *reason)
{
  for (guint i = 0; i < n_specs; i++)
    if (g_strcmp0 (specs[i].key, key) == 0)
      {
        mmm_field_set_widget_invalid (GTK_WIDGET (mmm_field_spin (panel, &specs[i])), reason);
        return TRUE;
      }
  return FALSE;
}

GtkSpinButton *
mmm_field_lookup (gpointer panel, const MmmFieldSpec *specs, guint n_specs, const char *key)
{
  for (guint i = 0; i < n_specs; i++)
    if (g_strcmp0 (specs[i].key, key) == 0)
      return mmm_field_spin (panel, &specs[i]);
  return NULL;
}

void
mmm_field_clear_marks (gpointer panel, const MmmFieldSpec *specs, guint n_specs)
{
  for (guint i = 0; i < n_specs; i++)
    mmm_field_set_widget_invalid (GTK_WIDGET (mmm_field_spin (panel, &specs[i])), NULL);
}
