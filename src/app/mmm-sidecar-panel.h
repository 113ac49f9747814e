/* "Input vehicle parameters" of a racing sidecar (MODEL.md §10): its three
 * wheels with their tyres, the masses (CG or corner weights), the moving
 * passenger, chassis, aero, drive and notes. Edits MmmSetup.sidecar inside
 * the document; the car's inputs are MmmVehiclePanel. */
#pragma once

#include <gtk/gtk.h>

#include "mmm-document.h"
#include "mmm-tyre-editor.h"

G_BEGIN_DECLS

#define MMM_TYPE_SIDECAR_PANEL (mmm_sidecar_panel_get_type ())
G_DECLARE_FINAL_TYPE (MmmSidecarPanel, mmm_sidecar_panel, MMM, SIDECAR_PANEL, GtkBox)

GtkWidget *mmm_sidecar_panel_new (MmmDocument *document);

/* Shows every sidecar value of the document's setup (after New, Open or a
 * change of vehicle type). */
void mmm_sidecar_panel_load (MmmSidecarPanel *self);

/* The tyre editor of wheel (MMM_AXLE_SIDECAR_FRONT, _REAR or _SIDE). */
MmmTyreEditor *mmm_sidecar_panel_get_tyre_editor (MmmSidecarPanel *self, MmmAxle wheel);

/* Marks the input for setup key `key` invalid with `reason`; FALSE when the
 * key is not one of this panel's. */
gboolean mmm_sidecar_panel_mark_invalid (MmmSidecarPanel *self, const char *key,
                                         const char *reason);
void mmm_sidecar_panel_clear_marks (MmmSidecarPanel *self);

/* The input of setup key `key` ("vehicle.masses.passenger.mass_kg"), NULL if
 * not here. */
GtkWidget *mmm_sidecar_panel_get_input (MmmSidecarPanel *self, const char *key);

G_END_DECLS
