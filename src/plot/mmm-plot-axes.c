/* Page layout and the frame shared by every plot: grid, axes, ticks, titles, messages. */
#include "mmm-plot-axes-private.h"

#include <math.h>
#include <string.h>

static const char *const mmm_plot_kind_names[MMM_PLOT_KIND_COUNT] = {
  "mmd", "si", "delta", "beta", "curves",
};

const char *
mmm_plot_kind_name (MmmPlotKind kind)
{
  return kind >= 0 && kind < MMM_PLOT_KIND_COUNT ? mmm_plot_kind_names[kind] : "unknown";
}

MmmPlotKind
mmm_plot_kind_from_name (const char *name)
{
  for (int i = 0; name && i < MMM_PLOT_KIND_COUNT; i++)
    if (strcmp (name, mmm_plot_kind_names[i]) == 0)
      return (MmmPlotKind)i;
  return MMM_PLOT_KIND_COUNT;
}

bool
mmm_plot_layout_compact (const MmmPlotStyle *style, int width)
{
  double s = style && isfinite (style->scale) && style->scale > 0.0 ? style->scale : 1.0;
  return width / s < MMM_PLOT_LAYOUT_COMPACT_BELOW_PT;
}

MmmPlotRect
mmm_plot_layout_area (MmmPlotKind kind, const MmmPlotDiagram *d, const MmmPlotStyle *style,
                      int width, int height)
{
  MmmPlotStyle defaults;
  if (!style)
    {
      mmm_plot_style_init (&defaults);
      style = &defaults;
    }
  double s = isfinite (style->scale) && style->scale > 0.0 ? style->scale : 1.0;
  double top = style->show_title ? 62.0 : 16.0;
  double bottom = 58.0, left = 86.0, right = 24.0;
  if (kind == MMM_PLOT_KIND_MMD)
    {
      bool y2 = true, bars = style->show_colourbars;
      if (d)
        {
          y2 = false;
          for (int r = 0; d->runs && r < d->n_runs; r++)
            y2 = y2 || (isfinite (d->runs[r].cn_per_nm) && d->runs[r].cn_per_nm > 0.0);
          bars = bars && d->n_runs > 0 && mmm_plot_style_uses_gradient (style, d->n_runs);
        }
      bool compact = mmm_plot_layout_compact (style, width);
      right = 18.0 + (y2 ? MMM_PLOT_LAYOUT_Y2_PT : 0.0)
              + (bars && !compact ? 2.0 * MMM_PLOT_LAYOUT_COLOURBAR_PT : 0.0);
      if (bars && compact)
        bottom += MMM_PLOT_LAYOUT_COMPACT_BARS_PT;
    }
  MmmPlotRect r = { left * s, top * s, width - (left + right) * s, height - (top + bottom) * s };
  /* A page too small for the margins still gets a usable (if tiny) area. */
  if (r.width < 1.0)
    r.x = fmax (0.0, 0.5 * (width - 1.0)), r.width = 1.0;
  if (r.height < 1.0)
    r.y = fmax (0.0, 0.5 * (height - 1.0)), r.height = 1.0;
  return r;
}

MmmPlotView
mmm_plot_layout_view (MmmPlotKind kind, const MmmPlotDiagram *d, const MmmPlotStyle *style,
                      const MmmPlotView *view, int width, int height)
{
  MmmPlotView v = *view;
  mmm_plot_view_set_area (&v, mmm_plot_layout_area (kind, d, style, width, height));
  return v;
}

static double
mmm_plot_axes_first_tick (double lo, double step)
{
  return ceil (lo / step - 1e-6) * step;
}

void
mmm_plot_axes_clip (MmmPlotCanvas *c, const MmmPlotView *view)
{
  cairo_rectangle (c->cr, view->area.x, view->area.y, view->area.width, view->area.height);
  cairo_clip (c->cr);
}

void
mmm_plot_axes_hline (MmmPlotCanvas *c, const MmmPlotView *view, double y)
{
  double px, py;
  mmm_plot_view_to_pixel (view, view->x_min, y, &px, &py);
  cairo_move_to (c->cr, view->area.x, py);
  cairo_line_to (c->cr, view->area.x + view->area.width, py);
}

/* The y axis title, rotated to read upwards, its baseline side at x. */
static void
mmm_plot_axes_vertical_label (MmmPlotCanvas *c, const char *markup, double x, double y,
                              double angle, double size_pt)
{
  cairo_t *cr = c->cr;
  cairo_save (cr);
  cairo_translate (cr, x, y);
  cairo_rotate (cr, angle);
  pango_cairo_update_layout (cr, c->layout);
  mmm_plot_canvas_text (c, markup, true, size_pt, false, 0.0, 0.0, 0.5, 1.0, c->style->foreground,
                        false);
  cairo_restore (cr);
  pango_cairo_update_layout (cr, c->layout);
}

double
mmm_plot_axes_x_step (const MmmPlotView *view, double s)
{
  return mmm_plot_nice_step_min (view->x_min, view->x_max,
                                 (int)fmax (2.0, view->area.width / (95.0 * s)), 3);
}

double
mmm_plot_axes_y_step (const MmmPlotView *view, double s)
{
  return mmm_plot_nice_step_min (view->y_min, view->y_max,
                                 (int)fmax (2.0, view->area.height / (58.0 * s)), 3);
}

static bool
mmm_plot_label_clash (const double *pos, const double *half, int i, int j, double gap)
{
  return fabs (pos[j] - pos[i]) < half[i] + half[j] + gap;
}

int
mmm_plot_label_thin (const double *pos, const double *half, int n, double gap, bool *keep)
{
  /* Every k-th tick for the smallest k whose labels clear each other; the last tick is always
   * labelled (its kept neighbour dropped if they would touch, unless that is the first), so
   * both ends of the axis read. */
  for (int k = 1; k <= n; k++)
    {
      for (int i = 0; i < n; i++)
        keep[i] = i % k == 0;
      if (n > 0 && !keep[n - 1])
        {
          int j = (n - 1) / k * k;
          keep[n - 1] = true;
          if (j > 0 && mmm_plot_label_clash (pos, half, j, n - 1, gap))
            keep[j] = false;
        }
      bool ok = true;
      for (int i = 0, prev = -1; i < n && ok; i++)
        if (keep[i])
          {
            ok = prev < 0 || !mmm_plot_label_clash (pos, half, prev, i, gap);
            prev = i;
          }
      if (ok)
        break;
    }
  int kept = 0;
  for (int i = 0; i < n; i++)
    kept += keep[i];
  return kept;
}

int
mmm_plot_axes_x_labels (MmmPlotCanvas *c, const MmmPlotView *view, double *values, int max)
{
  double step = mmm_plot_axes_x_step (view, c->s);
  double pos[MMM_PLOT_AXES_MAX_TICKS], half[MMM_PLOT_AXES_MAX_TICKS],
      v_all[MMM_PLOT_AXES_MAX_TICKS];
  bool keep[MMM_PLOT_AXES_MAX_TICKS];
  char buf[64];
  int n = 0;
  for (double v = mmm_plot_axes_first_tick (view->x_min, step);
       v <= view->x_max + 1e-6 * step && n < MMM_PLOT_AXES_MAX_TICKS; v += step)
    {
      double py, w;
      mmm_plot_view_to_pixel (view, v, 0.0, &pos[n], &py);
      mmm_plot_format_tick (v, step, buf, sizeof buf);
      mmm_plot_canvas_set_text (c, buf, false, c->style->tick_font_pt, false, &w, NULL);
      half[n] = 0.5 * w;
      v_all[n++] = v;
    }
  mmm_plot_label_thin (pos, half, n, 4.0 * c->s, keep);
  int out = 0;
  for (int i = 0; i < n && out < max; i++)
    if (keep[i])
      values[out++] = v_all[i];
  return out;
}

int
mmm_plot_axes_x_tick_labels (const MmmPlotView *view, const MmmPlotStyle *style, double *values,
                             int max)
{
  cairo_surface_t *surface = cairo_image_surface_create (CAIRO_FORMAT_ARGB32, 1, 1);
  cairo_t *cr = cairo_create (surface);
  MmmPlotStyle storage;
  MmmPlotCanvas c;
  mmm_plot_canvas_init (&c, cr, style, &storage);
  int n = mmm_plot_axes_x_labels (&c, view, values, max);
  mmm_plot_canvas_clear (&c);
  cairo_destroy (cr);
  cairo_surface_destroy (surface);
  return n;
}

void
mmm_plot_axes_draw (MmmPlotCanvas *c, const MmmPlotView *view, const MmmPlotAxesSpec *spec,
                    int width, int height)
{
  cairo_t *cr = c->cr;
  const MmmPlotStyle *st = c->style;
  const MmmPlotRect *a = &view->area;
  double s = c->s;
  char buf[64];

  cairo_save (cr);
  mmm_plot_canvas_rgb (c, st->background, 1.0);
  cairo_paint (cr);

  double x_step = mmm_plot_axes_x_step (view, s);
  double y_step = mmm_plot_axes_y_step (view, s);
  double x0 = mmm_plot_axes_first_tick (view->x_min, x_step);
  double y0 = mmm_plot_axes_first_tick (view->y_min, y_step);
  double eps_x = 1e-6 * x_step, eps_y = 1e-6 * y_step;

  /* Grid, and a darker line through each axis' zero: the diagram's quadrants matter. */
  cairo_save (cr);
  mmm_plot_axes_clip (c, view);
  cairo_set_line_width (cr, 0.8 * s);
  cairo_set_dash (cr, NULL, 0, 0.0);
  if (st->show_grid)
    {
      mmm_plot_canvas_rgb (c, st->grid, 1.0);
      for (double v = x0; v <= view->x_max + eps_x; v += x_step)
        {
          double px, py;
          mmm_plot_view_to_pixel (view, v, 0.0, &px, &py);
          px = round (px) + 0.5;
          cairo_move_to (cr, px, a->y);
          cairo_line_to (cr, px, a->y + a->height);
        }
      for (double v = y0; v <= view->y_max + eps_y; v += y_step)
        {
          double px, py;
          mmm_plot_view_to_pixel (view, 0.0, v, &px, &py);
          py = round (py) + 0.5;
          cairo_move_to (cr, a->x, py);
          cairo_line_to (cr, a->x + a->width, py);
        }
      cairo_stroke (cr);
    }
  if (view->x_min < 0.0 && view->x_max > 0.0)
    {
      double px, py;
      mmm_plot_view_to_pixel (view, 0.0, 0.0, &px, &py);
      mmm_plot_canvas_rgb (c, (MmmPlotRgb){ 0.62, 0.63, 0.65 }, 1.0);
      cairo_set_line_width (cr, 1.0 * s);
      cairo_move_to (cr, px, a->y);
      cairo_line_to (cr, px, a->y + a->height);
      cairo_stroke (cr);
    }
  cairo_restore (cr);

  /* Frame and ticks. */
  mmm_plot_canvas_rgb (c, st->foreground, 1.0);
  cairo_set_line_width (cr, 1.0 * s);
  cairo_rectangle (cr, a->x, a->y, a->width, a->height);
  cairo_stroke (cr);

  double tick = 5.0 * s, gap = 3.0 * s;
  double label_h = 0.0, label_w = 0.0;
  double labelled[MMM_PLOT_AXES_MAX_TICKS];
  int n_labelled = mmm_plot_axes_x_labels (c, view, labelled, MMM_PLOT_AXES_MAX_TICKS);
  for (double v = x0; v <= view->x_max + eps_x; v += x_step)
    {
      double px, py;
      mmm_plot_view_to_pixel (view, v, 0.0, &px, &py);
      cairo_move_to (cr, px, a->y + a->height);
      cairo_line_to (cr, px, a->y + a->height + tick);
      cairo_stroke (cr);
    }
  for (int i = 0; i < n_labelled; i++)
    {
      double px, py, h;
      mmm_plot_view_to_pixel (view, labelled[i], 0.0, &px, &py);
      mmm_plot_format_tick (labelled[i], x_step, buf, sizeof buf);
      mmm_plot_canvas_set_text (c, buf, false, st->tick_font_pt, false, NULL, &h);
      mmm_plot_canvas_show (c, px, a->y + a->height + tick + gap, 0.5, 0.0, st->foreground, false);
      label_h = fmax (label_h, h);
    }
  for (double v = y0; v <= view->y_max + eps_y; v += y_step)
    {
      double px, py, w;
      mmm_plot_view_to_pixel (view, 0.0, v, &px, &py);
      cairo_move_to (cr, a->x, py);
      cairo_line_to (cr, a->x - tick, py);
      cairo_stroke (cr);
      mmm_plot_format_tick (v, y_step, buf, sizeof buf);
      mmm_plot_canvas_set_text (c, buf, false, st->tick_font_pt, false, &w, NULL);
      mmm_plot_canvas_show (c, a->x - tick - gap, py, 1.0, 0.5, st->foreground, false);
      label_w = fmax (label_w, w);
    }

  if (spec->x_label)
    mmm_plot_canvas_text (c, spec->x_label, true, st->label_font_pt, false, a->x + 0.5 * a->width,
                          a->y + a->height + tick + gap + label_h + 4.0 * s, 0.5, 0.0,
                          st->foreground, false);
  if (spec->y_label)
    mmm_plot_axes_vertical_label (c, spec->y_label,
                                  fmax (a->x - tick - gap - label_w - 6.0 * s, 18.0 * s),
                                  a->y + 0.5 * a->height, -M_PI / 2.0, st->label_font_pt);

  /* The secondary axis maps the same pixels to y2 = y * y2_per_y, with its own nice ticks. */
  double k = spec->y2_per_y;
  if (spec->y2_label && isfinite (k) && k != 0.0)
    {
      double lo = fmin (view->y_min * k, view->y_max * k);
      double hi = fmax (view->y_min * k, view->y_max * k);
      double step = mmm_plot_nice_step_min (lo, hi, (int)fmax (2.0, a->height / (58.0 * s)), 3);
      double w2 = 0.0;
      double xr = a->x + a->width;
      for (double v = mmm_plot_axes_first_tick (lo, step); v <= hi + 1e-6 * step; v += step)
        {
          double px, py, w;
          mmm_plot_view_to_pixel (view, 0.0, v / k, &px, &py);
          cairo_move_to (cr, xr, py);
          cairo_line_to (cr, xr + tick, py);
          cairo_stroke (cr);
          mmm_plot_format_tick (v, step, buf, sizeof buf);
          mmm_plot_canvas_set_text (c, buf, false, st->tick_font_pt, false, &w, NULL);
          mmm_plot_canvas_show (c, xr + tick + gap, py, 0.0, 0.5, st->foreground, false);
          w2 = fmax (w2, w);
        }
      mmm_plot_axes_vertical_label (c, spec->y2_label, xr + tick + gap + w2 + 6.0 * s,
                                    a->y + 0.5 * a->height, M_PI / 2.0, st->label_font_pt);
    }
  (void)width;
  (void)height;
  cairo_restore (cr);
}

void
mmm_plot_axes_draw_title (MmmPlotCanvas *c, const MmmPlotView *view, const char *title,
                          const char *detail)
{
  if (!c->style->show_title)
    return;
  double s = c->s, h = 0.0;
  double y = fmax (4.0 * s, view->area.y - 56.0 * s);
  if (title)
    {
      mmm_plot_canvas_set_text (c, title, false, c->style->title_font_pt, true, NULL, &h);
      mmm_plot_canvas_show (c, view->area.x, y, 0.0, 0.0, c->style->foreground, false);
    }
  if (detail)
    mmm_plot_canvas_text (c, detail, false, c->style->tick_font_pt, false, view->area.x,
                          y + h + 3.0 * s, 0.0, 0.0, (MmmPlotRgb){ 0.38, 0.39, 0.42 }, false);
}

void
mmm_plot_axes_draw_message (MmmPlotCanvas *c, const MmmPlotView *view, const char *message,
                            const char *detail)
{
  double cx = view->area.x + 0.5 * view->area.width;
  double cy = view->area.y + 0.5 * view->area.height;
  double h = 0.0;
  mmm_plot_canvas_set_text (c, message, false, c->style->label_font_pt * 1.2, true, NULL, &h);
  mmm_plot_canvas_show (c, cx, cy, 0.5, detail ? 1.0 : 0.5, c->style->foreground, true);
  if (detail)
    mmm_plot_canvas_text (c, detail, false, c->style->tick_font_pt, false, cx, cy + 4.0 * c->s, 0.5,
                          0.0, (MmmPlotRgb){ 0.38, 0.39, 0.42 }, true);
}
