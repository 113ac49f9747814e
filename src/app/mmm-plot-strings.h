/* The plot library's texts in the user's language: the renderers have no
 * gettext, so the GUI hands them translated MmmPlotStrings. */
#pragma once

#include "mmm-plot-style.h"

/* Fills *strings with the translations of the English defaults (the
 * catalogue's strings live as long as the process). */
void mmm_plot_strings_translate (MmmPlotStrings *strings);
