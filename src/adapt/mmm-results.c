/* What the result writers share: the limit's cause and locale-proof numbers. */
#include "mmm-results.h"

#include <locale.h>
#include <math.h>
#include <string.h>

const char *
mmm_results_limited_by (const MmmGrid *grid, const MmmKpis *kpis)
{
  const MmmKpiLocation *lim = &kpis->limit;
  if (!lim->delta_deg.available || !lim->beta_deg.available)
    return NULL;
  if (kpis->limit_state.available)
    for (int w = 0; w < kpis->limit_state.n_wheels; w++)
      if (kpis->limit_state.wheels[w].lifted)
        return "wheel lift";
  for (int j = 0; j < grid->n_delta; j++)
    for (int k = 0; k < grid->n_beta; k++)
      {
        const MmmPoint *p = mmm_grid_point (grid, j, k);
        if (fabs (p->delta_deg - lim->delta_deg.value) > 1e-9
            || fabs (p->beta_deg - lim->beta_deg.value) > 1e-9)
          continue;
        if (p->flags & MMM_POINT_WHEEL_LIFTED)
          return "wheel lift";
        static const int dj[] = { -1, 1, 0, 0 }, dk[] = { 0, 0, -1, 1 };
        for (int d = 0; d < 4; d++)
          {
            int jj = j + dj[d], kk = k + dk[d];
            if (jj < 0 || kk < 0 || jj >= grid->n_delta || kk >= grid->n_beta)
              continue;
            if (mmm_grid_point (grid, jj, kk)->flags
                & (MMM_POINT_ROLLOVER | MMM_POINT_WHEEL_LIFTED))
              return "rollover";
          }
      }
  return lim->at_grid_edge ? "grid edge" : "tyre saturation";
}

void
mmm_results_write_number (FILE *out, int digits, double v)
{
  if (!isfinite (v))
    return;
  char buf[64];
  snprintf (buf, sizeof buf, "%.*g", digits, v);
  /* localeconv's point is one or more bytes; %g writes it at most once. */
  const char *point = localeconv ()->decimal_point;
  char *at = point != NULL && strcmp (point, ".") != 0 ? strstr (buf, point) : NULL;
  if (at != NULL)
    {
      size_t n = strlen (point);
      *at = '.';
      memmove (at + 1, at + n, strlen (at + n) + 1);
    }
  fputs (buf, out);
}
