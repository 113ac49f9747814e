/* Where the GUI's translations are: $MMM_LOCALEDIR, the build folder's po/
 * when running uninstalled, else the installed locale folder. */
#pragma once

/* Calls setlocale (LC_ALL, "") and binds mmm's gettext domain. */
void mmm_i18n_init (void);
