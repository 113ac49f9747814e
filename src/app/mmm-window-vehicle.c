/* The Vehicle tab of the window: the vehicle-type choice and the stack that
 * shows the car panel or the sidecar panel, with validation marks routed to
 * whichever panel owns the key. */
#include <glib/gi18n.h>

#include "mmm-setup-io.h"
#include "mmm-window-private.h"

static const char *const mmm_window_vehicle_pages[] = { "car", "sidecar" };

/* A setup read from a file holds only its own type's inputs; the other type's
 * are zero. Switching to such an empty vehicle starts from the bundled one, so
 * the user edits a vehicle that runs instead of forty zeros. */
static gboolean
mmm_window_vehicle_is_empty (const MmmSetup *setup, MmmVehicleType type)
{
  if (type == MMM_VEHICLE_CAR)
    return !(setup->car.wheelbase_m > 0);
  const MmmSidecarParams *p = &setup->sidecar;
  return p->front.x_m == p->rear.x_m && p->front.y_m == p->rear.y_m && p->side.x_m == p->rear.x_m
         && p->side.y_m == p->rear.y_m;
}

static void
mmm_window_vehicle_fill_from_template (MmmSetup *setup, MmmVehicleType type)
{
  MmmSetup template;

  if (!mmm_setup_io_load_template (type == MMM_VEHICLE_CAR ? "fsae.yaml" : "sidecar.yaml",
                                   &template))
    {
      mmm_setup_clear (&template);
      return;
    }
  /* Both parameter blocks are plain values (no owned pointers). */
  if (type == MMM_VEHICLE_CAR)
    setup->car = template.car;
  else
    setup->sidecar = template.sidecar;
  mmm_setup_clear (&template);
}

static void
mmm_window_vehicle_show_type (MmmWindow *self, MmmVehicleType type)
{
  g_signal_handlers_block_by_func (self->vehicle_type_combo, mmm_window_vehicle_type_changed_cb,
                                   self);
  gtk_combo_box_set_active (GTK_COMBO_BOX (self->vehicle_type_combo), (int)type);
  g_signal_handlers_unblock_by_func (self->vehicle_type_combo, mmm_window_vehicle_type_changed_cb,
                                     self);
  gtk_stack_set_visible_child_name (self->vehicle_stack, mmm_window_vehicle_pages[type]);
}

void
mmm_window_vehicle_type_changed_cb (GtkComboBox *combo, MmmWindow *self)
{
  int active = gtk_combo_box_get_active (combo);

  if (active < 0 || active > MMM_VEHICLE_SIDECAR)
    return;
  MmmVehicleType type = (MmmVehicleType)active;
  MmmSetup *setup = mmm_document_edit (self->document);
  if (setup->vehicle_type == type)
    return;
  setup->vehicle_type = type;
  if (mmm_window_vehicle_is_empty (setup, type))
    mmm_window_vehicle_fill_from_template (setup, type);
  /* The notes are shared by both panels; the one shown must show the latest. */
  mmm_window_vehicle_load (self);
  mmm_document_changed (self->document);
}

void
mmm_window_vehicle_compose (MmmWindow *self)
{
  self->vehicle_panel = MMM_VEHICLE_PANEL (mmm_vehicle_panel_new (self->document));
  self->sidecar_panel = MMM_SIDECAR_PANEL (mmm_sidecar_panel_new (self->document));
  gtk_container_add (GTK_CONTAINER (self->vehicle_scroller), GTK_WIDGET (self->vehicle_panel));
  gtk_container_add (GTK_CONTAINER (self->sidecar_scroller), GTK_WIDGET (self->sidecar_panel));
  gtk_widget_show (GTK_WIDGET (self->vehicle_panel));
  gtk_widget_show (GTK_WIDGET (self->sidecar_panel));
  mmm_window_vehicle_show_type (self, mmm_document_get_setup (self->document)->vehicle_type);
}

void
mmm_window_vehicle_load (MmmWindow *self)
{
  mmm_vehicle_panel_load (self->vehicle_panel);
  mmm_sidecar_panel_load (self->sidecar_panel);
  mmm_window_vehicle_show_type (self, mmm_document_get_setup (self->document)->vehicle_type);
}

void
mmm_window_vehicle_clear_marks (MmmWindow *self)
{
  mmm_vehicle_panel_clear_marks (self->vehicle_panel);
  mmm_sidecar_panel_clear_marks (self->sidecar_panel);
}

gboolean
mmm_window_vehicle_mark_invalid (MmmWindow *self, const char *key, const char *reason)
{
  /* Only the shown panel can carry the mark: ask the one of the setup's type. */
  if (mmm_document_get_setup (self->document)->vehicle_type == MMM_VEHICLE_SIDECAR)
    return mmm_sidecar_panel_mark_invalid (self->sidecar_panel, key, reason);
  return mmm_vehicle_panel_mark_invalid (self->vehicle_panel, key, reason);
}

void
mmm_window_set_vehicle_type (MmmWindow *self, MmmVehicleType type)
{
  g_return_if_fail (MMM_IS_WINDOW (self));
  /* Through the combo, so its "changed" handler is the one code path. */
  gtk_combo_box_set_active (GTK_COMBO_BOX (self->vehicle_type_combo), (int)type);
}
