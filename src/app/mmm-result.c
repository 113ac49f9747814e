#include "mmm-result.h"

#include <glib/gi18n.h>
#include <math.h>
#include <string.h>

#include "mmm-adapt-plot.h"
#include "mmm-gerror.h"

struct _MmmResult
{
  GObject parent_instance;

  MmmRunResult run;
  MmmSidecarKpis *sidecar; /* NULL for a car */
  MmmPlotRun plot;
  char labels[MMM_PLOT_KPI_COUNT][96]; /* translated marker labels, borrowed by plot */
  double elapsed_s;
};

G_DEFINE_FINAL_TYPE (MmmResult, mmm_result, G_TYPE_OBJECT)

static void
mmm_result_finalize (GObject *object)
{
  MmmResult *self = MMM_RESULT (object);

  mmm_plot_run_free_results (&self->plot);
  mmm_run_result_clear (&self->run);
  g_free (self->sidecar);
  G_OBJECT_CLASS (mmm_result_parent_class)->finalize (object);
}

static void
mmm_result_class_init (MmmResultClass *klass)
{
  G_OBJECT_CLASS (klass)->finalize = mmm_result_finalize;
}

static void
mmm_result_init (MmmResult *self)
{
}

/* The plot library names its markers in English; the GUI gives its own. */
static void
mmm_result_label_markers (MmmResult *self)
{
  const MmmKpis *kpis = &self->run.kpis;

  g_strlcpy (self->labels[MMM_PLOT_KPI_ORIGIN], _ ("Origin"), sizeof self->labels[0]);
  g_snprintf (self->labels[MMM_PLOT_KPI_LIMIT], sizeof self->labels[0], _ ("Limit %.2f g"),
              kpis->limit.ay_g.value);
  g_snprintf (self->labels[MMM_PLOT_KPI_MAX_STEADY], sizeof self->labels[0],
              _ ("Max steady state %.2f g"), kpis->steady.ay_g.value);
  g_snprintf (self->labels[MMM_PLOT_KPI_MAX_N], sizeof self->labels[0], _ ("Max N %.0f N·m"),
              kpis->yaw_max.n_nm.value);
  g_snprintf (self->labels[MMM_PLOT_KPI_MIN_N], sizeof self->labels[0], _ ("Min N %.0f N·m"),
              kpis->yaw_min.n_nm.value);
  for (int m = 0; m < MMM_PLOT_KPI_COUNT; m++)
    self->plot.markers[m].label = self->labels[m];
}

MmmResult *
mmm_result_new (MmmRunResult *run, const MmmSidecarKpis *sidecar, double elapsed_s, GError **error)
{
  g_autoptr (MmmResult) self = g_object_new (MMM_TYPE_RESULT, NULL);
  MmmError core_error = { 0 };

  self->run = *run;
  memset (run, 0, sizeof *run);
  if (sidecar != NULL)
    self->sidecar = g_memdup2 (sidecar, sizeof *sidecar);
  self->elapsed_s = elapsed_s;
  /* Built here, on the worker, so the main thread only draws. */
  if (mmm_plot_run_from_results (self->run.grid, self->run.line, &self->run.kpis, NULL,
                                 self->run.setup.name, &self->plot, &core_error)
      != MMM_OK)
    {
      mmm_gerror_from_core (error, &core_error);
      return NULL;
    }
  mmm_result_label_markers (self);
  return g_steal_pointer (&self);
}

const MmmSetup *
mmm_result_get_setup (MmmResult *self)
{
  g_return_val_if_fail (MMM_IS_RESULT (self), NULL);
  return &self->run.setup;
}

const MmmGrid *
mmm_result_get_grid (MmmResult *self)
{
  g_return_val_if_fail (MMM_IS_RESULT (self), NULL);
  return self->run.grid;
}

const MmmSteadyStateLine *
mmm_result_get_steady_state (MmmResult *self)
{
  g_return_val_if_fail (MMM_IS_RESULT (self), NULL);
  return self->run.line;
}

const char *
mmm_result_get_steady_state_error (MmmResult *self)
{
  g_return_val_if_fail (MMM_IS_RESULT (self), NULL);
  return self->run.line_error[0] != '\0' ? self->run.line_error : NULL;
}

const MmmKpis *
mmm_result_get_kpis (MmmResult *self)
{
  g_return_val_if_fail (MMM_IS_RESULT (self), NULL);
  return &self->run.kpis;
}

gboolean
mmm_result_has_sides (MmmResult *self)
{
  g_return_val_if_fail (MMM_IS_RESULT (self), FALSE);
  return self->sidecar != NULL;
}

const MmmKpis *
mmm_result_get_side_kpis (MmmResult *self, MmmKpiSide side)
{
  g_return_val_if_fail (MMM_IS_RESULT (self), NULL);
  if (self->sidecar == NULL)
    return &self->run.kpis;
  return side == MMM_KPI_SIDE_RIGHT ? &self->sidecar->right : &self->sidecar->left;
}

const MmmSidecarKpis *
mmm_result_get_sidecar_kpis (MmmResult *self)
{
  g_return_val_if_fail (MMM_IS_RESULT (self), NULL);
  return self->sidecar;
}

double
mmm_result_get_elapsed (MmmResult *self)
{
  g_return_val_if_fail (MMM_IS_RESULT (self), 0.0);
  return self->elapsed_s;
}

const MmmRunResult *
mmm_result_get_run (MmmResult *self)
{
  g_return_val_if_fail (MMM_IS_RESULT (self), NULL);
  return &self->run;
}

const MmmPlotRun *
mmm_result_get_plot_run (MmmResult *self)
{
  g_return_val_if_fail (MMM_IS_RESULT (self), NULL);
  return &self->plot;
}

int
mmm_result_count_failed (MmmResult *self)
{
  g_return_val_if_fail (MMM_IS_RESULT (self), 0);
  return (int)((long)self->run.grid->n_delta * self->run.grid->n_beta
               - mmm_run_result_valid_points (&self->run));
}

static const char *
mmm_result_point_problem (const MmmPoint *point)
{
  if (point->flags & MMM_POINT_ROLLOVER)
    return _ ("rollover");
  if (point->flags & MMM_POINT_WHEEL_BACKWARDS)
    return _ ("a wheel rolls backwards");
  return _ ("not converged");
}

char *
mmm_result_dup_failed_summary (MmmResult *self, int max_lines)
{
  g_autoptr (GString) text = g_string_new (NULL);
  int shown = 0, total = 0;

  g_return_val_if_fail (MMM_IS_RESULT (self), NULL);
  for (long i = 0; i < (long)self->run.grid->n_delta * self->run.grid->n_beta; i++)
    {
      const MmmPoint *point = &self->run.grid->points[i];
      if (mmm_point_is_valid (point))
        continue;
      total++;
      if (shown >= max_lines)
        continue;
      if (text->len > 0)
        g_string_append_c (text, '\n');
      /* TRANSLATORS: one failed grid point, e.g. "δ 40°, β −6.0°: not converged" */
      g_string_append_printf (text, _ ("δ %.1f°, β %.1f°: %s"), point->delta_deg, point->beta_deg,
                              mmm_result_point_problem (point));
      shown++;
    }
  if (total > shown)
    {
      g_string_append_c (text, '\n');
      g_string_append_printf (
          text, g_dngettext (GETTEXT_PACKAGE, "… and %d more", "… and %d more", total - shown),
          total - shown);
    }
  return g_string_free (g_steal_pointer (&text), FALSE);
}

const MmmPoint *
mmm_result_find_nearest (MmmResult *self, double ay_g, double n_nm, double ay_scale, double n_scale)
{
  const MmmPoint *best = NULL;
  double best_d2 = INFINITY;

  g_return_val_if_fail (MMM_IS_RESULT (self), NULL);
  for (long i = 0; i < (long)self->run.grid->n_delta * self->run.grid->n_beta; i++)
    {
      const MmmPoint *point = &self->run.grid->points[i];
      double dx = (point->ay_g - ay_g) * ay_scale;
      double dy = (point->n_nm - n_nm) * n_scale;
      double d2 = dx * dx + dy * dy;
      if (isfinite (d2) && d2 < best_d2)
        {
          best_d2 = d2;
          best = point;
        }
    }
  return best;
}
