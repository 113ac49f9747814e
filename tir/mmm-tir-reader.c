/* Reader for TNO/MF-Tyre property files (.tir) as written by MF-Tool, MFeval,
 * OptimumTire and teams' own fits.
 *
 * The format is line based: `[SECTION]` headers, `KEY = VALUE` lines with an
 * optional trailing `$comment`, whole-line comments starting with `$` or `!`,
 * quoted strings, and tables (`[SHAPE]`, `{...}` blocks) that mmm does not use.
 * Every problem is reported with the file, line, column and key, and nothing is
 * half-loaded: on error the caller's struct is left zeroed. */
#include "mmm-tir.h"

#include "mmm-file.h"

#include <ctype.h>
#include <errno.h>
#include <locale.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

/* A .tir file is a few tens of kilobytes; anything far larger is not one. */
#define MMM_TIR_MAX_FILE_BYTES (16L * 1024 * 1024)
#define MMM_TIR_MAX_TOKEN 256

static const MmmTirKeyInfo mmm_tir_keys[MMM_TIR_KEY_COUNT] = {
#define MMM_TIR_KEY(section, name, kind, default_value) { #section, #name, kind, default_value },
#include "mmm-tir-keys.h"
#undef MMM_TIR_KEY
};

static const size_t mmm_tir_key_offsets[MMM_TIR_KEY_COUNT] = {
#define MMM_TIR_KEY(section, name, kind, default_value) offsetof (MmmTirParams, name),
#include "mmm-tir-keys.h"
#undef MMM_TIR_KEY
};

const MmmTirKeyInfo *
mmm_tir_key_info (MmmTirKeyIndex index)
{
  if ((int)index < 0 || index >= MMM_TIR_KEY_COUNT)
    return NULL;
  return &mmm_tir_keys[index];
}

double
mmm_tir_params_get (const MmmTirParams *params, MmmTirKeyIndex index)
{
  const double *value = (const double *)((const char *)params + mmm_tir_key_offsets[index]);
  return *value;
}

void
mmm_tir_params_set (MmmTirParams *params, MmmTirKeyIndex index, double value)
{
  double *slot = (double *)((char *)params + mmm_tir_key_offsets[index]);
  *slot = value;
}

/* State of one parse: where we are and what has been seen. */
typedef struct
{
  const char *name; /* file name for messages */
  MmmTirParams *params;
  MmmError *error;
  char section[MMM_TIR_MAX_TOKEN];
  int line;
  int in_block;         /* inside a `{ ... }` table */
  int skipping_section; /* inside [SHAPE] or another table section */
  int key_line[MMM_TIR_KEY_COUNT];
  int blank_line[MMM_TIR_KEY_COUNT]; /* line of a `KEY =` with no value, 0 if none */
  int fittyp_line;
  int tyreside_line;
} MmmTirParser;

/* A slice of the input line. */
typedef struct
{
  const char *start;
  size_t length;
} MmmTirSpan;

static MmmTirSpan
mmm_tir_span_trim (MmmTirSpan s)
{
  while (s.length > 0 && isspace ((unsigned char)s.start[0]))
    {
      s.start++;
      s.length--;
    }
  while (s.length > 0 && isspace ((unsigned char)s.start[s.length - 1]))
    s.length--;
  return s;
}

static void
mmm_tir_span_copy (MmmTirSpan s, char *buf, size_t size)
{
  size_t n = s.length < size - 1 ? s.length : size - 1;
  memcpy (buf, s.start, n);
  buf[n] = '\0';
}

static int
mmm_tir_parser_column (const MmmTirParser *parser, const char *line_start, const char *at)
{
  (void)parser;
  return (int)(at - line_start) + 1;
}

static MmmStatus
mmm_tir_parser_fail (MmmTirParser *parser, MmmStatus status, int column, const char *field,
                     const char *message)
{
  return mmm_error_set (parser->error, status, parser->name, parser->line, column, field, "%s",
                        message);
}

static int
mmm_tir_find_key (const char *name)
{
  /* Some exporters write LFZ0 (digit zero) for LFZO (letter O). */
  if (strcasecmp (name, "LFZ0") == 0)
    name = "LFZO";
  for (int i = 0; i < MMM_TIR_KEY_COUNT; i++)
    if (strcasecmp (mmm_tir_keys[i].name, name) == 0)
      return i;
  return -1;
}

/* Parses a whole token as a finite number. Accepts Fortran's D exponent. */
static int
mmm_tir_parse_number (const char *text, double *value)
{
  char buf[MMM_TIR_MAX_TOKEN];
  snprintf (buf, sizeof buf, "%s", text);
  for (char *c = buf; *c; c++)
    if (*c == 'd' || *c == 'D')
      *c = 'e';
  if (buf[0] == '\0')
    return 0;
  errno = 0;
  char *end = NULL;
  double v = strtod (buf, &end);
  if (end == buf || *end != '\0' || errno == ERANGE || !isfinite (v))
    return 0;
  /* strtod takes "nan", "inf" and hex floats; a .tir file has none of them. */
  for (const char *c = buf; *c; c++)
    if (!(isdigit ((unsigned char)*c) || *c == '.' || *c == 'e' || *c == 'E' || *c == '+'
          || *c == '-'))
      return 0;
  *value = v;
  return 1;
}

static MmmStatus
mmm_tir_parser_section (MmmTirParser *parser, const char *line_start, MmmTirSpan rest)
{
  const char *close = memchr (rest.start, ']', rest.length);
  if (close == NULL)
    return mmm_tir_parser_fail (parser, MMM_ERROR_SYNTAX,
                                mmm_tir_parser_column (parser, line_start, rest.start), NULL,
                                "section header without closing ']'");
  MmmTirSpan name
      = mmm_tir_span_trim ((MmmTirSpan){ rest.start + 1, (size_t)(close - rest.start - 1) });
  if (name.length == 0 || name.length >= MMM_TIR_MAX_TOKEN)
    return mmm_tir_parser_fail (parser, MMM_ERROR_SYNTAX,
                                mmm_tir_parser_column (parser, line_start, rest.start), NULL,
                                "empty or over-long section name");
  mmm_tir_span_copy (name, parser->section, sizeof parser->section);
  /* [SHAPE] holds a radial/width table, not KEY = VALUE lines. */
  parser->skipping_section = strcasecmp (parser->section, "SHAPE") == 0;
  return MMM_OK;
}

static int
mmm_tir_unit_is_si (const char *quantity, const char *unit)
{
  static const struct
  {
    const char *quantity;
    const char *units[4];
  } si[] = {
    { "LENGTH", { "meter", "metre", "m", NULL } },     { "FORCE", { "newton", "n", NULL, NULL } },
    { "ANGLE", { "radians", "radian", "rad", NULL } }, { "MASS", { "kg", "kilogram", NULL, NULL } },
    { "TIME", { "second", "sec", "s", NULL } },
  };
  for (size_t i = 0; i < sizeof si / sizeof si[0]; i++)
    if (strcasecmp (quantity, si[i].quantity) == 0)
      {
        for (int j = 0; j < 4 && si[i].units[j] != NULL; j++)
          if (strcasecmp (unit, si[i].units[j]) == 0)
            return 1;
        return 0;
      }
  return 1; /* other [UNITS] entries (e.g. PRESSURE in some files) are checked below */
}

static MmmStatus
mmm_tir_parser_units (MmmTirParser *parser, const char *key, const char *value, int column)
{
  if (strcasecmp (key, "PRESSURE") == 0)
    {
      if (strcasecmp (value, "pascal") == 0 || strcasecmp (value, "pa") == 0)
        return MMM_OK;
    }
  else if (mmm_tir_unit_is_si (key, value))
    return MMM_OK;
  char detail[2 * MMM_TIR_MAX_TOKEN];
  snprintf (detail, sizeof detail,
            "unit '%s' is not supported: mmm reads .tir files in SI units "
            "(meter, newton, radians, kg, second, pascal); convert the file with your tyre tool",
            value);
  return mmm_tir_parser_fail (parser, MMM_ERROR_UNSUPPORTED, column, key, detail);
}

static MmmStatus
mmm_tir_parser_fittyp (MmmTirParser *parser, const char *key, const char *value, int column)
{
  double v;
  if (!mmm_tir_parse_number (value, &v) || v != floor (v) || fabs (v) > 1e6)
    return mmm_error_set (parser->error, MMM_ERROR_TYPE, parser->name, parser->line, column, key,
                          "'%s' is not an integer model version", value);
  if (parser->fittyp_line)
    return mmm_error_set (parser->error, MMM_ERROR_DUPLICATE, parser->name, parser->line, column,
                          key, "given twice (first on line %d)", parser->fittyp_line);
  int fittyp = (int)v;
  if (fittyp != 61 && fittyp != 62)
    {
      const char *hint = fittyp == 5 || fittyp == 6 || fittyp == 21 || fittyp == 52
                             ? " (an MF5.2 / PAC2002 file)"
                             : "";
      return mmm_error_set (parser->error, MMM_ERROR_UNSUPPORTED, parser->name, parser->line,
                            column, key,
                            "FITTYP %d%s is not supported: mmm needs a Magic Formula 6.1 file "
                            "(FITTYP = 61; 62 is read as 6.1)",
                            fittyp, hint);
    }
  parser->params->fittyp = fittyp;
  parser->fittyp_line = parser->line;
  return MMM_OK;
}

static MmmStatus
mmm_tir_parser_tyreside (MmmTirParser *parser, const char *key, const char *value, int column)
{
  if (parser->tyreside_line)
    return mmm_error_set (parser->error, MMM_ERROR_DUPLICATE, parser->name, parser->line, column,
                          key, "given twice (first on line %d)", parser->tyreside_line);
  /* A SYMMETRIC tyre has no handedness; reading it as LEFT mirrors nothing wrongly. */
  if (strcasecmp (value, "LEFT") == 0 || strcasecmp (value, "SYMMETRIC") == 0)
    parser->params->tyre_side = MMM_TYRE_SIDE_LEFT;
  else if (strcasecmp (value, "RIGHT") == 0)
    parser->params->tyre_side = MMM_TYRE_SIDE_RIGHT;
  else
    return mmm_error_set (parser->error, MMM_ERROR_RANGE, parser->name, parser->line, column, key,
                          "'%s' is not a tyre side (LEFT or RIGHT)", value);
  parser->tyreside_line = parser->line;
  return MMM_OK;
}

/* FITTYP and TYRESIDE are not coefficients. Returns 1 and sets *status when key is one. */
static int
mmm_tir_parser_model_key (MmmTirParser *parser, const char *key, const char *value, int column,
                          MmmStatus *status)
{
  if (strcasecmp (key, "FITTYP") == 0)
    *status = mmm_tir_parser_fittyp (parser, key, value, column);
  else if (strcasecmp (key, "TYRESIDE") == 0)
    *status = mmm_tir_parser_tyreside (parser, key, value, column);
  else
    return 0;
  return 1;
}

/* Splits `VALUE [$comment]` into the value text. Quoted strings keep '$' inside. */
static MmmStatus
mmm_tir_parser_value (MmmTirParser *parser, const char *line_start, MmmTirSpan rest,
                      const char *key, char *value, int *quoted)
{
  rest = mmm_tir_span_trim (rest);
  *quoted = 0;
  if (rest.length > 0 && (rest.start[0] == '\'' || rest.start[0] == '"'))
    {
      char quote = rest.start[0];
      const char *end = memchr (rest.start + 1, quote, rest.length - 1);
      if (end == NULL)
        return mmm_tir_parser_fail (parser, MMM_ERROR_SYNTAX,
                                    mmm_tir_parser_column (parser, line_start, rest.start), key,
                                    "string without closing quote");
      MmmTirSpan inner = { rest.start + 1, (size_t)(end - rest.start - 1) };
      mmm_tir_span_copy (mmm_tir_span_trim (inner), value, MMM_TIR_MAX_TOKEN);
      *quoted = 1;
      return MMM_OK;
    }
  size_t n = 0;
  while (n < rest.length && rest.start[n] != '$' && rest.start[n] != '!')
    n++;
  MmmTirSpan v = mmm_tir_span_trim ((MmmTirSpan){ rest.start, n });
  if (v.length >= MMM_TIR_MAX_TOKEN)
    return mmm_tir_parser_fail (parser, MMM_ERROR_SYNTAX,
                                mmm_tir_parser_column (parser, line_start, v.start), key,
                                "value too long");
  mmm_tir_span_copy (v, value, MMM_TIR_MAX_TOKEN);
  return MMM_OK;
}

static void
mmm_tir_parser_note_unknown (MmmTirParams *params, const char *key)
{
  params->n_unknown_keys++;
  size_t used = strlen (params->unknown_keys);
  size_t room = sizeof params->unknown_keys - used;
  if (room > strlen (key) + 8)
    snprintf (params->unknown_keys + used, room, "%s%s", used ? ", " : "", key);
  else if (room > 5 && strstr (params->unknown_keys, "...") == NULL)
    snprintf (params->unknown_keys + used, room, ", ...");
}

/* Lists every absent required key in one message, so a truncated file is
 * fixed in one go rather than key by key. */
static MmmStatus
mmm_tir_parser_missing_required (MmmTirParser *parser)
{
  char names[MMM_ERROR_MESSAGE_MAX / 2] = "";
  int first = -1, count = 0;
  for (int i = 0; i < MMM_TIR_KEY_COUNT; i++)
    {
      if (parser->key_line[i] || mmm_tir_keys[i].kind != MMM_TIR_REQUIRED)
        continue;
      if (parser->blank_line[i])
        return mmm_error_set (parser->error, MMM_ERROR_MISSING, parser->name, parser->blank_line[i],
                              0, mmm_tir_keys[i].name, "required key has no value");
      if (first < 0)
        first = i;
      size_t used = strlen (names);
      if (count > 0 && used + 2 < sizeof names)
        snprintf (names + used, sizeof names - used, ", ");
      used = strlen (names);
      snprintf (names + used, sizeof names - used, "%s", mmm_tir_keys[i].name);
      count++;
    }
  if (first < 0)
    return MMM_OK;
  if (count == 1)
    return mmm_error_set (parser->error, MMM_ERROR_MISSING, parser->name, 0, 0,
                          mmm_tir_keys[first].name, "required key missing (expected in [%s])",
                          mmm_tir_keys[first].section);
  return mmm_error_set (parser->error, MMM_ERROR_MISSING, parser->name, 0, 0,
                        mmm_tir_keys[first].name, "%d required keys missing: %s", count, names);
}

static MmmStatus
mmm_tir_parser_assignment (MmmTirParser *parser, const char *line_start, MmmTirSpan text)
{
  const char *eq = memchr (text.start, '=', text.length);
  if (eq == NULL)
    return mmm_tir_parser_fail (parser, MMM_ERROR_SYNTAX,
                                mmm_tir_parser_column (parser, line_start, text.start), NULL,
                                "expected 'KEY = VALUE', a [SECTION] or a comment");
  MmmTirSpan key_span = mmm_tir_span_trim ((MmmTirSpan){ text.start, (size_t)(eq - text.start) });
  int key_column = mmm_tir_parser_column (parser, line_start, key_span.start);
  if (key_span.length == 0 || key_span.length >= MMM_TIR_MAX_TOKEN)
    return mmm_tir_parser_fail (parser, MMM_ERROR_SYNTAX, key_column, NULL,
                                "missing or over-long key before '='");
  for (size_t i = 0; i < key_span.length; i++)
    {
      unsigned char c = (unsigned char)key_span.start[i];
      if (!(isalnum (c) || c == '_'))
        return mmm_tir_parser_fail (parser, MMM_ERROR_SYNTAX, key_column + (int)i, NULL,
                                    "invalid character in key");
    }
  char key[MMM_TIR_MAX_TOKEN];
  mmm_tir_span_copy (key_span, key, sizeof key);

  char value[MMM_TIR_MAX_TOKEN];
  int quoted;
  MmmTirSpan rest = { eq + 1, (size_t)(text.start + text.length - eq - 1) };
  MmmStatus status = mmm_tir_parser_value (parser, line_start, rest, key, value, &quoted);
  if (status != MMM_OK)
    return status;
  int value_column = mmm_tir_parser_column (parser, line_start, eq + 1);

  if (strcasecmp (parser->section, "UNITS") == 0)
    return mmm_tir_parser_units (parser, key, value, value_column);
  if (strcasecmp (parser->section, "MDI_HEADER") == 0)
    return MMM_OK;
  MmmStatus model_status;
  if (mmm_tir_parser_model_key (parser, key, value, value_column, &model_status))
    return model_status;

  int index = mmm_tir_find_key (key);
  if (index < 0)
    {
      /* Quoted values are descriptive strings (PROPERTY_FILE_FORMAT, FUNCTION_NAME);
       * an unquoted unknown key is a coefficient mmm does not use. */
      if (!quoted)
        mmm_tir_parser_note_unknown (parser->params, key);
      return MMM_OK;
    }
  if (parser->key_line[index])
    return mmm_error_set (parser->error, MMM_ERROR_DUPLICATE, parser->name, parser->line,
                          key_column, mmm_tir_keys[index].name, "given twice (first on line %d)",
                          parser->key_line[index]);
  if (value[0] == '\0' && !quoted)
    {
      /* TTC-derived files leave values blank: absent, but remembered so that a
       * blank required key is reported at its line. */
      parser->blank_line[index] = parser->line;
      return MMM_OK;
    }
  double v;
  if (quoted || !mmm_tir_parse_number (value, &v))
    return mmm_error_set (parser->error, MMM_ERROR_TYPE, parser->name, parser->line, value_column,
                          mmm_tir_keys[index].name, "'%s' is not a number", value);
  mmm_tir_params_set (parser->params, index, v);
  parser->key_line[index] = parser->line;
  return MMM_OK;
}

static MmmStatus
mmm_tir_parser_line (MmmTirParser *parser, const char *line_start, size_t length)
{
  if (memchr (line_start, '\0', length) != NULL)
    return mmm_tir_parser_fail (parser, MMM_ERROR_SYNTAX,
                                (int)((const char *)memchr (line_start, '\0', length) - line_start)
                                    + 1,
                                NULL, "unexpected NUL byte: not a text file");
  MmmTirSpan text = mmm_tir_span_trim ((MmmTirSpan){ line_start, length });
  if (text.length == 0)
    return MMM_OK;
  if (parser->in_block)
    {
      if (memchr (text.start, '}', text.length) != NULL)
        parser->in_block = 0;
      return MMM_OK;
    }
  char first = text.start[0];
  if (first == '$' || first == '!')
    return MMM_OK;
  if (first == '[')
    return mmm_tir_parser_section (parser, line_start, text);
  if (parser->skipping_section)
    return MMM_OK;
  if (first == '{')
    {
      parser->in_block = memchr (text.start, '}', text.length) == NULL;
      return MMM_OK;
    }
  return mmm_tir_parser_assignment (parser, line_start, text);
}

/* Applies defaults, rejects missing required keys and impossible values. */
static MmmStatus
mmm_tir_parser_finish (MmmTirParser *parser)
{
  MmmTirParams *p = parser->params;
  if (!parser->fittyp_line)
    return mmm_error_set (
        parser->error, MMM_ERROR_MISSING, parser->name, 0, 0, "FITTYP",
        "missing: mmm needs a Magic Formula 6.1 file with FITTYP = 61 in [MODEL]");
  MmmStatus missing = mmm_tir_parser_missing_required (parser);
  if (missing != MMM_OK)
    return missing;
  for (int i = 0; i < MMM_TIR_KEY_COUNT; i++)
    {
      if (parser->key_line[i])
        continue;
      mmm_tir_params_set (p, i, mmm_tir_keys[i].default_value);
      p->defaulted[i] = true;
      p->n_defaulted++;
    }
  /* INFLPRES is the operating pressure; absent means the nominal one. */
  if (!parser->key_line[MMM_TIR_KEY_INFLPRES])
    p->INFLPRES = p->NOMPRES;

  /* A zero or negative peak, stiffness or shape scaling factor leaves a tyre
   * with no grip or no cornering stiffness: a typo, not a setting. */
  static const MmmTirKeyIndex positive[] = {
    MMM_TIR_KEY_UNLOADED_RADIUS,
    MMM_TIR_KEY_FNOMIN,
    MMM_TIR_KEY_NOMPRES,
    MMM_TIR_KEY_LFZO,
    MMM_TIR_KEY_LMUX,
    MMM_TIR_KEY_LMUY,
    MMM_TIR_KEY_LKX,
    MMM_TIR_KEY_LKY,
    MMM_TIR_KEY_LCX,
    MMM_TIR_KEY_LCY,
  };
  for (size_t i = 0; i < sizeof positive / sizeof positive[0]; i++)
    if (!(mmm_tir_params_get (p, positive[i]) > 0))
      return mmm_error_set (parser->error, MMM_ERROR_RANGE, parser->name,
                            parser->key_line[positive[i]], 0, mmm_tir_keys[positive[i]].name,
                            "must be greater than zero (is %g)",
                            mmm_tir_params_get (p, positive[i]));
  static const struct
  {
    MmmTirKeyIndex min, max;
  } ranges[] = {
    { MMM_TIR_KEY_FZMIN, MMM_TIR_KEY_FZMAX },     { MMM_TIR_KEY_KPUMIN, MMM_TIR_KEY_KPUMAX },
    { MMM_TIR_KEY_ALPMIN, MMM_TIR_KEY_ALPMAX },   { MMM_TIR_KEY_CAMMIN, MMM_TIR_KEY_CAMMAX },
    { MMM_TIR_KEY_PRESMIN, MMM_TIR_KEY_PRESMAX },
  };
  for (size_t i = 0; i < sizeof ranges / sizeof ranges[0]; i++)
    if (mmm_tir_params_get (p, ranges[i].min) > mmm_tir_params_get (p, ranges[i].max))
      return mmm_error_set (parser->error, MMM_ERROR_RANGE, parser->name,
                            parser->key_line[ranges[i].max], 0, mmm_tir_keys[ranges[i].max].name,
                            "is below %s (%g < %g)", mmm_tir_keys[ranges[i].min].name,
                            mmm_tir_params_get (p, ranges[i].max),
                            mmm_tir_params_get (p, ranges[i].min));
  return MMM_OK;
}

/* .tir numbers always use '.', whatever LC_NUMERIC the program (the GUI) runs
 * with, so parsing switches this thread to the C locale and back. */
static MmmStatus mmm_tir_parse_in_c_locale (const char *text, unsigned long length,
                                            const char *name, MmmTirParams *params,
                                            MmmError *error);

MmmStatus
mmm_tir_parse (const char *text, unsigned long length, const char *name, MmmTirParams *params,
               MmmError *error)
{
  locale_t c_locale = newlocale (LC_NUMERIC_MASK, "C", (locale_t)0);
  if (c_locale == (locale_t)0)
    return mmm_error_set (error, MMM_ERROR_NOMEM, name, 0, 0, NULL, "cannot create the C locale");
  locale_t previous = uselocale (c_locale);
  MmmStatus status = mmm_tir_parse_in_c_locale (text, length, name, params, error);
  uselocale (previous);
  freelocale (c_locale);
  return status;
}

static MmmStatus
mmm_tir_parse_in_c_locale (const char *text, unsigned long length, const char *name,
                           MmmTirParams *params, MmmError *error)
{
  MmmTirParser *parser = calloc (1, sizeof *parser);
  if (parser == NULL)
    return mmm_error_set (error, MMM_ERROR_NOMEM, name, 0, 0, NULL, "out of memory");
  memset (params, 0, sizeof *params);
  mmm_error_clear (error);
  parser->name = name != NULL ? name : "";
  parser->params = params;
  parser->error = error;
  snprintf (params->path, sizeof params->path, "%s", parser->name);

  MmmStatus status = MMM_OK;
  unsigned long pos = 0;
  while (pos < length && status == MMM_OK)
    {
      unsigned long end = pos;
      /* LF, CRLF and lone CR (old Mac exports) all end a line. */
      while (end < length && text[end] != '\n' && text[end] != '\r')
        end++;
      parser->line++;
      status = mmm_tir_parser_line (parser, text + pos, end - pos);
      if (end < length && text[end] == '\r' && end + 1 < length && text[end + 1] == '\n')
        end++;
      pos = end + 1;
    }
  if (status == MMM_OK && parser->in_block)
    status = mmm_error_set (error, MMM_ERROR_SYNTAX, parser->name, parser->line, 0, NULL,
                            "file ends inside a '{' block");
  if (status == MMM_OK)
    status = mmm_tir_parser_finish (parser);
  free (parser);
  if (status != MMM_OK)
    memset (params, 0, sizeof *params);
  return status;
}

MmmStatus
mmm_tir_load_file (const char *path, MmmTirParams *params, MmmError *error)
{
  memset (params, 0, sizeof *params);
  char *text;
  unsigned long length;
  MmmStatus status
      = mmm_file_read_all (path, MMM_TIR_MAX_FILE_BYTES, "a .tir file", &text, &length, error);
  if (status == MMM_OK)
    status = mmm_tir_parse (text, length, path, params, error);
  free (text);
  return status;
}
