/* Crosshair and read-out. */
#include "mmm-plot-crosshair.h"

#include <math.h>
#include <stdio.h>

#include "mmm-plot-canvas.h"
#include "mmm-plot-axes-private.h"

/* Decimals that resolve about a pixel at the current zoom. */
static int
mmm_plot_crosshair_decimals (double span, double pixels)
{
  double per_px = span / fmax (pixels, 1.0);
  int d = (int)ceil (-log10 (per_px));
  return d < 0 ? 0 : (d > 6 ? 6 : d);
}

void
mmm_plot_draw_crosshair (MmmPlotKind kind, const MmmPlotDiagram *d, const MmmPlotView *view,
                         const MmmPlotStyle *style, const MmmPlotCursor *cursor, cairo_t *cr,
                         int width, int height)
{
  if (!cursor || !cursor->active || !view)
    return;
  MmmPlotView v = mmm_plot_layout_view (kind, d, style, view, width, height);
  if (!mmm_plot_view_contains (&v, cursor->x_px, cursor->y_px))
    return;
  MmmPlotStyle storage;
  MmmPlotCanvas c;
  mmm_plot_canvas_init (&c, cr, style, &storage);
  cairo_save (cr);
  mmm_plot_axes_clip (&c, &v);
  mmm_plot_canvas_line (&c, 1.0, MMM_PLOT_DASH_DASHED);
  mmm_plot_canvas_rgb (&c, (MmmPlotRgb){ 0.35, 0.36, 0.40 }, 0.8);
  double px = round (cursor->x_px) + 0.5, py = round (cursor->y_px) + 0.5;
  cairo_move_to (cr, px, v.area.y);
  cairo_line_to (cr, px, v.area.y + v.area.height);
  cairo_move_to (cr, v.area.x, py);
  cairo_line_to (cr, v.area.x + v.area.width, py);
  cairo_stroke (cr);

  double x, y;
  mmm_plot_view_to_data (&v, cursor->x_px, cursor->y_px, &x, &y);
  int dx = mmm_plot_crosshair_decimals (v.x_max - v.x_min, v.area.width);
  int dy = mmm_plot_crosshair_decimals (v.y_max - v.y_min, v.area.height);
  char xs[48], ys[48], cns[48], text[256];
  mmm_plot_format_fixed (x, dx, xs, sizeof xs);
  mmm_plot_format_fixed (y, dy, ys, sizeof ys);
  switch (kind)
    {
    case MMM_PLOT_KIND_MMD:
      {
        double k = d && d->n_runs > 0 ? d->runs[0].cn_per_nm : 0.0;
        if (isfinite (k) && k > 0.0)
          {
            mmm_plot_format_fixed (
                y * k, mmm_plot_crosshair_decimals ((v.y_max - v.y_min) * k, v.area.height), cns,
                sizeof cns);
            snprintf (text, sizeof text,
                      "<i>A</i><sub>y</sub> %s g   <i>N</i> %s N·m   <i>C</i><sub>N</sub> %s", xs,
                      ys, cns);
          }
        else
          snprintf (text, sizeof text, "<i>A</i><sub>y</sub> %s g   <i>N</i> %s N·m", xs, ys);
        break;
      }
    case MMM_PLOT_KIND_SI:
      snprintf (text, sizeof text, "<i>A</i><sub>y</sub> %s g   SI %s /g", xs, ys);
      break;
    case MMM_PLOT_KIND_DELTA:
      snprintf (text, sizeof text, "<i>A</i><sub>y</sub> %s g   <i>δ</i> %s°", xs, ys);
      break;
    case MMM_PLOT_KIND_BETA:
      snprintf (text, sizeof text, "<i>A</i><sub>y</sub> %s g   <i>β</i> %s°", xs, ys);
      break;
    case MMM_PLOT_KIND_CURVES:
    case MMM_PLOT_KIND_COUNT:
    default: snprintf (text, sizeof text, "x %s   y %s", xs, ys); break;
    }
  double w, h, off = 8.0 * c.s;
  mmm_plot_canvas_set_text (&c, text, true, c.style->tick_font_pt, false, &w, &h);
  /* Up and to the right of the pointer, flipped where it would leave the area. */
  double tx = cursor->x_px + off, ty = cursor->y_px - off - h;
  if (tx + w > v.area.x + v.area.width)
    tx = cursor->x_px - off - w;
  if (ty < v.area.y)
    ty = cursor->y_px + off;
  mmm_plot_canvas_show (&c, tx, ty, 0.0, 0.0, c.style->foreground, true);
  cairo_restore (cr);
  mmm_plot_canvas_clear (&c);
}
