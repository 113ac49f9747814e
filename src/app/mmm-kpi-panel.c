#include "mmm-kpi-panel.h"

#include <glib/gi18n.h>
#include <math.h>

#include "mmm-kpi-rows.h"
#include "mmm-kpi-sidecar.h"

/* The widgets of one KPI row. A sidecar shows its left and right turns side
 * by side (value, value_right) without C_N, which would not fit twice; its
 * deltas go under the values (grid row `row_index + 1`, empty for a car, so
 * GtkGrid gives it no height), as two more columns would not fit at 1366 px. */
typedef struct
{
  const MmmKpiRow *row;
  int row_index;
  GtkLabel *value;
  GtkLabel *value_right;
  GtkLabel *cn;
  GtkLabel *delta;
  GtkLabel *delta_right;
} MmmKpiPanelRow;

enum
{
  MMM_KPI_COLUMN_NAME = 0,
  MMM_KPI_COLUMN_VALUE,
  MMM_KPI_COLUMN_VALUE_RIGHT,
  MMM_KPI_COLUMN_CN,
  MMM_KPI_COLUMN_DELTA,
};

/* Per-wheel quantities of the car state zones. */
enum
{
  MMM_KPI_WHEEL_FY = 0,
  MMM_KPI_WHEEL_SA,
  MMM_KPI_WHEEL_FZ,
  MMM_KPI_WHEEL_IA,
  MMM_KPI_WHEEL_N_QUANTITIES
};

typedef struct
{
  GtkLabel *title; /* "Left turn" or "Right turn" for a sidecar, "" for a car */
  GtkLabel *names[MMM_MAX_WHEELS];
  GtkLabel *quantities[MMM_KPI_WHEEL_N_QUANTITIES];
  GtkLabel *cells[MMM_KPI_WHEEL_N_QUANTITIES][MMM_MAX_WHEELS];
} MmmKpiPanelWheels;

struct _MmmKpiPanel
{
  GtkBox parent_instance;

  GtkLabel *baseline_label;
  GtkLabel *edge_label; /* what an orange value means, shown while there is one */
  GtkWidget *sidecar_frame;
  GtkGrid *sidecar_grid;
  GtkGrid *entry_grid;
  GtkGrid *limit_grid;
  GtkGrid *limit_state_grid;
  GtkGrid *steady_grid;
  GtkGrid *steady_state_grid;
  GtkGrid *yaw_grid;
  GtkGrid *roll_grid;

  MmmResult *result;
  MmmResult *baseline;
  GArray *rows;                              /* MmmKpiPanelRow */
  GtkLabel *headings[MMM_KPI_ZONE_COUNT][2]; /* "Left turn", "Right turn" above the values */
  MmmKpiPanelWheels wheels[2][2];            /* [zone 3, zone 5][left, right turns] */
  GtkLabel *sidecar_values[MMM_KPI_SIDECAR_N_ROWS];
};

G_DEFINE_FINAL_TYPE (MmmKpiPanel, mmm_kpi_panel, GTK_TYPE_BOX)

static const char *const mmm_kpi_panel_unavailable = "—";

/* For xgettext only: the sidecar's wheel names as the core spells them
 * (mmm-sidecar-model.c), looked up with _() in mmm_kpi_panel_show_wheels. */
static const char *const mmm_kpi_panel_sidecar_wheels[] G_GNUC_UNUSED = {
  N_ ("front"),
  N_ ("rear"),
  N_ ("side"),
};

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
    self->entry_grid,        self->limit_grid, self->limit_state_grid, self->steady_grid,
    self->steady_state_grid, self->yaw_grid,   self->roll_grid,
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
      MmmKpiZone zone = rows[i].zone;
      if (next_row[zone] == 0)
        {
          /* Row 0: the turn directions of a sidecar, hidden for a car. */
          self->headings[zone][0]
              = mmm_kpi_panel_add_label (grid, MMM_KPI_COLUMN_VALUE, 0, 1.0f, "mmm-column-heading");
          self->headings[zone][1] = mmm_kpi_panel_add_label (grid, MMM_KPI_COLUMN_VALUE_RIGHT, 0,
                                                             1.0f, "mmm-column-heading");
          gtk_label_set_text (self->headings[zone][0], _ ("Left turn"));
          gtk_label_set_text (self->headings[zone][1], _ ("Right turn"));
          next_row[zone] = 1;
        }
      int r = next_row[zone];
      next_row[zone] += 2; /* r + 1: a sidecar's deltas */
      MmmKpiPanelRow row = { .row = &rows[i], .row_index = r };
      GtkLabel *name = mmm_kpi_panel_add_label (grid, MMM_KPI_COLUMN_NAME, r, 0.0f, NULL);

      gtk_label_set_text (name, _ (rows[i].label));
      gtk_widget_set_hexpand (GTK_WIDGET (name), TRUE);
      /* A sidecar's two value columns must not widen the window at 1366 px:
       * names give way by wrapping onto a second line, numbers never do. */
      gtk_label_set_line_wrap (name, TRUE);
      gtk_label_set_line_wrap_mode (name, PANGO_WRAP_WORD_CHAR);
      gtk_label_set_width_chars (name, 12);
      gtk_label_set_max_width_chars (name, 24);
      gtk_widget_set_tooltip_text (GTK_WIDGET (name), _ (mmm_kpi_row_tooltip (&rows[i])));
      row.value = mmm_kpi_panel_add_label (grid, MMM_KPI_COLUMN_VALUE, r, 1.0f, "mmm-kpi-value");
      row.value_right
          = mmm_kpi_panel_add_label (grid, MMM_KPI_COLUMN_VALUE_RIGHT, r, 1.0f, "mmm-kpi-value");
      row.cn = mmm_kpi_panel_add_label (grid, MMM_KPI_COLUMN_CN, r, 1.0f, "mmm-kpi-value");
      gtk_style_context_add_class (gtk_widget_get_style_context (GTK_WIDGET (row.cn)), "dim-label");
      row.delta = mmm_kpi_panel_add_label (grid, MMM_KPI_COLUMN_DELTA, r, 1.0f, "mmm-kpi-value");
      row.delta_right = mmm_kpi_panel_add_label (grid, MMM_KPI_COLUMN_VALUE_RIGHT, r + 1, 1.0f,
                                                 "mmm-kpi-value");
      g_array_append_val (self->rows, row);
    }
}

/* One block of per-wheel cells from first_row down; a sidecar stacks its
 * right-turn block under the left-turn one (six wheel columns would not fit). */
static void
mmm_kpi_panel_build_wheels (GtkGrid *grid, MmmKpiPanelWheels *wheels, int first_row)
{
  static const char *const quantities[MMM_KPI_WHEEL_N_QUANTITIES] = {
    N_ ("Fy (N)"),
    N_ ("SA (deg)"),
    N_ ("Fz (N)"),
    N_ ("IA (deg)"),
  };

  wheels->title = mmm_kpi_panel_add_label (grid, 0, first_row, 0.0f, "mmm-column-heading");
  for (int w = 0; w < MMM_MAX_WHEELS; w++)
    {
      wheels->names[w]
          = mmm_kpi_panel_add_label (grid, w + 1, first_row, 1.0f, "mmm-column-heading");
      gtk_widget_set_hexpand (GTK_WIDGET (wheels->names[w]), TRUE);
    }
  for (int q = 0; q < MMM_KPI_WHEEL_N_QUANTITIES; q++)
    {
      int r = first_row + q + 1;
      wheels->quantities[q] = mmm_kpi_panel_add_label (grid, 0, r, 0.0f, NULL);
      gtk_label_set_text (wheels->quantities[q], _ (quantities[q]));
      for (int w = 0; w < MMM_MAX_WHEELS; w++)
        wheels->cells[q][w] = mmm_kpi_panel_add_label (grid, w + 1, r, 1.0f, "mmm-kpi-value");
    }
}

static void
mmm_kpi_panel_show_wheel_block (MmmKpiPanelWheels *wheels, gboolean visible)
{
  gtk_widget_set_visible (GTK_WIDGET (wheels->title), visible);
  for (int w = 0; w < MMM_MAX_WHEELS; w++)
    gtk_widget_set_visible (GTK_WIDGET (wheels->names[w]), visible);
  for (int q = 0; q < MMM_KPI_WHEEL_N_QUANTITIES; q++)
    {
      gtk_widget_set_visible (GTK_WIDGET (wheels->quantities[q]), visible);
      for (int w = 0; w < MMM_MAX_WHEELS; w++)
        gtk_widget_set_visible (GTK_WIDGET (wheels->cells[q][w]), visible);
    }
}

static void
mmm_kpi_panel_set_unavailable (GtkLabel *label, const char *reason)
{
  gtk_label_set_text (label, mmm_kpi_panel_unavailable);
  /* Core reasons are English; a translation is used when the catalogue has one. */
  gtk_widget_set_tooltip_text (GTK_WIDGET (label), reason != NULL ? _ (reason) : NULL);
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
  g_autofree char *tip = g_strdup_printf (_ ("Baseline: %.*f %s"), row->digits,
                                          baseline->value * row->scale, _ (row->unit));
  gtk_widget_set_tooltip_text (GTK_WIDGET (label), tip);
}

/* Returns whether the value is on the edge of the grid (shown orange). */
static gboolean
mmm_kpi_panel_show_value (GtkLabel *label, const MmmKpiRow *row, const MmmKpis *kpis)
{
  const MmmKpiValue *value = mmm_kpi_row_value (row, kpis);

  if (!value->available)
    {
      mmm_kpi_panel_set_unavailable (label, value->reason);
      gtk_style_context_remove_class (gtk_widget_get_style_context (GTK_WIDGET (label)),
                                      "mmm-warning");
      return FALSE;
    }
  gboolean edge = mmm_kpi_row_at_grid_edge (row, kpis);
  mmm_kpi_panel_set_number (label, value->value * row->scale, row->digits, _ (row->unit),
                            edge ? _ ("On the edge of the grid: the true extreme may lie "
                                      "outside it; widen the δ or β range")
                                 : NULL);
  GtkStyleContext *style = gtk_widget_get_style_context (GTK_WIDGET (label));
  if (edge)
    gtk_style_context_add_class (style, "mmm-warning");
  else
    gtk_style_context_remove_class (style, "mmm-warning");
  return edge;
}

/* right and right_baseline are the right turns of a sidecar, NULL for a car.
 * Returns whether a value is on the edge of the grid. */
static gboolean
mmm_kpi_panel_show_row (MmmKpiPanelRow *row, const MmmKpis *kpis, const MmmKpis *baseline,
                        const MmmKpis *right, const MmmKpis *right_baseline)
{
  const MmmKpiValue *cn = right == NULL ? mmm_kpi_row_cn (row->row, kpis) : NULL;

  gboolean edge = mmm_kpi_panel_show_value (row->value, row->row, kpis);
  gtk_widget_set_visible (GTK_WIDGET (row->value_right), right != NULL);
  gtk_widget_set_visible (GTK_WIDGET (row->delta_right), right != NULL && right_baseline != NULL);
  /* A sidecar's delta has a line of its own: no baseline, no empty line. */
  gtk_widget_set_visible (GTK_WIDGET (row->delta), right == NULL || baseline != NULL);
  if (right != NULL)
    {
      edge = mmm_kpi_panel_show_value (row->value_right, row->row, right) || edge;
      mmm_kpi_panel_set_delta (row->delta_right, row->row, mmm_kpi_row_value (row->row, right),
                               right_baseline != NULL ? mmm_kpi_row_value (row->row, right_baseline)
                                                      : NULL);
    }
  if (cn == NULL)
    gtk_label_set_text (row->cn, "");
  else if (!cn->available)
    mmm_kpi_panel_set_unavailable (row->cn, cn->reason);
  else
    {
      /* TRANSLATORS: the yaw moment coefficient, e.g. "C_N −0.0123" */
      g_autofree char *text = g_strdup_printf (_ ("C_N %.4f"), cn->value);
      gtk_label_set_text (row->cn, text);
      gtk_widget_set_tooltip_text (GTK_WIDGET (row->cn),
                                   _ ("Yaw moment coefficient C_N = N / (m g l)"));
    }
  mmm_kpi_panel_set_delta (row->delta, row->row, mmm_kpi_row_value (row->row, kpis),
                           baseline != NULL ? mmm_kpi_row_value (row->row, baseline) : NULL);
  return edge;
}

static void
mmm_kpi_panel_show_wheels (MmmKpiPanelWheels *wheels, const MmmKpiCarState *state)
{
  mmm_kpi_panel_show_wheel_block (wheels, TRUE);
  for (int w = 0; w < MMM_MAX_WHEELS; w++)
    {
      gboolean present = state != NULL && w < state->n_wheels;
      /* The core's names ("fl" ... or a sidecar's "front", "rear", "side"), in
       * capitals as column headings; the sidecar's words are translated. */
      g_autofree char *name = present ? g_utf8_strup (_ (state->wheel_names[w]), -1) : NULL;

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
            &wheel->fy_n,
            &wheel->sa_deg,
            &wheel->fz_n,
            &wheel->ia_deg,
          };
          static const int digits[MMM_KPI_WHEEL_N_QUANTITIES] = { 0, 2, 0, 2 };
          if (!values[q]->available)
            mmm_kpi_panel_set_unavailable (cell, values[q]->reason);
          else
            mmm_kpi_panel_set_number (cell, values[q]->value, digits[q], NULL,
                                      wheel->lifted ? _ ("This wheel has lifted") : NULL);
        }
    }
}

/* A car's delta follows its C_N on the value's line; a sidecar's sits under
 * the left-turn value, as delta_right does under the right-turn one. */
static void
mmm_kpi_panel_place_deltas (MmmKpiPanel *self, gboolean sidecar)
{
  for (guint i = 0; i < self->rows->len; i++)
    {
      MmmKpiPanelRow *row = &g_array_index (self->rows, MmmKpiPanelRow, i);
      GtkWidget *delta = GTK_WIDGET (row->delta);
      GtkContainer *grid = GTK_CONTAINER (gtk_widget_get_parent (delta));
      gtk_container_child_set (grid, delta, "left-attach",
                               sidecar ? MMM_KPI_COLUMN_VALUE : MMM_KPI_COLUMN_DELTA, "top-attach",
                               row->row_index + (sidecar ? 1 : 0), NULL);
    }
}

static void
mmm_kpi_panel_show_sides (MmmKpiPanel *self, gboolean sidecar)
{
  mmm_kpi_panel_place_deltas (self, sidecar);
  for (int z = 0; z < MMM_KPI_ZONE_COUNT; z++)
    for (int side = 0; side < 2; side++)
      if (self->headings[z][side] != NULL)
        gtk_widget_set_visible (GTK_WIDGET (self->headings[z][side]), sidecar);
  for (int z = 0; z < 2; z++)
    {
      gtk_label_set_text (self->wheels[z][0].title, sidecar ? _ ("Left turn") : "");
      gtk_label_set_text (self->wheels[z][1].title, _ ("Right turn"));
      if (!sidecar)
        mmm_kpi_panel_show_wheel_block (&self->wheels[z][1], FALSE);
    }
  gtk_widget_set_visible (self->sidecar_frame, sidecar);
}

static void
mmm_kpi_panel_refresh (MmmKpiPanel *self)
{
  const MmmSidecarKpis *sidecar = mmm_result_get_sidecar_kpis (self->result);
  const MmmKpis *kpis = mmm_result_get_side_kpis (self->result, MMM_KPI_SIDE_LEFT);
  const MmmKpis *base = self->baseline != NULL
                            ? mmm_result_get_side_kpis (self->baseline, MMM_KPI_SIDE_LEFT)
                            : NULL;
  const MmmKpis *right = sidecar != NULL ? &sidecar->right : NULL;
  /* A car baseline has no right turns to compare a sidecar's with. */
  const MmmKpis *right_base = right != NULL && self->baseline != NULL
                                      && mmm_result_get_sidecar_kpis (self->baseline) != NULL
                                  ? mmm_result_get_side_kpis (self->baseline, MMM_KPI_SIDE_RIGHT)
                                  : NULL;

  gboolean edge = FALSE;
  for (guint i = 0; i < self->rows->len; i++)
    edge = mmm_kpi_panel_show_row (&g_array_index (self->rows, MmmKpiPanelRow, i), kpis, base,
                                   right, right_base)
           || edge;
  mmm_kpi_panel_show_wheels (&self->wheels[0][0], &kpis->limit_state);
  mmm_kpi_panel_show_wheels (&self->wheels[1][0], &kpis->steady_state);
  if (right != NULL)
    {
      mmm_kpi_panel_show_wheels (&self->wheels[0][1], &right->limit_state);
      mmm_kpi_panel_show_wheels (&self->wheels[1][1], &right->steady_state);
      mmm_kpi_sidecar_show (self->sidecar_values, sidecar);
    }
  mmm_kpi_panel_show_sides (self, right != NULL);
  gtk_widget_set_visible (GTK_WIDGET (self->baseline_label), self->baseline != NULL);
  gtk_widget_set_visible (GTK_WIDGET (self->edge_label), edge);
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

void
mmm_kpi_panel_clear (MmmKpiPanel *self, const char *reason)
{
  g_return_if_fail (MMM_IS_KPI_PANEL (self));

  for (guint i = 0; i < self->rows->len; i++)
    {
      MmmKpiPanelRow *row = &g_array_index (self->rows, MmmKpiPanelRow, i);
      mmm_kpi_panel_set_unavailable (row->value, reason);
      gtk_widget_set_visible (GTK_WIDGET (row->value_right), FALSE);
      gtk_widget_set_visible (GTK_WIDGET (row->delta_right), FALSE);
      gtk_label_set_text (row->cn, "");
      gtk_label_set_text (row->delta, "");
    }
  for (int z = 0; z < 2; z++)
    {
      mmm_kpi_panel_show_wheels (&self->wheels[z][0], NULL);
      for (int q = 0; q < MMM_KPI_WHEEL_N_QUANTITIES; q++)
        for (int w = 0; w < MMM_MAX_WHEELS; w++)
          gtk_widget_set_tooltip_text (GTK_WIDGET (self->wheels[z][0].cells[q][w]), reason);
    }
  mmm_kpi_panel_show_sides (self, FALSE);
  gtk_widget_set_visible (GTK_WIDGET (self->baseline_label), FALSE);
  gtk_widget_set_visible (GTK_WIDGET (self->edge_label), FALSE);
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
  return mmm_kpi_panel_get_side_text (self, key, MMM_KPI_SIDE_LEFT);
}

const char *
mmm_kpi_panel_get_side_text (MmmKpiPanel *self, const char *key, MmmKpiSide side)
{
  g_return_val_if_fail (MMM_IS_KPI_PANEL (self), NULL);
  MmmKpiPanelRow *row = mmm_kpi_panel_find_row (self, key);
  if (row != NULL)
    return gtk_label_get_text (side == MMM_KPI_SIDE_RIGHT ? row->value_right : row->value);
  int index = mmm_kpi_sidecar_find (key);
  return index >= 0 ? gtk_label_get_text (self->sidecar_values[index]) : NULL;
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
  gtk_widget_class_bind_template_child (widget_class, MmmKpiPanel, edge_label);
  gtk_widget_class_bind_template_child (widget_class, MmmKpiPanel, sidecar_frame);
  gtk_widget_class_bind_template_child (widget_class, MmmKpiPanel, sidecar_grid);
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
  self->rows = g_array_new (FALSE, TRUE, sizeof (MmmKpiPanelRow));
  /* Rows come from the table in mmm-kpi-rows.c: one list decides what is shown. */
  mmm_kpi_panel_build_rows (self);
  for (int side = 0; side < 2; side++)
    {
      int first_row = side * (MMM_KPI_WHEEL_N_QUANTITIES + 1);
      mmm_kpi_panel_build_wheels (self->limit_state_grid, &self->wheels[0][side], first_row);
      mmm_kpi_panel_build_wheels (self->steady_state_grid, &self->wheels[1][side], first_row);
    }
  mmm_kpi_sidecar_build (self->sidecar_grid, self->sidecar_values);
  mmm_kpi_panel_clear (self, _ ("No result yet: run the simulation"));
}

GtkWidget *
mmm_kpi_panel_new (void)
{
  return g_object_new (MMM_TYPE_KPI_PANEL, NULL);
}
