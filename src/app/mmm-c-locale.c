#include "mmm-c-locale.h"

void
mmm_c_locale_push (MmmCLocale *saved)
{
  saved->c_locale = newlocale (LC_NUMERIC_MASK, "C", (locale_t) 0);
  saved->previous = saved->c_locale != (locale_t) 0 ? uselocale (saved->c_locale) : (locale_t) 0;
}

void
mmm_c_locale_pop (MmmCLocale *saved)
{
  if (saved->c_locale == (locale_t) 0)
    return;
  uselocale (saved->previous);
  freelocale (saved->c_locale);
}
