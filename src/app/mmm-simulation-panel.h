/* "Input simulation parameters": speed, the δ and β grid, and the solver's
 * relaxation, tolerance and iteration limit. */
#pragma once

#include <gtk/gtk.h>

#include "mmm-document.h"

G_BEGIN_DECLS

#define MMM_TYPE_SIMULATION_PANEL (mmm_simulation_panel_get_type ())
G_DECLARE_FINAL_TYPE (MmmSimulationPanel, mmm_simulation_panel, MMM, SIMULATION_PANEL, GtkBox)

GtkWidget *mmm_simulation_panel_new (MmmDocument *document);

void mmm_simulation_panel_load (MmmSimulationPanel *self);

/* TRUE when every input of the panel parses (the tolerance is typed text). */
gboolean mmm_simulation_panel_is_valid (MmmSimulationPanel *self);

gboolean mmm_simulation_panel_mark_invalid (MmmSimulationPanel *self, const char *key,
                                            const char *reason);
void mmm_simulation_panel_clear_marks (MmmSimulationPanel *self);

G_END_DECLS
