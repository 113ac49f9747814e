/* Marks the core's user-visible English texts (KPI "unavailable" reasons,
 * steady-state end reasons) for translation without making the core depend on
 * gettext: MMM_N_ expands to its argument, and xgettext collects the marked
 * literals (po/meson.build passes --keyword=MMM_N_) into the GUI's catalogue.
 * The GUI then shows _(reason), looking the English text up as the msgid, so
 * a marked string must be a constant: never build a reason with numbers in it. */
#pragma once

#define MMM_N_(text) (text)
