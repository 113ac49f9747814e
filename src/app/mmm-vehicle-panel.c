#include "mmm-vehicle-panel.h"

#include <glib/gi18n.h>
#include <stdlib.h>
#include <string.h>

#include "mmm-field.h"

struct _MmmVehiclePanel
{
  GtkBox parent_instance;

  MmmDocument *document;
  gboolean loading;

  GtkSpinButton *mass_spin;
  GtkSpinButton *front_weight_spin;
  GtkSpinButton *cg_height_spin;
  GtkSpinButton *yaw_inertia_spin;
  GtkSpinButton *wheelbase_spin;
  GtkSpinButton *track_front_spin;
  GtkSpinButton *track_rear_spin;
  GtkSpinButton *unsprung_mass_front_spin;
  GtkSpinButton *unsprung_mass_rear_spin;
  GtkSpinButton *unsprung_height_front_spin;
  GtkSpinButton *unsprung_height_rear_spin;
  GtkSpinButton *roll_centre_front_spin;
  GtkSpinButton *roll_centre_rear_spin;
  GtkSpinButton *roll_stiffness_front_spin;
  GtkSpinButton *roll_stiffness_rear_spin;
  GtkSpinButton *toe_front_spin;
  GtkSpinButton *toe_rear_spin;
  GtkSpinButton *camber_front_spin;
  GtkSpinButton *camber_rear_spin;
  GtkComboBoxText *steering_mode_combo;
  GtkWidget *steer_quadratic_grid;
  GtkWidget *steer_ratio_grid;
  GtkSpinButton *steer_left_c1_spin;
  GtkSpinButton *steer_left_c2_spin;
  GtkSpinButton *steer_right_c1_spin;
  GtkSpinButton *steer_right_c2_spin;
  GtkSpinButton *steering_ratio_spin;
  GtkSpinButton *ackermann_spin;
  GtkSpinButton *roll_camber_front_c1_spin;
  GtkSpinButton *roll_camber_rear_c1_spin;
  GtkSpinButton *roll_camber_front_c2_spin;
  GtkSpinButton *roll_camber_rear_c2_spin;
  GtkSpinButton *kpi_c0_spin;
  GtkSpinButton *kpi_c1_spin;
  GtkSpinButton *kpi_c2_spin;
  GtkSpinButton *caster_c0_spin;
  GtkSpinButton *caster_c1_spin;
  GtkSpinButton *air_density_spin;
  GtkSpinButton *cla_spin;
  GtkSpinButton *aero_balance_spin;
  GtkSpinButton *cda_spin;
  GtkCheckButton *rear_driven_check;
  GtkBox *tyre_front_box;
  GtkBox *tyre_rear_box;
  GtkTextBuffer *notes_buffer;

  MmmTyreEditor *tyre_front_editor;
  MmmTyreEditor *tyre_rear_editor;
};

G_DEFINE_FINAL_TYPE (MmmVehiclePanel, mmm_vehicle_panel, GTK_TYPE_BOX)

enum
{
  PROP_0,
  PROP_DOCUMENT,
  N_PROPS
};

static GParamSpec *mmm_vehicle_panel_props[N_PROPS];

#define SPIN(widget, member, unit, key)                                                            \
  MMM_FIELD_SPIN (MmmVehiclePanel, MmmSetup, widget, car.member, MMM_FIELD_DOUBLE, unit, key)

/* The keys are the setup file's (core/mmm-setup-yaml.h), as mmm_setup_validate
 * names them, so its error lands on the right input. */
static const MmmFieldSpec mmm_vehicle_panel_fields[] = {
  SPIN (mass_spin, mass_kg, MMM_UNIT_SI, "vehicle.mass.mass_kg"),
  SPIN (front_weight_spin, front_weight_fraction, MMM_UNIT_PERCENT_FROM_FRACTION,
        "vehicle.mass.front_weight_fraction"),
  SPIN (cg_height_spin, cg_height_m, MMM_UNIT_MM_FROM_M, "vehicle.mass.cg_height_m"),
  SPIN (yaw_inertia_spin, yaw_inertia_kgm2, MMM_UNIT_SI, "vehicle.mass.yaw_inertia_kgm2"),
  SPIN (wheelbase_spin, wheelbase_m, MMM_UNIT_MM_FROM_M, "vehicle.geometry.wheelbase_m"),
  SPIN (track_front_spin, track_front_m, MMM_UNIT_MM_FROM_M, "vehicle.geometry.track_front_m"),
  SPIN (track_rear_spin, track_rear_m, MMM_UNIT_MM_FROM_M, "vehicle.geometry.track_rear_m"),
  SPIN (unsprung_mass_front_spin, unsprung_mass_front_kg, MMM_UNIT_SI,
        "vehicle.suspension.unsprung_mass_front_kg"),
  SPIN (unsprung_mass_rear_spin, unsprung_mass_rear_kg, MMM_UNIT_SI,
        "vehicle.suspension.unsprung_mass_rear_kg"),
  SPIN (unsprung_height_front_spin, unsprung_cg_height_front_m, MMM_UNIT_MM_FROM_M,
        "vehicle.suspension.unsprung_cg_height_front_m"),
  SPIN (unsprung_height_rear_spin, unsprung_cg_height_rear_m, MMM_UNIT_MM_FROM_M,
        "vehicle.suspension.unsprung_cg_height_rear_m"),
  SPIN (roll_centre_front_spin, roll_centre_height_front_m, MMM_UNIT_MM_FROM_M,
        "vehicle.suspension.roll_centre_height_front_m"),
  SPIN (roll_centre_rear_spin, roll_centre_height_rear_m, MMM_UNIT_MM_FROM_M,
        "vehicle.suspension.roll_centre_height_rear_m"),
  SPIN (roll_stiffness_front_spin, roll_stiffness_front_nm_per_rad,
        MMM_UNIT_NM_PER_DEG_FROM_NM_PER_RAD, "vehicle.suspension.roll_stiffness_front_nm_per_deg"),
  SPIN (roll_stiffness_rear_spin, roll_stiffness_rear_nm_per_rad,
        MMM_UNIT_NM_PER_DEG_FROM_NM_PER_RAD, "vehicle.suspension.roll_stiffness_rear_nm_per_deg"),
  SPIN (toe_front_spin, static_toe_front_rad, MMM_UNIT_DEG_FROM_RAD,
        "vehicle.alignment.static_toe_front_deg"),
  SPIN (toe_rear_spin, static_toe_rear_rad, MMM_UNIT_DEG_FROM_RAD,
        "vehicle.alignment.static_toe_rear_deg"),
  SPIN (camber_front_spin, static_camber_front_rad, MMM_UNIT_DEG_FROM_RAD,
        "vehicle.alignment.static_camber_front_deg"),
  SPIN (camber_rear_spin, static_camber_rear_rad, MMM_UNIT_DEG_FROM_RAD,
        "vehicle.alignment.static_camber_rear_deg"),
  SPIN (steer_left_c1_spin, steer_left_c1, MMM_UNIT_SI, "vehicle.steering.left_c1"),
  SPIN (steer_left_c2_spin, steer_left_c2, MMM_UNIT_SI, "vehicle.steering.left_c2_per_deg"),
  SPIN (steer_right_c1_spin, steer_right_c1, MMM_UNIT_SI, "vehicle.steering.right_c1"),
  SPIN (steer_right_c2_spin, steer_right_c2, MMM_UNIT_SI, "vehicle.steering.right_c2_per_deg"),
  SPIN (steering_ratio_spin, steering_ratio, MMM_UNIT_SI, "vehicle.steering.steering_ratio"),
  SPIN (ackermann_spin, ackermann_factor, MMM_UNIT_SI, "vehicle.steering.ackermann_factor"),
  SPIN (roll_camber_front_c1_spin, roll_camber_front_c1, MMM_UNIT_SI,
        "vehicle.camber_kinematics.roll_camber_front_c1"),
  SPIN (roll_camber_rear_c1_spin, roll_camber_rear_c1, MMM_UNIT_SI,
        "vehicle.camber_kinematics.roll_camber_rear_c1"),
  SPIN (roll_camber_front_c2_spin, roll_camber_front_c2, MMM_UNIT_SI,
        "vehicle.camber_kinematics.roll_camber_front_c2_per_deg"),
  SPIN (roll_camber_rear_c2_spin, roll_camber_rear_c2, MMM_UNIT_SI,
        "vehicle.camber_kinematics.roll_camber_rear_c2_per_deg"),
  SPIN (kpi_c0_spin, kpi_front_c0_deg, MMM_UNIT_SI, "vehicle.camber_kinematics.kpi_front_deg"),
  SPIN (kpi_c1_spin, kpi_front_c1, MMM_UNIT_SI, "vehicle.camber_kinematics.kpi_front_c1"),
  SPIN (kpi_c2_spin, kpi_front_c2, MMM_UNIT_SI, "vehicle.camber_kinematics.kpi_front_c2_per_deg"),
  SPIN (caster_c0_spin, caster_front_c0_deg, MMM_UNIT_SI,
        "vehicle.camber_kinematics.caster_front_deg"),
  SPIN (caster_c1_spin, caster_front_c1, MMM_UNIT_SI, "vehicle.camber_kinematics.caster_front_c1"),
  SPIN (air_density_spin, air_density_kg_per_m3, MMM_UNIT_SI, "vehicle.aero.air_density_kg_per_m3"),
  SPIN (cla_spin, downforce_cla_m2, MMM_UNIT_SI, "vehicle.aero.downforce_cla_m2"),
  SPIN (aero_balance_spin, aero_balance_front, MMM_UNIT_PERCENT_FROM_FRACTION,
        "vehicle.aero.aero_balance_front"),
  SPIN (cda_spin, drag_cda_m2, MMM_UNIT_SI, "vehicle.aero.drag_cda_m2"),
};

#undef SPIN

static void
mmm_vehicle_panel_show_steering_mode (MmmVehiclePanel *self, MmmSteeringMode mode)
{
  gtk_widget_set_visible (self->steer_quadratic_grid, mode == MMM_STEERING_QUADRATIC);
  gtk_widget_set_visible (self->steer_ratio_grid, mode == MMM_STEERING_RATIO_ACKERMANN);
}

void
mmm_vehicle_panel_load (MmmVehiclePanel *self)
{
  const MmmSetup *setup = mmm_document_get_setup (self->document);

  g_return_if_fail (MMM_IS_VEHICLE_PANEL (self));
  self->loading = TRUE;
  mmm_field_load (self, mmm_vehicle_panel_fields, G_N_ELEMENTS (mmm_vehicle_panel_fields), setup);
  gtk_combo_box_set_active (GTK_COMBO_BOX (self->steering_mode_combo),
                            (int)setup->car.steering_mode);
  mmm_vehicle_panel_show_steering_mode (self, setup->car.steering_mode);
  gtk_toggle_button_set_active (GTK_TOGGLE_BUTTON (self->rear_driven_check),
                                setup->car.rear_axle_driven);
  gtk_text_buffer_set_text (self->notes_buffer, setup->notes != NULL ? setup->notes : "", -1);
  mmm_tyre_editor_load (self->tyre_front_editor);
  mmm_tyre_editor_load (self->tyre_rear_editor);
  self->loading = FALSE;
}

static void
mmm_vehicle_panel_steering_mode_changed_cb (GtkComboBox *combo, MmmVehiclePanel *self)
{
  int active = gtk_combo_box_get_active (combo);

  if (active < 0)
    return;
  mmm_vehicle_panel_show_steering_mode (self, (MmmSteeringMode)active);
  if (self->loading)
    return;
  mmm_document_edit (self->document)->car.steering_mode = (MmmSteeringMode)active;
  mmm_document_changed (self->document);
}

static void
mmm_vehicle_panel_rear_driven_toggled_cb (GtkToggleButton *button, MmmVehiclePanel *self)
{
  if (self->loading)
    return;
  mmm_document_edit (self->document)->car.rear_axle_driven = gtk_toggle_button_get_active (button);
  mmm_document_changed (self->document);
}

static void
mmm_vehicle_panel_notes_changed_cb (GtkTextBuffer *buffer, MmmVehiclePanel *self)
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
mmm_vehicle_panel_get_tyre_editor (MmmVehiclePanel *self, MmmAxle axle)
{
  g_return_val_if_fail (MMM_IS_VEHICLE_PANEL (self), NULL);
  return axle == MMM_AXLE_FRONT ? self->tyre_front_editor : self->tyre_rear_editor;
}

gboolean
mmm_vehicle_panel_mark_invalid (MmmVehiclePanel *self, const char *key, const char *reason)
{
  g_return_val_if_fail (MMM_IS_VEHICLE_PANEL (self), FALSE);
  if (g_str_has_prefix (key, "vehicle.tyres.front"))
    {
      mmm_tyre_editor_mark_file (self->tyre_front_editor, reason);
      return TRUE;
    }
  if (g_str_has_prefix (key, "vehicle.tyres.rear"))
    {
      mmm_tyre_editor_mark_file (self->tyre_rear_editor, reason);
      return TRUE;
    }
  return mmm_field_mark_invalid (self, mmm_vehicle_panel_fields,
                                 G_N_ELEMENTS (mmm_vehicle_panel_fields), key, reason);
}

GtkWidget *
mmm_vehicle_panel_get_input (MmmVehiclePanel *self, const char *key)
{
  g_return_val_if_fail (MMM_IS_VEHICLE_PANEL (self), NULL);
  return GTK_WIDGET (mmm_field_lookup (self, mmm_vehicle_panel_fields,
                                       G_N_ELEMENTS (mmm_vehicle_panel_fields), key));
}

void
mmm_vehicle_panel_clear_marks (MmmVehiclePanel *self)
{
  g_return_if_fail (MMM_IS_VEHICLE_PANEL (self));
  mmm_field_clear_marks (self, mmm_vehicle_panel_fields, G_N_ELEMENTS (mmm_vehicle_panel_fields));
  mmm_tyre_editor_mark_file (self->tyre_front_editor, NULL);
  mmm_tyre_editor_mark_file (self->tyre_rear_editor, NULL);
}

static void
mmm_vehicle_panel_dispose (GObject *object)
{
  MmmVehiclePanel *self = MMM_VEHICLE_PANEL (object);

  G_OBJECT_CLASS (mmm_vehicle_panel_parent_class)->dispose (object);
  g_clear_object (&self->document);
}

static void
mmm_vehicle_panel_constructed (GObject *object)
{
  MmmVehiclePanel *self = MMM_VEHICLE_PANEL (object);

  G_OBJECT_CLASS (mmm_vehicle_panel_parent_class)->constructed (object);
  g_return_if_fail (MMM_IS_DOCUMENT (self->document));
  /* Tyre editors are composed here, not in the .ui, so gtk-builder-tool can
   * validate the template without knowing mmm's types. */
  self->tyre_front_editor = MMM_TYRE_EDITOR (mmm_tyre_editor_new (self->document, MMM_AXLE_FRONT));
  self->tyre_rear_editor = MMM_TYRE_EDITOR (mmm_tyre_editor_new (self->document, MMM_AXLE_REAR));
  gtk_container_add (GTK_CONTAINER (self->tyre_front_box), GTK_WIDGET (self->tyre_front_editor));
  gtk_container_add (GTK_CONTAINER (self->tyre_rear_box), GTK_WIDGET (self->tyre_rear_editor));
  gtk_widget_show (GTK_WIDGET (self->tyre_front_editor));
  gtk_widget_show (GTK_WIDGET (self->tyre_rear_editor));
  mmm_field_connect (self, mmm_vehicle_panel_fields, G_N_ELEMENTS (mmm_vehicle_panel_fields),
                     self->document);
  mmm_vehicle_panel_load (self);
}

static void
mmm_vehicle_panel_get_property (GObject *object, guint prop_id, GValue *value, GParamSpec *pspec)
{
  MmmVehiclePanel *self = MMM_VEHICLE_PANEL (object);

  switch (prop_id)
    {
    case PROP_DOCUMENT: g_value_set_object (value, self->document); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
    }
}

static void
mmm_vehicle_panel_set_property (GObject *object, guint prop_id, const GValue *value,
                                GParamSpec *pspec)
{
  MmmVehiclePanel *self = MMM_VEHICLE_PANEL (object);

  switch (prop_id)
    {
    case PROP_DOCUMENT: self->document = g_value_dup_object (value); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
    }
}

static void
mmm_vehicle_panel_class_init (MmmVehiclePanelClass *klass)
{
  GObjectClass *object_class = G_OBJECT_CLASS (klass);
  GtkWidgetClass *widget_class = GTK_WIDGET_CLASS (klass);

  object_class->constructed = mmm_vehicle_panel_constructed;
  object_class->dispose = mmm_vehicle_panel_dispose;
  object_class->get_property = mmm_vehicle_panel_get_property;
  object_class->set_property = mmm_vehicle_panel_set_property;

  mmm_vehicle_panel_props[PROP_DOCUMENT]
      = g_param_spec_object ("document", NULL, NULL, MMM_TYPE_DOCUMENT,
                             G_PARAM_READWRITE | G_PARAM_CONSTRUCT_ONLY | G_PARAM_STATIC_STRINGS);
  g_object_class_install_properties (object_class, N_PROPS, mmm_vehicle_panel_props);

  gtk_widget_class_set_template_from_resource (widget_class, "/org/mmm/Mmm/ui/vehicle-panel.ui");
#define CHILD(name) gtk_widget_class_bind_template_child (widget_class, MmmVehiclePanel, name)
  CHILD (mass_spin);
  CHILD (front_weight_spin);
  CHILD (cg_height_spin);
  CHILD (yaw_inertia_spin);
  CHILD (wheelbase_spin);
  CHILD (track_front_spin);
  CHILD (track_rear_spin);
  CHILD (unsprung_mass_front_spin);
  CHILD (unsprung_mass_rear_spin);
  CHILD (unsprung_height_front_spin);
  CHILD (unsprung_height_rear_spin);
  CHILD (roll_centre_front_spin);
  CHILD (roll_centre_rear_spin);
  CHILD (roll_stiffness_front_spin);
  CHILD (roll_stiffness_rear_spin);
  CHILD (toe_front_spin);
  CHILD (toe_rear_spin);
  CHILD (camber_front_spin);
  CHILD (camber_rear_spin);
  CHILD (steering_mode_combo);
  CHILD (steer_quadratic_grid);
  CHILD (steer_ratio_grid);
  CHILD (steer_left_c1_spin);
  CHILD (steer_left_c2_spin);
  CHILD (steer_right_c1_spin);
  CHILD (steer_right_c2_spin);
  CHILD (steering_ratio_spin);
  CHILD (ackermann_spin);
  CHILD (roll_camber_front_c1_spin);
  CHILD (roll_camber_rear_c1_spin);
  CHILD (roll_camber_front_c2_spin);
  CHILD (roll_camber_rear_c2_spin);
  CHILD (kpi_c0_spin);
  CHILD (kpi_c1_spin);
  CHILD (kpi_c2_spin);
  CHILD (caster_c0_spin);
  CHILD (caster_c1_spin);
  CHILD (air_density_spin);
  CHILD (cla_spin);
  CHILD (aero_balance_spin);
  CHILD (cda_spin);
  CHILD (rear_driven_check);
  CHILD (tyre_front_box);
  CHILD (tyre_rear_box);
  CHILD (notes_buffer);
#undef CHILD
  gtk_widget_class_bind_template_callback (widget_class,
                                           mmm_vehicle_panel_steering_mode_changed_cb);
  gtk_widget_class_bind_template_callback (widget_class, mmm_vehicle_panel_rear_driven_toggled_cb);
  gtk_widget_class_bind_template_callback (widget_class, mmm_vehicle_panel_notes_changed_cb);
}

static void
mmm_vehicle_panel_init (MmmVehiclePanel *self)
{
  self->loading = TRUE; /* until a document is attached */
  gtk_widget_init_template (GTK_WIDGET (self));
}

GtkWidget *
mmm_vehicle_panel_new (MmmDocument *document)
{
  return g_object_new (MMM_TYPE_VEHICLE_PANEL, "document", document, NULL);
}
