#include "mmm-window-private.h"

#include <glib/gi18n.h>
#include <string.h>

#include "mmm-field.h"
#include "mmm-setup-io.h"
#include "mmm-study-window.h"

G_DEFINE_FINAL_TYPE (MmmWindow, mmm_window, GTK_TYPE_APPLICATION_WINDOW)

enum
{
  SIGNAL_RESULT_CHANGED,
  SIGNAL_RUN_FAILED,
  N_SIGNALS
};

static guint mmm_window_signals[N_SIGNALS];

static void
mmm_window_set_action_enabled (MmmWindow *self, const char *name, gboolean enabled)
{
  GAction *action = g_action_map_lookup_action (G_ACTION_MAP (self), name);

  g_simple_action_set_enabled (G_SIMPLE_ACTION (action), enabled);
}

void
mmm_window_update_actions (MmmWindow *self)
{
  gboolean running = mmm_runner_get_running (self->runner);

  mmm_window_set_action_enabled (self, "run", self->input_valid);
  mmm_window_set_action_enabled (self, "cancel", running);
  mmm_window_set_action_enabled (self, "set-baseline", self->result != NULL);
  mmm_window_set_action_enabled (self, "clear-baseline", self->baseline != NULL);
  mmm_window_set_action_enabled (self, "export-results", self->result != NULL);
  mmm_window_set_action_enabled (self, "export-plot", self->result != NULL);
  mmm_window_set_action_enabled (self, "export-report", self->result != NULL);
}

void
mmm_window_update_title (MmmWindow *self)
{
  const MmmSetup *setup = mmm_document_get_setup (self->document);
  const char *path = mmm_document_get_path (self->document);
  g_autofree char *file = path != NULL ? g_path_get_basename (path) : g_strdup (_ ("Not saved"));
  g_autofree char *name = mmm_document_dup_display_name (self->document);
  const char *setup_name = setup->name[0] != '\0' ? setup->name : name;
  /* The GNOME convention: a leading bullet marks unsaved changes. */
  g_autofree char *subtitle = mmm_document_get_modified (self->document)
                                  ? g_strdup_printf ("• %s", file)
                                  : g_strdup (file);

  gtk_header_bar_set_title (self->header_bar, setup_name);
  gtk_header_bar_set_subtitle (self->header_bar, subtitle);
  g_autofree char *title = g_strdup_printf ("%s — mmm", setup_name);
  gtk_window_set_title (GTK_WINDOW (self), title);
}

void
mmm_window_show_error (MmmWindow *self, const char *primary, const GError *error)
{
  GtkWidget *dialog = gtk_message_dialog_new (GTK_WINDOW (self),
                                              GTK_DIALOG_MODAL | GTK_DIALOG_DESTROY_WITH_PARENT,
                                              GTK_MESSAGE_ERROR, GTK_BUTTONS_CLOSE, "%s", primary);

  gtk_message_dialog_format_secondary_text (GTK_MESSAGE_DIALOG (dialog), "%s",
                                            error != NULL ? error->message : "");
  g_signal_connect (dialog, "response", G_CALLBACK (gtk_widget_destroy), NULL);
  gtk_widget_show (dialog);
}

/* Marks the input that makes the setup invalid; the run is blocked, editing
 * is not. */
void
mmm_window_validate (MmmWindow *self)
{
  g_autoptr (GError) error = NULL;
  g_autofree char *key = NULL;

  gboolean in_vehicle = FALSE, in_simulation = FALSE;

  mmm_window_vehicle_clear_marks (self);
  mmm_simulation_panel_clear_marks (self->simulation_panel);
  g_clear_pointer (&self->input_error, g_free);

  if (!mmm_simulation_panel_is_valid (self->simulation_panel))
    {
      self->input_error = g_strdup (_ ("The tolerance is not a number between 0 and 1"));
      in_simulation = TRUE;
    }
  else if (!mmm_setup_io_validate (mmm_document_get_setup (self->document), &key, &error))
    {
      self->input_error = g_strdup (error->message);
      if (key != NULL)
        {
          in_vehicle = mmm_window_vehicle_mark_invalid (self, key, error->message);
          in_simulation
              = !in_vehicle
                && mmm_simulation_panel_mark_invalid (self->simulation_panel, key, error->message);
        }
    }
  /* The mark may sit on the hidden page: its tab says so too. */
  mmm_field_set_widget_invalid (self->vehicle_tab_label, in_vehicle ? self->input_error : NULL);
  mmm_field_set_widget_invalid (self->simulation_tab_label,
                                in_simulation ? self->input_error : NULL);
  self->input_valid = self->input_error == NULL;
  if (!self->input_valid)
    {
      mmm_runner_cancel (self->runner);
      mmm_status_panel_show_error (self->status_panel, _ ("Invalid input"), self->input_error);
    }
  mmm_window_update_actions (self);
}

void
mmm_window_run (MmmWindow *self)
{
  g_return_if_fail (MMM_IS_WINDOW (self));
  mmm_window_validate (self);
  if (self->input_valid)
    mmm_runner_run_now (self->runner);
}

static void
mmm_window_show_results (MmmWindow *self)
{
  mmm_plot_panel_set_results (self->plot_panel, self->result, self->baseline);
  if (self->result != NULL)
    mmm_kpi_panel_show (self->kpi_panel, self->result, self->baseline);
  else
    mmm_kpi_panel_clear (self->kpi_panel, _ ("No result yet: run the simulation"));
  mmm_window_update_actions (self);
}

void
mmm_window_set_baseline (MmmWindow *self)
{
  g_return_if_fail (MMM_IS_WINDOW (self));
  if (self->result == NULL)
    return;
  g_set_object (&self->baseline, self->result);
  mmm_window_show_results (self);
}

void
mmm_window_set_live (MmmWindow *self, gboolean live)
{
  g_return_if_fail (MMM_IS_WINDOW (self));
  g_action_group_change_action_state (G_ACTION_GROUP (self), "live", g_variant_new_boolean (live));
}

static void
mmm_window_document_changed_cb (MmmDocument *document, MmmWindow *self)
{
  mmm_window_update_title (self);
  mmm_window_validate (self);
  if (self->input_valid && self->live)
    mmm_runner_run_later (self->runner);
  else if (self->input_valid && !mmm_runner_get_running (self->runner))
    mmm_status_panel_show_idle (self->status_panel, _ ("Edited: press Run to update"));
}

static void
mmm_window_document_replaced_cb (MmmDocument *document, MmmWindow *self)
{
  mmm_window_vehicle_load (self);
  mmm_simulation_panel_load (self->simulation_panel);
  mmm_window_update_title (self);
  g_clear_object (&self->result);
  mmm_window_show_results (self);
  mmm_window_validate (self);
  if (self->input_valid)
    mmm_status_panel_show_idle (self->status_panel, _ ("Ready"));
  if (self->input_valid && self->live)
    mmm_runner_run_now (self->runner);
}

static void
mmm_window_document_notify_cb (MmmDocument *document, GParamSpec *pspec, MmmWindow *self)
{
  mmm_window_update_title (self);
}

static void
mmm_window_runner_started_cb (MmmRunner *runner, MmmWindow *self)
{
  const MmmSimulation *sim = &mmm_document_get_setup (self->document)->simulation;
  int total = mmm_grid_axis_count (sim->delta_min_deg, sim->delta_step_deg, sim->delta_max_deg)
              * mmm_grid_axis_count (sim->beta_min_deg, sim->beta_step_deg, sim->beta_max_deg);

  mmm_status_panel_show_progress (self->status_panel, 0.0, total, 0.0);
  mmm_window_update_actions (self);
}

static void
mmm_window_runner_progress_cb (MmmRunner *runner, double fraction, double elapsed, MmmWindow *self)
{
  const MmmSimulation *sim = &mmm_document_get_setup (self->document)->simulation;
  int total = mmm_grid_axis_count (sim->delta_min_deg, sim->delta_step_deg, sim->delta_max_deg)
              * mmm_grid_axis_count (sim->beta_min_deg, sim->beta_step_deg, sim->beta_max_deg);

  mmm_status_panel_show_progress (self->status_panel, fraction, total, elapsed);
}

static void
mmm_window_runner_finished_cb (MmmRunner *runner, MmmResult *result, MmmWindow *self)
{
  const MmmGrid *grid = mmm_result_get_grid (result);
  g_autofree char *detail = mmm_result_dup_failed_summary (result, 12);

  g_set_object (&self->result, result);
  mmm_status_panel_show_finished (self->status_panel, grid->n_delta * grid->n_beta,
                                  mmm_result_count_failed (result), mmm_result_get_elapsed (result),
                                  detail);
  mmm_window_show_results (self);
  g_signal_emit (self, mmm_window_signals[SIGNAL_RESULT_CHANGED], 0);
}

static void
mmm_window_runner_failed_cb (MmmRunner *runner, const GError *error, MmmWindow *self)
{
  mmm_status_panel_show_error (self->status_panel, _ ("Run failed"), error->message);
  mmm_window_update_actions (self);
  g_signal_emit (self, mmm_window_signals[SIGNAL_RUN_FAILED], 0, error);
}

static void
mmm_window_runner_cancelled_cb (MmmRunner *runner, MmmWindow *self)
{
  mmm_status_panel_show_idle (self->status_panel, _ ("Cancelled"));
  mmm_window_update_actions (self);
}

static void
mmm_window_run_action_cb (GSimpleAction *action, GVariant *param, gpointer user_data)
{
  mmm_window_run (MMM_WINDOW (user_data));
}

static void
mmm_window_cancel_action_cb (GSimpleAction *action, GVariant *param, gpointer user_data)
{
  mmm_runner_cancel (MMM_WINDOW (user_data)->runner);
}

static void
mmm_window_live_action_cb (GSimpleAction *action, GVariant *state, gpointer user_data)
{
  MmmWindow *self = MMM_WINDOW (user_data);

  g_simple_action_set_state (action, state);
  self->live = g_variant_get_boolean (state);
  /* Turning live on catches up with the edits made while it was off. */
  if (self->live && self->input_valid && mmm_document_get_modified (self->document))
    mmm_runner_run_later (self->runner);
}

void
mmm_window_load_variant (MmmWindow *self, const MmmSetup *variant,
                         gboolean set_original_as_baseline)
{
  MmmSetup copy;
  g_autofree char *path = NULL;

  g_return_if_fail (MMM_IS_WINDOW (self));
  if (mmm_setup_copy (&copy, variant) != MMM_OK)
    return;
  if (set_original_as_baseline)
    mmm_window_set_baseline (self);
  /* Replacing reloads every panel; the variant is an unsaved edit of the file. */
  path = g_strdup (mmm_document_get_path (self->document));
  mmm_document_take_setup (self->document, &copy, path);
  mmm_document_set_modified (self->document, TRUE);
}

static void
mmm_window_study_action_cb (GSimpleAction *action, GVariant *param, gpointer user_data)
{
  mmm_study_window_present_for (MMM_WINDOW (user_data));
}

static void
mmm_window_set_baseline_action_cb (GSimpleAction *action, GVariant *param, gpointer user_data)
{
  mmm_window_set_baseline (MMM_WINDOW (user_data));
}

static void
mmm_window_clear_baseline_action_cb (GSimpleAction *action, GVariant *param, gpointer user_data)
{
  MmmWindow *self = MMM_WINDOW (user_data);

  g_clear_object (&self->baseline);
  mmm_window_show_results (self);
}

static void
mmm_window_show_inputs_action_cb (GSimpleAction *action, GVariant *state, gpointer user_data)
{
  MmmWindow *self = MMM_WINDOW (user_data);

  g_simple_action_set_state (action, state);
  /* Hiding the inputs gives a laptop's width to the plots and KPIs. */
  gtk_widget_set_visible (GTK_WIDGET (self->input_notebook), g_variant_get_boolean (state));
}

static void
mmm_window_show_menu_action_cb (GSimpleAction *action, GVariant *param, gpointer user_data)
{
  MmmWindow *self = MMM_WINDOW (user_data);
  GtkToggleButton *button = GTK_TOGGLE_BUTTON (self->menu_button);

  /* F10 opens the primary menu, as in other GNOME applications; again closes it. */
  gtk_toggle_button_set_active (button, !gtk_toggle_button_get_active (button));
}

static const GActionEntry mmm_window_actions[] = {
  { "show-menu", mmm_window_show_menu_action_cb, NULL, NULL, NULL, { 0 } },
  { "show-inputs", NULL, NULL, "true", mmm_window_show_inputs_action_cb, { 0 } },
  { "run", mmm_window_run_action_cb, NULL, NULL, NULL, { 0 } },
  { "cancel", mmm_window_cancel_action_cb, NULL, NULL, NULL, { 0 } },
  { "live", NULL, NULL, "true", mmm_window_live_action_cb, { 0 } },
  { "set-baseline", mmm_window_set_baseline_action_cb, NULL, NULL, NULL, { 0 } },
  { "clear-baseline", mmm_window_clear_baseline_action_cb, NULL, NULL, NULL, { 0 } },
  { "study", mmm_window_study_action_cb, NULL, NULL, NULL, { 0 } },
};

gboolean
mmm_window_load_file (MmmWindow *self, const char *given_path, GError **error)
{
  MmmSetup setup;
  /* Absolute, so tyre paths relative to the file resolve whatever the cwd. */
  g_autofree char *path = g_canonicalize_filename (given_path, NULL);

  g_return_val_if_fail (MMM_IS_WINDOW (self), FALSE);
  memset (&setup, 0, sizeof setup);
  if (!mmm_setup_io_load (path, &setup, error))
    return FALSE;
  g_autofree char *uri = g_filename_to_uri (path, NULL, NULL);
  if (uri != NULL)
    gtk_recent_manager_add_item (gtk_recent_manager_get_default (), uri);
  mmm_document_take_setup (self->document, &setup, path);
  return TRUE;
}

void
mmm_window_show_inputs_page (MmmWindow *self, MmmWindowInputsPage page)
{
  g_return_if_fail (MMM_IS_WINDOW (self));
  gtk_notebook_set_current_page (self->input_notebook, (int)page);
}

MmmResult *
mmm_window_get_result (MmmWindow *self)
{
  g_return_val_if_fail (MMM_IS_WINDOW (self), NULL);
  return self->result;
}

MmmResult *
mmm_window_get_baseline (MmmWindow *self)
{
  g_return_val_if_fail (MMM_IS_WINDOW (self), NULL);
  return self->baseline;
}

#define MMM_WINDOW_GETTER(type, name)                                                              \
  type *mmm_window_get_##name (MmmWindow *self)                                                    \
  {                                                                                                \
    g_return_val_if_fail (MMM_IS_WINDOW (self), NULL);                                             \
    return self->name;                                                                             \
  }

MMM_WINDOW_GETTER (MmmDocument, document)
MMM_WINDOW_GETTER (MmmRunner, runner)
MMM_WINDOW_GETTER (MmmVehiclePanel, vehicle_panel)
MMM_WINDOW_GETTER (MmmSidecarPanel, sidecar_panel)
MMM_WINDOW_GETTER (MmmSimulationPanel, simulation_panel)
MMM_WINDOW_GETTER (MmmStatusPanel, status_panel)
MMM_WINDOW_GETTER (MmmKpiPanel, kpi_panel)
MMM_WINDOW_GETTER (MmmPlotPanel, plot_panel)

#undef MMM_WINDOW_GETTER

static void
mmm_window_dispose (GObject *object)
{
  MmmWindow *self = MMM_WINDOW (object);

  /* Stop the worker first: its result would arrive at a half-destroyed window. */
  if (self->runner != NULL)
    {
      g_signal_handlers_disconnect_by_data (self->runner, self);
      mmm_runner_cancel (self->runner);
    }
  if (self->document != NULL)
    g_signal_handlers_disconnect_by_data (self->document, self);
  G_OBJECT_CLASS (mmm_window_parent_class)->dispose (object);
  g_clear_object (&self->runner);
  g_clear_object (&self->document);
  g_clear_object (&self->result);
  g_clear_object (&self->baseline);
  g_clear_pointer (&self->input_error, g_free);
}

static void
mmm_window_class_init (MmmWindowClass *klass)
{
  GObjectClass *object_class = G_OBJECT_CLASS (klass);
  GtkWidgetClass *widget_class = GTK_WIDGET_CLASS (klass);

  object_class->dispose = mmm_window_dispose;

  /* Emitted after a new result is shown in the plots and KPI zones. */
  mmm_window_signals[SIGNAL_RESULT_CHANGED]
      = g_signal_new ("result-changed", G_TYPE_FROM_CLASS (klass), G_SIGNAL_RUN_LAST, 0, NULL, NULL,
                      NULL, G_TYPE_NONE, 0);
  mmm_window_signals[SIGNAL_RUN_FAILED]
      = g_signal_new ("run-failed", G_TYPE_FROM_CLASS (klass), G_SIGNAL_RUN_LAST, 0, NULL, NULL,
                      NULL, G_TYPE_NONE, 1, G_TYPE_ERROR);

  gtk_widget_class_set_template_from_resource (widget_class, "/org/mmm/Mmm/ui/window.ui");
  gtk_widget_class_bind_template_child (widget_class, MmmWindow, header_bar);
  gtk_widget_class_bind_template_child (widget_class, MmmWindow, run_button);
  gtk_widget_class_bind_template_child (widget_class, MmmWindow, menu_button);
  gtk_widget_class_bind_template_child (widget_class, MmmWindow, main_paned);
  gtk_widget_class_bind_template_child (widget_class, MmmWindow, input_notebook);
  gtk_widget_class_bind_template_child (widget_class, MmmWindow, vehicle_tab_label);
  gtk_widget_class_bind_template_child (widget_class, MmmWindow, simulation_tab_label);
  gtk_widget_class_bind_template_child (widget_class, MmmWindow, vehicle_type_combo);
  gtk_widget_class_bind_template_child (widget_class, MmmWindow, vehicle_stack);
  gtk_widget_class_bind_template_child (widget_class, MmmWindow, vehicle_scroller);
  gtk_widget_class_bind_template_child (widget_class, MmmWindow, sidecar_scroller);
  gtk_widget_class_bind_template_child (widget_class, MmmWindow, simulation_scroller);
  gtk_widget_class_bind_template_child (widget_class, MmmWindow, result_paned);
  gtk_widget_class_bind_template_child (widget_class, MmmWindow, plot_box);
  gtk_widget_class_bind_template_child (widget_class, MmmWindow, kpi_scroller);
  gtk_widget_class_bind_template_child (widget_class, MmmWindow, status_box);
  gtk_widget_class_bind_template_child (widget_class, MmmWindow, recent_menu);
  gtk_widget_class_bind_template_callback (widget_class, mmm_window_recent_activated_cb);
  gtk_widget_class_bind_template_callback (widget_class, mmm_window_delete_event_cb);
  gtk_widget_class_bind_template_callback (widget_class, mmm_window_vehicle_type_changed_cb);
}

static void
mmm_window_compose (MmmWindow *self)
{
  self->simulation_panel = MMM_SIMULATION_PANEL (mmm_simulation_panel_new (self->document));
  self->status_panel = MMM_STATUS_PANEL (mmm_status_panel_new ());
  self->kpi_panel = MMM_KPI_PANEL (mmm_kpi_panel_new ());
  self->plot_panel = MMM_PLOT_PANEL (mmm_plot_panel_new ());

  mmm_window_vehicle_compose (self);
  gtk_container_add (GTK_CONTAINER (self->simulation_scroller),
                     GTK_WIDGET (self->simulation_panel));
  gtk_container_add (GTK_CONTAINER (self->kpi_scroller), GTK_WIDGET (self->kpi_panel));
  gtk_box_pack_start (self->plot_box, GTK_WIDGET (self->plot_panel), TRUE, TRUE, 0);
  gtk_box_pack_start (self->status_box, GTK_WIDGET (self->status_panel), FALSE, TRUE, 0);
  gtk_widget_show (GTK_WIDGET (self->simulation_panel));
  gtk_widget_show (GTK_WIDGET (self->kpi_panel));
  gtk_widget_show (GTK_WIDGET (self->plot_panel));
  gtk_widget_show (GTK_WIDGET (self->status_panel));
}

static void
mmm_window_init (MmmWindow *self)
{
  gtk_widget_init_template (GTK_WIDGET (self));

  self->live = TRUE;
  self->document = mmm_document_new ();
  self->runner = mmm_runner_new (self->document);
  mmm_window_compose (self);

  g_action_map_add_action_entries (G_ACTION_MAP (self), mmm_window_actions,
                                   G_N_ELEMENTS (mmm_window_actions), self);
  g_action_map_add_action_entries (G_ACTION_MAP (self), mmm_window_file_actions,
                                   (int)mmm_window_n_file_actions, self);

  g_signal_connect (self->document, "changed", G_CALLBACK (mmm_window_document_changed_cb), self);
  g_signal_connect (self->document, "replaced", G_CALLBACK (mmm_window_document_replaced_cb), self);
  g_signal_connect (self->document, "notify::modified", G_CALLBACK (mmm_window_document_notify_cb),
                    self);
  g_signal_connect (self->runner, "started", G_CALLBACK (mmm_window_runner_started_cb), self);
  g_signal_connect (self->runner, "progress", G_CALLBACK (mmm_window_runner_progress_cb), self);
  g_signal_connect (self->runner, "finished", G_CALLBACK (mmm_window_runner_finished_cb), self);
  g_signal_connect (self->runner, "failed", G_CALLBACK (mmm_window_runner_failed_cb), self);
  g_signal_connect (self->runner, "cancelled", G_CALLBACK (mmm_window_runner_cancelled_cb), self);
  g_signal_connect_swapped (self->runner, "notify::running", G_CALLBACK (mmm_window_update_actions),
                            self);

  mmm_window_files_init (self);
  mmm_window_update_title (self);
  mmm_window_validate (self);
  if (self->input_valid)
    mmm_status_panel_show_idle (self->status_panel, _ ("Ready"));
}

MmmWindow *
mmm_window_new (GtkApplication *application)
{
  /* The accelerators are the application's (mmm_application_startup). */
  return g_object_new (MMM_TYPE_WINDOW, "application", application, NULL);
}
