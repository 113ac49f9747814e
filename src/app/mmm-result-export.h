/* Results to files: the grid points as CSV (one row per point, every wheel's
 * state in columns) or the KPIs as JSON, chosen by the file's extension. The
 * bytes are `mmm-cli run`'s grid.csv and kpi.json (src/adapt's writers;
 * docs/output-format.md), with a '.' decimal point whatever the GUI's
 * language; the write is atomic (g_file_set_contents). */
#pragma once

#include <glib.h>

#include "mmm-result.h"

G_BEGIN_DECLS

/* The text of the file (free with g_free); NULL (errno set) if it cannot be made. */
char *mmm_result_export_csv (MmmResult *result);
char *mmm_result_export_json (MmmResult *result);

/* .json writes the KPIs, anything else the CSV. */
gboolean mmm_result_export_file (MmmResult *result, const char *path, GError **error);

/* The printable A4 report of `mmm-cli report` (MMM_REPORT_PAGES pages: setup,
 * KPIs, the four plots) as a PDF at path. The pages are in English, as the
 * CLI's, so a report reads the same whoever exported it. */
gboolean mmm_result_export_report (MmmResult *result, const char *path, GError **error);

G_END_DECLS
