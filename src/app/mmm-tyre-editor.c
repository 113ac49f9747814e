#include "mmm-tyre-editor.h"

#include <glib/gi18n.h>
#include <math.h>
#include <stdlib.h>

#include "mmm-field.h"
#include "mmm-gerror.h"
#include "mmm-units.h"

struct _MmmTyreEditor
{
  GtkGrid parent_instance;

  MmmDocument *document;
  MmmAxle axle;
  gboolean loading; /* set while showing the setup, so handlers do not write back */

  GtkLabel *title_label;
  GtkFileChooserButton *tir_chooser;
  GtkLabel *info_label;
  GtkSpinButton *pressure_spin;
  GtkSpinButton *friction_spin;
  GtkComboBoxText *mirror_combo;
};

G_DEFINE_FINAL_TYPE (MmmTyreEditor, mmm_tyre_editor, GTK_TYPE_GRID)

enum
{
  PROP_0,
  PROP_DOCUMENT,
  PROP_AXLE,
  N_PROPS
};

static GParamSpec *mmm_tyre_editor_props[N_PROPS];

static MmmTyreSpec *
mmm_tyre_editor_spec (MmmTyreEditor *self)
{
  MmmSetup *setup = mmm_document_edit (self->document);

  switch (self->axle)
    {
    case MMM_AXLE_REAR: return &setup->car.tyre_rear;
    case MMM_AXLE_SIDECAR_FRONT: return &setup->sidecar.front.tyre;
    case MMM_AXLE_SIDECAR_REAR: return &setup->sidecar.rear.tyre;
    case MMM_AXLE_SIDECAR_SIDE: return &setup->sidecar.side.tyre;
    case MMM_AXLE_FRONT:
    default: return &setup->car.tyre_front;
    }
}

static void
mmm_tyre_editor_show_info (MmmTyreEditor *self)
{
  const MmmTyreSpec *spec = mmm_tyre_editor_spec (self);

  if (spec->model == MMM_TYRE_MODEL_LINEAR)
    {
      g_autofree char *text = g_strdup_printf (_ ("Linear tyre, cornering stiffness %.0f N/deg"),
                                               spec->cornering_stiffness_n_per_rad * M_PI / 180.0);
      gtk_label_set_text (self->info_label, text);
      return;
    }
  if (spec->tir_file[0] == '\0')
    {
      gtk_label_set_text (self->info_label, _ ("No tyre file: the run needs one"));
      return;
    }
  /* Radius and width in mm and loads in N, the way tyre data sheets quote them. */
  g_autofree char *text = g_strdup_printf (
      _ ("MF%.1f, %s side, radius %.0f mm, width %.0f mm, nominal load %.0f N, "
         "nominal pressure %.0f kPa"),
      spec->tir.fittyp / 10.0, spec->tir.tyre_side == MMM_TYRE_SIDE_LEFT ? _ ("left") : _ ("right"),
      spec->tir.UNLOADED_RADIUS * 1e3, spec->tir.WIDTH * 1e3, spec->tir.FNOMIN,
      spec->tir.NOMPRES * 1e-3);
  gtk_label_set_text (self->info_label, text);
}

/* The file chooser wants an absolute path; the setup keeps paths relative to
 * the setup file, so resolve against its folder. */
static char *
mmm_tyre_editor_absolute_tir_path (MmmTyreEditor *self, const char *tir_file)
{
  const char *setup_path = mmm_document_get_path (self->document);

  if (g_path_is_absolute (tir_file) || setup_path == NULL)
    return g_canonicalize_filename (tir_file, NULL);
  g_autofree char *dir = g_path_get_dirname (setup_path);
  return g_canonicalize_filename (tir_file, dir);
}

void
mmm_tyre_editor_load (MmmTyreEditor *self)
{
  const MmmTyreSpec *spec = mmm_tyre_editor_spec (self);
  static const char *const mirror_ids[] = { "auto", "on", "off" };

  self->loading = TRUE;
  if (spec->tir_file[0] != '\0')
    {
      g_autofree char *abs = mmm_tyre_editor_absolute_tir_path (self, spec->tir_file);
      gtk_file_chooser_set_filename (GTK_FILE_CHOOSER (self->tir_chooser), abs);
    }
  else
    gtk_file_chooser_unselect_all (GTK_FILE_CHOOSER (self->tir_chooser));
  gtk_spin_button_set_value (self->pressure_spin,
                             spec->pressure_pa > 0 ? spec->pressure_pa * 1e-3 : 0.0);
  gtk_spin_button_set_value (self->friction_spin, spec->friction_scale);
  gtk_combo_box_set_active_id (GTK_COMBO_BOX (self->mirror_combo),
                               mirror_ids[CLAMP ((int)spec->mirror, 0, 2)]);
  mmm_tyre_editor_mark_file (self, NULL);
  mmm_tyre_editor_show_info (self);
  self->loading = FALSE;
}

/* Stores path relative to the setup file when the tyre sits beside or below
 * it, so a setup folder can be moved with its tyres. */
static void
mmm_tyre_editor_store_path (MmmTyreEditor *self, MmmTyreSpec *spec, const char *path)
{
  const char *setup_path = mmm_document_get_path (self->document);
  const char *stored = path;
  g_autofree char *dir = setup_path != NULL ? g_path_get_dirname (setup_path) : NULL;

  if (dir != NULL && g_str_has_prefix (path, dir) && path[strlen (dir)] == G_DIR_SEPARATOR)
    stored = path + strlen (dir) + 1;
  g_strlcpy (spec->tir_file, stored, sizeof spec->tir_file);
}

gboolean
mmm_tyre_editor_load_tir (MmmTyreEditor *self, const char *path, GError **error)
{
  g_return_val_if_fail (MMM_IS_TYRE_EDITOR (self), FALSE);

  /* The parameter block is large: read it on the heap, then copy it in only
   * when the whole file was good. */
  g_autofree MmmTirParams *params = g_new0 (MmmTirParams, 1);
  MmmError core_error = { 0 };
  /* The reader parses numbers in the C locale itself, whatever the GUI's. */
  if (mmm_tir_load_file (path, params, &core_error) != MMM_OK)
    {
      g_autoptr (GError) local = NULL;
      mmm_gerror_from_core (&local, &core_error);
      mmm_tyre_editor_mark_file (self, local->message);
      g_propagate_error (error, g_steal_pointer (&local));
      return FALSE;
    }

  MmmTyreSpec *spec = mmm_tyre_editor_spec (self);
  spec->model = MMM_TYRE_MODEL_MF61;
  spec->tir = *params;
  mmm_tyre_editor_store_path (self, spec, path);
  mmm_document_changed (self->document);
  mmm_tyre_editor_load (self);
  return TRUE;
}

void
mmm_tyre_editor_mark_file (MmmTyreEditor *self, const char *reason)
{
  g_return_if_fail (MMM_IS_TYRE_EDITOR (self));
  mmm_field_set_widget_invalid (GTK_WIDGET (self->tir_chooser), reason);
}

static void
mmm_tyre_editor_file_set_cb (GtkFileChooserButton *chooser, MmmTyreEditor *self)
{
  g_autofree char *path = gtk_file_chooser_get_filename (GTK_FILE_CHOOSER (chooser));

  if (path == NULL || self->loading)
    return;
  /* A bad file is reported at the chooser (mark + tooltip), not in a dialog:
   * editing goes on, only the run is blocked. */
  mmm_tyre_editor_load_tir (self, path, NULL);
}

static gboolean
mmm_tyre_editor_pressure_output_cb (GtkSpinButton *spin, MmmTyreEditor *self)
{
  /* 0 is "the file's nominal pressure", which a bare 0 kPa would misstate. */
  if (gtk_spin_button_get_value (spin) <= 0.0)
    {
      gtk_entry_set_text (GTK_ENTRY (spin), _ ("nominal"));
      return TRUE;
    }
  return FALSE;
}

static int
mmm_tyre_editor_pressure_input_cb (GtkSpinButton *spin, double *new_value, MmmTyreEditor *self)
{
  const char *text = gtk_entry_get_text (GTK_ENTRY (spin));
  char *end = NULL;

  if (g_strcmp0 (text, _ ("nominal")) == 0)
    {
      *new_value = 0.0;
      return TRUE;
    }
  *new_value = g_strtod (text, &end);
  return end != text && *end == '\0' ? TRUE : GTK_INPUT_ERROR;
}

static void
mmm_tyre_editor_pressure_changed_cb (GtkSpinButton *spin, MmmTyreEditor *self)
{
  if (self->loading)
    return;
  mmm_tyre_editor_spec (self)->pressure_pa = gtk_spin_button_get_value (spin) * 1e3;
  mmm_document_changed (self->document);
}

static void
mmm_tyre_editor_friction_changed_cb (GtkSpinButton *spin, MmmTyreEditor *self)
{
  if (self->loading)
    return;
  mmm_tyre_editor_spec (self)->friction_scale = gtk_spin_button_get_value (spin);
  mmm_document_changed (self->document);
}

static void
mmm_tyre_editor_mirror_changed_cb (GtkComboBox *combo, MmmTyreEditor *self)
{
  int active = gtk_combo_box_get_active (combo);

  if (self->loading || active < 0)
    return;
  mmm_tyre_editor_spec (self)->mirror = (MmmTyreMirror)active;
  mmm_document_changed (self->document);
}

static void
mmm_tyre_editor_dispose (GObject *object)
{
  MmmTyreEditor *self = MMM_TYRE_EDITOR (object);

  G_OBJECT_CLASS (mmm_tyre_editor_parent_class)->dispose (object);
  g_clear_object (&self->document);
}

static void
mmm_tyre_editor_constructed (GObject *object)
{
  MmmTyreEditor *self = MMM_TYRE_EDITOR (object);

  G_OBJECT_CLASS (mmm_tyre_editor_parent_class)->constructed (object);
  g_return_if_fail (MMM_IS_DOCUMENT (self->document));
  static const char *const titles[] = {
    N_ ("Front axle"), N_ ("Rear axle"), N_ ("Front wheel"), N_ ("Rear wheel"), N_ ("Side wheel"),
  };

  gtk_label_set_text (self->title_label, _ (titles[self->axle]));
  mmm_tyre_editor_load (self);
}

static void
mmm_tyre_editor_get_property (GObject *object, guint prop_id, GValue *value, GParamSpec *pspec)
{
  MmmTyreEditor *self = MMM_TYRE_EDITOR (object);

  switch (prop_id)
    {
    case PROP_DOCUMENT: g_value_set_object (value, self->document); break;
    case PROP_AXLE: g_value_set_int (value, (int)self->axle); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
    }
}

static void
mmm_tyre_editor_set_property (GObject *object, guint prop_id, const GValue *value,
                              GParamSpec *pspec)
{
  MmmTyreEditor *self = MMM_TYRE_EDITOR (object);

  switch (prop_id)
    {
    case PROP_DOCUMENT: self->document = g_value_dup_object (value); break;
    case PROP_AXLE: self->axle = (MmmAxle)g_value_get_int (value); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
    }
}

static void
mmm_tyre_editor_class_init (MmmTyreEditorClass *klass)
{
  GObjectClass *object_class = G_OBJECT_CLASS (klass);
  GtkWidgetClass *widget_class = GTK_WIDGET_CLASS (klass);

  object_class->constructed = mmm_tyre_editor_constructed;
  object_class->dispose = mmm_tyre_editor_dispose;
  object_class->get_property = mmm_tyre_editor_get_property;
  object_class->set_property = mmm_tyre_editor_set_property;

  mmm_tyre_editor_props[PROP_DOCUMENT]
      = g_param_spec_object ("document", NULL, NULL, MMM_TYPE_DOCUMENT,
                             G_PARAM_READWRITE | G_PARAM_CONSTRUCT_ONLY | G_PARAM_STATIC_STRINGS);
  /* An MmmAxle; int rather than a registered enum type for a private list. */
  mmm_tyre_editor_props[PROP_AXLE]
      = g_param_spec_int ("axle", NULL, NULL, MMM_AXLE_FRONT, MMM_AXLE_SIDECAR_SIDE, MMM_AXLE_FRONT,
                          G_PARAM_READWRITE | G_PARAM_CONSTRUCT_ONLY | G_PARAM_STATIC_STRINGS);
  g_object_class_install_properties (object_class, N_PROPS, mmm_tyre_editor_props);

  gtk_widget_class_set_template_from_resource (widget_class, "/org/mmm/Mmm/ui/tyre-editor.ui");
  gtk_widget_class_bind_template_child (widget_class, MmmTyreEditor, title_label);
  gtk_widget_class_bind_template_child (widget_class, MmmTyreEditor, tir_chooser);
  gtk_widget_class_bind_template_child (widget_class, MmmTyreEditor, info_label);
  gtk_widget_class_bind_template_child (widget_class, MmmTyreEditor, pressure_spin);
  gtk_widget_class_bind_template_child (widget_class, MmmTyreEditor, friction_spin);
  gtk_widget_class_bind_template_child (widget_class, MmmTyreEditor, mirror_combo);
  gtk_widget_class_bind_template_callback (widget_class, mmm_tyre_editor_file_set_cb);
  gtk_widget_class_bind_template_callback (widget_class, mmm_tyre_editor_pressure_output_cb);
  gtk_widget_class_bind_template_callback (widget_class, mmm_tyre_editor_pressure_input_cb);
  gtk_widget_class_bind_template_callback (widget_class, mmm_tyre_editor_pressure_changed_cb);
  gtk_widget_class_bind_template_callback (widget_class, mmm_tyre_editor_friction_changed_cb);
  gtk_widget_class_bind_template_callback (widget_class, mmm_tyre_editor_mirror_changed_cb);
}

static void
mmm_tyre_editor_init (MmmTyreEditor *self)
{
  self->loading = TRUE; /* until a document is attached */
  gtk_widget_init_template (GTK_WIDGET (self));
}

GtkWidget *
mmm_tyre_editor_new (MmmDocument *document, MmmAxle axle)
{
  return g_object_new (MMM_TYPE_TYRE_EDITOR, "document", document, "axle", (int)axle, NULL);
}
