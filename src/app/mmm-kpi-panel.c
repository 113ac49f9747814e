#include "mmm-kpi-panel.h"

#include <glib/gi18n.h>
#include <math.h>

#include "mmm-kpi-rows.h"

/* The widgets of one KPI row. */
typedef struct {
  const MmmKpiRow *row;
  GtkLabel *value;
  GtkLabel *cn;
  GtkLabel *delta;
} MmmKpiPanelRow;

/* Per-wheel quantities of the car state zones. */
enum {
  MMM_KPI_WHEEL_FY = 0,
  MMM_KPI_WHEEL_SA,
  MMM_KPI_WHEEL_FZ,
  MMM_KPI_WHEEL_IA,
  MMM_KPI_WHEEL_N_QUANTITIES
};

typedef struct {
  GtkLabel *names[MMM_MAX_WHEELS];
  GtkLabel *cells[MMM_KPI_WHEEL_N_QUANTITIES][MMM_MAX_WHEELS];
} MmmKpiPanelWheels;

struct _MmmKpiPanel
{
  GtkBox parent_instance;

  GtkLabel *baseline_label;
  GtkWidget *side_box;
  GtkComboBoxText *side_combo;
  GtkLabel *side_label;
  GtkGrid *entry_grid;
  GtkGrid *limit_grid;
  GtkGrid *limit_state_grid;
  GtkGrid *steady_grid;
  GtkGrid *steady_state_grid;
  GtkGrid *yaw_grid;
  GtkGrid *roll_grid;

  MmmResult *result;   /* shown, for re-showing another turn direction */
  MmmResult *baseline;
  GArray *rows; /* MmmKpiPanelRow */
  MmmKpiPanelWheels wheels[2]; /* zone 3, zone 5 */
};

G_DEFINE_FINAL_TYPE (MmmKpiPanel, mmm_kpi_panel, GTK_TYPE_BOX)

static const char *const mmm_kpi_panel_unavailable = "—";

static GtkLabel *
mmm_kpi_panel_add_label (GtkGrid *grid, int column, int row, float xalign, const char *style_class)
{
  GtkWidget *label = gtk_label_new (NULL);

  gtk_label_set_xalign (GTK_LABEL (label), xalign);
  if (style_class != NULL)
    gtk_style_context_add_class (gtk_widget_get_style_context (label), style_class);
  gtk_grid_attach (grid, label, column, row, 1, 1);
  gtk_widget_show (label);
  return GTK_LABEL (label);
}

static GtkGrid *
mmm_kpi_panel_zone_grid (MmmKpiPanel *self, MmmKpiZone zone)
{
  GtkGrid *grids[MMM_KPI_ZONE_COUNT] = {
    self->entry_grid, self->limit_grid,        self->limit_state_grid, self->steady_grid,
    self->steady_state_grid, self->yaw_grid, self->roll_grid,
  };
  return grids[zone];
}

static void
mmm_kpi_panel_build_rows (MmmKpiPanel *self)
{
  guint n_rows;
  const MmmKpiRow *rows = mmm_kpi_rows (&n_rows);
  int next_row[MMM_KPI_ZONE_COUNT] = { 0 };

  for (guint i = 0; i < n_rows; i++)
    {
      GtkGrid *grid = mmm_kpi_panel_zone_grid (self, rows[i].zone);
      int r = next_row[rows[i].zone]++;
      MmmKpiPanelRow row = { .row = &rows[i] };
      GtkLabel *name = mmm_kpi_panel_add_label (grid, 0, r, 0.0f, NULL);

      gtk_label_set_text (name, _(rows[i].label));
      gtk_widget_set_hexpand (GTK_WIDGET (name), TRUE);
      row.value = mmm_kpi_panel_add_label (grid, 1, r, 1.0f, "mmm-kpi-value");
      row.cn = mmm_kpi_panel_add_label (grid, 2, r, 1.0f, "mmm-kpi-value");
      gtk_style_context_add_class (gtk_widget_get_style_context (GTK_WIDGET (row.cn)),
                                   "dim-label");
      row.delta = mmm_kpi_panel_add_label (grid, 3, r, 1.0f, "mmm-kpi-value");
      g_array_append_val (self->rows, row);
    }
}

static void
mmm_kpi_panel_build_wheels (MmmKpiPanel *self, GtkGrid *grid, MmmKpiPanelWheels *wheels)
{
  static const char *const quantities[MMM_KPI_WHEEL_N_QUANTITIES] = {
    N_("Fy (N)"), N_("SA (deg)"), N_("Fz (N)"), N_("IA (deg)"),
  };

  for (int w = 0; w < MMM_MAX_WHEELS; w++)
    {
      wheels->names[w] = mmm_kpi_panel_add_label (grid, w + 1, 0, 1.0f, "mmm-column-heading");
      gtk_widget_set_hexpand (GTK_WIDGET (wheels->names[w]), TRUE);
    }
  for (int q = 0; q < MMM_KPI_WHEEL_N_QUANTITIES; q++)
    {
      GtkLabel *name = mmm_kpi_panel_add_label (grid, 0, q + 1, 0.0f, NULL);
      gtk_label_set_text (name, _(quantities[q]));
      for (int w = 0; w < MMM_MAX_WHEELS; w++)
        wheels->cells[q][w] = mmm_kpi_panel_add_label (grid, w + 1, q + 1, 1.0f, "mmm-kpi-value");
    }
}

static void
mmm_kpi_panel_set_unavailable (GtkLabel *label, const char *reason)
{
  gtk_label_set_text (label, mmm_kpi_panel_unavailable);
  /* Core reasons are English; a translation is used when the catalogue has one. */
  gtk_widget_set_tooltip_text (GTK_WIDGET (label), reason != NULL ? _(reason) : NULL);
  gtk_style_context_add_class (gtk_widget_get_style_context (GTK_WIDGET (label)),
                               "mmm-kpi-unavailable");
}

static void
mmm_kpi_panel_set_number (GtkLabel *label, double value, int digits, const char *unit,
                          const char *tooltip)
{
  /* printf follows LC_NUMERIC: the user's decimal separator, as shown numbers should. */
  g_autofree char *text = unit != NULL && unit[0] != '\0'
                              ? g_strdup_printf ("%.*f %s", digits, value, unit)
                              : g_strdup_printf ("%.*f", digits, value);
  gtk_label_set_text (label, text);
  gtk_widget_set_tooltip_text (GTK_WIDGET (label), tooltip);
  gtk_style_context_remove_class (gtk_widget_get_style_context (GTK_WIDGET (label)),
                                  "mmm-kpi-unavailable");
}

static void
mmm_kpi_panel_set_delta (GtkLabel *label, const MmmKpiRow *row, const MmmKpiValue *variant,
                         const MmmKpiValue *baseline)
{
  GtkStyleContext *style = gtk_widget_get_style_context (GTK_WIDGET (label));

  gtk_style_context_remove_class (style, "mmm-delta-better");
  gtk_style_context_remove_class (style, "mmm-delta-worse");
  if (baseline == NULL || !variant->available || !baseline->available)
    {
      gtk_label_set_text (label, baseline != NULL ? mmm_kpi_panel_unavailable : "");
      return;
    }
  double delta = (variant->value - baseline->value) * row->scale;
  g_autofree char *text = g_strdup_printf ("Δ %+.*f", row->digits, delta);
  gtk_label_set_text (label, text);
  int verdict = mmm_kpi_row_compare (row, variant->value, baseline->value);
  if (verdict > 0)
    gtk_style_context_add_class (style, "mmm-delta-better");
  else if (verdict < 0)
    gtk_style_context_add_class (style, "mmm-delta-worse");
  g_autofree char *tip = g_strdup_printf (_("Baseline: %.*f %s"), row->digits,
                                          baseline->value * row->scale, _(row->unit));
  gtk_widget_set_tooltip_text (GTK_WIDGET (label), tip);
}

static void
mmm_kpi_panel_show_row (MmmKpiPanelRow *row, const MmmKpis *kpis, const MmmKpis *baseline)
{
  const MmmKpiValue *value = mmm_kpi_row_value (row->row, kpis);
  const MmmKpiValue *cn = mmm_kpi_row_cn (row->row, kpis);

  if (!value->available)
    mmm_kpi_panel_set_unavailable (row->value, value->reason);
  else
    {
      gboolean edge = mmm_kpi_row_at_grid_edge (row->row, kpis);
      mmm_kpi_panel_set_number (row->value, value->value * row->row->scale, row->row->digits,
                                _(row->row->unit),
                                edge ? _("On the edge of the grid: the true extreme may lie "
                                         "outside it; widen the δ or β range")
                                     : NULL);
      GtkStyleContext *style = gtk_widget_get_style_context (GTK_WIDGET (row->value));
      if (edge)
        gtk_style_context_add_class (style, "mmm-warning");
      else
        gtk_style_context_remove_class (style, "mmm-warning");
    }
  if (cn == NULL)
    gtk_label_set_text (row->cn, "");
  else if (!cn->available)
    mmm_kpi_panel_set_unavailable (row->cn, cn->reason);
  else
    {
      /* TRANSLATORS: the yaw moment coefficient, e.g. "C_N −0.0123" */
      g_autofree char *text = g_strdup_printf (_("C_N %.4f"), cn->value);
      gtk_label_set_text (row->cn, text);
      gtk_widget_set_tooltip_text (GTK_WIDGET (row->cn),
                                   _("Yaw moment coefficient C_N = N / (m g l)"));
    }
  mmm_kpi_panel_set_delta (row->delta, row->row, value,
                           baseline != NULL ? mmm_kpi_row_value (row->row, baseline) : NULL);
}

static void
mmm_kpi_panel_show_wheels (MmmKpiPanelWheels *wheels, const MmmKpiCarState *state)
{
  for (int w = 0; w < MMM_MAX_WHEELS; w++)
    {
      gboolean present = state != NULL && w < state->n_wheels;
      g_autofree char *name = present ? g_ascii_strup (state->wheel_names[w], -1) : NULL;

      gtk_label_set_text (wheels->names[w], present ? name : "");
      for (int q = 0; q < MMM_KPI_WHEEL_N_QUANTITIES; q++)
        {
          GtkLabel *cell = wheels->cells[q][w];
          if (state == NULL || !state->available)
            {
              mmm_kpi_panel_set_unavailable (cell, state != NULL ? state->reason : NULL);
              continue;
            }
          if (!present)
            {
              gtk_label_set_text (cell, "");
              continue;
            }
          const MmmKpiWheel *wheel = &state->wheels[w];
          const MmmKpiValue *values[MMM_KPI_WHEEL_N_QUANTITIES] = {
            &wheel->fy_n, &wheel->sa_deg, &wheel->fz_n, &wheel->ia_deg,
          };
          static const int digits[MMM_KPI_WHEEL_N_QUANTITIES] = { 0, 2, 0, 2 };
          if (!values[q]->available)
            mmm_kpi_panel_set_unavailable (cell, values[q]->reason);
          else
            mmm_kpi_panel_set_number (cell, values[q]->value, digits[q], NULL,
                                      wheel->lifted ? _("This wheel has lifted") : NULL);
        }
    }
}

static MmmKpiSide
mmm_kpi_panel_side (MmmKpiPanel *self)
{
  return gtk_combo_box_get_active (GTK_COMBO_BOX (self->side_combo)) == 1 ? MMM_KPI_SIDE_RIGHT
                                                                           : MMM_KPI_SIDE_LEFT;
}

static void
mmm_kpi_panel_show_sides (MmmKpiPanel *self)
{
  const MmmSidecarKpis *sidecar = mmm_result_get_sidecar_kpis (self->result);

  gtk_widget_set_visible (self->side_box, sidecar != NULL);
  if (sidecar == NULL)
    return;
  g_autofree char *limit = sidecar->grip_ratio_limit.available
                               ? g_strdup_printf ("%.3f", sidecar->grip_ratio_limit.value)
                               : g_strdup (mmm_kpi_panel_unavailable);
  g_autofree char *steady = sidecar->grip_ratio_steady.available
                                ? g_strdup_printf ("%.3f", sidecar->grip_ratio_steady.value)
                                : g_strdup (mmm_kpi_panel_unavailable);
  /* TRANSLATORS: the sidecar's left/right grip ratio at the limit and in steady state */
  g_autofree char *text = g_strdup_printf (_("Grip left / right: %s at the limit, %s in steady "
                                             "state"),
                                           limit, steady);
  gtk_label_set_text (self->side_label, text);
}

static void
mmm_kpi_panel_refresh (MmmKpiPanel *self)
{
  MmmKpiSide side = mmm_kpi_panel_side (self);
  const MmmKpis *kpis = mmm_result_get_side_kpis (self->result, side);
  const MmmKpis *base = self->baseline != NULL ? mmm_result_get_side_kpis (self->baseline, side)
                                               : NULL;

  for (guint i = 0; i < self->rows->len; i++)
    mmm_kpi_panel_show_row (&g_array_index (self->rows, MmmKpiPanelRow, i), kpis, base);
  mmm_kpi_panel_show_wheels (&self->wheels[0], &kpis->limit_state);
  mmm_kpi_panel_show_wheels (&self->wheels[1], &kpis->steady_state);
  gtk_widget_set_visible (GTK_WIDGET (self->baseline_label), self->baseline != NULL);
  mmm_kpi_panel_show_sides (self);
}

void
mmm_kpi_panel_show (MmmKpiPanel *self, MmmResult *result, MmmResult *baseline)
{
  g_return_if_fail (MMM_IS_KPI_PANEL (self));
  g_return_if_fail (MMM_IS_RESULT (result));

  g_set_object (&self->result, result);
  g_set_object (&self->baseline, baseline);
  mmm_kpi_panel_refresh (self);
}

static void
mmm_kpi_panel_side_changed_cb (GtkComboBox *combo, MmmKpiPanel *self)
{
  if (self->result != NULL)
    mmm_kpi_panel_refresh (self);
}

void
mmm_kpi_panel_clear (MmmKpiPanel *self, const char *reason)
{
  g_return_if_fail (MMM_IS_KPI_PANEL (self));

  for (guint i = 0; i < self->rows->len; i++)
    {
      MmmKpiPanelRow *row = &g_array_index (self->rows, MmmKpiPanelRow, i);
      mmm_kpi_panel_set_unavailable (row->value, reason);
      gtk_label_set_text (row->cn, "");
      gtk_label_set_text (row->delta, "");
    }
  mmm_kpi_panel_show_wheels (&self->wheels[0], NULL);
  mmm_kpi_panel_show_wheels (&self->wheels[1], NULL);
  for (int z = 0; z < 2; z++)
    for (int q = 0; q < MMM_KPI_WHEEL_N_QUANTITIES; q++)
      for (int w = 0; w < MMM_MAX_WHEELS; w++)
        gtk_widget_set_tooltip_text (GTK_WIDGET (self->wheels[z].cells[q][w]), reason);
  gtk_widget_set_visible (GTK_WIDGET (self->baseline_label), FALSE);
  gtk_widget_set_visible (self->side_box, FALSE);
  g_clear_object (&self->result);
  g_clear_object (&self->baseline);
}

static MmmKpiPanelRow *
mmm_kpi_panel_find_row (MmmKpiPanel *self, const char *key)
{
  for (guint i = 0; i < self->rows->len; i++)
    {
      MmmKpiPanelRow *row = &g_array_index (self->rows, MmmKpiPanelRow, i);
      if (g_strcmp0 (row->row->key, key) == 0)
        return row;
    }
  return NULL;
}

const char *
mmm_kpi_panel_get_value_text (MmmKpiPanel *self, const char *key)
{
  g_return_val_if_fail (MMM_IS_KPI_PANEL (self), NULL);
  MmmKpiPanelRow *row = mmm_kpi_panel_find_row (self, key);
  return row != NULL ? gtk_label_get_text (row->value) : NULL;
}

const char *
mmm_kpi_panel_get_delta_text (MmmKpiPanel *self, const char *key)
{
  g_return_val_if_fail (MMM_IS_KPI_PANEL (self), NULL);
  MmmKpiPanelRow *row = mmm_kpi_panel_find_row (self, key);
  return row != NULL ? gtk_label_get_text (row->delta) : NULL;
}

static void
mmm_kpi_panel_finalize (GObject *object)
{
  MmmKpiPanel *self = MMM_KPI_PANEL (object);

  g_clear_object (&self->result);
  g_clear_object (&self->baseline);
  g_array_unref (self->rows);
  G_OBJECT_CLASS (mmm_kpi_panel_parent_class)->finalize (object);
}

static void
mmm_kpi_panel_class_init (MmmKpiPanelClass *klass)
{
  GObjectClass *object_class = G_OBJECT_CLASS (klass);
  GtkWidgetClass *widget_class = GTK_WIDGET_CLASS (klass);

  object_class->finalize = mmm_kpi_panel_finalize;

  gtk_widget_class_set_template_from_resource (widget_class, "/org/mmm/Mmm/ui/kpi-panel.ui");
  gtk_widget_class_bind_template_child (widget_class, MmmKpiPanel, baseline_label);
  gtk_widget_class_bind_template_child (widget_class, MmmKpiPanel, side_box);
  gtk_widget_class_bind_template_child (widget_class, MmmKpiPanel, side_combo);
  gtk_widget_class_bind_template_child (widget_class, MmmKpiPanel, side_label);
  gtk_widget_class_bind_template_callback (widget_class, mmm_kpi_panel_side_changed_cb);
  gtk_widget_class_bind_template_child (widget_class, MmmKpiPanel, entry_grid);
  gtk_widget_class_bind_template_child (widget_class, MmmKpiPanel, limit_grid);
  gtk_widget_class_bind_template_child (widget_class, MmmKpiPanel, limit_state_grid);
  gtk_widget_class_bind_template_child (widget_class, MmmKpiPanel, steady_grid);
  gtk_widget_class_bind_template_child (widget_class, MmmKpiPanel, steady_state_grid);
  gtk_widget_class_bind_template_child (widget_class, MmmKpiPanel, yaw_grid);
  gtk_widget_class_bind_template_child (widget_class, MmmKpiPanel, roll_grid);
}

static void
mmm_kpi_panel_init (MmmKpiPanel *self)
{
  gtk_widget_init_template (GTK_WIDGET (self));
  gtk_combo_box_set_active (GTK_COMBO_BOX (self->side_combo), 0);
  self->rows = g_array_new (FALSE, TRUE, sizeof (MmmKpiPanelRow));
  /* Rows come from the table in mmm-kpi-rows.c: one list decides what is shown. */
  mmm_kpi_panel_build_rows (self);
  mmm_kpi_panel_build_wheels (self, self->limit_state_grid, &self->wheels[0]);
  mmm_kpi_panel_build_wheels (self, self->steady_state_grid, &self->wheels[1]);
  mmm_kpi_panel_clear (self, _("No result yet: run the simulation"));
}

GtkWidget *
mmm_kpi_panel_new (void)
{
  return g_object_new (MMM_TYPE_KPI_PANEL, NULL);
}
