#include "mmm-application.h"

#include <glib/gi18n.h>
#include <stdio.h>

#include "mmm-config.h"
#include "mmm-data-path.h"
#include "mmm-screenshot.h"
#include "mmm-window.h"

/* How long screenshot mode waits for the result before giving up, seconds. */
#define MMM_APPLICATION_SCREENSHOT_TIMEOUT_S 300

struct _MmmApplication
{
  GtkApplication parent_instance;

  char *setup_path;      /* --setup */
  char *screenshot_path; /* --screenshot */
  int width, height;     /* --size, 0 = default */
  int exit_status;
  guint screenshot_timeout_id;
};

G_DEFINE_FINAL_TYPE (MmmApplication, mmm_application, GTK_TYPE_APPLICATION)

static const GOptionEntry mmm_application_options[] = {
  { "setup", 's', 0, G_OPTION_ARG_FILENAME, NULL, N_ ("Open this setup file"), N_ ("FILE.yaml") },
  { "screenshot", 0, 0, G_OPTION_ARG_FILENAME, NULL,
    N_ ("Run, save the window as a PNG image and quit"), N_ ("OUT.png") },
  { "size", 0, 0, G_OPTION_ARG_STRING, NULL,
    N_ ("Outer window size for --screenshot, header bar included"), N_ ("WxH") },
  { "version", 0, 0, G_OPTION_ARG_NONE, NULL, N_ ("Print the version and quit"), NULL },
  { NULL, 0, 0, 0, NULL, NULL, NULL },
};

static void
mmm_application_finish_screenshot (MmmApplication *self, int status)
{
  self->exit_status = status;
  g_clear_handle_id (&self->screenshot_timeout_id, g_source_remove);
  g_application_quit (G_APPLICATION (self));
}

static gboolean
mmm_application_capture_tick_cb (GtkWidget *widget, GdkFrameClock *clock, gpointer user_data)
{
  MmmApplication *self = MMM_APPLICATION (user_data);
  g_autoptr (GError) error = NULL;
  int *frames = g_object_get_data (G_OBJECT (widget), "mmm-screenshot-frames");

  /* Two frames: the first lays out the new KPI texts, the second paints. */
  if (++*frames < 2)
    return G_SOURCE_CONTINUE;
  if (!mmm_screenshot_save (widget, self->screenshot_path, &error))
    {
      g_printerr ("mmm: %s\n", error->message);
      mmm_application_finish_screenshot (self, 1);
    }
  else
    mmm_application_finish_screenshot (self, 0);
  return G_SOURCE_REMOVE;
}

static void
mmm_application_result_changed_cb (MmmWindow *window, MmmApplication *self)
{
  g_object_set_data_full (G_OBJECT (window), "mmm-screenshot-frames", g_new0 (int, 1), g_free);
  g_signal_handlers_disconnect_by_data (window, self);
  gtk_widget_add_tick_callback (GTK_WIDGET (window), mmm_application_capture_tick_cb, self, NULL);
  gtk_widget_queue_draw (GTK_WIDGET (window));
}

static void
mmm_application_run_failed_cb (MmmWindow *window, const GError *error, MmmApplication *self)
{
  g_printerr ("mmm: %s\n", error->message);
  mmm_application_finish_screenshot (self, 1);
}

static gboolean
mmm_application_screenshot_timeout_cb (gpointer user_data)
{
  MmmApplication *self = MMM_APPLICATION (user_data);

  self->screenshot_timeout_id = 0;
  g_printerr ("mmm: %s\n", _ ("no result within the time limit"));
  mmm_application_finish_screenshot (self, 1);
  return G_SOURCE_REMOVE;
}

static void
mmm_application_open_setup (MmmApplication *self, const char *path)
{
  MmmWindow *window = mmm_window_new (GTK_APPLICATION (self));
  g_autoptr (GError) error = NULL;

  if (self->width > 0 && self->height > 0)
    mmm_screenshot_set_outer_size (GTK_WINDOW (window), self->width, self->height);
  if (self->screenshot_path != NULL)
    {
      g_signal_connect (window, "result-changed", G_CALLBACK (mmm_application_result_changed_cb),
                        self);
      g_signal_connect (window, "run-failed", G_CALLBACK (mmm_application_run_failed_cb), self);
      self->screenshot_timeout_id = g_timeout_add_seconds (
          MMM_APPLICATION_SCREENSHOT_TIMEOUT_S, mmm_application_screenshot_timeout_cb, self);
    }
  gtk_window_present (GTK_WINDOW (window));

  if (path == NULL)
    return;
  if (!mmm_window_load_file (window, path, &error))
    {
      if (self->screenshot_path != NULL)
        {
          g_printerr ("mmm: %s\n", error->message);
          mmm_application_finish_screenshot (self, 1);
          return;
        }
      GtkWidget *dialog
          = gtk_message_dialog_new (GTK_WINDOW (window), GTK_DIALOG_MODAL, GTK_MESSAGE_ERROR,
                                    GTK_BUTTONS_CLOSE, "%s", _ ("The setup could not be opened"));
      gtk_message_dialog_format_secondary_text (GTK_MESSAGE_DIALOG (dialog), "%s", error->message);
      g_signal_connect (dialog, "response", G_CALLBACK (gtk_widget_destroy), NULL);
      gtk_widget_show (dialog);
    }
}

static void
mmm_application_activate (GApplication *application)
{
  MmmApplication *self = MMM_APPLICATION (application);
  char bundled[4096];

  /* With no file named, the bundled Formula SAE car: something to look at at once. */
  mmm_application_open_setup (
      self, self->setup_path != NULL ? self->setup_path
                                     : mmm_data_path ("setups/fsae.yaml", bundled, sizeof bundled));
}

static void
mmm_application_open (GApplication *application, GFile **files, int n_files, const char *hint)
{
  for (int i = 0; i < n_files; i++)
    {
      g_autofree char *path = g_file_get_path (files[i]);
      mmm_application_open_setup (MMM_APPLICATION (application), path);
    }
}

static int
mmm_application_handle_local_options (GApplication *application, GVariantDict *options)
{
  MmmApplication *self = MMM_APPLICATION (application);
  g_autofree char *size = NULL;

  if (g_variant_dict_contains (options, "version"))
    {
      g_print ("mmm %s\n", MMM_VERSION);
      return 0;
    }
  g_variant_dict_lookup (options, "setup", "^ay", &self->setup_path);
  g_variant_dict_lookup (options, "screenshot", "^ay", &self->screenshot_path);
  if (g_variant_dict_lookup (options, "size", "s", &size)
      && (sscanf (size, "%dx%d", &self->width, &self->height) != 2 || self->width < 200
          || self->height < 200))
    {
      g_printerr ("mmm: %s\n", _ ("--size takes WIDTHxHEIGHT, e.g. 1366x768"));
      return 2;
    }
  return -1;
}

static void
mmm_application_quit_action_cb (GSimpleAction *action, GVariant *param, gpointer user_data)
{
  /* Closing each window passes through its unsaved-changes guard. */
  for (GList *l = gtk_application_get_windows (GTK_APPLICATION (user_data)); l != NULL;)
    {
      GList *next = l->next;
      gtk_window_close (GTK_WINDOW (l->data));
      l = next;
    }
}

static void
mmm_application_about_action_cb (GSimpleAction *action, GVariant *param, gpointer user_data)
{
  static const char *const authors[] = { "The mmm developers", NULL };

  gtk_show_about_dialog (gtk_application_get_active_window (GTK_APPLICATION (user_data)),
                         "program-name", "mmm", "logo-icon-name", MMM_APPLICATION_ID, "version",
                         MMM_VERSION, "comments",
                         _ ("Milliken Moment Diagrams and handling KPIs from a "
                            "vehicle model and Magic Formula 6.1 tyres"),
                         "license-type", GTK_LICENSE_GPL_3_0, "authors", authors,
                         /* TRANSLATORS: your name(s), one per line */
                         "translator-credits", _ ("translator-credits"), NULL);
}

static const GActionEntry mmm_application_actions[] = {
  { "quit", mmm_application_quit_action_cb, NULL, NULL, NULL, { 0 } },
  { "about", mmm_application_about_action_cb, NULL, NULL, NULL, { 0 } },
};

static void
mmm_application_startup (GApplication *application)
{
  static const struct
  {
    const char *action;
    const char *accels[3];
  } accels[] = {
    { "app.quit", { "<Primary>q", NULL } },
    { "win.new", { "<Primary>n", NULL } },
    { "win.open", { "<Primary>o", NULL } },
    { "win.save", { "<Primary>s", NULL } },
    { "win.save-as", { "<Primary><Shift>s", NULL } },
    { "win.run", { "<Primary>r", "F5", NULL } },
    { "win.cancel", { "Escape", NULL } },
    { "win.set-baseline", { "<Primary>b", NULL } },
    { "win.export-results", { "<Primary>e", NULL } },
    { "win.export-report", { "<Primary><Shift>e", NULL } },
    { "win.show-help-overlay", { "<Primary>question", NULL } },
    { "win.show-inputs", { "F9", NULL } },
    { "win.show-menu", { "F10", NULL } },
    { "win.study", { "<Primary><Shift>d", NULL } },
    { "win.live", { "<Primary>l", NULL } },
  };

  G_APPLICATION_CLASS (mmm_application_parent_class)->startup (application);

  g_action_map_add_action_entries (G_ACTION_MAP (application), mmm_application_actions,
                                   G_N_ELEMENTS (mmm_application_actions), application);
  for (gsize i = 0; i < G_N_ELEMENTS (accels); i++)
    gtk_application_set_accels_for_action (GTK_APPLICATION (application), accels[i].action,
                                           accels[i].accels);

  g_autoptr (GtkCssProvider) css = gtk_css_provider_new ();
  gtk_css_provider_load_from_resource (css, "/org/mmm/Mmm/ui/style.css");
  gtk_style_context_add_provider_for_screen (gdk_screen_get_default (), GTK_STYLE_PROVIDER (css),
                                             GTK_STYLE_PROVIDER_PRIORITY_APPLICATION);
  gtk_window_set_default_icon_name (MMM_APPLICATION_ID);
}

static void
mmm_application_finalize (GObject *object)
{
  MmmApplication *self = MMM_APPLICATION (object);

  g_clear_handle_id (&self->screenshot_timeout_id, g_source_remove);
  g_free (self->setup_path);
  g_free (self->screenshot_path);
  G_OBJECT_CLASS (mmm_application_parent_class)->finalize (object);
}

static void
mmm_application_class_init (MmmApplicationClass *klass)
{
  GApplicationClass *app_class = G_APPLICATION_CLASS (klass);

  G_OBJECT_CLASS (klass)->finalize = mmm_application_finalize;
  app_class->startup = mmm_application_startup;
  app_class->activate = mmm_application_activate;
  app_class->open = mmm_application_open;
  app_class->handle_local_options = mmm_application_handle_local_options;
}

static void
mmm_application_init (MmmApplication *self)
{
  g_application_add_main_option_entries (G_APPLICATION (self), mmm_application_options);
  g_application_set_option_context_parameter_string (G_APPLICATION (self), _ ("[FILE.yaml]"));
}

MmmApplication *
mmm_application_new (void)
{
  /* Non-unique: each invocation (tests, screenshots, a second setup) is its own
   * process and needs no session bus. */
  return g_object_new (MMM_TYPE_APPLICATION, "application-id", MMM_APPLICATION_ID, "flags",
                       G_APPLICATION_HANDLES_OPEN | G_APPLICATION_NON_UNIQUE, "resource-base-path",
                       "/org/mmm/Mmm", NULL);
}

int
mmm_application_get_exit_status (MmmApplication *self)
{
  g_return_val_if_fail (MMM_IS_APPLICATION (self), 1);
  return self->exit_status;
}
