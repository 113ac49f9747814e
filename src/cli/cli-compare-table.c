/* compare.csv and the terminal comparison table (cli-compare-table.h). */
#include "cli-compare-table.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli-csv.h"
#include "mmm-kpi-list.h"

/* Each run's KPI list, flattened once; rows follow the first run's keys. */
typedef struct
{
  MmmKpiItem items[MMM_KPI_LIST_MAX];
  int n;
} MmmCliCompareList;

static MmmCliCompareList *
mmm_cli_compare_lists (const MmmCliCompareRun *runs, int n_runs)
{
  MmmCliCompareList *lists = calloc ((size_t)n_runs, sizeof *lists);
  if (lists == NULL)
    return NULL;
  for (int r = 0; r < n_runs; r++)
    lists[r].n = mmm_kpi_list (runs[r].kpis, lists[r].items, MMM_KPI_LIST_MAX);
  return lists;
}

/* Run r's value of key, or NULL when r has no such KPI (another vehicle type). */
static const MmmKpiItem *
mmm_cli_compare_item (const MmmCliCompareList *lists, int r, const char *key)
{
  int i = mmm_kpi_list_find (lists[r].items, lists[r].n, key);
  return i < 0 ? NULL : &lists[r].items[i];
}

static bool
mmm_cli_compare_delta (const MmmKpiItem *v, const MmmKpiItem *b, double *delta)
{
  if (v == NULL || b == NULL || !v->value.available || !b->value.available)
    return false;
  *delta = v->value.value - b->value.value;
  return isfinite (*delta);
}

static const char *
mmm_cli_compare_reason (const MmmKpiItem *it)
{
  if (it == NULL)
    return "not computed for this vehicle";
  return it->value.reason != NULL ? it->value.reason : "not computed";
}

int
mmm_cli_compare_write_csv (FILE *out, const MmmCliCompareRun *runs, int n_runs)
{
  MmmCliCompareList *lists = mmm_cli_compare_lists (runs, n_runs);
  if (lists == NULL)
    return -1;
  fputs ("key,zone,kpi,unit", out);
  for (int r = 0; r < n_runs; r++)
    {
      fputc (',', out);
      mmm_cli_csv_write_cell (out, runs[r].name);
      if (runs[r].baseline != r)
        {
          char head[512];
          snprintf (head, sizeof head, "delta %s", runs[r].name);
          fputc (',', out);
          mmm_cli_csv_write_cell (out, head);
        }
    }
  fputs (",note\n", out);

  for (int i = 0; i < lists[0].n; i++)
    {
      const MmmKpiItem *row = &lists[0].items[i];
      fprintf (out, "%s,%d,", row->key, row->zone);
      mmm_cli_csv_write_cell (out, row->label);
      fputc (',', out);
      mmm_cli_csv_write_cell (out, row->unit);
      char note[2048] = "";
      size_t used = 0;
      for (int r = 0; r < n_runs; r++)
        {
          const MmmKpiItem *v = mmm_cli_compare_item (lists, r, row->key);
          const MmmKpiItem *b = mmm_cli_compare_item (lists, runs[r].baseline, row->key);
          fputc (',', out);
          if (v != NULL && v->value.available)
            fprintf (out, "%.10g", v->value.value);
          else if (used < sizeof note)
            used += (size_t)snprintf (note + used, sizeof note - used, "%s%s: %s", used ? "; " : "",
                                      runs[r].name, mmm_cli_compare_reason (v));
          if (runs[r].baseline != r)
            {
              double d;
              fputc (',', out);
              if (mmm_cli_compare_delta (v, b, &d))
                fprintf (out, "%.10g", d);
            }
        }
      if (row->at_grid_edge && used < sizeof note)
        snprintf (note + used, sizeof note - used, "%son the grid's edge in %s", used ? "; " : "",
                  runs[0].name);
      fputc (',', out);
      mmm_cli_csv_write_cell (out, note);
      fputc ('\n', out);
    }
  free (lists);
  return ferror (out) ? -1 : 0;
}

/* A number in a fixed-width column: enough digits for the size of the KPI. */
static void
mmm_cli_compare_cell (FILE *out, bool available, double value, bool is_delta)
{
  if (!available)
    fprintf (out, " %11s", "n/a");
  else if (is_delta && value == 0)
    fprintf (out, " %11s", "0");
  else if (fabs (value) >= 1e6 || (value != 0 && fabs (value) < 1e-3))
    fprintf (out, is_delta ? " %+11.3e" : " %11.3e", value);
  else if (fabs (value) >= 1000)
    fprintf (out, is_delta ? " %+11.1f" : " %11.1f", value);
  else
    fprintf (out, is_delta ? " %+11.4f" : " %11.4f", value);
}

void
mmm_cli_compare_print_table (FILE *out, const MmmCliCompareRun *runs, int n_runs)
{
  MmmCliCompareList *lists = mmm_cli_compare_lists (runs, n_runs);
  if (lists == NULL)
    return;
  fprintf (out, "Runs:\n");
  for (int r = 0; r < n_runs; r++)
    {
      if (runs[r].baseline == r)
        fprintf (out, "  [%d] %s (baseline)\n", r + 1, runs[r].name);
      else
        fprintf (out, "  [%d] %s (against [%d])\n", r + 1, runs[r].name, runs[r].baseline + 1);
    }

  fprintf (out, "\n  %-36s %-8s", "KPI", "unit");
  for (int r = 0; r < n_runs; r++)
    {
      char head[32];
      snprintf (head, sizeof head, "[%d]", r + 1);
      fprintf (out, " %11s", head);
      if (runs[r].baseline != r)
        {
          snprintf (head, sizeof head, "[%d]-[%d]", r + 1, runs[r].baseline + 1);
          fprintf (out, " %11s", head);
        }
    }
  fputc ('\n', out);

  int zone = 0;
  for (int i = 0; i < lists[0].n; i++)
    {
      const MmmKpiItem *row = &lists[0].items[i];
      if (row->zone != zone)
        {
          zone = row->zone;
          fprintf (out, "\n%d. %s\n", zone, mmm_kpi_list_zone_title (zone));
        }
      /* The unit column is counted in characters, not bytes ("N·m" has a two-byte dot). */
      int unit_bytes = (int)strlen (row->unit), unit_chars = 0;
      for (const unsigned char *p = (const unsigned char *)row->unit; *p; p++)
        unit_chars += (*p & 0xc0) != 0x80;
      fprintf (out, "  %-36s %-*s", row->label, 8 + unit_bytes - unit_chars, row->unit);
      for (int r = 0; r < n_runs; r++)
        {
          const MmmKpiItem *v = mmm_cli_compare_item (lists, r, row->key);
          const MmmKpiItem *b = mmm_cli_compare_item (lists, runs[r].baseline, row->key);
          mmm_cli_compare_cell (out, v != NULL && v->value.available, v ? v->value.value : 0,
                                false);
          if (runs[r].baseline != r)
            {
              double d = 0;
              /* Not in the call's arguments: their order of evaluation is unspecified. */
              bool have = mmm_cli_compare_delta (v, b, &d);
              mmm_cli_compare_cell (out, have, d, true);
            }
        }
      fputc ('\n', out);
    }
  free (lists);
}
