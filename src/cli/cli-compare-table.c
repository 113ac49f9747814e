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
  MmmKpiItem items[MMM_KPI_LIST_SIDECAR_MAX];
  int n;
} MmmCliCompareList;

/* Each run's list, and in lists[n_runs] the rows: every key of any run once, in the order the
 * runs list them (a car against a sidecar shows both key sets). */
static MmmCliCompareList *
mmm_cli_compare_lists (const MmmCliCompareRun *runs, int n_runs)
{
  MmmCliCompareList *lists = calloc ((size_t)n_runs + 1, sizeof *lists);
  if (lists == NULL)
    return NULL;
  MmmCliCompareList *rows = &lists[n_runs];
  for (int r = 0; r < n_runs; r++)
    {
      lists[r].n
          = runs[r].sidecar != NULL
                ? mmm_kpi_list_sidecar (runs[r].sidecar, lists[r].items, MMM_KPI_LIST_SIDECAR_MAX)
                : mmm_kpi_list (runs[r].kpis, lists[r].items, MMM_KPI_LIST_MAX);
      for (int i = 0; i < lists[r].n && rows->n < MMM_KPI_LIST_SIDECAR_MAX; i++)
        if (mmm_kpi_list_find (rows->items, rows->n, lists[r].items[i].key) < 0)
          rows->items[rows->n++] = lists[r].items[i];
    }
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

  const MmmCliCompareList *rows = &lists[n_runs];
  for (int i = 0; i < rows->n; i++)
    {
      const MmmKpiItem *row = &rows->items[i];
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
      /* Every run whose point of this KPI lies on its grid's edge, by name. */
      bool any_edge = false;
      for (int r = 0; r < n_runs && used < sizeof note; r++)
        {
          const MmmKpiItem *v = mmm_cli_compare_item (lists, r, row->key);
          if (v == NULL || !v->at_grid_edge)
            continue;
          used += (size_t)snprintf (note + used, sizeof note - used, "%s%s%s",
                                    any_edge ? ", "
                                    : used   ? "; at_grid_edge: "
                                             : "at_grid_edge: ",
                                    runs[r].name, "");
          any_edge = true;
        }
      if (any_edge && used < sizeof note)
        snprintf (note + used, sizeof note - used, " (the true extreme may lie outside the grid)");
      fputc (',', out);
      mmm_cli_csv_write_cell (out, note);
      fputc ('\n', out);
    }
  free (lists);
  return ferror (out) ? -1 : 0;
}

/* A number in a fixed-width column, 5 significant figures at most (fixed point, so a column
 * reads alike; below 1e-3 in e-notation), a residual below 5e-4 as 0.000 and never a
 * negative zero; edge: '*' after it
 * (its point lies on the grid's edge), else a blank, so the columns stay aligned. */
static void
mmm_cli_compare_cell (FILE *out, bool available, double value, bool is_delta, bool edge,
                      bool residual)
{
  char text[40];
  double a = fabs (value);
  if (residual && a < 5e-4)
    value = 0, a = 0; /* a solver residual: round-off, not a number to read */
  if (!available)
    snprintf (text, sizeof text, "n/a");
  else if (is_delta && value == 0)
    snprintf (text, sizeof text, "0");
  else if (residual && value == 0)
    snprintf (text, sizeof text, "0.000");
  else if (a >= 1e6 || (a != 0 && a < 1e-3))
    snprintf (text, sizeof text, is_delta ? "%+.3e" : "%.3e", value);
  else
    {
      /* decimals for 5 significant figures, 1 to 4 of them: 3045.2, 57.446, 0.1176 */
      int decimals = a >= 1000 ? 1 : a >= 100 ? 2 : a >= 10 ? 3 : 4;
      snprintf (text, sizeof text, is_delta ? "%+.*f" : "%.*f", decimals, value + 0.0);
      /* "-0.000": the sign of a number that rounds to zero says nothing. */
      if ((text[0] == '-' || text[0] == '+') && strspn (text + 1, "0.") == strlen (text + 1))
        memmove (text, text + 1, strlen (text));
    }
  fprintf (out, " %11s%c", text, edge ? '*' : ' ');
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

  fprintf (out, "\n  %-42s %-8s", "KPI", "unit");
  for (int r = 0; r < n_runs; r++)
    {
      char head[32];
      snprintf (head, sizeof head, "[%d]", r + 1);
      fprintf (out, " %11s ", head);
      if (runs[r].baseline != r)
        {
          snprintf (head, sizeof head, "[%d]-[%d]", r + 1, runs[r].baseline + 1);
          fprintf (out, " %11s ", head);
        }
    }
  fputc ('\n', out);

  const MmmCliCompareList *rows = &lists[n_runs];
  int zone = -1;
  char side[8] = "";
  bool any_edge = false;
  for (int i = 0; i < rows->n; i++)
    {
      const MmmKpiItem *row = &rows->items[i];
      /* A sidecar's rows: left.*, then right.*, then its extras (zone 0). */
      char row_side[8] = "";
      if (strncmp (row->key, "left.", 5) == 0)
        snprintf (row_side, sizeof row_side, "left");
      else if (strncmp (row->key, "right.", 6) == 0)
        snprintf (row_side, sizeof row_side, "right");
      if (row->zone != zone || strcmp (row_side, side) != 0)
        {
          zone = row->zone;
          memcpy (side, row_side, sizeof side);
          if (zone == 0)
            fprintf (out, "\n%s\n", mmm_kpi_list_zone_title (zone));
          else if (side[0] != '\0')
            fprintf (out, "\n%d. %s (%s turns)\n", zone, mmm_kpi_list_zone_title (zone), side);
          else
            fprintf (out, "\n%d. %s\n", zone, mmm_kpi_list_zone_title (zone));
        }
      /* The unit column is counted in characters, not bytes ("N·m" has a two-byte dot). */
      int unit_bytes = (int)strlen (row->unit), unit_chars = 0;
      for (const unsigned char *p = (const unsigned char *)row->unit; *p; p++)
        unit_chars += (*p & 0xc0) != 0x80;
      fprintf (out, "  %-42s %-*s", row->label, 8 + unit_bytes - unit_chars, row->unit);
      for (int r = 0; r < n_runs; r++)
        {
          const MmmKpiItem *v = mmm_cli_compare_item (lists, r, row->key);
          const MmmKpiItem *b = mmm_cli_compare_item (lists, runs[r].baseline, row->key);
          bool edge = v != NULL && v->value.available && v->at_grid_edge;
          any_edge |= edge;
          bool residual = strstr (row->key, "residual") != NULL;
          mmm_cli_compare_cell (out, v != NULL && v->value.available, v ? v->value.value : 0, false,
                                edge, residual);
          if (runs[r].baseline != r)
            {
              double d = 0;
              /* Not in the call's arguments: their order of evaluation is unspecified. */
              bool have = mmm_cli_compare_delta (v, b, &d);
              mmm_cli_compare_cell (out, have, d, true, false, residual);
            }
        }
      fputc ('\n', out);
    }
  if (any_edge)
    fprintf (out, "\n  * the KPI's point lies on the run's grid edge (at_grid_edge): the true "
                  "extreme may lie\n    outside the grid; widen the range or use --auto-range\n");
  free (lists);
}
