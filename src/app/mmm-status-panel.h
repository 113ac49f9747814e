/* "Simulation status": what the solver is doing, progress, points done of the
 * total, elapsed time, Cancel, and which points did not converge. */
#pragma once

#include <gtk/gtk.h>

G_BEGIN_DECLS

#define MMM_TYPE_STATUS_PANEL (mmm_status_panel_get_type ())
G_DECLARE_FINAL_TYPE (MmmStatusPanel, mmm_status_panel, MMM, STATUS_PANEL, GtkBox)

GtkWidget *mmm_status_panel_new (void);

/* Nothing running: state text (e.g. "Ready"), no progress. */
void mmm_status_panel_show_idle (MmmStatusPanel *self, const char *state);

/* A run in flight: fraction in [0, 1] of total points. */
void mmm_status_panel_show_progress (MmmStatusPanel *self, double fraction, int total_points,
                                     double elapsed_s);

/* A run finished: n_failed of total points were not converged or invalid;
 * detail (may be NULL) lists them for the tooltip. */
void mmm_status_panel_show_finished (MmmStatusPanel *self, int total_points, int n_failed,
                                     double elapsed_s, const char *detail);

/* The input is invalid or the run failed: message in the error colour. */
void mmm_status_panel_show_error (MmmStatusPanel *self, const char *state, const char *message);

/* The state text shown ("Done", "Solving…"), for tests. */
const char *mmm_status_panel_get_state (MmmStatusPanel *self);

G_END_DECLS
