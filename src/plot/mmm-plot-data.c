/* Accessors over the plain plot input, shared by every renderer. */
#include "mmm-plot-data.h"

#include <math.h>

#include "mmm-plot-style.h"

double
mmm_plot_run_delta (const MmmPlotRun *run, int j)
{
  if (run->delta_deg)
    return run->delta_deg[j];
  return run->nodes && run->n_beta > 0 ? run->nodes[(long)j * run->n_beta].delta_deg : NAN;
}

double
mmm_plot_run_beta (const MmmPlotRun *run, int k)
{
  if (run->beta_deg)
    return run->beta_deg[k];
  return run->nodes && run->n_delta > 0 ? run->nodes[k].beta_deg : NAN;
}

bool
mmm_plot_run_node_usable (const MmmPlotRun *run, int j, int k)
{
  const MmmPlotNode *node = &run->nodes[(long)j * run->n_beta + k];
  return node->status == MMM_PLOT_NODE_VALID && isfinite (node->ay_g) && isfinite (node->n_nm);
}

long
mmm_plot_diagram_count_usable (const MmmPlotDiagram *d)
{
  long count = 0;
  for (int r = 0; d && d->runs && r < d->n_runs; r++)
    {
      const MmmPlotRun *run = &d->runs[r];
      if (!run->nodes)
        continue;
      for (int j = 0; j < run->n_delta; j++)
        for (int k = 0; k < run->n_beta; k++)
          count += mmm_plot_run_node_usable (run, j, k);
    }
  return count;
}

MmmPlotRunStyle
mmm_plot_diagram_run_style (const MmmPlotDiagram *d, int i)
{
  if (d && d->run_styles)
    return d->run_styles[i];
  return mmm_plot_run_style_default (i);
}
