/* The Study window under Xvfb: a front roll share sweep on the bundled car
 * gives mmm-cli study's grip for every variant, a bigger study cancels, and
 * a variant loads into the main window with the old result as baseline.
 * Screenshots go to the test output folder. */
#include <glib/gi18n.h>
#include <glib/gstdio.h>
#include <gtk/gtk.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mmm-study-runner.h"
#include "mmm-i18n.h"
#include "mmm-screenshot.h"
#include "mmm-setup-path.h"
#include "mmm-study-window.h"
#include "mmm-window.h"

#define TEST_TIMEOUT_S 120
#define TEST_SHARE "derived.roll_stiffness_front_share_pct"

static int test_failures;

#define CHECK(cond, ...)                                                                           \
  do                                                                                               \
    {                                                                                              \
      if (!(cond))                                                                                 \
        {                                                                                          \
          test_failures++;                                                                         \
          g_printerr ("%s:%d: check failed: %s: ", __FILE__, __LINE__, #cond);                     \
          g_printerr (__VA_ARGS__);                                                                \
          g_printerr ("\n");                                                                       \
        }                                                                                          \
    }                                                                                              \
  while (0)

typedef struct
{
  int results;  /* main window "result-changed" */
  int finished; /* study window "finished" */
  gboolean completed;
} TestState;

static void
test_result_changed_cb (MmmWindow *window, TestState *state)
{
  state->results++;
}

static void
test_finished_cb (MmmStudyWindow *window, gboolean completed, TestState *state)
{
  state->finished++;
  state->completed = completed;
}

static gboolean
test_timeout_cb (gpointer data)
{
  *(gboolean *)data = TRUE;
  return G_SOURCE_REMOVE;
}

static gboolean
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

static void
test_pump (double seconds)
{
  gboolean done = FALSE;

  g_timeout_add ((guint)(seconds * 1000), test_timeout_cb, &done);
  while (!done)
    g_main_context_iteration (NULL, TRUE);
}

static void
test_activate (MmmStudyWindow *study, const char *action)
{
  GActionGroup *group = gtk_widget_get_action_group (GTK_WIDGET (study), "study");

  CHECK (g_action_group_get_action_enabled (group, action), "study.%s is disabled", action);
  g_action_group_activate_action (group, action, NULL);
}

static void
test_screenshot (GtkWidget *window, const char *name)
{
  const char *dir = g_getenv ("MMM_TEST_OUTPUT_DIR");
  g_autofree char *path = g_build_filename (dir != NULL ? dir : ".", name, NULL);

  CHECK (mmm_screenshot_save (window, path, NULL), "no screenshot %s", path);
  /* And what the X server shows: tree view headers are child windows. */
  g_autofree char *x_path = g_strdup_printf ("%.*s-x.png", (int)strlen (path) - 4, path);
  GdkWindow *gdk_window = gtk_widget_get_window (window);
  g_autoptr (GdkPixbuf) pixbuf = gdk_pixbuf_get_from_window (
      gdk_window, 0, 0, gdk_window_get_width (gdk_window), gdk_window_get_height (gdk_window));
  CHECK (pixbuf != NULL && gdk_pixbuf_save (pixbuf, x_path, "png", NULL, NULL), "no %s", x_path);
}

/* The KPI list key of the study's grip_g ("limit.grip_g"). */
static const char *
test_grip_key (void)
{
  static char keys[2][64];
  const char *suggestion = NULL;

  CHECK (mmm_study_runner_kpi_resolve ("grip_g", false, keys, &suggestion) == 1, "grip_g unknown");
  return keys[0];
}

/* mmm-cli study on the same sweep: the grip of each variant from study.csv. */
static int
test_cli_grip (const char *setup_path, double *grip, int max)
{
  const char *cli = g_getenv ("MMM_CLI");
  g_autofree char *dir = g_dir_make_tmp ("mmm-study-XXXXXX", NULL);
  g_autofree char *yaml = g_build_filename (dir, "study.yaml", NULL);
  g_autofree char *csv_path = g_build_filename (dir, "study.csv", NULL);
  g_autofree char *text
      = g_strdup_printf ("mmm_study: 1\nsetup: %s\nparameters:\n  - path: " TEST_SHARE "\n"
                         "    range: {min: 40, step: 5, max: 55}\nkpis: [grip_g]\n",
                         setup_path);
  g_autofree char *csv = NULL;
  const char *argv[] = { cli, "study", yaml, "--out", dir, "--no-plots", "--quiet", NULL };
  int status = -1, n = 0;

  if (cli == NULL || !g_file_set_contents (yaml, text, -1, NULL))
    return -1;
  CHECK (g_spawn_sync (NULL, (char **)argv, NULL, G_SPAWN_STDOUT_TO_DEV_NULL, NULL, NULL, NULL,
                       NULL, &status, NULL)
             && status == 0,
         "mmm-cli study failed");
  if (g_file_get_contents (csv_path, &csv, NULL, NULL))
    {
      g_auto (GStrv) lines = g_strsplit (csv, "\n", -1);
      g_auto (GStrv) header = g_strsplit (lines[0], ",", -1);
      int column = -1;
      for (int c = 0; header[c] != NULL; c++)
        if (strcmp (header[c], test_grip_key ()) == 0)
          column = c;
      for (int i = 1; lines[i] != NULL && lines[i][0] != '\0' && n < max && column >= 0; i++)
        {
          g_auto (GStrv) cells = g_strsplit (lines[i], ",", -1);
          grip[n++] = g_ascii_strtod (cells[column], NULL);
        }
    }
  g_remove (csv_path);
  g_remove (yaml);
  g_rmdir (dir);
  return n;
}

static void
test_sweep (MmmStudyWindow *study, TestState *state, const char *setup_path)
{
  GtkTreeView *view = mmm_study_window_get_results_view (study);
  MmmStudyParam *share = mmm_study_window_get_param (study, 0);
  double cli[8];
  int n_cli = test_cli_grip (setup_path, cli, G_N_ELEMENTS (cli));

  mmm_study_param_set_path (share, TEST_SHARE);
  mmm_study_param_set_range (share, 40, 5, 55);
  mmm_study_window_set_second (study, FALSE);
  CHECK (mmm_study_param_count (share) == 4, "%d values", mmm_study_param_count (share));
  int before = state->finished;
  test_activate (study, "run");
  CHECK (test_wait_for_count (&state->finished, before, TEST_TIMEOUT_S), "the study never ended");
  CHECK (state->completed, "the study did not complete");

  GtkTreeModel *model = gtk_tree_view_get_model (view);
  int column = mmm_study_window_get_kpi_column (study, test_grip_key ());
  CHECK (model != NULL && gtk_tree_model_iter_n_children (model, NULL) == 4, "not 4 rows");
  CHECK (column >= 0, "no grip column");
  CHECK (n_cli == 4, "mmm-cli study gave %d rows", n_cli);
  for (int v = 0; model != NULL && column >= 0 && v < 4 && v < n_cli; v++)
    {
      GtkTreeIter iter;
      double grip = NAN, share_value = NAN;
      CHECK (gtk_tree_model_iter_nth_child (model, &iter, NULL, v), "no row %d", v);
      gtk_tree_model_get (model, &iter, column, &grip, MMM_STUDY_COLUMN_VALUE0, &share_value, -1);
      CHECK (share_value == 40 + 5 * v, "row %d: share %g", v, share_value);
      CHECK (fabs (grip - cli[v]) <= 1e-9, "row %d: grip %.12g, mmm-cli study %.12g", v, grip,
             cli[v]);
    }
  test_pump (0.3);
  test_screenshot (GTK_WIDGET (study), "study-window.png");
}

static void
test_cancel (MmmStudyWindow *study, TestState *state)
{
  MmmStudyParam *share = mmm_study_window_get_param (study, 0);
  MmmStudyResult *previous = mmm_study_window_get_result (study);

  /* 401 × 2 variants: far longer than the moment we wait before cancelling. */
  mmm_study_param_set_range (share, 40, 0.05, 60);
  mmm_study_window_set_second (study, TRUE);
  mmm_study_param_set_path (mmm_study_window_get_param (study, 1), "derived.speed_kph");
  mmm_study_param_set_values (mmm_study_window_get_param (study, 1), (double[]){ 40, 80 }, 2);
  int before = state->finished;
  gint64 start = g_get_monotonic_time ();
  test_activate (study, "run");
  test_pump (0.5);
  CHECK (state->finished == before, "the big study ended before the cancel");
  test_activate (study, "cancel");
  CHECK (test_wait_for_count (&state->finished, before, 30), "the cancel never ended the study");
  CHECK (!state->completed, "a cancelled study reported completion");
  CHECK ((g_get_monotonic_time () - start) / 1e6 < 20, "the cancel took too long");
  CHECK (mmm_study_window_get_result (study) == previous, "a cancelled study replaced the result");
}

/* A 2-D study for the heat map screenshot: share × speed, 4 × 2 variants. */
static void
test_grid (MmmStudyWindow *study, TestState *state)
{
  mmm_study_param_set_range (mmm_study_window_get_param (study, 0), 40, 5, 55);
  int before = state->finished;
  test_activate (study, "run");
  CHECK (test_wait_for_count (&state->finished, before, TEST_TIMEOUT_S), "the grid never ended");
  CHECK (state->completed, "the grid study did not complete");
  test_pump (0.3);
  test_screenshot (GTK_WIDGET (study), "study-window-lines-2d.png");
}

static void
test_load_variant (MmmStudyWindow *study, MmmWindow *window, TestState *state)
{
  double share = NAN;

  CHECK (mmm_window_get_baseline (window) == NULL, "a baseline before loading");
  mmm_study_window_select_variant (study, 2 * 2); /* share 50 %, 40 km/h */
  int before = state->results;
  test_activate (study, "load-variant");
  CHECK (mmm_window_get_baseline (window) != NULL, "no baseline after loading a variant");
  const MmmSetup *setup = mmm_document_get_setup (mmm_window_get_document (window));
  CHECK (mmm_setup_get_by_path (setup, TEST_SHARE, &share, NULL) == MMM_OK
             && fabs (share - 50) < 1e-9,
         "the main window's share is %g", share);
  CHECK (fabs (setup->simulation.speed_mps - 40 / 3.6) < 1e-9, "speed %g m/s",
         setup->simulation.speed_mps);
  CHECK (mmm_document_get_modified (mmm_window_get_document (window)), "not marked modified");
  CHECK (test_wait_for_count (&state->results, before, TEST_TIMEOUT_S), "the variant never ran");
}

int
main (int argc, char **argv)
{
  TestState state = { 0 };
  char setup_path[4096];
  g_autoptr (GError) error = NULL;

  mmm_i18n_init ();
  gtk_init (&argc, &argv);
  g_snprintf (setup_path, sizeof setup_path, "%s/setups/fsae.yaml", g_getenv ("MMM_DATADIR"));

  g_autoptr (GtkCssProvider) css = gtk_css_provider_new ();
  gtk_css_provider_load_from_resource (css, "/org/mmm/Mmm/ui/style.css");
  gtk_style_context_add_provider_for_screen (gdk_screen_get_default (), GTK_STYLE_PROVIDER (css),
                                             GTK_STYLE_PROVIDER_PRIORITY_APPLICATION);

  MmmWindow *window = mmm_window_new (NULL);
  g_object_ref_sink (window);
  gtk_window_set_default_size (GTK_WINDOW (window), 1366, 768);
  g_signal_connect (window, "result-changed", G_CALLBACK (test_result_changed_cb), &state);
  gtk_widget_show (GTK_WIDGET (window));
  int before = state.results;
  CHECK (mmm_window_load_file (window, setup_path, &error), "%s", error ? error->message : "");
  CHECK (test_wait_for_count (&state.results, before, TEST_TIMEOUT_S), "the setup never ran");

  GtkWidget *study = mmm_study_window_new (window);
  gtk_window_set_default_size (GTK_WINDOW (study), 1366, 768);
  g_signal_connect (study, "finished", G_CALLBACK (test_finished_cb), &state);
  gtk_widget_show (study);
  test_pump (0.3);

  test_sweep (MMM_STUDY_WINDOW (study), &state, setup_path);
  test_cancel (MMM_STUDY_WINDOW (study), &state);
  test_grid (MMM_STUDY_WINDOW (study), &state);
  test_load_variant (MMM_STUDY_WINDOW (study), window, &state);

  gtk_widget_destroy (GTK_WIDGET (window));
  g_object_unref (window);
  g_print ("study: %d failed checks\n", test_failures);
  return test_failures == 0 ? 0 : 1;
}
