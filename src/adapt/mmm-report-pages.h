/* The pages of the report (`mmm-cli report`, the GUI's Export Report): an A4 landscape PDF
 * an engineer can print.
 *
 *   page 1       the setup: name, file, key parameters with units, notes
 *   page 2       the seven KPI zones as tables
 *   pages 3-6    the N–Ay diagram, stability index, steer and body slip against Ay
 *
 * Every page has a footer with the setup, the date and "page n of N". */
#pragma once

#include <cairo.h>
#include <stdbool.h>

#include "mmm-plot.h"
#include "mmm-run.h"

#define MMM_REPORT_PAGES 6

/* A4 landscape in points. */
#define MMM_REPORT_WIDTH_PT 841.89
#define MMM_REPORT_HEIGHT_PT 595.28

typedef struct
{
  const MmmRunResult *result;    /* the solved run, borrowed */
  const MmmPlotDiagram *diagram; /* its plots' input (one run), borrowed */
  const char *date;              /* shown in the footer ("2025-05-01 14:02"), borrowed */
} MmmReport;

/* An MmmPlotPageFunc: draws page (0-based) of the report in user_data (an MmmReport). */
bool mmm_report_draw_page_cb (cairo_t *cr, double width_pt, double height_pt, int page,
                              void *user_data);
