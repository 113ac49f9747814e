/* Numbers in setup files: unit conversions between the file and SI, strict
 * YAML decimal parsing, and the shortest decimal that reads back to the same
 * double, all in the C locale whatever LC_NUMERIC the GUI has set. */
#include "mmm-setup-schema.h"

#include <errno.h>
#include <locale.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

double
mmm_setup_unit_to_si (MmmSetupUnit unit, double file_value)
{
  switch (unit)
    {
    case MMM_SETUP_UNIT_NONE: return file_value;
    case MMM_SETUP_UNIT_DEG: return file_value * (M_PI / 180.0);
    case MMM_SETUP_UNIT_KPH: return file_value / 3.6;
    case MMM_SETUP_UNIT_KPA: return file_value * 1000.0;
    case MMM_SETUP_UNIT_NM_PER_DEG: return file_value * (180.0 / M_PI);
    case MMM_SETUP_UNIT_N_PER_MM: return file_value * 1000.0;
    case MMM_SETUP_UNIT_MM: return file_value / 1000.0;
    case MMM_SETUP_UNIT_GPA: return file_value * 1e9;
    }
  return file_value;
}

double
mmm_setup_unit_from_si (MmmSetupUnit unit, double si_value)
{
  switch (unit)
    {
    case MMM_SETUP_UNIT_NONE: return si_value;
    case MMM_SETUP_UNIT_DEG: return si_value * (180.0 / M_PI);
    case MMM_SETUP_UNIT_KPH: return si_value * 3.6;
    case MMM_SETUP_UNIT_KPA: return si_value / 1000.0;
    case MMM_SETUP_UNIT_NM_PER_DEG: return si_value * (M_PI / 180.0);
    case MMM_SETUP_UNIT_N_PER_MM: return si_value / 1000.0;
    case MMM_SETUP_UNIT_MM: return si_value * 1000.0;
    case MMM_SETUP_UNIT_GPA: return si_value / 1e9;
    }
  return si_value;
}

const char *
mmm_setup_unit_name (MmmSetupUnit unit)
{
  switch (unit)
    {
    case MMM_SETUP_UNIT_NONE: return "";
    case MMM_SETUP_UNIT_DEG: return " deg";
    case MMM_SETUP_UNIT_KPH: return " km/h";
    case MMM_SETUP_UNIT_KPA: return " kPa";
    case MMM_SETUP_UNIT_NM_PER_DEG: return " N·m/deg";
    case MMM_SETUP_UNIT_N_PER_MM: return " N/mm";
    case MMM_SETUP_UNIT_MM: return " mm";
    case MMM_SETUP_UNIT_GPA: return " GPa";
    }
  return "";
}

static const char *
mmm_setup_skip_digits (const char *p)
{
  while (*p >= '0' && *p <= '9')
    p++;
  return p;
}

bool
mmm_setup_parse_number (const char *text, double *value)
{
  /* YAML 1.2's decimal forms only: strtod alone would also take "0x1p3",
     "nan", "infinity" and leading blanks. */
  const char *p = text;
  if (*p == '+' || *p == '-')
    p++;
  const char *digits = p;
  p = mmm_setup_skip_digits (p);
  bool whole = p > digits;
  bool fraction = false;
  if (*p == '.')
    {
      const char *after = p + 1;
      p = mmm_setup_skip_digits (after);
      fraction = p > after;
    }
  if (!whole && !fraction)
    return false;
  if (*p == 'e' || *p == 'E')
    {
      p++;
      if (*p == '+' || *p == '-')
        p++;
      const char *exponent = p;
      p = mmm_setup_skip_digits (p);
      if (p == exponent)
        return false;
    }
  if (*p != '\0')
    return false;
  errno = 0;
  char *end = NULL;
  *value = strtod (text, &end);
  return end != NULL && *end == '\0';
}

bool
mmm_setup_parse_integer (const char *text, long *value)
{
  const char *p = text;
  if (*p == '+' || *p == '-')
    p++;
  const char *end_digits = mmm_setup_skip_digits (p);
  if (end_digits == p || *end_digits != '\0')
    return false;
  errno = 0;
  char *end = NULL;
  long parsed = strtol (text, &end, 10);
  if (errno == ERANGE || *end != '\0')
    return false;
  *value = parsed;
  return true;
}

/* Writes value with `precision` significant digits as a plain decimal
   ("280", "0.47", "-0.0001") or, far from 1, as "1.0e-6": YAML 1.1 readers
   (PyYAML) want the '.' and the exponent's sign to see a float. */
static void
mmm_setup_format_digits (double value, int precision, char *buf, size_t size)
{
  char scientific[40];
  snprintf (scientific, sizeof scientific, "%.*e", precision - 1, value);
  const char *p = scientific;
  bool negative = *p == '-';
  if (negative)
    p++;
  char digits[24];
  size_t n = 0;
  for (; *p != 'e' && *p != '\0'; p++)
    if (*p != '.' && n + 1 < sizeof digits)
      digits[n++] = *p;
  int exponent = *p == 'e' ? atoi (p + 1) : 0;
  while (n > 1 && digits[n - 1] == '0')
    n--;
  digits[n] = '\0';

  size_t used = 0;
  char out[64];
  if (negative)
    out[used++] = '-';
  if (exponent >= -5 && exponent < 16)
    {
      if (exponent < 0)
        {
          out[used++] = '0';
          out[used++] = '.';
          for (int i = 0; i < -exponent - 1; i++)
            out[used++] = '0';
          memcpy (out + used, digits, n);
          used += n;
        }
      else
        {
          for (int i = 0; i <= exponent; i++)
            out[used++] = (size_t)i < n ? digits[i] : '0';
          if (n > (size_t)exponent + 1)
            {
              out[used++] = '.';
              size_t rest = n - (size_t)exponent - 1;
              memcpy (out + used, digits + exponent + 1, rest);
              used += rest;
            }
        }
      out[used] = '\0';
    }
  else
    snprintf (out + used, sizeof out - used, "%c.%se%+d", digits[0], n > 1 ? digits + 1 : "0",
              exponent);
  snprintf (buf, size, "%s", out);
}

void
mmm_setup_format_number (double si_value, MmmSetupUnit unit, char *buf, size_t size)
{
  /* The file value of a double read from text is within an ulp or two of
     from_si (si_value); trying its neighbours finds the short decimal the
     user typed ("70" km/h) instead of 70.000000000000014. */
  double file_value = mmm_setup_unit_from_si (unit, si_value);
  double candidates[5] = { file_value };
  candidates[1] = nextafter (file_value, INFINITY);
  candidates[2] = nextafter (file_value, -INFINITY);
  candidates[3] = nextafter (candidates[1], INFINITY);
  candidates[4] = nextafter (candidates[2], -INFINITY);
  for (int precision = 1; precision <= 17; precision++)
    for (int c = 0; c < 5; c++)
      {
        double back;
        mmm_setup_format_digits (candidates[c], precision, buf, size);
        if (mmm_setup_parse_number (buf, &back) && mmm_setup_unit_to_si (unit, back) == si_value)
          return;
      }
  /* No decimal maps exactly onto si_value (a value set by the GUI, not read
     from a file): the nearest one, which is stable from the next save on. */
  mmm_setup_format_digits (file_value, 17, buf, size);
}

MmmStatus
mmm_setup_with_c_locale (MmmStatus (*fn) (void *data), void *data, MmmError *error)
{
  /* uselocale is per thread, so a GUI worker reading a file does not change
     how the main thread prints numbers. */
  locale_t c_locale = newlocale (LC_NUMERIC_MASK, "C", (locale_t)0);
  if (c_locale == (locale_t)0)
    return mmm_error_set (error, MMM_ERROR_NOMEM, NULL, 0, 0, NULL,
                          "cannot create the C locale for numbers");
  locale_t previous = uselocale (c_locale);
  MmmStatus status = fn (data);
  uselocale (previous);
  freelocale (c_locale);
  return status;
}
