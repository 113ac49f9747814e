#include "mmm-plot-strings.h"

#include <glib/gi18n.h>

/* The msgids repeat mmm_plot_strings_english () (src/plot/mmm-plot-style.c)
 * word for word, so an untranslated language draws exactly what mmm-cli draws.
 * Markup (<i>, <sub>) must survive translation: Pango parses it. */
void
mmm_plot_strings_translate (MmmPlotStrings *strings)
{
  *strings = (MmmPlotStrings){
    /* TRANSLATORS: the title of the N–Ay (Milliken moment) diagram */
    .mmd_title = _("Yaw moment diagram"),
    /* TRANSLATORS: Pango markup; keep the tags */
    .mmd_x_label = _("Lateral acceleration <i>A</i><sub>y</sub> (g)"),
    .mmd_y_label = _("Yaw moment <i>N</i> (N·m)"),
    .mmd_y2_label = _("Yaw moment coefficient <i>C</i><sub>N</sub>"),
    .mmd_subtitle = _("constant speed"),
    .overlay = _("overlay"),
    /* TRANSLATORS: after a number: "3 runs" */
    .runs = _("runs"),
    .speed_unit = _("km/h"),
    .colourbar_delta = _("δ (°)"),
    .colourbar_beta = _("β (°)"),
    .legend_iso_delta = _("iso-δ (steer)"),
    .legend_iso_beta = _("iso-β (body slip)"),
    .legend_iso_beta_lighter = _("iso-β (body slip), lighter"),
    /* TRANSLATORS: legend, before a step in degrees: "bold every 5°" */
    .legend_bold_every = _("bold every"),
    .legend_steady_state = _("<i>N</i> = 0: steady state"),
    .legend_run = _("run"),
    .status_names = { _("valid"), _("not converged"), _("wheel lifted"), _("rollover") },
    .kpi_names = { _("Origin"), _("Limit"), _("Max steady state"), _("Max N"), _("Min N") },
    .mmd_empty = _("No valid points to plot"),
    .mmd_empty_one_point = _("Only one grid point converged: lines need two."),
    .mmd_empty_no_point = _("The run has no converged grid points."),
    .steady_titles = { _("Stability index vs steady-state Ay"), _("Steer vs steady-state Ay"),
                       _("Body slip vs steady-state Ay") },
    .steady_y_labels = {
      _("Stability index SI = ∂<i>C</i><sub>N</sub>/∂(<i>A</i><sub>y</sub>/g) (1/g)"),
      _("Steer <i>δ</i> (°)"),
      _("Body slip <i>β</i> (°)"),
    },
    .steady_x_label = _("Steady-state lateral acceleration <i>A</i><sub>y</sub> (g)"),
    .steady_subtitle = _("steady state (N = 0)"),
    .si_negative_is_stable = _("negative is stable"),
    .si_unstable = _("unstable (SI > 0)"),
    .si_stable = _("stable (SI < 0)"),
    .steady_empty = _("No steady-state line to plot"),
    .steady_empty_detail = _("The run has fewer than two solved steady-state points."),
    .curves_empty = _("No curves to plot"),
    .curves_empty_detail = _("No series has two finite points."),
    .nothing_to_plot = _("Nothing to plot"),
  };
}
