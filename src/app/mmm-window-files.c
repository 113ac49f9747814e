/* The window's file handling: New, Open, Save, Save As, recent files, the
 * guard before unsaved edits are discarded, drag-and-drop of setups and
 * tyres, and the exports. */
#include "mmm-window-private.h"

#include <glib/gi18n.h>

#include "mmm-result-export.h"
#include "mmm-setup-io.h"

/* What to do once the user has saved or discarded the edits. */
typedef void (*MmmWindowContinuation) (MmmWindow *self, gpointer data);

typedef struct
{
  MmmWindow *self;
  MmmWindowContinuation next;
  gpointer data;
  GDestroyNotify destroy;
} MmmWindowGuard;

static void
mmm_window_guard_free (MmmWindowGuard *guard)
{
  if (guard->destroy != NULL)
    guard->destroy (guard->data);
  g_object_unref (guard->self);
  g_free (guard);
}

static gboolean mmm_window_save_to (MmmWindow *self, const char *path);
static void mmm_window_save_as_then (MmmWindow *self, MmmWindowGuard *guard);

static void
mmm_window_guard_continue (MmmWindowGuard *guard)
{
  guard->next (guard->self, guard->data);
  mmm_window_guard_free (guard);
}

static void
mmm_window_guard_response_cb (GtkDialog *dialog, int response, MmmWindowGuard *guard)
{
  gtk_widget_destroy (GTK_WIDGET (dialog));
  switch (response)
    {
    case GTK_RESPONSE_REJECT: /* discard */ mmm_window_guard_continue (guard); break;
    case GTK_RESPONSE_ACCEPT: /* save first */
      {
        const char *path = mmm_document_get_path (guard->self->document);
        if (path == NULL)
          mmm_window_save_as_then (guard->self, guard);
        else if (mmm_window_save_to (guard->self, path))
          mmm_window_guard_continue (guard);
        else
          mmm_window_guard_free (guard);
      }
      break;
    default: mmm_window_guard_free (guard);
    }
}

/* Runs next at once when there is nothing to lose, otherwise after asking. */
static void
mmm_window_guard_then (MmmWindow *self, MmmWindowContinuation next, gpointer data,
                       GDestroyNotify destroy)
{
  MmmWindowGuard *guard = g_new0 (MmmWindowGuard, 1);

  guard->self = g_object_ref (self);
  guard->next = next;
  guard->data = data;
  guard->destroy = destroy;
  if (!mmm_document_get_modified (self->document))
    {
      mmm_window_guard_continue (guard);
      return;
    }
  g_autofree char *name = mmm_document_dup_display_name (self->document);
  GtkWidget *dialog = gtk_message_dialog_new (
      GTK_WINDOW (self), GTK_DIALOG_MODAL | GTK_DIALOG_DESTROY_WITH_PARENT, GTK_MESSAGE_QUESTION,
      GTK_BUTTONS_NONE, _ ("Save the changes to “%s”?"), name);
  gtk_message_dialog_format_secondary_text (GTK_MESSAGE_DIALOG (dialog), "%s",
                                            _ ("Unsaved changes will be lost."));
  gtk_dialog_add_buttons (GTK_DIALOG (dialog), _ ("_Discard"), GTK_RESPONSE_REJECT, _ ("_Cancel"),
                          GTK_RESPONSE_CANCEL, _ ("_Save"), GTK_RESPONSE_ACCEPT, NULL);
  gtk_dialog_set_default_response (GTK_DIALOG (dialog), GTK_RESPONSE_ACCEPT);
  gtk_style_context_add_class (gtk_widget_get_style_context (gtk_dialog_get_widget_for_response (
                                   GTK_DIALOG (dialog), GTK_RESPONSE_REJECT)),
                               "destructive-action");
  g_signal_connect (dialog, "response", G_CALLBACK (mmm_window_guard_response_cb), guard);
  gtk_widget_show (dialog);
}

static gboolean
mmm_window_save_to (MmmWindow *self, const char *path)
{
  g_autoptr (GError) error = NULL;
  const char *old_path = mmm_document_get_path (self->document);
  g_autofree char *old_dir = old_path != NULL ? g_path_get_dirname (old_path) : NULL;
  g_autofree char *new_dir = g_path_get_dirname (path);

  /* Tyre paths are relative to the setup file: moving the file must not
   * lose its tyres. (Same folder: nothing changes.) */
  mmm_setup_io_rebase_tyres (mmm_document_edit (self->document), old_dir, new_dir);
  if (!mmm_setup_io_save (mmm_document_get_setup (self->document), path, &error))
    {
      mmm_window_show_error (self, _ ("The setup could not be saved"), error);
      return FALSE;
    }
  mmm_document_set_path (self->document, path);
  mmm_document_set_modified (self->document, FALSE);
  g_autofree char *uri = g_filename_to_uri (path, NULL, NULL);
  if (uri != NULL)
    gtk_recent_manager_add_item (gtk_recent_manager_get_default (), uri);
  return TRUE;
}

static GtkFileFilter *
mmm_window_filter (const char *name, const char *const *patterns)
{
  GtkFileFilter *filter = gtk_file_filter_new ();

  gtk_file_filter_set_name (filter, name);
  for (; *patterns != NULL; patterns++)
    gtk_file_filter_add_pattern (filter, *patterns);
  return filter;
}

static GtkFileFilter *
mmm_window_setup_filter (void)
{
  static const char *const patterns[] = { "*.yaml", "*.yml", NULL };
  return mmm_window_filter (_ ("Setup files (YAML)"), patterns);
}

static void
mmm_window_save_as_response_cb (GtkNativeDialog *dialog, int response, MmmWindowGuard *guard)
{
  g_autofree char *path = NULL;

  if (response == GTK_RESPONSE_ACCEPT)
    path = gtk_file_chooser_get_filename (GTK_FILE_CHOOSER (dialog));
  g_object_unref (dialog);
  if (path != NULL && mmm_window_save_to (guard->self, path) && guard->next != NULL)
    {
      mmm_window_guard_continue (guard);
      return;
    }
  mmm_window_guard_free (guard);
}

/* Asks for a file name, saves, then continues with guard (its next may be NULL). */
static void
mmm_window_save_as_then (MmmWindow *self, MmmWindowGuard *guard)
{
  GtkFileChooserNative *dialog
      = gtk_file_chooser_native_new (_ ("Save Setup"), GTK_WINDOW (self),
                                     GTK_FILE_CHOOSER_ACTION_SAVE, _ ("_Save"), _ ("_Cancel"));
  const char *path = mmm_document_get_path (self->document);

  gtk_file_chooser_set_do_overwrite_confirmation (GTK_FILE_CHOOSER (dialog), TRUE);
  gtk_file_chooser_add_filter (GTK_FILE_CHOOSER (dialog), mmm_window_setup_filter ());
  if (path != NULL)
    gtk_file_chooser_set_filename (GTK_FILE_CHOOSER (dialog), path);
  else
    {
      g_autofree char *name = mmm_document_dup_display_name (self->document);
      g_autofree char *file = g_strdup_printf ("%s.yaml", name);
      gtk_file_chooser_set_current_name (GTK_FILE_CHOOSER (dialog), file);
    }
  g_signal_connect (dialog, "response", G_CALLBACK (mmm_window_save_as_response_cb), guard);
  gtk_native_dialog_show (GTK_NATIVE_DIALOG (dialog));
}

static void
mmm_window_open_path (MmmWindow *self, gpointer data)
{
  g_autoptr (GError) error = NULL;
  const char *path = data;

  /* Nothing half-loaded: the reader fills a fresh setup or nothing. */
  if (!mmm_window_load_file (self, path, &error))
    mmm_window_show_error (self, _ ("The setup could not be opened"), error);
}

static void
mmm_window_open_response_cb (GtkNativeDialog *dialog, int response, MmmWindow *self)
{
  char *path = NULL;

  if (response == GTK_RESPONSE_ACCEPT)
    path = gtk_file_chooser_get_filename (GTK_FILE_CHOOSER (dialog));
  g_object_unref (dialog);
  if (path != NULL)
    mmm_window_guard_then (self, mmm_window_open_path, path, g_free);
}

static void
mmm_window_new_setup (MmmWindow *self, gpointer data)
{
  MmmSetup setup;

  mmm_setup_io_new_from_template (&setup);
  mmm_document_take_setup (self->document, &setup, NULL);
}

static void
mmm_window_new_action_cb (GSimpleAction *action, GVariant *param, gpointer user_data)
{
  mmm_window_guard_then (MMM_WINDOW (user_data), mmm_window_new_setup, NULL, NULL);
}

static void
mmm_window_open_action_cb (GSimpleAction *action, GVariant *param, gpointer user_data)
{
  MmmWindow *self = MMM_WINDOW (user_data);
  GtkFileChooserNative *dialog
      = gtk_file_chooser_native_new (_ ("Open Setup"), GTK_WINDOW (self),
                                     GTK_FILE_CHOOSER_ACTION_OPEN, _ ("_Open"), _ ("_Cancel"));

  gtk_file_chooser_add_filter (GTK_FILE_CHOOSER (dialog), mmm_window_setup_filter ());
  g_signal_connect (dialog, "response", G_CALLBACK (mmm_window_open_response_cb), self);
  gtk_native_dialog_show (GTK_NATIVE_DIALOG (dialog));
}

static void
mmm_window_save_as_action_cb (GSimpleAction *action, GVariant *param, gpointer user_data)
{
  MmmWindow *self = MMM_WINDOW (user_data);
  MmmWindowGuard *guard = g_new0 (MmmWindowGuard, 1);

  guard->self = g_object_ref (self);
  mmm_window_save_as_then (self, guard);
}

static void
mmm_window_save_action_cb (GSimpleAction *action, GVariant *param, gpointer user_data)
{
  MmmWindow *self = MMM_WINDOW (user_data);
  const char *path = mmm_document_get_path (self->document);

  if (path == NULL)
    mmm_window_save_as_action_cb (action, param, user_data);
  else
    mmm_window_save_to (self, path);
}

void
mmm_window_recent_activated_cb (GtkRecentChooser *chooser, MmmWindow *self)
{
  g_autofree char *uri = gtk_recent_chooser_get_current_uri (chooser);
  char *path = uri != NULL ? g_filename_from_uri (uri, NULL, NULL) : NULL;

  if (path != NULL)
    mmm_window_guard_then (self, mmm_window_open_path, path, g_free);
}

static void
mmm_window_close (MmmWindow *self, gpointer data)
{
  /* Modified is cleared so the second delete-event passes the guard. */
  mmm_document_set_modified (self->document, FALSE);
  gtk_widget_destroy (GTK_WIDGET (self));
}

gboolean
mmm_window_delete_event_cb (GtkWidget *widget, GdkEvent *event, MmmWindow *self)
{
  if (!mmm_document_get_modified (self->document))
    return GDK_EVENT_PROPAGATE;
  mmm_window_guard_then (self, mmm_window_close, NULL, NULL);
  return GDK_EVENT_STOP;
}

/* Exports ---------------------------------------------------------------- */

static void
mmm_window_export_results_response_cb (GtkNativeDialog *dialog, int response, MmmWindow *self)
{
  g_autofree char *path = NULL;
  g_autoptr (GError) error = NULL;

  if (response == GTK_RESPONSE_ACCEPT)
    path = gtk_file_chooser_get_filename (GTK_FILE_CHOOSER (dialog));
  g_object_unref (dialog);
  if (path == NULL || self->result == NULL)
    return;
  if (!mmm_result_export_file (self->result, path, &error))
    mmm_window_show_error (self, _ ("The results could not be exported"), error);
}

static void
mmm_window_export_results_action_cb (GSimpleAction *action, GVariant *param, gpointer user_data)
{
  MmmWindow *self = MMM_WINDOW (user_data);
  static const char *const csv[] = { "*.csv", NULL };
  static const char *const json[] = { "*.json", NULL };
  GtkFileChooserNative *dialog
      = gtk_file_chooser_native_new (_ ("Export Results"), GTK_WINDOW (self),
                                     GTK_FILE_CHOOSER_ACTION_SAVE, _ ("_Export"), _ ("_Cancel"));

  gtk_file_chooser_set_do_overwrite_confirmation (GTK_FILE_CHOOSER (dialog), TRUE);
  gtk_file_chooser_add_filter (GTK_FILE_CHOOSER (dialog),
                               mmm_window_filter (_ ("Grid points (CSV)"), csv));
  gtk_file_chooser_add_filter (GTK_FILE_CHOOSER (dialog),
                               mmm_window_filter (_ ("KPIs (JSON)"), json));
  gtk_file_chooser_set_current_name (GTK_FILE_CHOOSER (dialog), "results.csv");
  g_signal_connect (dialog, "response", G_CALLBACK (mmm_window_export_results_response_cb), self);
  gtk_native_dialog_show (GTK_NATIVE_DIALOG (dialog));
}

static void
mmm_window_export_plot_response_cb (GtkNativeDialog *dialog, int response, MmmWindow *self)
{
  g_autofree char *path = NULL;
  g_autoptr (GError) error = NULL;
  MmmPlotFormat format;
  MmmError core_error = { 0 };

  if (response == GTK_RESPONSE_ACCEPT)
    path = gtk_file_chooser_get_filename (GTK_FILE_CHOOSER (dialog));
  g_object_unref (dialog);
  if (path == NULL)
    return;
  if (mmm_plot_format_from_name (path, &format, &core_error) != MMM_OK)
    {
      g_set_error (&error, G_IO_ERROR, G_IO_ERROR_INVALID_FILENAME, "%s",
                   _ ("Name the file .png, .svg or .pdf"));
      mmm_window_show_error (self, _ ("The plot could not be exported"), error);
      return;
    }
  if (!mmm_plot_area_export (mmm_plot_panel_get_current (self->plot_panel), path, format, &error))
    mmm_window_show_error (self, _ ("The plot could not be exported"), error);
}

static void
mmm_window_export_plot_action_cb (GSimpleAction *action, GVariant *param, gpointer user_data)
{
  MmmWindow *self = MMM_WINDOW (user_data);
  static const char *const images[] = { "*.png", "*.svg", "*.pdf", NULL };
  MmmPlotArea *area = mmm_plot_panel_get_current (self->plot_panel);
  GtkFileChooserNative *dialog
      = gtk_file_chooser_native_new (_ ("Export Plot"), GTK_WINDOW (self),
                                     GTK_FILE_CHOOSER_ACTION_SAVE, _ ("_Export"), _ ("_Cancel"));
  g_autofree char *name
      = g_strdup_printf ("%s.png", mmm_plot_kind_name (mmm_plot_area_get_kind (area)));

  gtk_file_chooser_set_do_overwrite_confirmation (GTK_FILE_CHOOSER (dialog), TRUE);
  gtk_file_chooser_add_filter (GTK_FILE_CHOOSER (dialog),
                               mmm_window_filter (_ ("PNG, SVG or PDF"), images));
  gtk_file_chooser_set_current_name (GTK_FILE_CHOOSER (dialog), name);
  g_signal_connect (dialog, "response", G_CALLBACK (mmm_window_export_plot_response_cb), self);
  gtk_native_dialog_show (GTK_NATIVE_DIALOG (dialog));
}

static void
mmm_window_export_report_response_cb (GtkNativeDialog *dialog, int response, MmmWindow *self)
{
  g_autofree char *path = NULL;
  g_autoptr (GError) error = NULL;

  if (response == GTK_RESPONSE_ACCEPT)
    path = gtk_file_chooser_get_filename (GTK_FILE_CHOOSER (dialog));
  g_object_unref (dialog);
  if (path == NULL || self->result == NULL)
    return;
  /* Six pages of vector drawing: well under a second, so no background task. */
  if (!mmm_result_export_report (self->result, path, &error))
    mmm_window_show_error (self, _ ("The report could not be exported"), error);
}

static void
mmm_window_export_report_action_cb (GSimpleAction *action, GVariant *param, gpointer user_data)
{
  MmmWindow *self = MMM_WINDOW (user_data);
  static const char *const pdf[] = { "*.pdf", NULL };
  GtkFileChooserNative *dialog
      = gtk_file_chooser_native_new (_ ("Export Report"), GTK_WINDOW (self),
                                     GTK_FILE_CHOOSER_ACTION_SAVE, _ ("_Export"), _ ("_Cancel"));

  gtk_file_chooser_set_do_overwrite_confirmation (GTK_FILE_CHOOSER (dialog), TRUE);
  gtk_file_chooser_add_filter (GTK_FILE_CHOOSER (dialog), mmm_window_filter (_ ("PDF"), pdf));
  gtk_file_chooser_set_current_name (GTK_FILE_CHOOSER (dialog), "report.pdf");
  g_signal_connect (dialog, "response", G_CALLBACK (mmm_window_export_report_response_cb), self);
  gtk_native_dialog_show (GTK_NATIVE_DIALOG (dialog));
}

const GActionEntry mmm_window_file_actions[] = {
  { "new", mmm_window_new_action_cb, NULL, NULL, NULL, { 0 } },
  { "open", mmm_window_open_action_cb, NULL, NULL, NULL, { 0 } },
  { "save", mmm_window_save_action_cb, NULL, NULL, NULL, { 0 } },
  { "save-as", mmm_window_save_as_action_cb, NULL, NULL, NULL, { 0 } },
  { "export-results", mmm_window_export_results_action_cb, NULL, NULL, NULL, { 0 } },
  { "export-plot", mmm_window_export_plot_action_cb, NULL, NULL, NULL, { 0 } },
  { "export-report", mmm_window_export_report_action_cb, NULL, NULL, NULL, { 0 } },
};
const gsize mmm_window_n_file_actions = G_N_ELEMENTS (mmm_window_file_actions);

/* Drag and drop ---------------------------------------------------------- */

typedef struct
{
  MmmWindow *self;
  char *path;
} MmmWindowTyreDrop;

static void
mmm_window_tyre_drop_response_cb (GtkDialog *dialog, int response, MmmWindowTyreDrop *drop)
{
  gboolean sidecar
      = mmm_document_get_setup (drop->self->document)->vehicle_type == MMM_VEHICLE_SIDECAR;

  gtk_widget_destroy (GTK_WIDGET (dialog));
  for (int i = 0; i < (sidecar ? 3 : 2); i++)
    {
      g_autoptr (GError) error = NULL;
      /* Response ids are bit sets: 1 front, 2 rear, 4 side (a sidecar's wheel). */
      if (response <= 0 || !(response & (1 << i)))
        continue;
      MmmTyreEditor *editor
          = sidecar ? mmm_sidecar_panel_get_tyre_editor (drop->self->sidecar_panel,
                                                         (MmmAxle)(MMM_AXLE_SIDECAR_FRONT + i))
                    : mmm_vehicle_panel_get_tyre_editor (drop->self->vehicle_panel, (MmmAxle)i);
      if (!mmm_tyre_editor_load_tir (editor, drop->path, &error))
        {
          mmm_window_show_error (drop->self, _ ("The tyre file could not be read"), error);
          break;
        }
    }
  g_object_unref (drop->self);
  g_free (drop->path);
  g_free (drop);
}

static void
mmm_window_ask_tyre_axle (MmmWindow *self, const char *path)
{
  MmmWindowTyreDrop *drop = g_new0 (MmmWindowTyreDrop, 1);
  g_autofree char *name = g_path_get_basename (path);
  gboolean sidecar = mmm_document_get_setup (self->document)->vehicle_type == MMM_VEHICLE_SIDECAR;
  GtkWidget *dialog = gtk_message_dialog_new (
      GTK_WINDOW (self), GTK_DIALOG_MODAL | GTK_DIALOG_DESTROY_WITH_PARENT, GTK_MESSAGE_QUESTION,
      GTK_BUTTONS_NONE, sidecar ? _ ("Use “%s” on which wheel?") : _ ("Use “%s” on which axle?"),
      name);

  drop->self = g_object_ref (self);
  drop->path = g_strdup (path);
  if (sidecar)
    gtk_dialog_add_buttons (GTK_DIALOG (dialog), _ ("_Cancel"), GTK_RESPONSE_CANCEL, _ ("_Front"),
                            1, _ ("_Rear"), 2, _ ("_Side"), 4, _ ("_All"), 7, NULL);
  else
    gtk_dialog_add_buttons (GTK_DIALOG (dialog), _ ("_Cancel"), GTK_RESPONSE_CANCEL, _ ("_Front"),
                            1, _ ("_Rear"), 2, _ ("_Both"), 3, NULL);
  g_signal_connect (dialog, "response", G_CALLBACK (mmm_window_tyre_drop_response_cb), drop);
  gtk_widget_show (dialog);
}

static void
mmm_window_drag_data_received_cb (GtkWidget *widget, GdkDragContext *context, int x, int y,
                                  GtkSelectionData *data, guint info, guint time, MmmWindow *self)
{
  g_auto (GStrv) uris = gtk_selection_data_get_uris (data);
  gboolean handled = FALSE;

  for (int i = 0; uris != NULL && uris[i] != NULL && !handled; i++)
    {
      char *path = g_filename_from_uri (uris[i], NULL, NULL);
      if (path == NULL)
        continue;
      g_autofree char *lower = g_ascii_strdown (path, -1);
      if (g_str_has_suffix (lower, ".yaml") || g_str_has_suffix (lower, ".yml"))
        {
          mmm_window_guard_then (self, mmm_window_open_path, path, g_free);
          handled = TRUE;
          continue;
        }
      if (g_str_has_suffix (lower, ".tir"))
        {
          mmm_window_ask_tyre_axle (self, path);
          handled = TRUE;
        }
      g_free (path);
    }
  gtk_drag_finish (context, handled, FALSE, time);
}

void
mmm_window_files_init (MmmWindow *self)
{
  gtk_drag_dest_set (GTK_WIDGET (self), GTK_DEST_DEFAULT_ALL, NULL, 0, GDK_ACTION_COPY);
  gtk_drag_dest_add_uri_targets (GTK_WIDGET (self));
  g_signal_connect (self, "drag-data-received", G_CALLBACK (mmm_window_drag_data_received_cb),
                    self);
}
