/* The sidecar-only part of the KPI panel (MODEL.md §10, §11): the left/right
 * grip ratios, the straight-line trim and its pull, and the tip limit of each
 * turn direction. Rows of labels in the panel's "Sidecar" grid; the panel
 * owns the widgets, this file only knows what they show. */
#pragma once

#include <gtk/gtk.h>

#include "mmm-sidecar-kpi.h"

G_BEGIN_DECLS

#define MMM_KPI_SIDECAR_N_ROWS 7

/* Adds the rows' names and value labels to grid; values[] receives the
 * MMM_KPI_SIDECAR_N_ROWS value labels (owned by grid). */
void mmm_kpi_sidecar_build (GtkGrid *grid, GtkLabel **values);

/* Shows kpis in the value labels. */
void mmm_kpi_sidecar_show (GtkLabel **values, const MmmSidecarKpis *kpis);

/* The row index of key ("sidecar.pull", see mmm-kpi-sidecar.c), -1 if none. */
int mmm_kpi_sidecar_find (const char *key);

G_END_DECLS
