/* The Study window's results table: a row per variant with the parameter
 * values, the KPIs checked and the variant's status. Its model is rebuilt
 * for each result and KPI choice (a study has at most 10 000 rows). */
#include <glib/gi18n.h>
#include <math.h>
#include <string.h>

#include "mmm-study-names.h"
#include "mmm-study-window-private.h"

/* The table's model for result: a row per variant, a column per KPI key. */
static void
mmm_study_window_table_fill (MmmStudyWindow *self)
{
  const MmmStudySweep *sw = mmm_study_result_get_sweep (self->result);
  gboolean sidecar = mmm_study_result_get_sidecar (self->result);
  g_autofree GType *types = NULL;

  g_ptr_array_set_size (self->kpi_keys, 0);
  g_ptr_array_set_size (self->kpi_titles, 0);
  for (int k = 0; mmm_study_kpi_names ()[k].name != NULL; k++)
    {
      char keys[2][64];
      const char *suggestion = NULL;
      if (!gtk_toggle_button_get_active (self->kpi_checks[k]))
        continue;
      int n = mmm_study_runner_kpi_resolve (mmm_study_kpi_names ()[k].name, sidecar, keys,
                                            &suggestion);
      for (int i = 0; i < n; i++)
        {
          const char *heading = _ (mmm_study_kpi_names ()[k].heading);
          g_ptr_array_add (self->kpi_keys, g_strdup (keys[i]));
          /* A sidecar's two sides: "Grip L", "Grip R". */
          g_ptr_array_add (self->kpi_titles,
                           n < 2 ? g_strdup (heading)
                                 : g_strdup_printf ("%s %s", heading, i == 0 ? _ ("L") : _ ("R")));
        }
    }
  int n_columns = MMM_STUDY_N_FIXED_COLUMNS + (int)self->kpi_keys->len;
  types = g_new (GType, n_columns);
  types[MMM_STUDY_COLUMN_VARIANT] = G_TYPE_INT;
  types[MMM_STUDY_COLUMN_VALUE0] = G_TYPE_DOUBLE;
  types[MMM_STUDY_COLUMN_VALUE1] = G_TYPE_DOUBLE;
  types[MMM_STUDY_COLUMN_STATUS] = G_TYPE_STRING;
  for (int c = MMM_STUDY_N_FIXED_COLUMNS; c < n_columns; c++)
    types[c] = G_TYPE_DOUBLE;
  g_autoptr (GtkListStore) store = gtk_list_store_newv (n_columns, types);
  for (int v = 0; v < mmm_study_result_get_n_variants (self->result); v++)
    {
      GtkTreeIter iter;
      gtk_list_store_append (store, &iter);
      gtk_list_store_set (store, &iter, MMM_STUDY_COLUMN_VARIANT, v, MMM_STUDY_COLUMN_VALUE0,
                          mmm_study_variant_value (sw, v, 0), MMM_STUDY_COLUMN_VALUE1,
                          sw->n_parameters > 1 ? mmm_study_variant_value (sw, v, 1) : NAN,
                          MMM_STUDY_COLUMN_STATUS,
                          mmm_study_result_variant_ok (self->result, v)
                              ? _ ("ok")
                              : mmm_study_result_variant_error (self->result, v),
                          -1);
      for (guint k = 0; k < self->kpi_keys->len; k++)
        gtk_list_store_set (
            store, &iter, MMM_STUDY_N_FIXED_COLUMNS + (int)k,
            mmm_study_result_get_value (self->result, v, g_ptr_array_index (self->kpi_keys, k)),
            -1);
    }
  gtk_tree_view_set_model (self->results_view, GTK_TREE_MODEL (store));
}

/* Significant figures of a column's largest value; the others get as many
 * decimals, so a column reads with one precision ("1.805", "1.800"). */
#define MMM_STUDY_TABLE_SIGNIFICANT 4
#define MMM_STUDY_TABLE_MAX_DECIMALS 6

static int
mmm_study_window_column_decimals (GtkTreeModel *model, int column)
{
  GtkTreeIter iter;
  double largest = 0.0;

  for (gboolean ok = gtk_tree_model_get_iter_first (model, &iter); ok;
       ok = gtk_tree_model_iter_next (model, &iter))
    {
      double x = NAN;
      gtk_tree_model_get (model, &iter, column, &x, -1);
      if (isfinite (x))
        largest = fmax (largest, fabs (x));
    }
  if (largest == 0.0)
    return 0;
  int decimals = MMM_STUDY_TABLE_SIGNIFICANT - 1 - (int)floor (log10 (largest));
  return CLAMP (decimals, 0, MMM_STUDY_TABLE_MAX_DECIMALS);
}

static void
mmm_study_window_number_cell_cb (GtkTreeViewColumn *column, GtkCellRenderer *cell,
                                 GtkTreeModel *model, GtkTreeIter *iter, gpointer data)
{
  double x = NAN;
  char text[64] = "";
  int decimals = GPOINTER_TO_INT (g_object_get_data (G_OBJECT (column), "mmm-decimals"));

  gtk_tree_model_get (model, iter, GPOINTER_TO_INT (data), &x, -1);
  if (isfinite (x))
    g_snprintf (text, sizeof text, "%.*f", decimals, x);
  g_object_set (cell, "text", text, NULL);
}

static void
mmm_study_window_add_column (MmmStudyWindow *self, const char *title, int column, gboolean number)
{
  GtkCellRenderer *cell = gtk_cell_renderer_text_new ();
  GtkTreeViewColumn *col = gtk_tree_view_column_new ();

  gtk_tree_view_column_set_title (col, title);
  /* Long KPI names wrap in the header rather than widening their column, so
   * the table (which scrolls sideways when it must) shows its last column. */
  GtkWidget *header = gtk_label_new (title);
  gtk_label_set_line_wrap (GTK_LABEL (header), TRUE);
  gtk_label_set_line_wrap_mode (GTK_LABEL (header), PANGO_WRAP_WORD_CHAR);
  /* The header is sized at its minimum: ask for up to 12 characters a line. */
  gtk_label_set_width_chars (GTK_LABEL (header), MIN ((int)g_utf8_strlen (title, -1), 12));
  gtk_label_set_max_width_chars (GTK_LABEL (header), 14);
  gtk_label_set_justify (GTK_LABEL (header), number ? GTK_JUSTIFY_RIGHT : GTK_JUSTIFY_LEFT);
  gtk_label_set_xalign (GTK_LABEL (header), number ? 1.0f : 0.0f);
  gtk_widget_set_tooltip_text (header, title);
  gtk_widget_show (header);
  gtk_tree_view_column_set_widget (col, header);
  gtk_tree_view_column_set_alignment (col, number ? 1.0f : 0.0f);
  gtk_tree_view_column_set_expand (col, !number);
  gtk_tree_view_column_set_resizable (col, TRUE);
  gtk_tree_view_column_pack_start (col, cell, TRUE);
  if (number)
    {
      GtkTreeModel *model = gtk_tree_view_get_model (self->results_view);
      int decimals = model != NULL ? mmm_study_window_column_decimals (model, column) : 3;
      g_object_set_data (G_OBJECT (col), "mmm-decimals", GINT_TO_POINTER (decimals));
      g_object_set (cell, "xalign", 1.0, NULL);
      gtk_tree_view_column_set_cell_data_func (col, cell, mmm_study_window_number_cell_cb,
                                               GINT_TO_POINTER (column), NULL);
    }
  else
    {
      g_object_set (cell, "ellipsize", PANGO_ELLIPSIZE_END, "width-chars", 10, NULL);
      gtk_tree_view_column_add_attribute (col, cell, "text", column);
    }
  gtk_tree_view_append_column (self->results_view, col);
}

static void
mmm_study_window_table_columns (MmmStudyWindow *self)
{
  const MmmStudySweep *sw = mmm_study_result_get_sweep (self->result);
  GList *old = gtk_tree_view_get_columns (self->results_view);

  for (GList *l = old; l != NULL; l = l->next)
    gtk_tree_view_remove_column (self->results_view, l->data);
  g_list_free (old);
  for (int p = 0; p < sw->n_parameters; p++)
    mmm_study_window_add_column (self, sw->parameters[p].label, MMM_STUDY_COLUMN_VALUE0 + p, TRUE);
  for (guint k = 0; k < self->kpi_keys->len; k++)
    {
      const char *key = g_ptr_array_index (self->kpi_keys, k);
      const MmmKpiItem *item = mmm_study_result_find_item (self->result, key);
      g_autofree char *title = NULL;
      const char *heading = g_ptr_array_index (self->kpi_titles, k);
      if (item != NULL && item->unit != NULL && item->unit[0] != '\0'
          && strcmp (item->unit, "-") != 0)
        title = g_strdup_printf ("%s (%s)", heading, _ (item->unit));
      else
        title = g_strdup (heading);
      mmm_study_window_add_column (self, title, MMM_STUDY_N_FIXED_COLUMNS + (int)k, TRUE);
    }
  mmm_study_window_add_column (self, _ ("Status"), MMM_STUDY_COLUMN_STATUS, FALSE);
}

void
mmm_study_window_show_table (MmmStudyWindow *self)
{
  mmm_study_window_table_fill (self);
  mmm_study_window_table_columns (self);
}
