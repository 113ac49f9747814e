/* The real window under Xvfb: loads the bundled car, runs, and checks what a
 * user would see. Checks do not depend on font rendering: KPI texts against
 * mmm-cli's numbers, plot pixels against each other, colours by hue class.
 *
 *   test-gui            the main scenario (LANG=C)
 *   test-gui --locale   translated labels and locale numbers, under the
 *                       locale the caller set (run-in-locale.sh) */
#include <glib/gi18n.h>
#include <glib/gstdio.h>
#include <gtk/gtk.h>
#include <locale.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mmm-i18n.h"
#include "mmm-kpi-panel.h"
#include "mmm-report-pages.h"
#include "mmm-result-export.h"
#include "mmm-screenshot.h"
#include "mmm-window.h"
#include "test-gui.h"

int test_failures;

static void
test_result_changed_cb (MmmWindow *window, TestState *state)
{
  state->results++;
}

static void
test_run_failed_cb (MmmWindow *window, const GError *error, TestState *state)
{
  g_printerr ("run failed: %s\n", error->message);
  state->failures++;
}

static void
test_count_cb (int *counter)
{
  (*counter)++;
}

static gboolean
test_timeout_cb (gpointer data)
{
  *(gboolean *)data = TRUE;
  return G_SOURCE_REMOVE;
}

/* Iterates the main loop until *counter exceeds before, or the timeout. */
gboolean
test_wait_for_count (const int *counter, int before, double timeout_s)
{
  gboolean timed_out = FALSE;
  guint id = g_timeout_add ((guint)(timeout_s * 1000), test_timeout_cb, &timed_out);

  while (*counter <= before && !timed_out)
    g_main_context_iteration (NULL, TRUE);
  if (!timed_out)
    g_source_remove (id);
  return !timed_out;
}

void
test_pump (double seconds)
{
  gboolean done = FALSE;

  g_timeout_add ((guint)(seconds * 1000), test_timeout_cb, &done);
  while (!done)
    g_main_context_iteration (NULL, TRUE);
}

cairo_surface_t *
test_render (GtkWidget *widget)
{
  int w = gtk_widget_get_allocated_width (widget), h = gtk_widget_get_allocated_height (widget);
  cairo_surface_t *surface = cairo_image_surface_create (CAIRO_FORMAT_ARGB32, w, h);
  cairo_t *cr = cairo_create (surface);

  gtk_widget_draw (widget, cr);
  cairo_destroy (cr);
  cairo_surface_flush (surface);
  return surface;
}

/* Fraction of pixels that differ between two renderings of one widget. */
double
test_difference (cairo_surface_t *a, cairo_surface_t *b)
{
  int w = cairo_image_surface_get_width (a), h = cairo_image_surface_get_height (a);
  long differ = 0;

  if (w != cairo_image_surface_get_width (b) || h != cairo_image_surface_get_height (b))
    return 1.0;
  for (int y = 0; y < h; y++)
    {
      const guint32 *ra = (const guint32 *)(cairo_image_surface_get_data (a)
                                            + y * cairo_image_surface_get_stride (a));
      const guint32 *rb = (const guint32 *)(cairo_image_surface_get_data (b)
                                            + y * cairo_image_surface_get_stride (b));
      for (int x = 0; x < w; x++)
        differ += ra[x] != rb[x];
    }
  return (double)differ / ((double)w * h);
}

void
test_save_failure_image (cairo_surface_t *surface, const char *name)
{
  const char *dir = g_getenv ("MMM_TEST_OUTPUT_DIR");
  g_autofree char *path = g_build_filename (dir != NULL ? dir : ".", name, NULL);

  cairo_surface_write_to_png (surface, path);
  g_printerr ("actual image written to %s\n", path);
}

/* A JSON number after "key": in mmm-cli's kpi.json, within the object
 * that starts at section. */
static gboolean
test_json_number (const char *json, const char *section, const char *key, double *value)
{
  g_autofree char *section_pattern = g_strdup_printf ("\"%s\"", section);
  g_autofree char *key_pattern = g_strdup_printf ("\"%s\": {\"available\": true, \"value\": ", key);
  const char *s = strstr (json, section_pattern);
  const char *k = s != NULL ? strstr (s, key_pattern) : NULL;

  if (k == NULL)
    return FALSE;
  *value = g_ascii_strtod (k + strlen (key_pattern), NULL);
  return TRUE;
}

static void
test_kpis_match_cli (MmmWindow *window, const char *setup_path)
{
  const char *cli = g_getenv ("MMM_CLI");
  g_autofree char *dir = g_dir_make_tmp ("mmm-gui-XXXXXX", NULL);
  g_autofree char *json_path = g_build_filename (dir, "kpi.json", NULL);
  g_autofree char *json = NULL;
  const char *argv[] = { cli, "run", setup_path, "--out", dir, "--quiet", NULL };
  int status = -1;
  MmmKpiPanel *kpis = mmm_window_get_kpi_panel (window);
  static const struct
  {
    const char *section, *json_key, *panel_key;
    int digits;
    const char *unit;
  } pairs[] = {
    { "limit", "grip_g", "limit.grip", 3, "g" },
    { "limit", "balance_nm", "limit.balance", 0, "N·m" },
    { "corner_entry", "control_nm_per_deg", "entry.control", 1, "N·m/deg" },
    { "corner_entry", "stability_nm_per_deg", "entry.stability", 1, "N·m/deg" },
  };

  if (cli == NULL)
    return;
  CHECK (g_spawn_sync (NULL, (char **)argv, NULL, G_SPAWN_STDOUT_TO_DEV_NULL, NULL, NULL, NULL,
                       NULL, &status, NULL)
             && status == 0,
         "mmm-cli run failed");
  CHECK (g_file_get_contents (json_path, &json, NULL, NULL), "no %s", json_path);
  for (gsize i = 0; json != NULL && i < G_N_ELEMENTS (pairs); i++)
    {
      double value = NAN;
      CHECK (test_json_number (json, pairs[i].section, pairs[i].json_key, &value), "%s.%s",
             pairs[i].section, pairs[i].json_key);
      g_autofree char *expected
          = g_strdup_printf ("%.*f %s", pairs[i].digits, value, _ (pairs[i].unit));
      const char *shown = mmm_kpi_panel_get_value_text (kpis, pairs[i].panel_key);
      CHECK (g_strcmp0 (shown, expected) == 0, "%s shows %s, mmm-cli gives %s", pairs[i].panel_key,
             shown, expected);
    }
  g_remove (json_path);
  g_autofree char *grid = g_build_filename (dir, "grid.csv", NULL);
  g_autofree char *steady = g_build_filename (dir, "steady_state.csv", NULL);
  g_remove (grid);
  g_remove (steady);
  g_rmdir (dir);
}

/* Pixels of the gradients' hue families in rect of surface. */
static void
test_count_colours (cairo_surface_t *surface, GdkRectangle rect, long *reds, long *greens,
                    long *blues)
{
  *reds = *greens = *blues = 0;
  for (int y = rect.y; y < rect.y + rect.height; y++)
    for (int x = rect.x; x < rect.x + rect.width; x++)
      {
        guint32 p = ((const guint32 *)(cairo_image_surface_get_data (surface)
                                       + y * cairo_image_surface_get_stride (surface)))[x];
        int r = (p >> 16) & 0xff, g = (p >> 8) & 0xff, b = p & 0xff;
        if (r > 150 && r > g + 60 && r > b + 20)
          (*reds)++;
        else if (g > r + 40 && g > b + 10)
          (*greens)++;
        else if (b > r + 40 && b > g + 10)
          (*blues)++;
      }
}

void
test_screenshot_shows_diagram (MmmWindow *window, const char *name)
{
  g_autofree char *path = test_output_path (name);
  g_autoptr (GError) error = NULL;
  GtkWidget *plot = GTK_WIDGET (
      mmm_plot_panel_get_area (mmm_window_get_plot_panel (window), MMM_PLOT_KIND_MMD));
  GdkRectangle rect = { 0 };
  long reds, greens, blues;

  CHECK (mmm_screenshot_save (GTK_WIDGET (window), path, &error), "%s",
         error != NULL ? error->message : "");
  cairo_surface_t *shot = cairo_image_surface_create_from_png (path);
  CHECK (cairo_surface_status (shot) == CAIRO_STATUS_SUCCESS, "screenshot unreadable");
  if (cairo_surface_status (shot) != CAIRO_STATUS_SUCCESS)
    {
      cairo_surface_destroy (shot);
      return;
    }
  test_window_fits_screen (window);
  /* The PNG is the window's frame: header bar and content, no shadow. */
  GdkRectangle frame;
  mmm_screenshot_get_frame (GTK_WIDGET (window), &frame);
  CHECK (cairo_image_surface_get_width (shot) == frame.width
             && cairo_image_surface_get_height (shot) == frame.height,
         "screenshot %d×%d, frame %d×%d", cairo_image_surface_get_width (shot),
         cairo_image_surface_get_height (shot), frame.width, frame.height);
  CHECK (abs (cairo_image_surface_get_width (shot) - TEST_WIDTH) <= 24, "width %d",
         cairo_image_surface_get_width (shot));
  gtk_widget_translate_coordinates (plot, GTK_WIDGET (window), 0, 0, &rect.x, &rect.y);
  rect.x -= frame.x;
  rect.y -= frame.y;
  rect.width = gtk_widget_get_allocated_width (plot);
  rect.height = gtk_widget_get_allocated_height (plot);
  test_count_colours (shot, rect, &reds, &greens, &blues);
  /* Iso-δ lines run pink to red, iso-β green to blue: all three families show. */
  gboolean ok = reds > 200 && greens > 200 && blues > 200;
  CHECK (ok, "plot colours: %ld red, %ld green, %ld blue pixels", reds, greens, blues);
  if (!ok)
    {
      g_autofree char *failed = g_strconcat ("failed-", name, NULL);
      test_save_failure_image (shot, failed);
    }
  cairo_surface_destroy (shot);
}

void
test_window_fits_screen (MmmWindow *window)
{
  GtkWidget *widget = GTK_WIDGET (window);
  GdkRectangle frame;

  /* A 1366×768 laptop: the frame (header bar included) fits the screen, and
   * the toplevel's allocation adds at most the CSD shadow / resize border. */
  gtk_container_check_resize (GTK_CONTAINER (widget));
  mmm_screenshot_get_frame (widget, &frame);
  int shadow = gtk_widget_get_allocated_height (widget) - frame.height;
  CHECK (frame.height <= TEST_HEIGHT, "window is %d px tall with its header bar", frame.height);
  CHECK (frame.width <= TEST_WIDTH, "window is %d px wide", frame.width);
  CHECK (shadow >= 0 && shadow <= 2 * 24, "toplevel %d px tall for a %d px frame",
         gtk_widget_get_allocated_height (widget), frame.height);
}

static void
test_find_menu_button (GtkWidget *widget, gpointer data)
{
  GtkWidget **found = data;

  if (GTK_IS_MENU_BUTTON (widget) && gtk_menu_button_get_menu_model (GTK_MENU_BUTTON (widget)))
    *found = widget;
}

/* F10's action (win.show-menu) opens the primary menu and closes it again. */
static void
test_show_menu (MmmWindow *window)
{
  GtkWidget *button = NULL;

  gtk_container_foreach (GTK_CONTAINER (gtk_window_get_titlebar (GTK_WINDOW (window))),
                         test_find_menu_button, &button);
  CHECK (button != NULL, "no primary menu button");
  if (button == NULL)
    return;
  g_action_group_activate_action (G_ACTION_GROUP (window), "show-menu", NULL);
  test_pump (0.1);
  CHECK (gtk_toggle_button_get_active (GTK_TOGGLE_BUTTON (button)), "show-menu did not open it");
  g_action_group_activate_action (G_ACTION_GROUP (window), "show-menu", NULL);
  test_pump (0.1);
  CHECK (!gtk_toggle_button_get_active (GTK_TOGGLE_BUTTON (button)), "show-menu did not close it");
}

char *
test_output_path (const char *name)
{
  const char *dir = g_getenv ("MMM_TEST_OUTPUT_DIR");
  return g_build_filename (dir != NULL ? dir : ".", name, NULL);
}

static gsize
test_file_size (const char *path)
{
  g_autofree char *contents = NULL;
  gsize length = 0;

  if (!g_file_get_contents (path, &contents, &length, NULL))
    return 0;
  return length;
}

/* The PDF report of the current result: the pages of `mmm-cli report`, counted by pdfinfo. */
static void
test_report (MmmWindow *window)
{
  g_autoptr (GError) error = NULL;
  g_autofree char *path = test_output_path ("gui-report.pdf");
  g_autofree char *info = NULL;
  const char *argv[] = { "pdfinfo", path, NULL };
  int status = -1;

  CHECK (g_action_group_get_action_enabled (G_ACTION_GROUP (window), "export-report"),
         "Export Report disabled with a result");
  CHECK (mmm_result_export_report (mmm_window_get_result (window), path, &error), "%s",
         error != NULL ? error->message : "");
  if (!g_spawn_sync (NULL, (char **)argv, NULL, G_SPAWN_SEARCH_PATH | G_SPAWN_STDERR_TO_DEV_NULL,
                     NULL, NULL, &info, NULL, &status, NULL))
    return; /* no pdfinfo here: the export itself was checked */
  const char *pages = info != NULL ? strstr (info, "Pages:") : NULL;
  int n = pages != NULL ? atoi (pages + strlen ("Pages:")) : -1;
  CHECK (status == 0 && n == MMM_REPORT_PAGES, "the report has %d pages, not %d", n,
         MMM_REPORT_PAGES);
}

/* The exported KPIs are the CLI's kpi.json and valid JSON: no g_strescape octal escapes of
 * β, δ or °, no bare nan. json.load when python3 is here, else those two checks. Takes path. */
static void
test_export_json (char *path)
{
  g_autofree char *owned = path;
  g_autofree char *json = NULL;
  g_autofree char *python = g_find_program_in_path ("python3");

  CHECK (g_file_get_contents (path, &json, NULL, NULL), "cannot read %s", path);
  if (json == NULL)
    return;
  CHECK (g_str_has_prefix (json, "{\n  \"setup\": ") && strstr (json, "\"limit\": {") != NULL,
         "JSON is not kpi.json's layout");
  CHECK (strstr (json, ": nan") == NULL && strstr (json, ": -nan") == NULL, "JSON has a bare nan");
  for (const char *p = strchr (json, '\\'); p != NULL; p = strchr (p + 2, '\\'))
    CHECK (!g_ascii_isdigit (p[1]), "JSON has an octal escape at byte %d", (int)(p - json));
  if (python == NULL)
    return;
  const char *argv[]
      = { python, "-c", "import json,sys; json.load(open(sys.argv[1]))", path, NULL };
  g_autofree char *err = NULL;
  int wait_status = 0;
  g_autoptr (GError) error = NULL;
  CHECK (g_spawn_sync (NULL, (char **)argv, NULL, G_SPAWN_STDOUT_TO_DEV_NULL, NULL, NULL, NULL,
                       &err, &wait_status, &error),
         "python3: %s", error != NULL ? error->message : "");
  CHECK (g_spawn_check_wait_status (wait_status, NULL), "JSON does not parse: %s",
         err != NULL ? err : "");
}

/* The visible plot to PNG, SVG and PDF; the result to CSV and JSON; the PDF report. */
static void
test_exports (MmmWindow *window)
{
  MmmPlotArea *area
      = mmm_plot_panel_get_area (mmm_window_get_plot_panel (window), MMM_PLOT_KIND_MMD);
  static const struct
  {
    const char *name;
    MmmPlotFormat format;
  } plots[] = {
    { "gui-export.png", MMM_PLOT_FORMAT_PNG },
    { "gui-export.svg", MMM_PLOT_FORMAT_SVG },
    { "gui-export.pdf", MMM_PLOT_FORMAT_PDF },
  };

  for (gsize i = 0; i < G_N_ELEMENTS (plots); i++)
    {
      g_autoptr (GError) error = NULL;
      g_autofree char *path = test_output_path (plots[i].name);
      CHECK (mmm_plot_area_export (area, path, plots[i].format, &error), "%s: %s", plots[i].name,
             error != NULL ? error->message : "");
      CHECK (test_file_size (path) > 1000, "%s is (nearly) empty", plots[i].name);
    }
  const char *results[] = { "gui-results.csv", "gui-results.json" };
  for (gsize i = 0; i < G_N_ELEMENTS (results); i++)
    {
      g_autoptr (GError) error = NULL;
      g_autofree char *path = test_output_path (results[i]);
      CHECK (mmm_result_export_file (mmm_window_get_result (window), path, &error), "%s: %s",
             results[i], error != NULL ? error->message : "");
      CHECK (test_file_size (path) > 100, "%s is (nearly) empty", results[i]);
    }
  g_autofree char *csv_path = test_output_path ("gui-results.csv");
  g_autofree char *csv = NULL;
  g_file_get_contents (csv_path, &csv, NULL, NULL);
  CHECK (csv != NULL && g_str_has_prefix (csv, "delta_deg,beta_deg,ay_mps2"), "CSV header");
  CHECK (csv != NULL && strstr (csv, ",nan") == NULL && strstr (csv, "nan,") == NULL,
         "CSV has a nan field");
  test_export_json (test_output_path ("gui-results.json"));
  test_report (window);
}

/* A setup with an error is refused whole, with its line and key named. */
static void
test_bad_setup (MmmWindow *window, const char *good_path)
{
  g_autofree char *text = NULL;
  g_autofree char *bad_path = test_output_path ("gui-bad-setup.yaml");
  g_autoptr (GError) error = NULL;

  CHECK (g_file_get_contents (good_path, &text, NULL, NULL), "cannot read %s", good_path);
  char *mass = text != NULL ? strstr (text, "mass_kg: ") : NULL;
  CHECK (mass != NULL, "no mass_kg in the bundled setup");
  if (mass == NULL)
    return;
  /* Text where a number belongs, on the mass line. */
  memcpy (mass + strlen ("mass_kg: "), "abc", 3);
  CHECK (g_file_set_contents (bad_path, text, -1, NULL), "cannot write %s", bad_path);
  MmmResult *before = mmm_window_get_result (window);
  double mass_before = mmm_document_get_setup (mmm_window_get_document (window))->car.mass_kg;
  CHECK (!mmm_window_load_file (window, bad_path, &error), "a broken setup was accepted");
  CHECK (error != NULL && strstr (error->message, "mass_kg") != NULL
             && strstr (error->message, ":") != NULL,
         "error does not name the key: %s", error != NULL ? error->message : "(none)");
  CHECK (mmm_document_get_setup (mmm_window_get_document (window))->car.mass_kg == mass_before,
         "the broken setup was half-loaded");
  CHECK (mmm_window_get_result (window) == before, "the result was dropped");
  g_print ("bad setup reported as: %s\n", error != NULL ? error->message : "");
  g_remove (bad_path);
}

/* The open message dialog of window (the unsaved-changes guard), or NULL. */
static GtkDialog *
test_find_dialog (GtkWindow *window)
{
  g_autoptr (GList) toplevels = gtk_window_list_toplevels ();

  for (GList *l = toplevels; l != NULL; l = l->next)
    if (GTK_IS_MESSAGE_DIALOG (l->data) && gtk_window_get_transient_for (l->data) == window
        && gtk_widget_get_visible (l->data))
      return GTK_DIALOG (l->data);
  return NULL;
}

/* Closing with unsaved edits asks first: Cancel keeps the window, Discard closes it. */
static void
test_close_guard (TestState *state)
{
  MmmWindow *window = state->window;
  MmmDocument *document = mmm_window_get_document (window);

  mmm_document_changed (document);
  gtk_window_close (GTK_WINDOW (window));
  test_pump (0.3);
  GtkDialog *dialog = test_find_dialog (GTK_WINDOW (window));
  CHECK (dialog != NULL, "no guard dialog on close with unsaved edits");
  if (dialog == NULL)
    return;
  gtk_dialog_response (dialog, GTK_RESPONSE_CANCEL);
  test_pump (0.2);
  CHECK (gtk_widget_get_visible (GTK_WIDGET (window)), "Cancel closed the window");
  CHECK (mmm_document_get_modified (document), "Cancel dropped the edits");

  gtk_window_close (GTK_WINDOW (window));
  test_pump (0.3);
  dialog = test_find_dialog (GTK_WINDOW (window));
  CHECK (dialog != NULL, "no guard dialog the second time");
  if (dialog != NULL)
    gtk_dialog_response (dialog, GTK_RESPONSE_REJECT);
  test_pump (0.2);
  CHECK (gtk_widget_in_destruction (GTK_WIDGET (window))
             || !gtk_widget_get_visible (GTK_WIDGET (window)),
         "Discard did not close the window");
}

static int
test_main_scenario (TestState *state, const char *setup_path)
{
  MmmWindow *window = state->window;
  g_autoptr (GError) error = NULL;

  /* 1. The bundled car loads and runs by itself (live mode). */
  int before = state->results;
  CHECK (mmm_window_load_file (window, setup_path, &error), "%s", error ? error->message : "");
  CHECK (test_wait_for_count (&state->results, before, TEST_TIMEOUT_S), "no result");
  CHECK (state->failures == 0, "run failed");
  test_pump (0.3);
  test_kpis_match_cli (window, setup_path);
  CHECK (g_strcmp0 (mmm_status_panel_get_state (mmm_window_get_status_panel (window)), "Done") == 0,
         "status %s", mmm_status_panel_get_state (mmm_window_get_status_panel (window)));

  /* 2. The screenshot shows the diagram's gradients in the plot area. */
  test_screenshot_shows_diagram (window, "gui-screenshot.png");

  /* 3. Editing an input (the mass spin button) re-runs and changes the plot. */
  GtkWidget *plot = GTK_WIDGET (
      mmm_plot_panel_get_area (mmm_window_get_plot_panel (window), MMM_PLOT_KIND_MMD));
  cairo_surface_t *plot_before = test_render (plot);
  GtkSpinButton *mass = GTK_SPIN_BUTTON (
      mmm_vehicle_panel_get_input (mmm_window_get_vehicle_panel (window), "vehicle.mass.mass_kg"));
  CHECK (mass != NULL && fabs (gtk_spin_button_get_value (mass) - 280.0) < 1e-9,
         "the mass input does not show 280 kg");
  before = state->results;
  gtk_spin_button_set_value (mass, 330.0);
  CHECK (mmm_document_get_modified (mmm_window_get_document (window)), "edit not recorded");
  CHECK (test_wait_for_count (&state->results, before, TEST_TIMEOUT_S), "no live re-run");
  test_pump (0.2);
  cairo_surface_t *plot_after = test_render (plot);
  double changed = test_difference (plot_before, plot_after);
  CHECK (changed > 0.005, "plot unchanged after an edit (%.4f of pixels differ)", changed);
  if (changed <= 0.005)
    test_save_failure_image (plot_after, "gui-plot-after-edit.png");
  cairo_surface_destroy (plot_before);
  cairo_surface_destroy (plot_after);

  /* 4. Baseline: keep this result, edit again, see coloured deltas. */
  g_action_group_activate_action (G_ACTION_GROUP (window), "set-baseline", NULL);
  CHECK (mmm_window_get_baseline (window) == mmm_window_get_result (window), "no baseline");
  before = state->results;
  gtk_spin_button_set_value (mass, 280.0);
  CHECK (test_wait_for_count (&state->results, before, TEST_TIMEOUT_S), "no re-run");
  const char *delta
      = mmm_kpi_panel_get_delta_text (mmm_window_get_kpi_panel (window), "limit.grip");
  CHECK (delta != NULL && g_str_has_prefix (delta, "Δ ") && strcmp (delta, "Δ +0.000") != 0,
         "grip delta '%s'", delta);

  g_autofree char *baseline_shot = test_output_path ("gui-screenshot-baseline.png");
  mmm_screenshot_save (GTK_WIDGET (window), baseline_shot, NULL);

  /* 5. Exports, and a broken setup file that must change nothing. */
  test_exports (window);
  test_bad_setup (window, setup_path);

  /* 6. A long run can be cancelled. */
  MmmDocument *document = mmm_window_get_document (window);
  MmmSetup *setup = mmm_document_edit (document);
  /* About 190 000 points, just inside the setup's limit: seconds of work. */
  setup->simulation.delta_step_deg = 0.2;
  setup->simulation.beta_step_deg = 0.05;
  before = state->results;
  MmmRunner *runner = mmm_window_get_runner (window);
  int progress = 0;
  gulong id = g_signal_connect_swapped (runner, "progress", G_CALLBACK (test_count_cb), &progress);
  mmm_document_changed (document);
  CHECK (test_wait_for_count (&progress, 0, TEST_TIMEOUT_S), "no progress report");
  g_signal_handler_disconnect (runner, id);
  CHECK (mmm_runner_get_running (runner), "the long run is not running");
  g_action_group_activate_action (G_ACTION_GROUP (window), "cancel", NULL);
  test_pump (0.5);
  CHECK (!mmm_runner_get_running (runner), "still running after cancel");
  CHECK (state->results == before, "a cancelled run delivered a result");
  CHECK (g_strcmp0 (mmm_status_panel_get_state (mmm_window_get_status_panel (window)), "Cancelled")
             == 0,
         "status %s", mmm_status_panel_get_state (mmm_window_get_status_panel (window)));

  /* 7. Invalid input blocks the run and marks the field. */
  setup->simulation.delta_step_deg = 5.0;
  setup->simulation.beta_step_deg = 0.5;
  setup->simulation.relaxation = 0.0;
  mmm_document_changed (document);
  GAction *run = g_action_map_lookup_action (G_ACTION_MAP (window), "run");
  CHECK (!g_action_get_enabled (run), "run enabled with an invalid relaxation");
  CHECK (
      g_strcmp0 (mmm_status_panel_get_state (mmm_window_get_status_panel (window)), "Invalid input")
          == 0,
      "status %s", mmm_status_panel_get_state (mmm_window_get_status_panel (window)));
  mmm_window_show_inputs_page (window, MMM_WINDOW_INPUTS_SIMULATION);
  test_pump (0.2);
  g_autofree char *invalid_shot = test_output_path ("gui-screenshot-invalid.png");
  mmm_screenshot_save (GTK_WIDGET (window), invalid_shot, NULL);
  setup->simulation.relaxation = 0.5;
  mmm_document_changed (document);
  CHECK (g_action_get_enabled (run), "run still disabled after fixing the input");

  /* 8. New: an untitled copy of the bundled car, which runs at once. */
  mmm_document_set_modified (document, FALSE);
  before = state->results;
  g_action_group_activate_action (G_ACTION_GROUP (window), "new", NULL);
  CHECK (mmm_document_get_path (document) == NULL, "New has a file");
  CHECK (g_path_is_absolute (mmm_document_get_setup (document)->car.tyre_front.tir_file),
         "New's tyre path is not absolute: %s",
         mmm_document_get_setup (document)->car.tyre_front.tir_file);
  CHECK (test_wait_for_count (&state->results, before, TEST_TIMEOUT_S), "New did not run");
  mmm_window_show_inputs_page (window, MMM_WINDOW_INPUTS_VEHICLE);
  test_pump (0.2);
  g_autofree char *new_shot = test_output_path ("gui-screenshot-new.png");
  mmm_screenshot_save (GTK_WIDGET (window), new_shot, NULL);

  /* 9. A sidecar: its own input panel, KPIs for both turn directions. */
  test_sidecar_scenario (state);

  /* 10. Last: the guard before closing (the window is gone afterwards). */
  test_close_guard (state);
  return test_failures;
}

/* Translated labels (the caller chose the language) and numbers in the
 * locale's format, with the setup still read correctly. */
static int
test_locale_scenario (TestState *state, const char *setup_path)
{
  g_autoptr (GError) error = NULL;
  const char *ready = _ ("Ready");
  const char *language = g_getenv ("MMM_TEST_LANGUAGE");

  CHECK (strcmp (ready, "Ready") != 0, "\"Ready\" is not translated for %s", language);
  CHECK (strcmp (_ ("Roll gradient"), "Roll gradient") != 0, "\"Roll gradient\" is not translated");
  /* The plot's texts (MmmPlotStrings) and the core's reasons (MMM_N_) too. */
  CHECK (strcmp (_ ("Yaw moment diagram"), "Yaw moment diagram") != 0,
         "the plot title is not translated");
  CHECK (strcmp (_ ("no valid point on the grid"), "no valid point on the grid") != 0,
         "a core KPI reason is not translated");
  int before = state->results;
  CHECK (mmm_window_load_file (state->window, setup_path, &error), "%s",
         error ? error->message : "");
  CHECK (test_wait_for_count (&state->results, before, TEST_TIMEOUT_S), "no result");
  test_pump (0.3);
  const char *done = mmm_status_panel_get_state (mmm_window_get_status_panel (state->window));
  CHECK (strcmp (done, "Done") != 0 && strcmp (done, _ ("Done")) == 0, "status '%s'", done);
  /* The same numbers as mmm-cli, printed with the locale's decimal separator
   * (the setup file itself is read in the C locale). */
  test_kpis_match_cli (state->window, setup_path);
  const char *grip
      = mmm_kpi_panel_get_value_text (mmm_window_get_kpi_panel (state->window), "limit.grip");
  const char *point = localeconv ()->decimal_point;
  CHECK (grip != NULL && strstr (grip, point) != NULL, "grip '%s' without the locale's '%s'", grip,
         point);
  const char *dir = g_getenv ("MMM_TEST_OUTPUT_DIR");
  g_autofree char *name = g_strdup_printf ("gui-screenshot-%s.png", language ? language : "x");
  g_autofree char *path = g_build_filename (dir != NULL ? dir : ".", name, NULL);
  mmm_screenshot_save (GTK_WIDGET (state->window), path, NULL);
  return test_failures;
}

int
main (int argc, char **argv)
{
  gboolean locale_mode = argc > 1 && strcmp (argv[1], "--locale") == 0;
  TestState state = { 0 };
  char setup_path[4096];

  mmm_i18n_init ();
  gtk_init (&argc, &argv);
  g_snprintf (setup_path, sizeof setup_path, "%s/setups/fsae.yaml", g_getenv ("MMM_DATADIR"));

  g_autoptr (GtkCssProvider) css = gtk_css_provider_new ();
  gtk_css_provider_load_from_resource (css, "/org/mmm/Mmm/ui/style.css");
  gtk_style_context_add_provider_for_screen (gdk_screen_get_default (), GTK_STYLE_PROVIDER (css),
                                             GTK_STYLE_PROVIDER_PRIORITY_APPLICATION);

  state.window = mmm_window_new (NULL);
  g_object_ref_sink (state.window);
  mmm_screenshot_set_outer_size (GTK_WINDOW (state.window), TEST_WIDTH, TEST_HEIGHT);
  g_signal_connect (state.window, "result-changed", G_CALLBACK (test_result_changed_cb), &state);
  g_signal_connect (state.window, "run-failed", G_CALLBACK (test_run_failed_cb), &state);
  gtk_widget_show (GTK_WIDGET (state.window));
  test_pump (0.3);
  test_window_fits_screen (state.window);
  if (!locale_mode)
    test_show_menu (state.window);

  int failures = locale_mode ? test_locale_scenario (&state, setup_path)
                             : test_main_scenario (&state, setup_path);
  /* Destroying directly asks nothing (the guard is on delete-event). */
  if (!gtk_widget_in_destruction (GTK_WIDGET (state.window)))
    gtk_widget_destroy (GTK_WIDGET (state.window));
  g_object_unref (state.window);
  g_print ("%s: %d failed checks\n", locale_mode ? "locale" : "gui", failures);
  return failures == 0 ? 0 : 1;
}
