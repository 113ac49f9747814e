#include "mmm-result-export.h"

#include <math.h>

#include "mmm-gerror.h"
#include "mmm-kpi-rows.h"
#include "mmm-report-pages.h"

/* g_ascii_formatd is locale-independent, unlike printf under setlocale. */
static void
mmm_result_export_number (GString *out, double value)
{
  char buf[G_ASCII_DTOSTR_BUF_SIZE];

  if (!isfinite (value))
    {
      g_string_append (out, "nan");
      return;
    }
  g_string_append (out, g_ascii_formatd (buf, sizeof buf, "%.17g", value));
}

char *
mmm_result_export_csv (MmmResult *result)
{
  const MmmGrid *grid = mmm_result_get_grid (result);
  GString *out = g_string_new ("delta_deg,beta_deg,ay_mps2,ay_g,n_nm,cn,converged,iterations,flags");
  static const char *const wheel_columns[] = { "fz_n", "sa_deg", "ia_deg", "fx_n", "fy_n", "mz_nm" };

  for (int w = 0; w < grid->n_wheels; w++)
    for (gsize c = 0; c < G_N_ELEMENTS (wheel_columns); c++)
      g_string_append_printf (out, ",%s_%s", grid->wheel_names[w], wheel_columns[c]);
  g_string_append_c (out, '\n');

  for (long i = 0; i < (long) grid->n_delta * grid->n_beta; i++)
    {
      const MmmPoint *p = &grid->points[i];
      const double values[] = { p->delta_deg, p->beta_deg, p->ay_mps2, p->ay_g, p->n_nm, p->cn };
      for (gsize v = 0; v < G_N_ELEMENTS (values); v++)
        {
          if (v > 0)
            g_string_append_c (out, ',');
          mmm_result_export_number (out, values[v]);
        }
      g_string_append_printf (out, ",%d,%d,%u", p->converged ? 1 : 0, p->iterations, p->flags);
      for (int w = 0; w < grid->n_wheels; w++)
        {
          const MmmWheelResult *wheel = &p->wheels[w];
          const double wv[] = { wheel->fz_n, wheel->sa_deg, wheel->ia_deg,
                                wheel->fx_n, wheel->fy_n,   wheel->mz_nm };
          for (gsize v = 0; v < G_N_ELEMENTS (wv); v++)
            {
              g_string_append_c (out, ',');
              mmm_result_export_number (out, wv[v]);
            }
        }
      g_string_append_c (out, '\n');
    }
  return g_string_free (out, FALSE);
}

static void
mmm_result_export_json_value (GString *out, const MmmKpiValue *value)
{
  if (!value->available)
    {
      g_autofree char *reason = g_strescape (value->reason != NULL ? value->reason : "", NULL);
      g_string_append_printf (out, "{\"available\": false, \"reason\": \"%s\"}", reason);
      return;
    }
  g_string_append (out, "{\"available\": true, \"value\": ");
  mmm_result_export_number (out, value->value);
  g_string_append_c (out, '}');
}

char *
mmm_result_export_json (MmmResult *result)
{
  const MmmKpis *kpis = mmm_result_get_kpis (result);
  GString *out = g_string_new ("{\n  \"kpis\": {\n");
  guint n_rows;
  const MmmKpiRow *rows = mmm_kpi_rows (&n_rows);

  /* The same rows the panel shows, in SI as the core computes them. */
  for (guint i = 0; i < n_rows; i++)
    {
      g_string_append_printf (out, "    \"%s\": ", rows[i].key);
      mmm_result_export_json_value (out, mmm_kpi_row_value (&rows[i], kpis));
      g_string_append (out, i + 1 < n_rows ? ",\n" : "\n");
    }
  g_string_append (out, "  }\n}\n");
  return g_string_free (out, FALSE);
}

gboolean
mmm_result_export_file (MmmResult *result, const char *path, GError **error)
{
  g_autofree char *lower = g_ascii_strdown (path, -1);
  g_autofree char *text = g_str_has_suffix (lower, ".json") ? mmm_result_export_json (result)
                                                            : mmm_result_export_csv (result);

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
