/* The sidecar in the real window: the Vehicle tab switches to the sidecar
 * panel with the file's values, an edit of the passenger re-runs, and the KPI
 * panel's left- and right-turn columns show mmm-cli's numbers. */
#include <glib/gi18n.h>
#include <glib/gstdio.h>
#include <math.h>
#include <string.h>

#include "mmm-kpi-panel.h"
#include "mmm-screenshot.h"
#include "test-gui.h"

/* The number after "key": in json, searching from the first of the nested
 * object names in path (NULL-terminated), each after the one before. A value
 * is either {"available": true, "value": x} or a bare number. */
static gboolean
test_sidecar_json_number (const char *json, const char *const *path, const char *key, double *value)
{
  const char *at = json;

  for (int i = 0; path[i] != NULL && at != NULL; i++)
    {
      g_autofree char *pattern = g_strdup_printf ("\"%s\": {", path[i]);
      at = strstr (at, pattern);
    }
  if (at == NULL)
    return FALSE;
  g_autofree char *key_pattern = g_strdup_printf ("\"%s\": ", key);
  const char *k = strstr (at, key_pattern);
  if (k == NULL)
    return FALSE;
  k += strlen (key_pattern);
  const char *wrapped = "{\"available\": true, \"value\": ";
  if (g_str_has_prefix (k, wrapped))
    k += strlen (wrapped);
  else if (*k == '{')
    return FALSE; /* unavailable */
  *value = g_ascii_strtod (k, NULL);
  return TRUE;
}

static char *
test_sidecar_run_cli (const char *setup_path, char **dir_out)
{
  const char *cli = g_getenv ("MMM_CLI");
  g_autofree char *dir = g_dir_make_tmp ("mmm-gui-sidecar-XXXXXX", NULL);
  g_autofree char *json_path = g_build_filename (dir, "kpi.json", NULL);
  const char *argv[] = { cli, "run", setup_path, "--out", dir, "--quiet", NULL };
  char *json = NULL;
  int status = -1;

  CHECK (g_spawn_sync (NULL, (char **)argv, NULL, G_SPAWN_STDOUT_TO_DEV_NULL, NULL, NULL, NULL,
                       NULL, &status, NULL)
             && status == 0,
         "mmm-cli run %s failed", setup_path);
  CHECK (g_file_get_contents (json_path, &json, NULL, NULL), "no %s", json_path);
  *dir_out = g_steal_pointer (&dir);
  return json;
}

static void
test_sidecar_remove_outputs (const char *dir)
{
  static const char *const files[] = { "kpi.json", "grid.csv", "steady_state.csv" };

  for (gsize i = 0; i < G_N_ELEMENTS (files); i++)
    {
      g_autofree char *path = g_build_filename (dir, files[i], NULL);
      g_remove (path);
    }
  g_rmdir (dir);
}

static void
test_sidecar_check (MmmKpiPanel *kpis, const char *json, const char *const *path,
                    const char *json_key, const char *panel_key, MmmKpiSide side, int digits,
                    const char *unit)
{
  double value = NAN;

  CHECK (test_sidecar_json_number (json, path, json_key, &value), "%s.%s in kpi.json", path[0],
         json_key);
  g_autofree char *expected = unit[0] != '\0' ? g_strdup_printf ("%.*f %s", digits, value, _ (unit))
                                              : g_strdup_printf ("%.*f", digits, value);
  const char *shown = mmm_kpi_panel_get_side_text (kpis, panel_key, side);
  CHECK (g_strcmp0 (shown, expected) == 0, "%s (%s turns) shows %s, mmm-cli gives %s", panel_key,
         side == MMM_KPI_SIDE_RIGHT ? "right" : "left", shown, expected);
}

/* Both turn columns and the sidecar rows against mmm-cli's kpi.json. */
static void
test_sidecar_kpis_match_cli (MmmWindow *window, const char *setup_path)
{
  MmmKpiPanel *kpis = mmm_window_get_kpi_panel (window);
  g_autofree char *dir = NULL;
  g_autofree char *json = NULL;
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
  static const struct
  {
    const char *path[3];
    const char *json_key, *panel_key;
    int digits;
    const char *unit;
  } extras[] = {
    { { "left_right_grip_ratio", NULL }, "limit", "sidecar.grip_ratio_limit", 3, "" },
    { { "left_right_grip_ratio", NULL }, "max_steady_state", "sidecar.grip_ratio_steady", 3, "" },
    { { "straight_line_trim", NULL }, "delta_deg", "sidecar.trim_delta", 3, "deg" },
    { { "straight_line_trim", NULL }, "beta_deg", "sidecar.trim_beta", 3, "deg" },
    { { "straight_line_trim", NULL }, "pull_n_nm", "sidecar.pull", 1, "N·m" },
    { { "tip_limit", "left_turn", NULL }, "ay_g", "sidecar.tip_left", 3, "g" },
    { { "tip_limit", "right_turn", NULL }, "ay_g", "sidecar.tip_right", 3, "g" },
  };

  if (g_getenv ("MMM_CLI") == NULL)
    return;
  json = test_sidecar_run_cli (setup_path, &dir);
  for (gsize i = 0; json != NULL && i < G_N_ELEMENTS (pairs); i++)
    for (int side = 0; side < 2; side++)
      {
        const char *path[] = { side == 0 ? "left" : "right", pairs[i].section, NULL };
        test_sidecar_check (kpis, json, path, pairs[i].json_key, pairs[i].panel_key,
                            side == 0 ? MMM_KPI_SIDE_LEFT : MMM_KPI_SIDE_RIGHT, pairs[i].digits,
                            pairs[i].unit);
      }
  for (gsize i = 0; json != NULL && i < G_N_ELEMENTS (extras); i++)
    test_sidecar_check (kpis, json, extras[i].path, extras[i].json_key, extras[i].panel_key,
                        MMM_KPI_SIDE_LEFT, extras[i].digits, extras[i].unit);
  test_sidecar_remove_outputs (dir);
}

void
test_sidecar_scenario (TestState *state)
{
  MmmWindow *window = state->window;
  g_autoptr (GError) error = NULL;
  g_autofree char *path
      = g_build_filename (g_getenv ("MMM_DATADIR"), "setups", "sidecar.yaml", NULL);
  MmmSidecarPanel *panel = mmm_window_get_sidecar_panel (window);

  /* The car's baseline would turn the diagram into an overlay. */
  g_action_group_activate_action (G_ACTION_GROUP (window), "clear-baseline", NULL);
  int before = state->results;
  CHECK (mmm_window_load_file (window, path, &error), "%s", error ? error->message : "");
  CHECK (test_wait_for_count (&state->results, before, TEST_TIMEOUT_S), "no sidecar result");
  mmm_window_show_inputs_page (window, MMM_WINDOW_INPUTS_VEHICLE);
  test_pump (0.3);

  /* The Vehicle tab shows the sidecar panel, not the car's, with the file's values. */
  CHECK (gtk_widget_get_mapped (GTK_WIDGET (panel)), "the sidecar panel is not shown");
  CHECK (!gtk_widget_get_mapped (GTK_WIDGET (mmm_window_get_vehicle_panel (window))),
         "the car panel is shown for a sidecar");
  static const struct
  {
    const char *key;
    double shown;
  } inputs[] = {
    { "vehicle.wheels.front.x_m", 2175.0 }, /* mm */
    { "vehicle.wheels.side.y_m", 1150.0 },
    { "vehicle.masses.corner_weights.rear_kg", 210.0 },
    { "vehicle.masses.passenger.mass_kg", 65.0 },
    { "vehicle.masses.passenger.left_turn.y_m", 1000.0 },
    { "vehicle.wheels.side.static_camber_deg", -1.5 },
    { "vehicle.aerodynamics.centre_of_pressure_y_m", 400.0 },
  };
  for (gsize i = 0; i < G_N_ELEMENTS (inputs); i++)
    {
      GtkWidget *input = mmm_sidecar_panel_get_input (panel, inputs[i].key);
      CHECK (input != NULL
                 && fabs (gtk_spin_button_get_value (GTK_SPIN_BUTTON (input)) - inputs[i].shown)
                        < 1e-6,
             "%s shows %g, the file says %g", inputs[i].key,
             input != NULL ? gtk_spin_button_get_value (GTK_SPIN_BUTTON (input)) : NAN,
             inputs[i].shown);
    }

  /* Both turn directions filled, as mmm-cli computes them. */
  test_sidecar_kpis_match_cli (window, path);
  test_screenshot_shows_diagram (window, "gui-screenshot-sidecar.png");

  /* A heavier passenger changes the result, against this one as the baseline. */
  g_action_group_activate_action (G_ACTION_GROUP (window), "set-baseline", NULL);
  MmmKpiPanel *kpis = mmm_window_get_kpi_panel (window);
  g_autofree char *ratio_before
      = g_strdup (mmm_kpi_panel_get_side_text (kpis, "sidecar.tip_left", MMM_KPI_SIDE_LEFT));
  GtkSpinButton *passenger
      = GTK_SPIN_BUTTON (mmm_sidecar_panel_get_input (panel, "vehicle.masses.passenger.mass_kg"));
  before = state->results;
  gtk_spin_button_set_value (passenger, 90.0);
  CHECK (mmm_document_get_setup (mmm_window_get_document (window))->sidecar.passenger_mass_kg
             == 90.0,
         "the passenger mass was not written to the setup");
  CHECK (test_wait_for_count (&state->results, before, TEST_TIMEOUT_S), "no re-run");
  test_pump (0.2);
  const char *ratio_after
      = mmm_kpi_panel_get_side_text (kpis, "sidecar.tip_left", MMM_KPI_SIDE_LEFT);
  CHECK (g_strcmp0 (ratio_before, ratio_after) != 0,
         "left tip limit unchanged (%s) with a heavier passenger", ratio_after);
  /* Both turn directions have their delta, and the window still fits the screen. */
  g_autofree char *baseline_shot = test_output_path ("gui-screenshot-sidecar-baseline.png");
  mmm_screenshot_save (GTK_WIDGET (window), baseline_shot, NULL);
  CHECK (gtk_widget_get_allocated_width (GTK_WIDGET (window)) <= TEST_WIDTH + 24,
         "the sidecar's deltas widen the window to %d px",
         gtk_widget_get_allocated_width (GTK_WIDGET (window)));
  g_action_group_activate_action (G_ACTION_GROUP (window), "clear-baseline", NULL);

  /* An invalid value is marked at its input and blocks the run. */
  GtkSpinButton *shift = GTK_SPIN_BUTTON (
      mmm_sidecar_panel_get_input (panel, "vehicle.masses.passenger.ay_shift_g"));
  MmmSetup *setup = mmm_document_edit (mmm_window_get_document (window));
  double shift_g = setup->sidecar.passenger_shift_g;
  setup->sidecar.passenger_shift_g = 0.0;
  mmm_document_changed (mmm_window_get_document (window));
  GAction *run = g_action_map_lookup_action (G_ACTION_MAP (window), "run");
  CHECK (!g_action_get_enabled (run), "run enabled with a zero passenger shift");
  CHECK (gtk_style_context_has_class (gtk_widget_get_style_context (GTK_WIDGET (shift)), "error"),
         "the passenger shift input is not marked");
  g_autofree char *invalid = test_output_path ("gui-screenshot-sidecar-invalid.png");
  mmm_screenshot_save (GTK_WIDGET (window), invalid, NULL);
  setup->sidecar.passenger_shift_g = shift_g;
  mmm_document_changed (mmm_window_get_document (window));
  CHECK (g_action_get_enabled (run), "run still disabled after fixing the input");

  /* The vehicle-type choice: a car from the sidecar file starts as the bundled car and runs. */
  before = state->results;
  mmm_window_set_vehicle_type (window, MMM_VEHICLE_CAR);
  test_pump (0.2);
  setup = mmm_document_edit (mmm_window_get_document (window));
  CHECK (setup->vehicle_type == MMM_VEHICLE_CAR && setup->car.wheelbase_m > 1.0,
         "switching to a car: type %d, wheelbase %g m", (int)setup->vehicle_type,
         setup->car.wheelbase_m);
  CHECK (gtk_widget_get_mapped (GTK_WIDGET (mmm_window_get_vehicle_panel (window)))
             && !gtk_widget_get_mapped (GTK_WIDGET (panel)),
         "the car panel is not shown after choosing a car");
  CHECK (test_wait_for_count (&state->results, before, TEST_TIMEOUT_S), "the car did not run");
  CHECK (!mmm_result_has_sides (mmm_window_get_result (window)), "a car result with sides");
  /* And back: the sidecar's own inputs were kept. */
  mmm_window_set_vehicle_type (window, MMM_VEHICLE_SIDECAR);
  test_pump (0.2);
  CHECK (mmm_document_get_setup (mmm_window_get_document (window))->sidecar.passenger_mass_kg
             == 90.0,
         "the sidecar inputs were lost switching back");
  CHECK (gtk_widget_get_mapped (GTK_WIDGET (panel)), "the sidecar panel is not back");
}
