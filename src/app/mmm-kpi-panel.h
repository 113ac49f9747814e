/* "Result KPIs": the seven zones of MODEL.md §11 for the current result, with
 * the difference to the baseline when one is set; a sidecar's left and right
 * turns side by side, with its own left-against-right zone. A value that
 * could not be computed shows "—" and says why in its tooltip. */
#pragma once

#include <gtk/gtk.h>

#include "mmm-result.h"

G_BEGIN_DECLS

#define MMM_TYPE_KPI_PANEL (mmm_kpi_panel_get_type ())
G_DECLARE_FINAL_TYPE (MmmKpiPanel, mmm_kpi_panel, MMM, KPI_PANEL, GtkBox)

GtkWidget *mmm_kpi_panel_new (void);

/* Shows result's KPIs; baseline may be NULL (no deltas). */
void mmm_kpi_panel_show (MmmKpiPanel *self, MmmResult *result, MmmResult *baseline);

/* Shows every value as unavailable, with reason as the tooltip. */
void mmm_kpi_panel_clear (MmmKpiPanel *self, const char *reason);

/* The shown value and delta texts of row key (see mmm-kpi-rows.c), for tests
 * and exports; NULL for an unknown key. */
const char *mmm_kpi_panel_get_value_text (MmmKpiPanel *self, const char *key);
const char *mmm_kpi_panel_get_delta_text (MmmKpiPanel *self, const char *key);

/* The value text of row key for one turn direction (a sidecar's right-turn
 * column with MMM_KPI_SIDE_RIGHT); also the sidecar rows ("sidecar.pull",
 * see mmm-kpi-sidecar.c). */
const char *mmm_kpi_panel_get_side_text (MmmKpiPanel *self, const char *key, MmmKpiSide side);

G_END_DECLS
