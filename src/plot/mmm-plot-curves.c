/* Tyre curves: a thin wrapper over the line plot. */
#include "mmm-plot-curves.h"

#include "mmm-plot-xy.h"

static MmmPlotXy
mmm_plot_curves_xy (const MmmPlotCurves *curves, const MmmPlotStrings *t, char *x_label,
                    char *y_label, size_t size)
{
  /* Axis titles come as plain text from the caller; the frame takes markup. */
  char *x = g_markup_escape_text (curves && curves->x_label ? curves->x_label : "x", -1);
  char *y = g_markup_escape_text (curves && curves->y_label ? curves->y_label : "y", -1);
  g_strlcpy (x_label, x, size);
  g_strlcpy (y_label, y, size);
  g_free (x);
  g_free (y);
  return (MmmPlotXy){
    .series = curves ? curves->series : NULL,
    .n_series = curves && curves->series ? curves->n_series : 0,
    .styles = curves ? curves->series_styles : NULL,
    .axes = { .x_label = x_label, .y_label = y_label },
    .title = curves ? curves->title : NULL,
    .detail = curves ? curves->subtitle : NULL,
    .include_zero = true,
    .empty_message = t->curves_empty,
    .empty_detail = t->curves_empty_detail,
  };
}

void
mmm_plot_curves_autoscale (const MmmPlotCurves *curves, MmmPlotView *view)
{
  char xl[256], yl[256];
  MmmPlotXy xy = mmm_plot_curves_xy (curves, mmm_plot_strings_english (), xl, yl, sizeof xl);
  mmm_plot_xy_autoscale (&xy, view);
}

void
mmm_plot_draw_curves (const MmmPlotCurves *curves, const MmmPlotView *view,
                      const MmmPlotStyle *style, cairo_t *cr, int width, int height)
{
  char xl[256], yl[256];
  MmmPlotStyle storage;
  MmmPlotCanvas c;
  mmm_plot_canvas_init (&c, cr, style, &storage);
  MmmPlotXy xy = mmm_plot_curves_xy (curves, &c.style->strings, xl, yl, sizeof xl);
  MmmPlotView v = mmm_plot_layout_view (MMM_PLOT_KIND_CURVES, NULL, c.style, view, width, height);
  mmm_plot_xy_draw (&c, &v, &xy, width, height);
  mmm_plot_canvas_clear (&c);
}
