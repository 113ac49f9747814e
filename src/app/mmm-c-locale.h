/* Runs file parsers that use strtod under the C numeric locale on this thread
 * only: the GUI calls setlocale (LC_ALL, "") and a Dutch locale would read
 * "0.5" as 0. (tir/ should do this itself; until then the GUI wraps it.) */
#pragma once

#include <locale.h>

typedef struct {
  locale_t c_locale;
  locale_t previous;
} MmmCLocale;

void mmm_c_locale_push (MmmCLocale *saved);
void mmm_c_locale_pop (MmmCLocale *saved);
