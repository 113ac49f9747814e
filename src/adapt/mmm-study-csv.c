/* study.csv (mmm-study-runner.h): one row per variant, the parameters' values and
 * every scalar KPI; an unavailable KPI is an empty cell. */
#include <stdio.h>
#include <string.h>

#include "mmm-study-runner.h"

/* A CSV field: quoted when it holds a comma, quote or line break. */
static void
mmm_study_runner_csv_field (FILE *f, const char *text)
{
  if (strpbrk (text, ",\"\n\r") == NULL)
    {
      fputs (text, f);
      return;
    }
  fputc ('"', f);
  for (const char *p = text; *p != '\0'; p++)
    {
      if (*p == '"')
        fputc ('"', f);
      fputc (*p, f);
    }
  fputc ('"', f);
}

int
mmm_study_runner_write_csv (FILE *f, const MmmStudyRunnerResult *r)
{
  const MmmStudySweep *sw = r->sweep;
  /* The columns: the first variant that ran lists every key (a car's or a
     sidecar's set does not change between variants). */
  const MmmStudyRunnerVariant *first = NULL;
  for (int v = 0; v < r->n_variants && first == NULL; v++)
    if (r->variants[v].ok)
      first = &r->variants[v];
  fputs ("variant", f);
  for (int p = 0; p < sw->n_parameters; p++)
    {
      char name[160];
      snprintf (name, sizeof name, "%s%s", sw->parameters[p].path,
                sw->parameters[p].offset ? " offset" : "");
      fputc (',', f);
      mmm_study_runner_csv_field (f, name);
    }
  fputs (",status", f);
  for (int i = 0; first != NULL && i < first->n_items; i++)
    {
      fputc (',', f);
      mmm_study_runner_csv_field (f, first->items[i].key);
    }
  fputc ('\n', f);
  for (int v = 0; v < r->n_variants; v++)
    {
      const MmmStudyRunnerVariant *var = &r->variants[v];
      int indices[MMM_STUDY_MAX_PARAMETERS];
      mmm_study_variant_indices (sw, v, indices);
      fprintf (f, "%d", v + 1);
      for (int p = 0; p < sw->n_parameters; p++)
        fprintf (f, ",%.17g", sw->parameters[p].values[indices[p]]);
      fputc (',', f);
      mmm_study_runner_csv_field (f, var->ok ? "ok" : var->error);
      for (int i = 0; first != NULL && i < first->n_items; i++)
        {
          int j = var->ok ? mmm_kpi_list_find (var->items, var->n_items, first->items[i].key) : -1;
          if (j >= 0 && var->items[j].value.available)
            fprintf (f, ",%.10g", var->items[j].value.value);
          else
            fputc (',', f);
        }
      fputc ('\n', f);
    }
  return ferror (f) ? -1 : 0;
}
