#include "mmm-sidecar-panel.h"

#include <glib/gi18n.h>
#include <stdlib.h>
#include <string.h>

#include "mmm-field.h"

#define MMM_SIDECAR_PANEL_N_WHEELS 3

struct _MmmSidecarPanel
{
  GtkBox parent_instance;

  MmmDocument *document;
  gboolean loading;

  GtkSpinButton *front_x_spin;
  GtkSpinButton *front_y_spin;
  GtkSpinButton *front_toe_spin;
  GtkSpinButton *front_camber_spin;
  GtkSpinButton *front_roll_camber_c1_spin;
  GtkSpinButton *front_roll_camber_c2_spin;
  GtkSpinButton *rear_x_spin;
  GtkSpinButton *rear_y_spin;
  GtkSpinButton *rear_toe_spin;
  GtkSpinButton *rear_camber_spin;
  GtkSpinButton *rear_roll_camber_c1_spin;
  GtkSpinButton *rear_roll_camber_c2_spin;
  GtkSpinButton *side_x_spin;
  GtkSpinButton *side_y_spin;
  GtkSpinButton *side_toe_spin;
  GtkSpinButton *side_camber_spin;
  GtkSpinButton *side_roll_camber_c1_spin;
  GtkSpinButton *side_roll_camber_c2_spin;
  GtkSpinButton *vehicle_mass_spin;
  GtkSpinButton *vehicle_cg_x_spin;
  GtkSpinButton *vehicle_cg_y_spin;
  GtkSpinButton *vehicle_cg_height_spin;
  GtkSpinButton *yaw_inertia_spin;
  GtkSpinButton *corner_front_spin;
  GtkSpinButton *corner_rear_spin;
  GtkSpinButton *corner_side_spin;
  GtkSpinButton *driver_mass_spin;
  GtkSpinButton *driver_x_spin;
  GtkSpinButton *driver_y_spin;
  GtkSpinButton *passenger_mass_spin;
  GtkSpinButton *passenger_x_spin;
  GtkSpinButton *passenger_rest_y_spin;
  GtkSpinButton *passenger_rest_z_spin;
  GtkSpinButton *passenger_left_y_spin;
  GtkSpinButton *passenger_left_z_spin;
  GtkSpinButton *passenger_right_y_spin;
  GtkSpinButton *passenger_right_z_spin;
  GtkSpinButton *passenger_shift_spin;
  GtkSpinButton *handlebar_ratio_spin;
  GtkSpinButton *roll_gradient_spin;
  GtkSpinButton *air_density_spin;
  GtkSpinButton *cla_spin;
  GtkSpinButton *cda_spin;
  GtkSpinButton *cp_x_spin;
  GtkSpinButton *cp_y_spin;
  GtkComboBoxText *mass_input_combo;
  GtkWidget *cg_grid;
  GtkWidget *corner_grid;
  GtkWidget *driver_grid;
  GtkCheckButton *crew_on_board_check;
  GtkCheckButton *passenger_fixed_check;
  GtkCheckButton *rear_driven_check;
  GtkBox *tyre_front_box;
  GtkBox *tyre_rear_box;
  GtkBox *tyre_side_box;
  GtkTextBuffer *notes_buffer;

  MmmTyreEditor *tyre_editors[MMM_SIDECAR_PANEL_N_WHEELS]; /* front, rear, side */
};

G_DEFINE_FINAL_TYPE (MmmSidecarPanel, mmm_sidecar_panel, GTK_TYPE_BOX)

enum
{
  PROP_0,
  PROP_DOCUMENT,
  N_PROPS
};

static GParamSpec *mmm_sidecar_panel_props[N_PROPS];

#define SPIN(widget, member, unit, key)                                                            \
  MMM_FIELD_SPIN (MmmSidecarPanel, MmmSetup, widget, sidecar.member, MMM_FIELD_DOUBLE, unit, key)

/* The keys are the setup file's dotted paths (docs/setup-format.md, the
 * sidecar section), as mmm_setup_validate names them, so its error lands on
 * the right input. Lengths show in mm like the car panel's. */
static const MmmFieldSpec mmm_sidecar_panel_fields[] = {
  SPIN (front_x_spin, front.x_m, MMM_UNIT_MM_FROM_M, "vehicle.wheels.front.x_m"),
  SPIN (front_y_spin, front.y_m, MMM_UNIT_MM_FROM_M, "vehicle.wheels.front.y_m"),
  SPIN (front_toe_spin, front.static_toe_rad, MMM_UNIT_DEG_FROM_RAD,
        "vehicle.wheels.front.static_toe_deg"),
  SPIN (front_camber_spin, front.static_camber_rad, MMM_UNIT_DEG_FROM_RAD,
        "vehicle.wheels.front.static_camber_deg"),
  SPIN (front_roll_camber_c1_spin, front.roll_camber_c1, MMM_UNIT_SI,
        "vehicle.wheels.front.roll_camber_c1"),
  SPIN (front_roll_camber_c2_spin, front.roll_camber_c2, MMM_UNIT_SI,
        "vehicle.wheels.front.roll_camber_c2_per_deg"),
  SPIN (rear_x_spin, rear.x_m, MMM_UNIT_MM_FROM_M, "vehicle.wheels.rear.x_m"),
  SPIN (rear_y_spin, rear.y_m, MMM_UNIT_MM_FROM_M, "vehicle.wheels.rear.y_m"),
  SPIN (rear_toe_spin, rear.static_toe_rad, MMM_UNIT_DEG_FROM_RAD,
        "vehicle.wheels.rear.static_toe_deg"),
  SPIN (rear_camber_spin, rear.static_camber_rad, MMM_UNIT_DEG_FROM_RAD,
        "vehicle.wheels.rear.static_camber_deg"),
  SPIN (rear_roll_camber_c1_spin, rear.roll_camber_c1, MMM_UNIT_SI,
        "vehicle.wheels.rear.roll_camber_c1"),
  SPIN (rear_roll_camber_c2_spin, rear.roll_camber_c2, MMM_UNIT_SI,
        "vehicle.wheels.rear.roll_camber_c2_per_deg"),
  SPIN (side_x_spin, side.x_m, MMM_UNIT_MM_FROM_M, "vehicle.wheels.side.x_m"),
  SPIN (side_y_spin, side.y_m, MMM_UNIT_MM_FROM_M, "vehicle.wheels.side.y_m"),
  SPIN (side_toe_spin, side.static_toe_rad, MMM_UNIT_DEG_FROM_RAD,
        "vehicle.wheels.side.static_toe_deg"),
  SPIN (side_camber_spin, side.static_camber_rad, MMM_UNIT_DEG_FROM_RAD,
        "vehicle.wheels.side.static_camber_deg"),
  SPIN (side_roll_camber_c1_spin, side.roll_camber_c1, MMM_UNIT_SI,
        "vehicle.wheels.side.roll_camber_c1"),
  SPIN (side_roll_camber_c2_spin, side.roll_camber_c2, MMM_UNIT_SI,
        "vehicle.wheels.side.roll_camber_c2_per_deg"),
  SPIN (vehicle_mass_spin, vehicle_mass_kg, MMM_UNIT_SI, "vehicle.masses.vehicle_mass_kg"),
  SPIN (vehicle_cg_x_spin, vehicle_cg_x_m, MMM_UNIT_MM_FROM_M, "vehicle.masses.vehicle_cg_x_m"),
  SPIN (vehicle_cg_y_spin, vehicle_cg_y_m, MMM_UNIT_MM_FROM_M, "vehicle.masses.vehicle_cg_y_m"),
  SPIN (vehicle_cg_height_spin, vehicle_cg_height_m, MMM_UNIT_MM_FROM_M,
        "vehicle.masses.vehicle_cg_height_m"),
  SPIN (yaw_inertia_spin, yaw_inertia_kgm2, MMM_UNIT_SI, "vehicle.masses.yaw_inertia_kgm2"),
  SPIN (corner_front_spin, corner_front_kg, MMM_UNIT_SI, "vehicle.masses.corner_weights.front_kg"),
  SPIN (corner_rear_spin, corner_rear_kg, MMM_UNIT_SI, "vehicle.masses.corner_weights.rear_kg"),
  SPIN (corner_side_spin, corner_side_kg, MMM_UNIT_SI, "vehicle.masses.corner_weights.side_kg"),
  SPIN (driver_mass_spin, driver_mass_kg, MMM_UNIT_SI,
        "vehicle.masses.corner_weights.driver_mass_kg"),
  SPIN (driver_x_spin, driver_x_m, MMM_UNIT_MM_FROM_M, "vehicle.masses.corner_weights.driver_x_m"),
  SPIN (driver_y_spin, driver_y_m, MMM_UNIT_MM_FROM_M, "vehicle.masses.corner_weights.driver_y_m"),
  SPIN (passenger_mass_spin, passenger_mass_kg, MMM_UNIT_SI, "vehicle.masses.passenger.mass_kg"),
  SPIN (passenger_x_spin, passenger_x_m, MMM_UNIT_MM_FROM_M, "vehicle.masses.passenger.x_m"),
  SPIN (passenger_rest_y_spin, passenger_rest_y_m, MMM_UNIT_MM_FROM_M,
        "vehicle.masses.passenger.rest.y_m"),
  SPIN (passenger_rest_z_spin, passenger_rest_z_m, MMM_UNIT_MM_FROM_M,
        "vehicle.masses.passenger.rest.z_m"),
  SPIN (passenger_left_y_spin, passenger_left_y_m, MMM_UNIT_MM_FROM_M,
        "vehicle.masses.passenger.left_turn.y_m"),
  SPIN (passenger_left_z_spin, passenger_left_z_m, MMM_UNIT_MM_FROM_M,
        "vehicle.masses.passenger.left_turn.z_m"),
  SPIN (passenger_right_y_spin, passenger_right_y_m, MMM_UNIT_MM_FROM_M,
        "vehicle.masses.passenger.right_turn.y_m"),
  SPIN (passenger_right_z_spin, passenger_right_z_m, MMM_UNIT_MM_FROM_M,
        "vehicle.masses.passenger.right_turn.z_m"),
  SPIN (passenger_shift_spin, passenger_shift_g, MMM_UNIT_SI,
        "vehicle.masses.passenger.ay_shift_g"),
  SPIN (handlebar_ratio_spin, handlebar_ratio, MMM_UNIT_SI, "vehicle.chassis.handlebar_ratio"),
  SPIN (roll_gradient_spin, roll_gradient_deg_per_g, MMM_UNIT_SI,
        "vehicle.chassis.roll_gradient_deg_per_g"),
  SPIN (air_density_spin, air_density_kg_per_m3, MMM_UNIT_SI,
        "vehicle.aerodynamics.air_density_kg_per_m3"),
  SPIN (cla_spin, downforce_cla_m2, MMM_UNIT_SI, "vehicle.aerodynamics.downforce_cla_m2"),
  SPIN (cda_spin, drag_cda_m2, MMM_UNIT_SI, "vehicle.aerodynamics.drag_cda_m2"),
  SPIN (cp_x_spin, cp_x_m, MMM_UNIT_MM_FROM_M, "vehicle.aerodynamics.centre_of_pressure_x_m"),
  SPIN (cp_y_spin, cp_y_m, MMM_UNIT_MM_FROM_M, "vehicle.aerodynamics.centre_of_pressure_y_m"),
};

#undef SPIN

/* Only the inputs of the chosen mass input apply; the driver only counts when
 * the scales were read without the crew. The passenger's positions are moot
 * when the passenger is fixed at rest, except the rest position itself. */
static void
mmm_sidecar_panel_show_mass_input (MmmSidecarPanel *self)
{
  const MmmSidecarParams *p = &mmm_document_get_setup (self->document)->sidecar;
  gboolean corners = p->mass_input == MMM_SIDECAR_MASS_CORNER_WEIGHTS;

  gtk_widget_set_visible (self->cg_grid, !corners);
  gtk_widget_set_visible (self->corner_grid, corners);
  gtk_widget_set_visible (self->driver_grid, corners);
  gtk_widget_set_sensitive (self->driver_grid, !p->corner_crew_on_board);
  GtkSpinButton *moving[]
      = { self->passenger_left_y_spin, self->passenger_left_z_spin, self->passenger_right_y_spin,
          self->passenger_right_z_spin, self->passenger_shift_spin };
  for (gsize m = 0; m < G_N_ELEMENTS (moving); m++)
    gtk_widget_set_sensitive (GTK_WIDGET (moving[m]), !p->passenger_fixed);
}

void
mmm_sidecar_panel_load (MmmSidecarPanel *self)
{
  const MmmSetup *setup = mmm_document_get_setup (self->document);
  const MmmSidecarParams *p = &setup->sidecar;

  g_return_if_fail (MMM_IS_SIDECAR_PANEL (self));
  self->loading = TRUE;
  mmm_field_load (self, mmm_sidecar_panel_fields, G_N_ELEMENTS (mmm_sidecar_panel_fields), setup);
  gtk_combo_box_set_active (GTK_COMBO_BOX (self->mass_input_combo), (int)p->mass_input);
  gtk_toggle_button_set_active (GTK_TOGGLE_BUTTON (self->crew_on_board_check),
                                p->corner_crew_on_board);
  gtk_toggle_button_set_active (GTK_TOGGLE_BUTTON (self->passenger_fixed_check),
                                p->passenger_fixed);
  gtk_toggle_button_set_active (GTK_TOGGLE_BUTTON (self->rear_driven_check), p->rear_wheel_driven);
  gtk_text_buffer_set_text (self->notes_buffer, setup->notes != NULL ? setup->notes : "", -1);
  for (int w = 0; w < MMM_SIDECAR_PANEL_N_WHEELS; w++)
    mmm_tyre_editor_load (self->tyre_editors[w]);
  mmm_sidecar_panel_show_mass_input (self);
  self->loading = FALSE;
}

static void
mmm_sidecar_panel_mass_input_changed_cb (GtkComboBox *combo, MmmSidecarPanel *self)
{
  int active = gtk_combo_box_get_active (combo);

  if (active < 0 || self->loading)
    return;
  mmm_document_edit (self->document)->sidecar.mass_input = (MmmSidecarMassInput)active;
  mmm_sidecar_panel_show_mass_input (self);
  mmm_document_changed (self->document);
}

/* The three check buttons each own one bool of MmmSidecarParams. */
static void
mmm_sidecar_panel_set_flag (MmmSidecarPanel *self, bool *flag, GtkToggleButton *button)
{
  *flag = gtk_toggle_button_get_active (button);
  mmm_sidecar_panel_show_mass_input (self);
  mmm_document_changed (self->document);
}

static void
mmm_sidecar_panel_crew_toggled_cb (GtkToggleButton *button, MmmSidecarPanel *self)
{
  if (!self->loading)
    mmm_sidecar_panel_set_flag (
        self, &mmm_document_edit (self->document)->sidecar.corner_crew_on_board, button);
}

static void
mmm_sidecar_panel_fixed_toggled_cb (GtkToggleButton *button, MmmSidecarPanel *self)
{
  if (!self->loading)
    mmm_sidecar_panel_set_flag (self, &mmm_document_edit (self->document)->sidecar.passenger_fixed,
                                button);
}

static void
mmm_sidecar_panel_rear_driven_toggled_cb (GtkToggleButton *button, MmmSidecarPanel *self)
{
  if (!self->loading)
    mmm_sidecar_panel_set_flag (
        self, &mmm_document_edit (self->document)->sidecar.rear_wheel_driven, button);
}

static void
mmm_sidecar_panel_notes_changed_cb (GtkTextBuffer *buffer, MmmSidecarPanel *self)
{
  GtkTextIter start, end;
  MmmSetup *setup;

  if (self->loading)
    return;
  setup = mmm_document_edit (self->document);
  gtk_text_buffer_get_bounds (buffer, &start, &end);
  /* MmmSetup owns notes with malloc/free (core is GLib-free). */
  g_autofree char *text = gtk_text_buffer_get_text (buffer, &start, &end, FALSE);
  free (setup->notes);
  setup->notes = text[0] != '\0' ? strdup (text) : NULL;
  mmm_document_changed (self->document);
}

MmmTyreEditor *
mmm_sidecar_panel_get_tyre_editor (MmmSidecarPanel *self, MmmAxle wheel)
{
  g_return_val_if_fail (MMM_IS_SIDECAR_PANEL (self), NULL);
  g_return_val_if_fail (wheel >= MMM_AXLE_SIDECAR_FRONT && wheel <= MMM_AXLE_SIDECAR_SIDE, NULL);
  return self->tyre_editors[wheel - MMM_AXLE_SIDECAR_FRONT];
}

gboolean
mmm_sidecar_panel_mark_invalid (MmmSidecarPanel *self, const char *key, const char *reason)
{
  static const char *const tyre_keys[MMM_SIDECAR_PANEL_N_WHEELS] = {
    "vehicle.wheels.front.tyre",
    "vehicle.wheels.rear.tyre",
    "vehicle.wheels.side.tyre",
  };

  g_return_val_if_fail (MMM_IS_SIDECAR_PANEL (self), FALSE);
  /* Every tyre problem shows at the wheel's file chooser: the file is what the
   * user changes to fix it. */
  for (int w = 0; w < MMM_SIDECAR_PANEL_N_WHEELS; w++)
    if (g_str_has_prefix (key, tyre_keys[w]))
      {
        mmm_tyre_editor_mark_file (self->tyre_editors[w], reason);
        return TRUE;
      }
  return mmm_field_mark_invalid (self, mmm_sidecar_panel_fields,
                                 G_N_ELEMENTS (mmm_sidecar_panel_fields), key, reason);
}

GtkWidget *
mmm_sidecar_panel_get_input (MmmSidecarPanel *self, const char *key)
{
  g_return_val_if_fail (MMM_IS_SIDECAR_PANEL (self), NULL);
  return GTK_WIDGET (mmm_field_lookup (self, mmm_sidecar_panel_fields,
                                       G_N_ELEMENTS (mmm_sidecar_panel_fields), key));
}

void
mmm_sidecar_panel_clear_marks (MmmSidecarPanel *self)
{
  g_return_if_fail (MMM_IS_SIDECAR_PANEL (self));
  mmm_field_clear_marks (self, mmm_sidecar_panel_fields, G_N_ELEMENTS (mmm_sidecar_panel_fields));
  for (int w = 0; w < MMM_SIDECAR_PANEL_N_WHEELS; w++)
    mmm_tyre_editor_mark_file (self->tyre_editors[w], NULL);
}

static void
mmm_sidecar_panel_dispose (GObject *object)
{
  MmmSidecarPanel *self = MMM_SIDECAR_PANEL (object);

  G_OBJECT_CLASS (mmm_sidecar_panel_parent_class)->dispose (object);
  g_clear_object (&self->document);
}

static void
mmm_sidecar_panel_constructed (GObject *object)
{
  MmmSidecarPanel *self = MMM_SIDECAR_PANEL (object);
  GtkBox *boxes[MMM_SIDECAR_PANEL_N_WHEELS]
      = { self->tyre_front_box, self->tyre_rear_box, self->tyre_side_box };

  G_OBJECT_CLASS (mmm_sidecar_panel_parent_class)->constructed (object);
  g_return_if_fail (MMM_IS_DOCUMENT (self->document));
  /* Composed here, not in the .ui, so gtk-builder-tool validates the
   * template without knowing mmm's types (as the car panel does). */
  for (int w = 0; w < MMM_SIDECAR_PANEL_N_WHEELS; w++)
    {
      GtkWidget *editor = mmm_tyre_editor_new (self->document, MMM_AXLE_SIDECAR_FRONT + w);
      self->tyre_editors[w] = MMM_TYRE_EDITOR (editor);
      gtk_container_add (GTK_CONTAINER (boxes[w]), editor);
      gtk_widget_show (editor);
    }
  mmm_field_connect (self, mmm_sidecar_panel_fields, G_N_ELEMENTS (mmm_sidecar_panel_fields),
                     self->document);
  mmm_sidecar_panel_load (self);
}

static void
mmm_sidecar_panel_get_property (GObject *object, guint prop_id, GValue *value, GParamSpec *pspec)
{
  MmmSidecarPanel *self = MMM_SIDECAR_PANEL (object);

  switch (prop_id)
    {
    case PROP_DOCUMENT: g_value_set_object (value, self->document); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
    }
}

static void
mmm_sidecar_panel_set_property (GObject *object, guint prop_id, const GValue *value,
                                GParamSpec *pspec)
{
  MmmSidecarPanel *self = MMM_SIDECAR_PANEL (object);

  switch (prop_id)
    {
    case PROP_DOCUMENT: self->document = g_value_dup_object (value); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
    }
}

static void
mmm_sidecar_panel_class_init (MmmSidecarPanelClass *klass)
{
  GObjectClass *object_class = G_OBJECT_CLASS (klass);
  GtkWidgetClass *widget_class = GTK_WIDGET_CLASS (klass);

  object_class->constructed = mmm_sidecar_panel_constructed;
  object_class->dispose = mmm_sidecar_panel_dispose;
  object_class->get_property = mmm_sidecar_panel_get_property;
  object_class->set_property = mmm_sidecar_panel_set_property;

  mmm_sidecar_panel_props[PROP_DOCUMENT]
      = g_param_spec_object ("document", NULL, NULL, MMM_TYPE_DOCUMENT,
                             G_PARAM_READWRITE | G_PARAM_CONSTRUCT_ONLY | G_PARAM_STATIC_STRINGS);
  g_object_class_install_properties (object_class, N_PROPS, mmm_sidecar_panel_props);

  gtk_widget_class_set_template_from_resource (widget_class, "/org/mmm/Mmm/ui/sidecar-panel.ui");
#define CHILD(name) gtk_widget_class_bind_template_child (widget_class, MmmSidecarPanel, name)
  CHILD (front_x_spin);
  CHILD (front_y_spin);
  CHILD (front_toe_spin);
  CHILD (front_camber_spin);
  CHILD (front_roll_camber_c1_spin);
  CHILD (front_roll_camber_c2_spin);
  CHILD (rear_x_spin);
  CHILD (rear_y_spin);
  CHILD (rear_toe_spin);
  CHILD (rear_camber_spin);
  CHILD (rear_roll_camber_c1_spin);
  CHILD (rear_roll_camber_c2_spin);
  CHILD (side_x_spin);
  CHILD (side_y_spin);
  CHILD (side_toe_spin);
  CHILD (side_camber_spin);
  CHILD (side_roll_camber_c1_spin);
  CHILD (side_roll_camber_c2_spin);
  CHILD (vehicle_mass_spin);
  CHILD (vehicle_cg_x_spin);
  CHILD (vehicle_cg_y_spin);
  CHILD (vehicle_cg_height_spin);
  CHILD (yaw_inertia_spin);
  CHILD (corner_front_spin);
  CHILD (corner_rear_spin);
  CHILD (corner_side_spin);
  CHILD (driver_mass_spin);
  CHILD (driver_x_spin);
  CHILD (driver_y_spin);
  CHILD (passenger_mass_spin);
  CHILD (passenger_x_spin);
  CHILD (passenger_rest_y_spin);
  CHILD (passenger_rest_z_spin);
  CHILD (passenger_left_y_spin);
  CHILD (passenger_left_z_spin);
  CHILD (passenger_right_y_spin);
  CHILD (passenger_right_z_spin);
  CHILD (passenger_shift_spin);
  CHILD (handlebar_ratio_spin);
  CHILD (roll_gradient_spin);
  CHILD (air_density_spin);
  CHILD (cla_spin);
  CHILD (cda_spin);
  CHILD (cp_x_spin);
  CHILD (cp_y_spin);
  CHILD (mass_input_combo);
  CHILD (cg_grid);
  CHILD (corner_grid);
  CHILD (driver_grid);
  CHILD (crew_on_board_check);
  CHILD (passenger_fixed_check);
  CHILD (rear_driven_check);
  CHILD (tyre_front_box);
  CHILD (tyre_rear_box);
  CHILD (tyre_side_box);
  CHILD (notes_buffer);
#undef CHILD
  gtk_widget_class_bind_template_callback (widget_class, mmm_sidecar_panel_mass_input_changed_cb);
  gtk_widget_class_bind_template_callback (widget_class, mmm_sidecar_panel_crew_toggled_cb);
  gtk_widget_class_bind_template_callback (widget_class, mmm_sidecar_panel_fixed_toggled_cb);
  gtk_widget_class_bind_template_callback (widget_class, mmm_sidecar_panel_rear_driven_toggled_cb);
  gtk_widget_class_bind_template_callback (widget_class, mmm_sidecar_panel_notes_changed_cb);
}

static void
mmm_sidecar_panel_init (MmmSidecarPanel *self)
{
  self->loading = TRUE; /* until a document is attached */
  gtk_widget_init_template (GTK_WIDGET (self));
}

GtkWidget *
mmm_sidecar_panel_new (MmmDocument *document)
{
  return g_object_new (MMM_TYPE_SIDECAR_PANEL, "document", document, NULL);
}
