#include "mmm-simulation-panel.h"

#include <glib/gi18n.h>
#include <math.h>

#include "mmm-field.h"

struct _MmmSimulationPanel
{
  GtkBox parent_instance;

  MmmDocument *document;
  gboolean loading;
  gboolean tolerance_valid;

  GtkSpinButton *speed_spin;
  GtkSpinButton *delta_min_spin;
  GtkSpinButton *delta_step_spin;
  GtkSpinButton *delta_max_spin;
  GtkSpinButton *beta_min_spin;
  GtkSpinButton *beta_step_spin;
  GtkSpinButton *beta_max_spin;
  GtkLabel *points_label;
  GtkSpinButton *relaxation_spin;
  GtkEntry *tolerance_entry;
  GtkSpinButton *max_iterations_spin;
  GtkCheckButton *tyre_limits_check;
};

G_DEFINE_FINAL_TYPE (MmmSimulationPanel, mmm_simulation_panel, GTK_TYPE_BOX)

enum
{
  PROP_0,
  PROP_DOCUMENT,
  N_PROPS
};

static GParamSpec *mmm_simulation_panel_props[N_PROPS];

#define SPIN(widget, member, type, unit, key)                                                      \
  MMM_FIELD_SPIN (MmmSimulationPanel, MmmSetup, widget, simulation.member, type, unit, key)

static const MmmFieldSpec mmm_simulation_panel_fields[] = {
  SPIN (speed_spin, speed_mps, MMM_FIELD_DOUBLE, MMM_UNIT_KMH_FROM_MPS, "simulation.speed_kph"),
  SPIN (delta_min_spin, delta_min_deg, MMM_FIELD_DOUBLE, MMM_UNIT_SI, "simulation.delta_deg.min"),
  SPIN (delta_step_spin, delta_step_deg, MMM_FIELD_DOUBLE, MMM_UNIT_SI,
        "simulation.delta_deg.step"),
  SPIN (delta_max_spin, delta_max_deg, MMM_FIELD_DOUBLE, MMM_UNIT_SI, "simulation.delta_deg.max"),
  SPIN (beta_min_spin, beta_min_deg, MMM_FIELD_DOUBLE, MMM_UNIT_SI, "simulation.beta_deg.min"),
  SPIN (beta_step_spin, beta_step_deg, MMM_FIELD_DOUBLE, MMM_UNIT_SI, "simulation.beta_deg.step"),
  SPIN (beta_max_spin, beta_max_deg, MMM_FIELD_DOUBLE, MMM_UNIT_SI, "simulation.beta_deg.max"),
  SPIN (relaxation_spin, relaxation, MMM_FIELD_DOUBLE, MMM_UNIT_SI, "simulation.relaxation"),
  SPIN (max_iterations_spin, max_iterations, MMM_FIELD_INT, MMM_UNIT_SI,
        "simulation.max_iterations"),
};

#undef SPIN

/* Grid nodes along one axis, as the solver counts them (both ends included). */
static int
mmm_simulation_panel_count_nodes (double min, double step, double max)
{
  if (step <= 0.0 || max < min)
    return 0;
  return (int)floor ((max - min) / step + 1e-9) + 1;
}

static void
mmm_simulation_panel_update_points (MmmSimulationPanel *self)
{
  const MmmSimulation *sim = &mmm_document_get_setup (self->document)->simulation;
  int n_delta = mmm_simulation_panel_count_nodes (sim->delta_min_deg, sim->delta_step_deg,
                                                  sim->delta_max_deg);
  int n_beta
      = mmm_simulation_panel_count_nodes (sim->beta_min_deg, sim->beta_step_deg, sim->beta_max_deg);
  /* TRANSLATORS: the grid size, e.g. "33 × 25 = 825 points" */
  g_autofree char *text
      = g_strdup_printf (_ ("%d × %d = %d points"), n_delta, n_beta, n_delta * n_beta);
  gtk_label_set_text (self->points_label, text);
}

void
mmm_simulation_panel_load (MmmSimulationPanel *self)
{
  const MmmSetup *setup = mmm_document_get_setup (self->document);
  char text[G_ASCII_DTOSTR_BUF_SIZE];

  g_return_if_fail (MMM_IS_SIMULATION_PANEL (self));
  self->loading = TRUE;
  mmm_field_load (self, mmm_simulation_panel_fields, G_N_ELEMENTS (mmm_simulation_panel_fields),
                  setup);
  /* %g in the user's locale, as it is read back with g_strtod. */
  g_snprintf (text, sizeof text, "%g", setup->simulation.tolerance_mps2);
  gtk_entry_set_text (self->tolerance_entry, text);
  gtk_toggle_button_set_active (GTK_TOGGLE_BUTTON (self->tyre_limits_check),
                                setup->simulation.use_tyre_limits);
  mmm_simulation_panel_update_points (self);
  self->tolerance_valid = TRUE;
  mmm_field_set_widget_invalid (GTK_WIDGET (self->tolerance_entry), NULL);
  self->loading = FALSE;
}

static void
mmm_simulation_panel_document_changed_cb (MmmDocument *document, MmmSimulationPanel *self)
{
  mmm_simulation_panel_update_points (self);
}

static void
mmm_simulation_panel_tolerance_changed_cb (GtkEntry *entry, MmmSimulationPanel *self)
{
  const char *text = gtk_entry_get_text (entry);
  char *end = NULL;
  double value;

  if (self->loading)
    return;
  /* Both the locale's and the C decimal point are accepted. */
  value = g_strtod (text, &end);
  while (end != NULL && g_ascii_isspace (*end))
    end++;
  self->tolerance_valid = end != text && end != NULL && *end == '\0' && value > 0.0 && value < 1.0;
  mmm_field_set_widget_invalid (
      GTK_WIDGET (entry),
      self->tolerance_valid ? NULL : _ ("Enter a tolerance between 0 and 1 m/s², e.g. 1e-6"));
  if (!self->tolerance_valid)
    {
      /* Still a change: the window re-validates and blocks the run. */
      mmm_document_changed (self->document);
      return;
    }
  mmm_document_edit (self->document)->simulation.tolerance_mps2 = value;
  mmm_document_changed (self->document);
}

static void
mmm_simulation_panel_tyre_limits_toggled_cb (GtkToggleButton *button, MmmSimulationPanel *self)
{
  if (self->loading)
    return;
  mmm_document_edit (self->document)->simulation.use_tyre_limits
      = gtk_toggle_button_get_active (button);
  mmm_document_changed (self->document);
}

gboolean
mmm_simulation_panel_is_valid (MmmSimulationPanel *self)
{
  g_return_val_if_fail (MMM_IS_SIMULATION_PANEL (self), FALSE);
  return self->tolerance_valid;
}

gboolean
mmm_simulation_panel_mark_invalid (MmmSimulationPanel *self, const char *key, const char *reason)
{
  g_return_val_if_fail (MMM_IS_SIMULATION_PANEL (self), FALSE);
  if (g_strcmp0 (key, "simulation.tolerance_mps2") == 0)
    {
      mmm_field_set_widget_invalid (GTK_WIDGET (self->tolerance_entry), reason);
      return TRUE;
    }
  return mmm_field_mark_invalid (self, mmm_simulation_panel_fields,
                                 G_N_ELEMENTS (mmm_simulation_panel_fields), key, reason);
}

void
mmm_simulation_panel_clear_marks (MmmSimulationPanel *self)
{
  g_return_if_fail (MMM_IS_SIMULATION_PANEL (self));
  mmm_field_clear_marks (self, mmm_simulation_panel_fields,
                         G_N_ELEMENTS (mmm_simulation_panel_fields));
  if (self->tolerance_valid)
    mmm_field_set_widget_invalid (GTK_WIDGET (self->tolerance_entry), NULL);
}

static void
mmm_simulation_panel_dispose (GObject *object)
{
  MmmSimulationPanel *self = MMM_SIMULATION_PANEL (object);

  if (self->document != NULL)
    g_signal_handlers_disconnect_by_data (self->document, self);
  G_OBJECT_CLASS (mmm_simulation_panel_parent_class)->dispose (object);
  g_clear_object (&self->document);
}

static void
mmm_simulation_panel_constructed (GObject *object)
{
  MmmSimulationPanel *self = MMM_SIMULATION_PANEL (object);

  G_OBJECT_CLASS (mmm_simulation_panel_parent_class)->constructed (object);
  g_return_if_fail (MMM_IS_DOCUMENT (self->document));
  mmm_field_connect (self, mmm_simulation_panel_fields, G_N_ELEMENTS (mmm_simulation_panel_fields),
                     self->document);
  g_signal_connect (self->document, "changed",
                    G_CALLBACK (mmm_simulation_panel_document_changed_cb), self);
  mmm_simulation_panel_load (self);
}

static void
mmm_simulation_panel_get_property (GObject *object, guint prop_id, GValue *value, GParamSpec *pspec)
{
  MmmSimulationPanel *self = MMM_SIMULATION_PANEL (object);

  switch (prop_id)
    {
    case PROP_DOCUMENT: g_value_set_object (value, self->document); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
    }
}

static void
mmm_simulation_panel_set_property (GObject *object, guint prop_id, const GValue *value,
                                   GParamSpec *pspec)
{
  MmmSimulationPanel *self = MMM_SIMULATION_PANEL (object);

  switch (prop_id)
    {
    case PROP_DOCUMENT: self->document = g_value_dup_object (value); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
    }
}

static void
mmm_simulation_panel_class_init (MmmSimulationPanelClass *klass)
{
  GObjectClass *object_class = G_OBJECT_CLASS (klass);
  GtkWidgetClass *widget_class = GTK_WIDGET_CLASS (klass);

  object_class->constructed = mmm_simulation_panel_constructed;
  object_class->dispose = mmm_simulation_panel_dispose;
  object_class->get_property = mmm_simulation_panel_get_property;
  object_class->set_property = mmm_simulation_panel_set_property;

  mmm_simulation_panel_props[PROP_DOCUMENT]
      = g_param_spec_object ("document", NULL, NULL, MMM_TYPE_DOCUMENT,
                             G_PARAM_READWRITE | G_PARAM_CONSTRUCT_ONLY | G_PARAM_STATIC_STRINGS);
  g_object_class_install_properties (object_class, N_PROPS, mmm_simulation_panel_props);

  gtk_widget_class_set_template_from_resource (widget_class, "/org/mmm/Mmm/ui/simulation-panel.ui");
  gtk_widget_class_bind_template_child (widget_class, MmmSimulationPanel, speed_spin);
  gtk_widget_class_bind_template_child (widget_class, MmmSimulationPanel, delta_min_spin);
  gtk_widget_class_bind_template_child (widget_class, MmmSimulationPanel, delta_step_spin);
  gtk_widget_class_bind_template_child (widget_class, MmmSimulationPanel, delta_max_spin);
  gtk_widget_class_bind_template_child (widget_class, MmmSimulationPanel, beta_min_spin);
  gtk_widget_class_bind_template_child (widget_class, MmmSimulationPanel, beta_step_spin);
  gtk_widget_class_bind_template_child (widget_class, MmmSimulationPanel, beta_max_spin);
  gtk_widget_class_bind_template_child (widget_class, MmmSimulationPanel, points_label);
  gtk_widget_class_bind_template_child (widget_class, MmmSimulationPanel, relaxation_spin);
  gtk_widget_class_bind_template_child (widget_class, MmmSimulationPanel, tolerance_entry);
  gtk_widget_class_bind_template_child (widget_class, MmmSimulationPanel, max_iterations_spin);
  gtk_widget_class_bind_template_child (widget_class, MmmSimulationPanel, tyre_limits_check);
  gtk_widget_class_bind_template_callback (widget_class, mmm_simulation_panel_tolerance_changed_cb);
  gtk_widget_class_bind_template_callback (widget_class,
                                           mmm_simulation_panel_tyre_limits_toggled_cb);
}

static void
mmm_simulation_panel_init (MmmSimulationPanel *self)
{
  self->loading = TRUE;
  self->tolerance_valid = TRUE;
  gtk_widget_init_template (GTK_WIDGET (self));
}

GtkWidget *
mmm_simulation_panel_new (MmmDocument *document)
{
  return g_object_new (MMM_TYPE_SIMULATION_PANEL, "document", document, NULL);
}
