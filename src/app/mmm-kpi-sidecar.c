#include "mmm-kpi-sidecar.h"

#include <glib/gi18n.h>

#include "mmm-sidecar-model.h"

typedef struct
{
  const char *key;   /* stable id for tests and exports */
  const char *label; /* untranslated */
  const char *unit;  /* untranslated, "" for a ratio */
  int digits;
} MmmKpiSidecarRow;

static const MmmKpiSidecarRow mmm_kpi_sidecar_rows[MMM_KPI_SIDECAR_N_ROWS] = {
  { "sidecar.grip_ratio_limit", N_ ("Grip ratio left / right, limit"), "", 3 },
  { "sidecar.grip_ratio_steady", N_ ("Grip ratio left / right, steady state"), "", 3 },
  { "sidecar.trim_delta", N_ ("Straight-line trim: steer δ"), N_ ("deg"), 3 },
  { "sidecar.trim_beta", N_ ("Straight-line trim: body slip β"), N_ ("deg"), 3 },
  { "sidecar.pull", N_ ("Pull N at δ = β = 0"), N_ ("N·m"), 1 },
  { "sidecar.tip_left", N_ ("Tip limit, left turns"), N_ ("g"), 3 },
  { "sidecar.tip_right", N_ ("Tip limit, right turns"), N_ ("g"), 3 },
};

enum
{
  ROW_GRIP_LIMIT = 0,
  ROW_GRIP_STEADY,
  ROW_TRIM_DELTA,
  ROW_TRIM_BETA,
  ROW_PULL,
  ROW_TIP_LEFT,
  ROW_TIP_RIGHT,
};

void
mmm_kpi_sidecar_build (GtkGrid *grid, GtkLabel **values)
{
  for (int r = 0; r < MMM_KPI_SIDECAR_N_ROWS; r++)
    {
      GtkWidget *name = gtk_label_new (_ (mmm_kpi_sidecar_rows[r].label));
      GtkWidget *value = gtk_label_new (NULL);

      gtk_label_set_xalign (GTK_LABEL (name), 0.0f);
      gtk_widget_set_hexpand (name, TRUE);
      /* Names give way to the numbers in a narrow panel by wrapping (as the zone rows). */
      gtk_label_set_line_wrap (GTK_LABEL (name), TRUE);
      gtk_label_set_line_wrap_mode (GTK_LABEL (name), PANGO_WRAP_WORD_CHAR);
      gtk_label_set_width_chars (GTK_LABEL (name), 12);
      gtk_label_set_max_width_chars (GTK_LABEL (name), 26);
      gtk_widget_set_tooltip_text (name, _ (mmm_kpi_sidecar_rows[r].label));
      gtk_label_set_xalign (GTK_LABEL (value), 1.0f);
      gtk_style_context_add_class (gtk_widget_get_style_context (value), "mmm-kpi-value");
      gtk_grid_attach (grid, name, 0, r, 1, 1);
      gtk_grid_attach (grid, value, 1, r, 1, 1);
      gtk_widget_show (name);
      gtk_widget_show (value);
      values[r] = GTK_LABEL (value);
    }
}

/* reason: a core English text (translated through the catalogue), or NULL. */
static void
mmm_kpi_sidecar_set (GtkLabel *label, int row, gboolean available, double value, const char *reason,
                     const char *tooltip)
{
  const MmmKpiSidecarRow *spec = &mmm_kpi_sidecar_rows[row];
  GtkStyleContext *style = gtk_widget_get_style_context (GTK_WIDGET (label));

  if (!available)
    {
      gtk_label_set_text (label, "—");
      gtk_widget_set_tooltip_text (GTK_WIDGET (label), reason != NULL ? _ (reason) : NULL);
      gtk_style_context_add_class (style, "mmm-kpi-unavailable");
      return;
    }
  /* The panel's number format: locale decimal separator, unit after a space. */
  g_autofree char *text = spec->unit[0] != '\0'
                              ? g_strdup_printf ("%.*f %s", spec->digits, value, _ (spec->unit))
                              : g_strdup_printf ("%.*f", spec->digits, value);
  gtk_label_set_text (label, text);
  gtk_widget_set_tooltip_text (GTK_WIDGET (label), tooltip);
  gtk_style_context_remove_class (style, "mmm-kpi-unavailable");
}

static const char *
mmm_kpi_sidecar_tip_tooltip (int wheel)
{
  switch (wheel)
    {
    case MMM_SIDECAR_FRONT: return _ ("The front wheel lifts first");
    case MMM_SIDECAR_REAR: return _ ("The rear wheel lifts first");
    case MMM_SIDECAR_SIDE: return _ ("The side wheel lifts first");
    default: return NULL;
    }
}

void
mmm_kpi_sidecar_show (GtkLabel **values, const MmmSidecarKpis *kpis)
{
  const MmmSidecarTrim *trim = &kpis->trim;
  const char *pull_tip = trim->pull_n_nm > 0   ? _ ("Pulls to the left")
                         : trim->pull_n_nm < 0 ? _ ("Pulls to the right")
                                               : NULL;

  mmm_kpi_sidecar_set (values[ROW_GRIP_LIMIT], ROW_GRIP_LIMIT, kpis->grip_ratio_limit.available,
                       kpis->grip_ratio_limit.value, kpis->grip_ratio_limit.reason,
                       _ ("Above 1: more grip in left turns"));
  mmm_kpi_sidecar_set (values[ROW_GRIP_STEADY], ROW_GRIP_STEADY, kpis->grip_ratio_steady.available,
                       kpis->grip_ratio_steady.value, kpis->grip_ratio_steady.reason,
                       _ ("Above 1: more grip in left turns"));
  mmm_kpi_sidecar_set (values[ROW_TRIM_DELTA], ROW_TRIM_DELTA, trim->available, trim->delta_deg,
                       trim->reason, _ ("Handlebar angle at which the vehicle runs straight"));
  mmm_kpi_sidecar_set (values[ROW_TRIM_BETA], ROW_TRIM_BETA, trim->available, trim->beta_deg,
                       trim->reason, _ ("Body slip at which the vehicle runs straight"));
  mmm_kpi_sidecar_set (values[ROW_PULL], ROW_PULL, trim->pull_available, trim->pull_n_nm,
                       trim->reason, pull_tip);
  mmm_kpi_sidecar_set (values[ROW_TIP_LEFT], ROW_TIP_LEFT, kpis->tip_limit_left_g.available,
                       kpis->tip_limit_left_g.value, kpis->tip_limit_left_g.reason,
                       mmm_kpi_sidecar_tip_tooltip (kpis->tip_wheel_left));
  mmm_kpi_sidecar_set (values[ROW_TIP_RIGHT], ROW_TIP_RIGHT, kpis->tip_limit_right_g.available,
                       kpis->tip_limit_right_g.value, kpis->tip_limit_right_g.reason,
                       mmm_kpi_sidecar_tip_tooltip (kpis->tip_wheel_right));
}

int
mmm_kpi_sidecar_find (const char *key)
{
  for (int r = 0; r < MMM_KPI_SIDECAR_N_ROWS; r++)
    if (g_strcmp0 (mmm_kpi_sidecar_rows[r].key, key) == 0)
      return r;
  return -1;
}
