/* Drawing the report's pages with Pango (mmm-report-pages.h). */
#include "mmm-report-pages.h"

#include <math.h>
#include <pango/pangocairo.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mmm-config.h"
#include "mmm-kpi-list.h"

#define MMM_REPORT_MARGIN_PT 36.0
#define MMM_REPORT_FOOTER_PT 22.0
#define MMM_REPORT_GAP_PT 20.0
/* The plots' lengths at print size: 11 pt ticks would be large on paper. */
#define MMM_REPORT_PLOT_SCALE 0.8

typedef enum
{
  MMM_CLI_ALIGN_LEFT,
  MMM_CLI_ALIGN_RIGHT,
} MmmCliAlign;

/* Draws plain UTF-8 text at (x, y) with font ("Sans Bold 10"); grey draws it lighter. With
 * width > 0 it wraps at words inside width; with width <= 0 it stays on one line (numbers,
 * units, table heads) and a right-aligned one ends at x. Returns its height. */
static double
mmm_report_text (cairo_t *cr, double x, double y, double width, const char *font, const char *text,
                 MmmCliAlign align, bool grey)
{
  PangoLayout *layout = pango_cairo_create_layout (cr);
  PangoFontDescription *desc = pango_font_description_from_string (font);
  pango_layout_set_font_description (layout, desc);
  pango_font_description_free (desc);
  if (width > 0)
    {
      pango_layout_set_width (layout, (int)(width * PANGO_SCALE));
      pango_layout_set_wrap (layout, PANGO_WRAP_WORD_CHAR);
      pango_layout_set_alignment (layout, align == MMM_CLI_ALIGN_RIGHT ? PANGO_ALIGN_RIGHT
                                                                       : PANGO_ALIGN_LEFT);
    }
  pango_layout_set_text (layout, text, -1);
  int w, h;
  pango_layout_get_size (layout, &w, &h);
  if (width <= 0 && align == MMM_CLI_ALIGN_RIGHT)
    x -= (double)w / PANGO_SCALE;
  cairo_save (cr);
  if (grey)
    cairo_set_source_rgb (cr, 0.42, 0.42, 0.45);
  else
    cairo_set_source_rgb (cr, 0.1, 0.1, 0.12);
  cairo_move_to (cr, x, y);
  pango_cairo_show_layout (cr, layout);
  cairo_restore (cr);
  g_object_unref (layout);
  return (double)h / PANGO_SCALE;
}

static void
mmm_report_rule (cairo_t *cr, double x0, double x1, double y, double width)
{
  cairo_save (cr);
  cairo_set_source_rgb (cr, 0.75, 0.75, 0.78);
  cairo_set_line_width (cr, width);
  cairo_move_to (cr, x0, y);
  cairo_line_to (cr, x1, y);
  cairo_stroke (cr);
  cairo_restore (cr);
}

static void
mmm_report_footer (cairo_t *cr, const MmmReport *r, double w, double h, int page)
{
  double x = MMM_REPORT_MARGIN_PT, width = w - 2 * MMM_REPORT_MARGIN_PT;
  double y = h - MMM_REPORT_FOOTER_PT;
  mmm_report_rule (cr, x, x + width, y - 4, 0.5);
  char left[1024], right[128];
  snprintf (left, sizeof left, "%s · %s · mmm %s", r->result->setup.name, r->date, MMM_VERSION);
  snprintf (right, sizeof right, "page %d of %d", page + 1, MMM_REPORT_PAGES);
  mmm_report_text (cr, x, y, width * 0.8, "Sans 7.5", left, MMM_CLI_ALIGN_LEFT, true);
  mmm_report_text (cr, x + width, y, 0, "Sans 7.5", right, MMM_CLI_ALIGN_RIGHT, true);
}

static double
mmm_report_heading (cairo_t *cr, double w, const char *title, const char *subtitle)
{
  double x = MMM_REPORT_MARGIN_PT, width = w - 2 * MMM_REPORT_MARGIN_PT;
  double y = MMM_REPORT_MARGIN_PT - 8;
  y += mmm_report_text (cr, x, y, width, "Sans Bold 16", title, MMM_CLI_ALIGN_LEFT, false);
  if (subtitle != NULL)
    y += mmm_report_text (cr, x, y + 2, width, "Sans 9", subtitle, MMM_CLI_ALIGN_LEFT, true) + 2;
  mmm_report_rule (cr, x, x + width, y + 6, 1.0);
  return y + 16;
}

/* ---- page 1: the setup ---------------------------------------------------- */

typedef struct
{
  double x, y, width;
} MmmCliColumn;

static void
mmm_report_section (cairo_t *cr, MmmCliColumn *c, const char *title)
{
  c->y += 6;
  c->y += mmm_report_text (cr, c->x, c->y, c->width, "Sans Bold 10", title, MMM_CLI_ALIGN_LEFT,
                           false);
  mmm_report_rule (cr, c->x, c->x + c->width, c->y + 1, 0.5);
  c->y += 4;
}

/* label ........ value unit */
static void
mmm_report_param (cairo_t *cr, MmmCliColumn *c, const char *label, const char *value,
                  const char *unit)
{
  const char *font = "Sans 8.5";
  /* Units and values stay on one line; a long value (a file name) gets the room it needs. */
  double unit_w = 64, value_right = c->x + c->width - unit_w;
  double label_w = c->width * 0.55;
  double h = mmm_report_text (cr, c->x, c->y, label_w, font, label, MMM_CLI_ALIGN_LEFT, false);
  double hv = mmm_report_text (cr, value_right, c->y, 0, font, value, MMM_CLI_ALIGN_RIGHT, false);
  mmm_report_text (cr, value_right + 5, c->y, 0, font, unit, MMM_CLI_ALIGN_LEFT, true);
  c->y += fmax (h, hv) + 1.5;
}

static void mmm_report_paramf (cairo_t *cr, MmmCliColumn *c, const char *label, const char *unit,
                               const char *format, ...) __attribute__ ((format (printf, 5, 6)));

static void
mmm_report_paramf (cairo_t *cr, MmmCliColumn *c, const char *label, const char *unit,
                   const char *format, ...)
{
  char value[512];
  va_list ap;
  va_start (ap, format);
  vsnprintf (value, sizeof value, format, ap);
  va_end (ap);
  mmm_report_param (cr, c, label, value, unit);
}

static void
mmm_report_tyre (cairo_t *cr, MmmCliColumn *c, const char *axle, const MmmTyreSpec *t)
{
  char label[64];
  if (t->model == MMM_TYRE_MODEL_LINEAR)
    {
      snprintf (label, sizeof label, "%s: linear, cornering stiffness", axle);
      mmm_report_paramf (cr, c, label, "N/deg", "%.1f",
                         t->cornering_stiffness_n_per_rad * M_PI / 180);
      return;
    }
  snprintf (label, sizeof label, "%s: MF6.1 file", axle);
  mmm_report_param (cr, c, label, t->tir_file, "");
  snprintf (label, sizeof label, "%s: pressure", axle);
  if (t->pressure_pa > 0)
    mmm_report_paramf (cr, c, label, "kPa", "%.1f", t->pressure_pa / 1000);
  else
    mmm_report_param (cr, c, label, "the file's INFLPRES", "");
  snprintf (label, sizeof label, "%s: friction scale", axle);
  mmm_report_paramf (cr, c, label, "-", "%.3g", t->friction_scale);
}

static void
mmm_report_vehicle (cairo_t *cr, MmmCliColumn *c, const MmmSetup *s)
{
  const MmmCarParams *car = &s->car;
  const double rad = 180 / M_PI;
  mmm_report_section (cr, c, "Mass and geometry");
  mmm_report_paramf (cr, c, "mass m (with driver)", "kg", "%.1f", car->mass_kg);
  mmm_report_paramf (cr, c, "front weight fraction", "%", "%.1f", 100 * car->front_weight_fraction);
  mmm_report_paramf (cr, c, "CG height h", "mm", "%.0f", 1000 * car->cg_height_m);
  if (car->yaw_inertia_kgm2 > 0)
    mmm_report_paramf (cr, c, "yaw inertia I_zz", "kg·m²", "%.1f", car->yaw_inertia_kgm2);
  else
    mmm_report_param (cr, c, "yaw inertia I_zz", "not given", "");
  mmm_report_paramf (cr, c, "wheelbase l", "mm", "%.0f", 1000 * car->wheelbase_m);
  mmm_report_paramf (cr, c, "track front / rear", "mm", "%.0f / %.0f", 1000 * car->track_front_m,
                     1000 * car->track_rear_m);

  mmm_report_section (cr, c, "Suspension and steering");
  mmm_report_paramf (cr, c, "roll stiffness front / rear", "N·m/deg", "%.0f / %.0f",
                     car->roll_stiffness_front_nm_per_rad / rad,
                     car->roll_stiffness_rear_nm_per_rad / rad);
  mmm_report_paramf (cr, c, "roll centre height front / rear", "mm", "%.0f / %.0f",
                     1000 * car->roll_centre_height_front_m, 1000 * car->roll_centre_height_rear_m);
  mmm_report_paramf (cr, c, "unsprung mass front / rear", "kg", "%.1f / %.1f",
                     car->unsprung_mass_front_kg, car->unsprung_mass_rear_kg);
  if (car->steering_mode == MMM_STEERING_QUADRATIC)
    mmm_report_paramf (cr, c, "steering map left: c1, c2", "-, 1/deg", "%.4g, %.3g",
                       car->steer_left_c1, car->steer_left_c2);
  else
    mmm_report_paramf (cr, c, "steering ratio, Ackermann factor", "-", "%.4g, %.3g",
                       car->steering_ratio, car->ackermann_factor);
  mmm_report_paramf (cr, c, "static toe front / rear (+ in)", "deg", "%.2f / %.2f",
                     car->static_toe_front_rad * rad, car->static_toe_rear_rad * rad);
  mmm_report_paramf (cr, c, "static camber front / rear", "deg", "%.2f / %.2f",
                     car->static_camber_front_rad * rad, car->static_camber_rear_rad * rad);
  mmm_report_paramf (cr, c, "roll camber c1 front / rear", "deg/deg", "%.3g / %.3g",
                     car->roll_camber_front_c1, car->roll_camber_rear_c1);
  mmm_report_paramf (cr, c, "kingpin inclination, caster (front)", "deg", "%.3g, %.3g",
                     car->kpi_front_c0_deg, car->caster_front_c0_deg);

  mmm_report_section (cr, c, "Aero and drive");
  mmm_report_paramf (cr, c, "downforce ClA, front share", "m², %", "%.2f, %.0f",
                     car->downforce_cla_m2, 100 * car->aero_balance_front);
  mmm_report_paramf (cr, c, "drag CdA, air density", "m², kg/m³", "%.2f, %.3f", car->drag_cda_m2,
                     car->air_density_kg_per_m3);
  mmm_report_param (cr, c, "drive", car->rear_axle_driven ? "rear axle driven" : "free rolling",
                    "");
}

static void
mmm_report_simulation (cairo_t *cr, MmmCliColumn *c, const MmmRunResult *r)
{
  const MmmSimulation *sim = &r->setup.simulation;
  mmm_report_section (cr, c, "Tyres");
  mmm_report_tyre (cr, c, "front", &r->setup.car.tyre_front);
  mmm_report_tyre (cr, c, "rear", &r->setup.car.tyre_rear);

  mmm_report_section (cr, c, "Simulation");
  mmm_report_paramf (cr, c, "speed V", "km/h", "%.1f", sim->speed_mps * 3.6);
  mmm_report_paramf (cr, c, "steer input δ: min, step, max", "deg", "%g, %g, %g",
                     sim->delta_min_deg, sim->delta_step_deg, sim->delta_max_deg);
  mmm_report_paramf (cr, c, "body slip β: min, step, max", "deg", "%g, %g, %g", sim->beta_min_deg,
                     sim->beta_step_deg, sim->beta_max_deg);
  mmm_report_paramf (cr, c, "tolerance, max iterations", "m/s², -", "%g, %d", sim->tolerance_mps2,
                     sim->max_iterations);
  mmm_report_paramf (cr, c, "relaxation, tyre limits", "-", "%g, %s", sim->relaxation,
                     sim->use_tyre_limits ? "clamped" : "off");

  mmm_report_section (cr, c, "Run");
  const MmmGrid *g = r->grid;
  mmm_report_paramf (cr, c, "grid points (valid)", "", "%d × %d (%ld)", g->n_delta, g->n_beta,
                     mmm_run_result_valid_points (r));
  mmm_report_paramf (cr, c, "solver iterations", "", "%ld", g->total_iterations);
  if (r->line != NULL)
    mmm_report_paramf (cr, c, "steady-state line points", "", "%d", r->line->n_points);
  else
    mmm_report_param (cr, c, "steady-state line", r->line_error, "");
}

/* A YAML block scalar keeps the author's line breaks: join lines into paragraphs (a blank
 * line still separates two) so Pango wraps them at the column's width. Caller frees. */
static char *
mmm_report_reflow (const char *notes)
{
  size_t n = strlen (notes);
  char *out = malloc (n + 1);
  if (out == NULL)
    return NULL;
  size_t o = 0;
  for (size_t i = 0; i < n; i++)
    {
      if (notes[i] != '\n')
        out[o++] = notes[i];
      else if (i + 1 < n && notes[i + 1] == '\n')
        {
          out[o++] = '\n';
          while (i + 1 < n && notes[i + 1] == '\n')
            i++;
          out[o++] = '\n';
        }
      else if (i + 1 < n)
        out[o++] = ' ';
    }
  out[o] = '\0';
  return out;
}

static void
mmm_report_page_setup (cairo_t *cr, const MmmReport *r, double w, double h)
{
  const MmmSetup *s = &r->result->setup;
  char subtitle[1400];
  snprintf (subtitle, sizeof subtitle, "Setup file: %s", s->path[0] ? s->path : "(none)");
  double y = mmm_report_heading (cr, w, s->name, subtitle);

  double col_w = (w - 2 * MMM_REPORT_MARGIN_PT - MMM_REPORT_GAP_PT * 2) / 2;
  MmmCliColumn left = { MMM_REPORT_MARGIN_PT, y, col_w };
  MmmCliColumn right = { MMM_REPORT_MARGIN_PT + col_w + 2 * MMM_REPORT_GAP_PT, y, col_w };
  mmm_report_vehicle (cr, &left, s);
  mmm_report_simulation (cr, &right, r->result);

  if (s->notes != NULL && s->notes[0] != '\0')
    {
      mmm_report_section (cr, &right, "Notes");
      /* Long notes are cut at the footer rather than drawn over it. */
      double room = h - MMM_REPORT_FOOTER_PT - 8 - right.y;
      PangoLayout *layout = pango_cairo_create_layout (cr);
      PangoFontDescription *desc = pango_font_description_from_string ("Sans 8.5");
      pango_layout_set_font_description (layout, desc);
      pango_font_description_free (desc);
      pango_layout_set_width (layout, (int)(right.width * PANGO_SCALE));
      pango_layout_set_height (layout, (int)(fmax (room, 10) * PANGO_SCALE));
      pango_layout_set_wrap (layout, PANGO_WRAP_WORD_CHAR);
      pango_layout_set_ellipsize (layout, PANGO_ELLIPSIZE_END);
      char *text = mmm_report_reflow (s->notes);
      pango_layout_set_text (layout, text ? text : s->notes, -1);
      free (text);
      cairo_set_source_rgb (cr, 0.1, 0.1, 0.12);
      cairo_move_to (cr, right.x, right.y);
      pango_cairo_show_layout (cr, layout);
      g_object_unref (layout);
    }
}

/* ---- page 2: the KPI zones ------------------------------------------------ */

static void
mmm_report_format_value (const MmmKpiItem *it, char *buf, size_t size)
{
  double v = it->value.value, a = fabs (v);
  /* A solver residual below 5e-4 is round-off: 0.000, never -4.547e-13 or -0.0000. */
  if (strstr (it->key, "residual") != NULL && a < 5e-4)
    snprintf (buf, size, "0.000");
  else if (a != 0 && (a < 1e-3 || a >= 1e6))
    snprintf (buf, size, "%.3e", v);
  else /* 5 significant figures: 3045.2, 57.446, 0.1176 */
    snprintf (buf, size, "%.*f", a >= 1000 ? 1 : a >= 100 ? 2 : a >= 10 ? 3 : 4, v);
  if (strspn (buf, "-0.") == strlen (buf) && buf[0] == '-')
    memmove (buf, buf + 1, strlen (buf)); /* never a negative zero */
}

#define MMM_CLI_KPI_FONT "Sans 7.5"
#define MMM_CLI_KPI_ROW_PT 10.2

/* Zones 3 and 5 as a wheel × (Fy, SA, Fz, IA) table, from the list's items. */
static void
mmm_report_wheel_table (cairo_t *cr, MmmCliColumn *c, const MmmKpiItem *items, int first, int n)
{
  if (n > 0 && !items[first].value.available)
    {
      c->y += mmm_report_text (cr, c->x, c->y, c->width, MMM_CLI_KPI_FONT,
                               items[first].value.reason, MMM_CLI_ALIGN_LEFT, true)
              + 2;
      return;
    }
  static const char *const heads[] = { "wheel", "Fy (N)", "SA (deg)", "Fz (N)", "IA (deg)" };
  /* A narrow wheel column, the four values right-aligned in equal columns. */
  double wheel_w = 34, cw = (c->width - wheel_w) / 4;
  for (int i = 0; i < 5; i++)
    mmm_report_text (cr, i == 0 ? c->x : c->x + wheel_w + i * cw, c->y, 0, "Sans Bold 7", heads[i],
                     i == 0 ? MMM_CLI_ALIGN_LEFT : MMM_CLI_ALIGN_RIGHT, true);
  c->y += MMM_CLI_KPI_ROW_PT + 1;
  for (int i = first; i + 3 < first + n; i += 4)
    {
      char wheel[8];
      snprintf (wheel, sizeof wheel, "%.*s", (int)strcspn (items[i].label, " "), items[i].label);
      mmm_report_text (cr, c->x, c->y, 0, MMM_CLI_KPI_FONT, wheel, MMM_CLI_ALIGN_LEFT, false);
      for (int f = 0; f < 4; f++)
        {
          char value[32];
          snprintf (value, sizeof value, f % 2 ? "%.3f" : "%.1f", items[i + f].value.value);
          mmm_report_text (cr, c->x + wheel_w + (f + 1) * cw, c->y, 0, MMM_CLI_KPI_FONT, value,
                           MMM_CLI_ALIGN_RIGHT, false);
        }
      c->y += MMM_CLI_KPI_ROW_PT;
    }
}

static void
mmm_report_kpi_row (cairo_t *cr, MmmCliColumn *c, const MmmKpiItem *it)
{
  /* label | value, right-aligned | † | unit: values line up whether or not they carry the
   * grid-edge mark. */
  double unit_w = 40, mark_w = 8, value_w = 60;
  double label_w = c->width - unit_w - mark_w - value_w;
  double value_right = c->x + label_w + value_w;
  double h = mmm_report_text (cr, c->x, c->y, label_w - 4, MMM_CLI_KPI_FONT, it->label,
                              MMM_CLI_ALIGN_LEFT, false);
  if (it->value.available)
    {
      char value[64];
      mmm_report_format_value (it, value, sizeof value);
      mmm_report_text (cr, value_right, c->y, 0, MMM_CLI_KPI_FONT, value, MMM_CLI_ALIGN_RIGHT,
                       false);
      if (it->at_grid_edge)
        mmm_report_text (cr, value_right + 1.5, c->y, 0, MMM_CLI_KPI_FONT, "†", MMM_CLI_ALIGN_LEFT,
                         true);
      mmm_report_text (cr, value_right + mark_w, c->y, 0, MMM_CLI_KPI_FONT, it->unit,
                       MMM_CLI_ALIGN_LEFT, true);
      c->y += fmax (h, MMM_CLI_KPI_ROW_PT - 1) + 1;
      return;
    }
  mmm_report_text (cr, value_right, c->y, 0, MMM_CLI_KPI_FONT, "n/a", MMM_CLI_ALIGN_RIGHT, true);
  c->y += fmax (h, MMM_CLI_KPI_ROW_PT - 1) + 1;
  /* Why, in small grey text under the row: an engineer should not have to guess. */
  char reason[300];
  snprintf (reason, sizeof reason, "(%s)", it->value.reason ? it->value.reason : "not computed");
  c->y += mmm_report_text (cr, c->x + 8, c->y, c->width - 8, "Sans Italic 6.5", reason,
                           MMM_CLI_ALIGN_LEFT, true);
}

/* A sidecar's row: label | left value † | right value † | unit (reasons under the row). */
static void
mmm_report_kpi_row_sides (cairo_t *cr, MmmCliColumn *c, const MmmKpiItem *l, const MmmKpiItem *r)
{
  double unit_w = 32, mark_w = 6, value_w = 44;
  double label_w = c->width - unit_w - 2 * (mark_w + value_w);
  double h = mmm_report_text (cr, c->x, c->y, label_w - 2, "Sans 7", l->label, MMM_CLI_ALIGN_LEFT,
                              false);
  const MmmKpiItem *side[2] = { l, r };
  const char *reason = NULL;
  for (int s = 0; s < 2; s++)
    {
      double right = c->x + label_w + value_w + s * (value_w + mark_w);
      const MmmKpiItem *it = side[s];
      if (it == NULL || !it->value.available)
        {
          mmm_report_text (cr, right, c->y, 0, MMM_CLI_KPI_FONT, "n/a", MMM_CLI_ALIGN_RIGHT, true);
          if (it != NULL && reason == NULL)
            reason = it->value.reason;
          continue;
        }
      char value[64];
      mmm_report_format_value (it, value, sizeof value);
      mmm_report_text (cr, right, c->y, 0, MMM_CLI_KPI_FONT, value, MMM_CLI_ALIGN_RIGHT, false);
      if (it->at_grid_edge)
        mmm_report_text (cr, right + 1.5, c->y, 0, MMM_CLI_KPI_FONT, "†", MMM_CLI_ALIGN_LEFT, true);
    }
  mmm_report_text (cr, c->x + label_w + 2 * (value_w + mark_w), c->y, 0, MMM_CLI_KPI_FONT, l->unit,
                   MMM_CLI_ALIGN_LEFT, true);
  c->y += fmax (h, MMM_CLI_KPI_ROW_PT - 1) + 1;
  if (reason != NULL)
    {
      char text[300];
      snprintf (text, sizeof text, "(%s)", reason);
      c->y += mmm_report_text (cr, c->x + 8, c->y, c->width - 8, "Sans Italic 6.5", text,
                               MMM_CLI_ALIGN_LEFT, true);
    }
}

/* Page 2 for a sidecar: left and right turns side by side, the car states per side, then the
 * trim, pull, tip limits and grip ratios; the same numbers as `mmm-cli run`. */
static void
mmm_report_page_kpis_sidecar (cairo_t *cr, const MmmReport *r, double w, double h)
{
  const MmmRunResult *res = r->result;
  const MmmSidecarKpis *sk = &res->sidecar;
  char subtitle[512];
  snprintf (subtitle, sizeof subtitle,
            "%.1f km/h, sidecar: left | right turns (MODEL.md §10, §11; right turns: N > 0 "
            "understeer) · † on the grid's edge: the true extreme may lie outside the grid",
            res->setup.simulation.speed_mps * 3.6);
  double top = mmm_report_heading (cr, w, "Key performance indicators", subtitle);
  double bottom = h - MMM_REPORT_FOOTER_PT - 8;

  static MmmKpiItem left[MMM_KPI_LIST_MAX], right[MMM_KPI_LIST_MAX];
  static MmmKpiItem all[MMM_KPI_LIST_SIDECAR_MAX];
  int n = mmm_kpi_list (&sk->left, left, MMM_KPI_LIST_MAX);
  int n_right = mmm_kpi_list (&sk->right, right, MMM_KPI_LIST_MAX);
  int n_all = mmm_kpi_list_sidecar (sk, all, MMM_KPI_LIST_SIDECAR_MAX);
  /* One page: the C_N forms (in kpi.json and compare.csv) give way to the second side. */
  int kept = 0;
  for (int i = 0; i < n; i++)
    {
      const char *key = left[i].key;
      size_t len = strlen (key);
      if (strstr (key, "_cn") != NULL || strstr (key, ".dcn_") != NULL
          || (len > 3 && strcmp (key + len - 3, ".cn") == 0))
        continue;
      left[kept] = left[i];
      char *p = strstr (left[kept].label, "handwheel");
      if (p != NULL)
        memcpy (p, "handlebar", 9);
      kept++;
    }
  n = kept;
  double col_w = (w - 2 * MMM_REPORT_MARGIN_PT - 2 * MMM_REPORT_GAP_PT) / 3;
  int column = 0;
  MmmCliColumn c = { MMM_REPORT_MARGIN_PT, top, col_w };
  for (int i = 0; i <= n;)
    {
      int zone = i < n ? left[i].zone : 0, end = i;
      while (end < n && left[end].zone == zone)
        end++;
      bool wheels = zone == 3 || zone == 5;
      int rows = i < n ? (wheels ? 2 * ((end - i) / 4 + 2) : end - i) : 8;
      double need = rows * MMM_CLI_KPI_ROW_PT + 14;
      if (c.y + need > bottom && c.y > top && column < 2)
        {
          column++;
          c.x += col_w + MMM_REPORT_GAP_PT;
          c.y = top;
        }
      char title[96];
      if (i == n)
        snprintf (title, sizeof title, "Straight line, tip limits, grip ratio");
      else if (zone == 1)
        snprintf (title, sizeof title, "1. Corner entry (δ = β = 0): left | right");
      else
        snprintf (title, sizeof title, "%d. %s: left | right", zone,
                  mmm_kpi_list_zone_title (zone));
      mmm_report_section (cr, &c, title);
      if (i == n)
        {
          for (int k = 0; k < n_all; k++)
            if (all[k].zone == 0)
              mmm_report_kpi_row (cr, &c, &all[k]);
          break;
        }
      if (wheels)
        for (int s = 0; s < 2; s++)
          {
            const MmmKpiItem *items = s == 0 ? left : right;
            int first = s == 0 ? i : mmm_kpi_list_find (right, n_right, left[i].key);
            c.y += mmm_report_text (cr, c.x, c.y, c.width, "Sans Italic 7",
                                    s == 0 ? "left turns" : "right turns", MMM_CLI_ALIGN_LEFT,
                                    true);
            if (first >= 0)
              mmm_report_wheel_table (cr, &c, items, first, end - i);
          }
      else
        for (int k = i; k < end; k++)
          {
            int j = mmm_kpi_list_find (right, n_right, left[k].key);
            mmm_report_kpi_row_sides (cr, &c, &left[k], j >= 0 ? &right[j] : NULL);
          }
      i = end;
    }
}

static void
mmm_report_page_kpis (cairo_t *cr, const MmmReport *r, double w, double h)
{
  const MmmRunResult *res = r->result;
  if (res->is_sidecar)
    {
      mmm_report_page_kpis_sidecar (cr, r, w, h);
      return;
    }
  char subtitle[512];
  snprintf (subtitle, sizeof subtitle,
            "%.1f km/h, left-turn side (MODEL.md §11) · corner entry from %s · † on the grid's "
            "edge: the true extreme may lie outside the grid",
            res->setup.simulation.speed_mps * 3.6,
            res->kpis.entry_from_grid ? "grid differences" : "fresh solves");
  double top = mmm_report_heading (cr, w, "Key performance indicators", subtitle);
  double bottom = h - MMM_REPORT_FOOTER_PT - 8;

  MmmKpiItem items[MMM_KPI_LIST_MAX];
  int n = mmm_kpi_list (&res->kpis, items, MMM_KPI_LIST_MAX);
  double col_w = (w - 2 * MMM_REPORT_MARGIN_PT - 2 * MMM_REPORT_GAP_PT) / 3;
  int column = 0;
  MmmCliColumn c = { MMM_REPORT_MARGIN_PT, top, col_w };
  for (int i = 0; i < n;)
    {
      int zone = items[i].zone, end = i;
      while (end < n && items[end].zone == zone)
        end++;
      bool wheels = zone == 3 || zone == 5;
      double need = (wheels ? (end - i) / 4 + 2 : end - i + 1) * MMM_CLI_KPI_ROW_PT + 20;
      /* A zone is never split over two columns: move on when it does not fit. */
      if (c.y + need > bottom && c.y > top && column < 2)
        {
          column++;
          c.x += col_w + MMM_REPORT_GAP_PT;
          c.y = top;
        }
      char title[96];
      /* Print can show the Greek letters the terminal table spells out. */
      if (zone == 1)
        snprintf (title, sizeof title, "1. Corner entry (δ = β = 0)");
      else
        snprintf (title, sizeof title, "%d. %s", zone, mmm_kpi_list_zone_title (zone));
      mmm_report_section (cr, &c, title);
      if (wheels)
        mmm_report_wheel_table (cr, &c, items, i, end - i);
      else
        for (int k = i; k < end; k++)
          mmm_report_kpi_row (cr, &c, &items[k]);
      i = end;
    }
}

/* ---- pages 3-6: the plots ------------------------------------------------- */

static void
mmm_report_page_plot (cairo_t *cr, const MmmReport *r, double w, double h, MmmPlotKind kind)
{
  MmmPlotStyle style;
  mmm_plot_style_init (&style);
  style.scale = MMM_REPORT_PLOT_SCALE;
  MmmPlotSource src = { kind, r->diagram, NULL, NULL, &style };
  /* The plot fills the page above the footer, inside a margin that printers can reach (its own
   * layout adds room for the axis labels); its title block names it. */
  double inset = 0.5 * MMM_REPORT_MARGIN_PT;
  int plot_w = (int)(w - 2 * inset), plot_h = (int)(h - MMM_REPORT_FOOTER_PT - 6 - inset);
  cairo_save (cr);
  cairo_translate (cr, inset, inset);
  cairo_rectangle (cr, 0, 0, plot_w, plot_h);
  cairo_clip (cr);
  mmm_plot_draw (&src, cr, plot_w, plot_h);
  cairo_restore (cr);
}

bool
mmm_report_draw_page_cb (cairo_t *cr, double width_pt, double height_pt, int page, void *user_data)
{
  const MmmReport *r = user_data;
  static const MmmPlotKind plots[]
      = { MMM_PLOT_KIND_MMD, MMM_PLOT_KIND_SI, MMM_PLOT_KIND_DELTA, MMM_PLOT_KIND_BETA };
  cairo_set_source_rgb (cr, 1, 1, 1);
  cairo_paint (cr);
  if (page == 0)
    mmm_report_page_setup (cr, r, width_pt, height_pt);
  else if (page == 1)
    mmm_report_page_kpis (cr, r, width_pt, height_pt);
  else if (page - 2 < (int)(sizeof plots / sizeof plots[0]))
    mmm_report_page_plot (cr, r, width_pt, height_pt, plots[page - 2]);
  mmm_report_footer (cr, r, width_pt, height_pt, page);
  return true;
}
