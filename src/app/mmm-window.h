/* The main window: input panels on the left, plots and KPI zones on the
 * right, the run status at the bottom; header bar with file, run, live and
 * baseline controls. One window edits one setup. */
#pragma once

#include <gtk/gtk.h>

#include "mmm-document.h"
#include "mmm-kpi-panel.h"
#include "mmm-plot-panel.h"
#include "mmm-result.h"
#include "mmm-runner.h"
#include "mmm-sidecar-panel.h"
#include "mmm-simulation-panel.h"
#include "mmm-status-panel.h"
#include "mmm-vehicle-panel.h"

G_BEGIN_DECLS

#define MMM_TYPE_WINDOW (mmm_window_get_type ())
G_DECLARE_FINAL_TYPE (MmmWindow, mmm_window, MMM, WINDOW, GtkApplicationWindow)

MmmWindow *mmm_window_new (GtkApplication *application);

/* Reads a setup file into the window (no unsaved-changes guard: callers that
 * replace user edits go through the win.open action). On error nothing
 * changes and *error names the file, line and key. */
gboolean mmm_window_load_file (MmmWindow *self, const char *path, GError **error);
/* (path may be relative to the current folder.) */

/* Starts a run now (what Ctrl+R does), if the input is valid. */
void mmm_window_run (MmmWindow *self);

/* Keeps the current result as the baseline (Ctrl+B). */
void mmm_window_set_baseline (MmmWindow *self);

/* Makes a copy of variant the current setup (a design study's variant: the
 * file stays the same, the setup is marked modified). With
 * set_original_as_baseline, the current result first becomes the baseline,
 * so the variant's run is compared with the setup it came from. */
void mmm_window_load_variant (MmmWindow *self, const MmmSetup *variant,
                              gboolean set_original_as_baseline);

/* Whether edits start runs by themselves (default TRUE). */
void mmm_window_set_live (MmmWindow *self, gboolean live);

typedef enum
{
  MMM_WINDOW_INPUTS_VEHICLE = 0,
  MMM_WINDOW_INPUTS_SIMULATION,
} MmmWindowInputsPage;

/* Shows one page of the input notebook. */
void mmm_window_show_inputs_page (MmmWindow *self, MmmWindowInputsPage page);

/* The current result and the baseline, NULL when there is none. */
MmmResult *mmm_window_get_result (MmmWindow *self);
MmmResult *mmm_window_get_baseline (MmmWindow *self);

MmmDocument *mmm_window_get_document (MmmWindow *self);
MmmRunner *mmm_window_get_runner (MmmWindow *self);
MmmVehiclePanel *mmm_window_get_vehicle_panel (MmmWindow *self);
MmmSidecarPanel *mmm_window_get_sidecar_panel (MmmWindow *self);

/* Chooses the vehicle type as the Vehicle tab's combo does: the setup
 * becomes that type (an empty vehicle starts from the bundled one) and its
 * panel is shown. */
void mmm_window_set_vehicle_type (MmmWindow *self, MmmVehicleType type);
MmmSimulationPanel *mmm_window_get_simulation_panel (MmmWindow *self);
MmmStatusPanel *mmm_window_get_status_panel (MmmWindow *self);
MmmKpiPanel *mmm_window_get_kpi_panel (MmmWindow *self);
MmmPlotPanel *mmm_window_get_plot_panel (MmmWindow *self);

G_END_DECLS
