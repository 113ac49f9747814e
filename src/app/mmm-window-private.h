/* The window's state, shared by its two source files: mmm-window.c (layout,
 * actions, runs, baseline) and mmm-window-files.c (open, save, guard, drops,
 * exports). Not for other classes. */
#pragma once

#include "mmm-window.h"

struct _MmmWindow
{
  GtkApplicationWindow parent_instance;

  /* Template children */
  GtkHeaderBar *header_bar;
  GtkWidget *run_button;
  GtkWidget *menu_button; /* the primary menu, opened by win.show-menu (F10) */
  GtkPaned *main_paned;
  GtkNotebook *input_notebook;
  GtkWidget *vehicle_tab_label;
  GtkWidget *simulation_tab_label;
  GtkComboBox *vehicle_type_combo;
  GtkStack *vehicle_stack;
  GtkScrolledWindow *vehicle_scroller;
  GtkScrolledWindow *sidecar_scroller;
  GtkScrolledWindow *simulation_scroller;
  GtkPaned *result_paned;
  GtkBox *plot_box;
  GtkScrolledWindow *kpi_scroller;
  GtkBox *status_box;
  GtkRecentChooserMenu *recent_menu;

  /* Composed in mmm_window_init (custom types stay out of the .ui files). */
  MmmVehiclePanel *vehicle_panel;
  MmmSidecarPanel *sidecar_panel;
  MmmSimulationPanel *simulation_panel;
  MmmStatusPanel *status_panel;
  MmmKpiPanel *kpi_panel;
  MmmPlotPanel *plot_panel;

  MmmDocument *document;
  MmmRunner *runner;
  MmmResult *result;
  MmmResult *baseline;
  gboolean input_valid;
  char *input_error; /* why the input is invalid, for the status panel */
  gboolean live;
};

/* mmm-window.c */
void mmm_window_update_title (MmmWindow *self);
void mmm_window_validate (MmmWindow *self);
void mmm_window_update_actions (MmmWindow *self);
void mmm_window_show_error (MmmWindow *self, const char *primary, const GError *error);

/* mmm-window-vehicle.c: the Vehicle tab (type choice, car or sidecar panel) */
void mmm_window_vehicle_compose (MmmWindow *self);
void mmm_window_vehicle_load (MmmWindow *self);
void mmm_window_vehicle_clear_marks (MmmWindow *self);
gboolean mmm_window_vehicle_mark_invalid (MmmWindow *self, const char *key, const char *reason);
void mmm_window_vehicle_type_changed_cb (GtkComboBox *combo, MmmWindow *self);

/* mmm-window-files.c */
void mmm_window_files_init (MmmWindow *self);
void mmm_window_recent_activated_cb (GtkRecentChooser *chooser, MmmWindow *self);
gboolean mmm_window_delete_event_cb (GtkWidget *widget, GdkEvent *event, MmmWindow *self);
extern const GActionEntry mmm_window_file_actions[];
extern const gsize mmm_window_n_file_actions;
