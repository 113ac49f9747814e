#include "mmm-result-export.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>

#include "mmm-gerror.h"
#include "mmm-report-pages.h"
#include "mmm-results-csv.h"
#include "mmm-results-json.h"

typedef int (*MmmResultExportWriter) (FILE *out, const MmmResultsView *view);

static int
mmm_result_export_grid_cb (FILE *out, const MmmResultsView *view)
{
  return mmm_results_write_grid_csv (out, view->grid);
}

/* The text src/adapt's writer makes of result: the very bytes `mmm-cli run` writes. NULL
 * (errno set) when the memory stream fails. */
static char *
mmm_result_export_write (MmmResult *result, MmmResultExportWriter writer)
{
  const MmmResultsView view = {
    .setup = mmm_result_get_setup (result),
    .grid = mmm_result_get_grid (result),
    .line = mmm_result_get_steady_state (result),
    .kpis = mmm_result_get_kpis (result),
    .sidecar = mmm_result_get_sidecar_kpis (result),
  };
  char *buffer = NULL;
  size_t size = 0;
  FILE *out = open_memstream (&buffer, &size);

  if (out == NULL)
    return NULL;
  int status = writer (out, &view);
  if (fclose (out) != 0 || status != 0)
    {
      free (buffer);
      return NULL;
    }
  /* open_memstream's buffer is malloc'd; hand out GLib memory as the header promises. */
  char *text = g_strndup (buffer, size);
  free (buffer);
  return text;
}

char *
mmm_result_export_csv (MmmResult *result)
{
  return mmm_result_export_write (result, mmm_result_export_grid_cb);
}

char *
mmm_result_export_json (MmmResult *result)
{
  return mmm_result_export_write (result, mmm_results_write_kpi_json);
}

gboolean
mmm_result_export_file (MmmResult *result, const char *path, GError **error)
{
  g_autofree char *lower = g_ascii_strdown (path, -1);
  g_autofree char *text = g_str_has_suffix (lower, ".json") ? mmm_result_export_json (result)
                                                            : mmm_result_export_csv (result);

  if (text == NULL)
    {
      int code = errno;
      g_set_error (error, G_FILE_ERROR, g_file_error_from_errno (code), "%s: %s", path,
                   g_strerror (code));
      return FALSE;
    }
  return g_file_set_contents (path, text, -1, error);
}

gboolean
mmm_result_export_report (MmmResult *result, const char *path, GError **error)
{
  g_autoptr (GDateTime) now = g_date_time_new_now_local ();
  g_autofree char *date = g_date_time_format (now, "%Y-%m-%d %H:%M");
  const MmmRunResult *run = mmm_result_get_run (result);
  /* The result's own plot run, one run per report as the CLI draws it. */
  MmmPlotDiagram diagram = { mmm_result_get_plot_run (result), 1, NULL, NULL };
  MmmReport report = { run, &diagram, date };
  g_autofree char *title = g_strdup_printf ("mmm report: %s", run->setup.name);
  MmmError core_error = { 0 };

  if (mmm_plot_export_pdf_pages (path, title, MMM_REPORT_WIDTH_PT, MMM_REPORT_HEIGHT_PT,
                                 MMM_REPORT_PAGES, mmm_report_draw_page_cb, &report, &core_error)
      != MMM_OK)
    {
      mmm_gerror_from_core (error, &core_error);
      return FALSE;
    }
  return TRUE;
}
