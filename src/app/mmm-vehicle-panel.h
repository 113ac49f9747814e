/* "Input vehicle parameters": mass and CG, geometry, suspension and roll,
 * alignment, steering, camber kinematics, aero, drive, tyres and notes. */
#pragma once

#include <gtk/gtk.h>

#include "mmm-document.h"
#include "mmm-tyre-editor.h"

G_BEGIN_DECLS

#define MMM_TYPE_VEHICLE_PANEL (mmm_vehicle_panel_get_type ())
G_DECLARE_FINAL_TYPE (MmmVehiclePanel, mmm_vehicle_panel, MMM, VEHICLE_PANEL, GtkBox)

GtkWidget *mmm_vehicle_panel_new (MmmDocument *document);

/* Shows every value of the document's setup (after New or Open). */
void mmm_vehicle_panel_load (MmmVehiclePanel *self);

/* The tyre editor of an axle (for drag-and-drop of .tir files). */
MmmTyreEditor *mmm_vehicle_panel_get_tyre_editor (MmmVehiclePanel *self, MmmAxle axle);

/* Marks the input for setup key `key` invalid with `reason`; FALSE when the
 * key is not one of this panel's. */
gboolean mmm_vehicle_panel_mark_invalid (MmmVehiclePanel *self, const char *key,
                                         const char *reason);
void mmm_vehicle_panel_clear_marks (MmmVehiclePanel *self);

/* The input of setup key `key` ("vehicle.mass.mass_kg"), NULL if not here. */
GtkWidget *mmm_vehicle_panel_get_input (MmmVehiclePanel *self, const char *key);

G_END_DECLS
