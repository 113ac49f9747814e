#include "mmm-study-window.h"

#include <glib/gi18n.h>
#include <math.h>
#include <string.h>

#include "mmm-gerror.h"
#include "mmm-study-names.h"
#include "mmm-study-plot.h"
#include "mmm-study-window-private.h"

G_DEFINE_FINAL_TYPE (MmmStudyWindow, mmm_study_window, GTK_TYPE_WINDOW)

enum
{
  SIGNAL_FINISHED,
  N_SIGNALS
};
static guint mmm_study_window_signals[N_SIGNALS];

static int
mmm_study_window_n_parameters (MmmStudyWindow *self)
{
  return gtk_toggle_button_get_active (GTK_TOGGLE_BUTTON (self->second_check)) ? 2 : 1;
}

static void
mmm_study_window_set_action_enabled (MmmStudyWindow *self, const char *name, gboolean enabled)
{
  GAction *action = g_action_map_lookup_action (G_ACTION_MAP (self->actions), name);
  g_simple_action_set_enabled (G_SIMPLE_ACTION (action), enabled);
}

static int
mmm_study_window_selected_variant (MmmStudyWindow *self)
{
  GtkTreeModel *model = NULL;
  GtkTreeIter iter;
  int v = -1;

  if (gtk_tree_selection_get_selected (gtk_tree_view_get_selection (self->results_view), &model,
                                       &iter))
    gtk_tree_model_get (model, &iter, MMM_STUDY_COLUMN_VARIANT, &v, -1);
  return v;
}

/* The variant count, the Run and Load buttons: after every input change. */
void
mmm_study_window_update (MmmStudyWindow *self)
{
  gboolean running = self->cancellable != NULL;
  long n = 1;
  g_autofree char *text = NULL;

  for (int p = 0; p < mmm_study_window_n_parameters (self); p++)
    n *= mmm_study_param_count (self->params[p]);
  if (n == 0)
    text = g_strdup (_ ("Fix the marked fields to run the study"));
  else if (n > MMM_STUDY_MAX_VARIANTS)
    text = g_strdup_printf (_ ("%ld variants: at most %d per study"), n, MMM_STUDY_MAX_VARIANTS);
  else
    text = g_strdup_printf (
        ngettext ("%ld variant, each a full run", "%ld variants, each a full run", n), n);
  gtk_label_set_text (self->variants_label, text);
  mmm_study_window_set_action_enabled (self, "run",
                                       !running && n > 0 && n <= MMM_STUDY_MAX_VARIANTS);
  mmm_study_window_set_action_enabled (self, "cancel", running);
  mmm_study_window_set_action_enabled (self, "open", !running);
  int v = mmm_study_window_selected_variant (self);
  mmm_study_window_set_action_enabled (self, "load-variant",
                                       self->result != NULL && v >= 0
                                           && mmm_study_result_variant_ok (self->result, v));
}

void
mmm_study_window_update_base_label (MmmStudyWindow *self)
{
  g_autofree char *text = NULL;

  if (self->study_name != NULL)
    text = g_strdup_printf (_ ("Base: the setup of study “%s”, with its overrides"),
                            self->study_name);
  else
    {
      g_autofree char *name = mmm_document_dup_display_name (mmm_window_get_document (self->main));
      text = g_strdup_printf (_ ("Base: a copy of “%s” as it was when this window opened"), name);
    }
  gtk_label_set_text (self->base_label, text);
}

/* The KPI selector lists the checked KPIs; the plot follows its choice. */
static void
mmm_study_window_fill_kpi_combo (MmmStudyWindow *self)
{
  g_autofree char *active
      = g_strdup (gtk_combo_box_get_active_id (GTK_COMBO_BOX (self->kpi_combo)));

  gtk_combo_box_text_remove_all (self->kpi_combo);
  for (int k = 0; mmm_study_kpi_names ()[k].name != NULL; k++)
    if (gtk_toggle_button_get_active (self->kpi_checks[k]))
      gtk_combo_box_text_append (self->kpi_combo, mmm_study_kpi_names ()[k].name,
                                 _ (mmm_study_kpi_names ()[k].label));
  if (active == NULL || !gtk_combo_box_set_active_id (GTK_COMBO_BOX (self->kpi_combo), active))
    gtk_combo_box_set_active (GTK_COMBO_BOX (self->kpi_combo), 0);
}

static void
mmm_study_window_show_result (MmmStudyWindow *self)
{
  const MmmStudySweep *sw = mmm_study_result_get_sweep (self->result);

  mmm_study_window_show_table (self);
  gtk_widget_set_sensitive (GTK_WIDGET (self->heatmap_check), sw->n_parameters > 1);
  mmm_study_plot_set_result (self->plot, self->result,
                             gtk_combo_box_get_active_id (GTK_COMBO_BOX (self->kpi_combo)));
  mmm_study_plot_set_selected (self->plot, -1);
}

static void
mmm_study_window_progress_cb (int done, int total, gpointer user_data)
{
  MmmStudyWindow *self = user_data;
  g_autofree char *text = g_strdup_printf (_ ("%d of %d variants"), done, total);

  gtk_progress_bar_set_fraction (self->progress_bar, total > 0 ? (double)done / total : 0);
  gtk_progress_bar_set_text (self->progress_bar, text);
}

static void
mmm_study_window_finished_cb (GObject *source, GAsyncResult *res, gpointer user_data)
{
  g_autoptr (MmmStudyWindow) self = user_data;
  g_autoptr (GError) error = NULL;
  g_autoptr (MmmStudyResult) result = mmm_study_job_finish (res, &error);

  /* A disposed window cancelled its study: nothing left to show it in. */
  if (gtk_widget_in_destruction (GTK_WIDGET (self)) || self->actions == NULL)
    return;
  g_clear_object (&self->cancellable);
  if (result == NULL)
    {
      gtk_label_set_text (self->status_label, error->message);
      gtk_progress_bar_set_text (self->progress_bar, _ ("Cancelled"));
    }
  else
    {
      int n = mmm_study_result_get_n_variants (result), failed = 0;
      for (int v = 0; v < n; v++)
        failed += !mmm_study_result_variant_ok (result, v);
      g_set_object (&self->result, result);
      mmm_study_window_show_result (self);
      g_autofree char *text
          = failed == 0 ? g_strdup_printf (ngettext ("%d variant ran. Select one to load it.",
                                                     "%d variants ran. Select one to load it.", n),
                                           n)
                        : g_strdup_printf (_ ("%d of %d variants failed: see the Status column"),
                                           failed, n);
      gtk_label_set_text (self->status_label, text);
      mmm_study_window_progress_cb (n, n, self);
    }
  mmm_study_window_update (self);
  g_signal_emit (self, mmm_study_window_signals[SIGNAL_FINISHED], 0, result != NULL);
}

static void
mmm_study_window_run_cb (GSimpleAction *action, GVariant *param, gpointer user_data)
{
  MmmStudyWindow *self = MMM_STUDY_WINDOW (user_data);
  g_autoptr (GError) error = NULL;
  MmmStudy study;

  memset (&study, 0, sizeof study);
  g_strlcpy (study.name, self->study_name != NULL ? self->study_name : _ ("Design study"),
             sizeof study.name);
  study.n_sweeps = 1;
  study.sweeps[0].n_parameters = mmm_study_window_n_parameters (self);
  for (int p = 0; p < study.sweeps[0].n_parameters; p++)
    if (!mmm_study_param_get (self->params[p], &study.sweeps[0].parameters[p], &error))
      {
        gtk_label_set_text (self->status_label, error->message);
        mmm_study_clear (&study);
        return;
      }
  for (int k = 0; mmm_study_kpi_names ()[k].name != NULL && study.n_kpis < MMM_STUDY_MAX_KPIS; k++)
    if (gtk_toggle_button_get_active (self->kpi_checks[k]))
      g_strlcpy (study.kpis[study.n_kpis++], mmm_study_kpi_names ()[k].name, sizeof study.kpis[0]);
  if (mmm_setup_copy (&study.base, &self->base) != MMM_OK)
    {
      mmm_study_clear (&study);
      return;
    }
  /* A new request cancels the previous one (STYLE.md). */
  if (self->cancellable != NULL)
    g_cancellable_cancel (self->cancellable);
  g_set_object (&self->cancellable, g_cancellable_new ());
  g_object_unref (self->cancellable);
  mmm_study_window_progress_cb (0, mmm_study_sweep_variants (&study.sweeps[0]), self);
  gtk_label_set_text (self->status_label, _ ("Running the study…"));
  mmm_study_job_start_async (&study, self->cancellable, mmm_study_window_progress_cb, self,
                             mmm_study_window_finished_cb, g_object_ref (self));
  mmm_study_window_update (self);
}

static void
mmm_study_window_cancel_cb (GSimpleAction *action, GVariant *param, gpointer user_data)
{
  MmmStudyWindow *self = MMM_STUDY_WINDOW (user_data);

  if (self->cancellable != NULL)
    g_cancellable_cancel (self->cancellable);
}

static void
mmm_study_window_load_variant_cb (GSimpleAction *action, GVariant *param, gpointer user_data)
{
  MmmStudyWindow *self = MMM_STUDY_WINDOW (user_data);
  int v = mmm_study_window_selected_variant (self);
  g_autoptr (GError) error = NULL;
  MmmSetup setup;

  if (self->result == NULL || v < 0)
    return;
  if (!mmm_study_result_variant_setup (self->result, v, &setup, &error))
    {
      gtk_label_set_text (self->status_label, error->message);
      return;
    }
  mmm_window_load_variant (self->main, &setup, TRUE);
  mmm_setup_clear (&setup);
  g_autofree char *text = g_strdup_printf (
      _ ("Variant %d is now the main window's setup; the previous result is the baseline"), v + 1);
  gtk_label_set_text (self->status_label, text);
}

static const GActionEntry mmm_study_window_actions[] = {
  { "open", mmm_study_window_open_cb, NULL, NULL, NULL, { 0 } },
  { "run", mmm_study_window_run_cb, NULL, NULL, NULL, { 0 } },
  { "cancel", mmm_study_window_cancel_cb, NULL, NULL, NULL, { 0 } },
  { "load-variant", mmm_study_window_load_variant_cb, NULL, NULL, NULL, { 0 } },
};

void
mmm_study_window_set_base (MmmStudyWindow *self, const MmmSetup *base)
{
  MmmSetup copy;

  if (mmm_setup_copy (&copy, base) != MMM_OK)
    return;
  mmm_setup_clear (&self->base);
  self->base = copy;
  for (int p = 0; p < MMM_STUDY_MAX_PARAMETERS; p++)
    mmm_study_param_set_base (self->params[p], &self->base);
  mmm_study_window_update_base_label (self);
}

static void
mmm_study_window_second_toggled_cb (GtkToggleButton *button, MmmStudyWindow *self)
{
  gtk_widget_set_sensitive (GTK_WIDGET (self->param2_box), gtk_toggle_button_get_active (button));
  mmm_study_window_update (self);
}

static void
mmm_study_window_kpi_changed_cb (GtkComboBox *combo, MmmStudyWindow *self)
{
  if (self->plot != NULL)
    mmm_study_plot_set_result (self->plot, self->result, gtk_combo_box_get_active_id (combo));
}

static void
mmm_study_window_heatmap_toggled_cb (GtkToggleButton *button, MmmStudyWindow *self)
{
  mmm_study_plot_set_heatmap (self->plot, gtk_toggle_button_get_active (button));
}

static void
mmm_study_window_row_activated_cb (GtkTreeView *view, GtkTreePath *path, GtkTreeViewColumn *column,
                                   MmmStudyWindow *self)
{
  g_action_group_activate_action (G_ACTION_GROUP (self->actions), "load-variant", NULL);
}

static void
mmm_study_window_selection_changed_cb (GtkTreeSelection *selection, MmmStudyWindow *self)
{
  mmm_study_plot_set_selected (self->plot, mmm_study_window_selected_variant (self));
  mmm_study_window_update (self);
}

static void
mmm_study_window_kpi_toggled_cb (GtkToggleButton *button, MmmStudyWindow *self)
{
  mmm_study_window_fill_kpi_combo (self);
  /* The table shows what is checked now; the numbers are all in the result. */
  if (self->result != NULL)
    mmm_study_window_show_result (self);
}

void
mmm_study_window_select_variant (MmmStudyWindow *self, int v)
{
  g_return_if_fail (MMM_IS_STUDY_WINDOW (self));
  if (self->result == NULL || v < 0 || v >= mmm_study_result_get_n_variants (self->result))
    return;
  g_autoptr (GtkTreePath) path = gtk_tree_path_new_from_indices (v, -1);
  gtk_tree_selection_select_path (gtk_tree_view_get_selection (self->results_view), path);
  gtk_tree_view_scroll_to_cell (self->results_view, path, NULL, FALSE, 0, 0);
}

static void
mmm_study_window_plot_clicked_cb (MmmStudyPlot *plot, int v, MmmStudyWindow *self)
{
  mmm_study_window_select_variant (self, v);
}

MmmStudyParam *
mmm_study_window_get_param (MmmStudyWindow *self, int index)
{
  g_return_val_if_fail (MMM_IS_STUDY_WINDOW (self), NULL);
  g_return_val_if_fail (index >= 0 && index < MMM_STUDY_MAX_PARAMETERS, NULL);
  return self->params[index];
}

void
mmm_study_window_set_second (MmmStudyWindow *self, gboolean enabled)
{
  g_return_if_fail (MMM_IS_STUDY_WINDOW (self));
  gtk_toggle_button_set_active (GTK_TOGGLE_BUTTON (self->second_check), enabled);
}

void
mmm_study_window_set_kpi (MmmStudyWindow *self, const char *name, gboolean shown)
{
  g_return_if_fail (MMM_IS_STUDY_WINDOW (self));
  for (int k = 0; mmm_study_kpi_names ()[k].name != NULL; k++)
    if (g_strcmp0 (mmm_study_kpi_names ()[k].name, name) == 0)
      gtk_toggle_button_set_active (self->kpi_checks[k], shown);
}

MmmStudyResult *
mmm_study_window_get_result (MmmStudyWindow *self)
{
  g_return_val_if_fail (MMM_IS_STUDY_WINDOW (self), NULL);
  return self->result;
}

GtkTreeView *
mmm_study_window_get_results_view (MmmStudyWindow *self)
{
  g_return_val_if_fail (MMM_IS_STUDY_WINDOW (self), NULL);
  return self->results_view;
}

int
mmm_study_window_get_kpi_column (MmmStudyWindow *self, const char *key)
{
  g_return_val_if_fail (MMM_IS_STUDY_WINDOW (self), -1);
  for (guint k = 0; k < self->kpi_keys->len; k++)
    if (g_strcmp0 (g_ptr_array_index (self->kpi_keys, k), key) == 0)
      return MMM_STUDY_N_FIXED_COLUMNS + (int)k;
  return -1;
}

static void
mmm_study_window_dispose (GObject *object)
{
  MmmStudyWindow *self = MMM_STUDY_WINDOW (object);

  if (self->cancellable != NULL)
    g_cancellable_cancel (self->cancellable);
  g_clear_object (&self->cancellable);
  g_clear_object (&self->actions);
  g_clear_object (&self->result);
  if (self->main != NULL)
    g_object_remove_weak_pointer (G_OBJECT (self->main), (gpointer *)&self->main);
  self->main = NULL;
  G_OBJECT_CLASS (mmm_study_window_parent_class)->dispose (object);
}

static void
mmm_study_window_finalize (GObject *object)
{
  MmmStudyWindow *self = MMM_STUDY_WINDOW (object);

  mmm_setup_clear (&self->base);
  g_free (self->study_name);
  g_free (self->kpi_checks);
  g_ptr_array_unref (self->kpi_keys);
  g_ptr_array_unref (self->kpi_titles);
  G_OBJECT_CLASS (mmm_study_window_parent_class)->finalize (object);
}

static void
mmm_study_window_class_init (MmmStudyWindowClass *klass)
{
  GObjectClass *object_class = G_OBJECT_CLASS (klass);
  GtkWidgetClass *widget_class = GTK_WIDGET_CLASS (klass);

  object_class->dispose = mmm_study_window_dispose;
  object_class->finalize = mmm_study_window_finalize;

  /* Emitted when a study ends: TRUE when it ran to the end, FALSE when
     cancelled. */
  mmm_study_window_signals[SIGNAL_FINISHED]
      = g_signal_new ("finished", G_TYPE_FROM_CLASS (klass), G_SIGNAL_RUN_LAST, 0, NULL, NULL, NULL,
                      G_TYPE_NONE, 1, G_TYPE_BOOLEAN);

  gtk_widget_class_set_template_from_resource (widget_class, "/org/mmm/Mmm/ui/study-window.ui");
  gtk_widget_class_bind_template_child (widget_class, MmmStudyWindow, header_bar);
  gtk_widget_class_bind_template_child (widget_class, MmmStudyWindow, base_label);
  gtk_widget_class_bind_template_child (widget_class, MmmStudyWindow, param1_box);
  gtk_widget_class_bind_template_child (widget_class, MmmStudyWindow, second_check);
  gtk_widget_class_bind_template_child (widget_class, MmmStudyWindow, param2_box);
  gtk_widget_class_bind_template_child (widget_class, MmmStudyWindow, kpi_flow);
  gtk_widget_class_bind_template_child (widget_class, MmmStudyWindow, variants_label);
  gtk_widget_class_bind_template_child (widget_class, MmmStudyWindow, kpi_combo);
  gtk_widget_class_bind_template_child (widget_class, MmmStudyWindow, heatmap_check);
  gtk_widget_class_bind_template_child (widget_class, MmmStudyWindow, plot_box);
  gtk_widget_class_bind_template_child (widget_class, MmmStudyWindow, results_view);
  gtk_widget_class_bind_template_child (widget_class, MmmStudyWindow, status_label);
  gtk_widget_class_bind_template_child (widget_class, MmmStudyWindow, progress_bar);
  gtk_widget_class_bind_template_callback (widget_class, mmm_study_window_second_toggled_cb);
  gtk_widget_class_bind_template_callback (widget_class, mmm_study_window_kpi_changed_cb);
  gtk_widget_class_bind_template_callback (widget_class, mmm_study_window_heatmap_toggled_cb);
  gtk_widget_class_bind_template_callback (widget_class, mmm_study_window_row_activated_cb);
}

/* The parameter rows, the KPI check boxes and the plot: custom types and a
 * table-driven list stay out of the .ui file. */
static void
mmm_study_window_compose (MmmStudyWindow *self)
{
  const MmmStudyKpiName *kpis = mmm_study_kpi_names ();
  int n_kpis = 0;

  for (int p = 0; p < MMM_STUDY_MAX_PARAMETERS; p++)
    {
      self->params[p] = MMM_STUDY_PARAM (mmm_study_param_new ());
      gtk_box_pack_start (p == 0 ? self->param1_box : self->param2_box,
                          GTK_WIDGET (self->params[p]), FALSE, TRUE, 0);
      g_signal_connect_swapped (self->params[p], "changed", G_CALLBACK (mmm_study_window_update),
                                self);
    }
  while (kpis[n_kpis].name != NULL)
    n_kpis++;
  self->kpi_checks = g_new0 (GtkToggleButton *, n_kpis);
  for (int k = 0; k < n_kpis; k++)
    {
      GtkWidget *check = gtk_check_button_new_with_label (_ (kpis[k].heading));
      gtk_widget_set_tooltip_text (check, _ (kpis[k].label));
      gtk_toggle_button_set_active (GTK_TOGGLE_BUTTON (check), kpis[k].checked);
      g_signal_connect (check, "toggled", G_CALLBACK (mmm_study_window_kpi_toggled_cb), self);
      gtk_container_add (GTK_CONTAINER (self->kpi_flow), check);
      gtk_widget_show (check);
      self->kpi_checks[k] = GTK_TOGGLE_BUTTON (check);
    }
  self->plot = MMM_STUDY_PLOT (mmm_study_plot_new ());
  gtk_widget_set_hexpand (GTK_WIDGET (self->plot), TRUE);
  gtk_box_pack_start (self->plot_box, GTK_WIDGET (self->plot), TRUE, TRUE, 0);
  gtk_widget_show (GTK_WIDGET (self->plot));
  g_signal_connect (self->plot, "variant-clicked", G_CALLBACK (mmm_study_window_plot_clicked_cb),
                    self);
  g_signal_connect (gtk_tree_view_get_selection (self->results_view), "changed",
                    G_CALLBACK (mmm_study_window_selection_changed_cb), self);
}

static void
mmm_study_window_init (MmmStudyWindow *self)
{
  gtk_widget_init_template (GTK_WIDGET (self));
  self->kpi_keys = g_ptr_array_new_with_free_func (g_free);
  self->kpi_titles = g_ptr_array_new_with_free_func (g_free);
  self->actions = g_simple_action_group_new ();
  g_action_map_add_action_entries (G_ACTION_MAP (self->actions), mmm_study_window_actions,
                                   G_N_ELEMENTS (mmm_study_window_actions), self);
  gtk_widget_insert_action_group (GTK_WIDGET (self), "study", G_ACTION_GROUP (self->actions));
  mmm_study_window_compose (self);
  mmm_study_window_fill_kpi_combo (self);
  gtk_label_set_text (self->status_label, _ ("Choose the parameters and press Run Study"));
  gtk_progress_bar_set_text (self->progress_bar, "");
}

GtkWidget *
mmm_study_window_new (MmmWindow *main)
{
  static const struct
  {
    const char *action;
    const char *accels[2];
  } accels[] = {
    { "study.run", { "<Primary>r", NULL } },
    { "study.cancel", { "Escape", NULL } },
    { "study.open", { "<Primary>o", NULL } },
    { "study.load-variant", { "<Primary>l", NULL } },
  };
  g_return_val_if_fail (MMM_IS_WINDOW (main), NULL);
  MmmStudyWindow *self = g_object_new (MMM_TYPE_STUDY_WINDOW, "transient-for", main, NULL);
  GtkApplication *application = gtk_window_get_application (GTK_WINDOW (main));

  /* In the main window's application, so that its accelerators reach us. */
  if (application != NULL)
    {
      gtk_window_set_application (GTK_WINDOW (self), application);
      for (gsize i = 0; i < G_N_ELEMENTS (accels); i++)
        gtk_application_set_accels_for_action (application, accels[i].action, accels[i].accels);
    }
  self->main = main;
  g_object_add_weak_pointer (G_OBJECT (main), (gpointer *)&self->main);
  mmm_study_window_set_base (self, mmm_document_get_setup (mmm_window_get_document (main)));
  mmm_study_param_set_path (self->params[0], "derived.roll_stiffness_front_share_pct");
  mmm_study_param_set_path (self->params[1], "derived.speed_kph");
  mmm_study_window_update (self);
  return GTK_WIDGET (self);
}

void
mmm_study_window_present_for (MmmWindow *main)
{
  g_autoptr (GList) toplevels = gtk_window_list_toplevels ();

  for (GList *l = toplevels; l != NULL; l = l->next)
    if (MMM_IS_STUDY_WINDOW (l->data) && MMM_STUDY_WINDOW (l->data)->main == main)
      {
        gtk_window_present (l->data);
        return;
      }
  gtk_window_present (GTK_WINDOW (mmm_study_window_new (main)));
}
