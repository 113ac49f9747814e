/* Reading the YAML of a setup file with libyaml's event parser.
 *
 * The schema (mmm-setup-yaml.c) is walked along with the events, so every key
 * is checked where it appears: unknown keys (with the closest valid one),
 * duplicates, wrong types and YAML syntax errors carry libyaml's mark. The
 * mark of every value is kept so that the checks that come after (required
 * keys, tyre files, ranges: mmm-setup-load.c) still name the line. */
#include "mmm-setup-schema.h"
#include "mmm-setup-yaml.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

typedef struct
{
  yaml_parser_t parser;
  const unsigned char *text;
  size_t length;
  const char *name; /* file name for messages, may be NULL */
  MmmSetup *setup;
  MmmSetupMarks *marks;
  MmmSetupSection section; /* mapping being read, for syntax errors */
  MmmError *error;
} MmmSetupReader;

static MmmStatus mmm_setup_reader_fail (MmmSetupReader *r, MmmStatus status,
                                        const yaml_mark_t *mark, const char *field,
                                        const char *format, ...)
    __attribute__ ((format (printf, 5, 6)));

static MmmStatus
mmm_setup_reader_fail (MmmSetupReader *r, MmmStatus status, const yaml_mark_t *mark,
                       const char *field, const char *format, ...)
{
  char message[MMM_ERROR_MESSAGE_MAX];
  va_list args;
  va_start (args, format);
  vsnprintf (message, sizeof message, format, args);
  va_end (args);
  int line = mark != NULL ? (int)mark->line + 1 : 0;
  int column = mark != NULL ? (int)mark->column + 1 : 0;
  return mmm_error_set (r->error, status, r->name, line, column, field, "%s", message);
}

static char *
mmm_setup_reader_section_path (MmmSetupSection section, char *buf, size_t size)
{
  MmmSetupKey key = mmm_setup_section_key (section);
  if (key == MMM_SETUP_KEY_COUNT)
    {
      buf[0] = '\0';
      return buf;
    }
  return mmm_setup_key_path (key, buf, size);
}

/* libyaml's own problem and mark, e.g. "could not find expected ':' (while
   scanning a simple key at line 3, column 1)". */
static MmmStatus
mmm_setup_reader_syntax_error (MmmSetupReader *r)
{
  yaml_parser_t *p = &r->parser;
  char field[MMM_ERROR_FIELD_MAX];
  mmm_setup_reader_section_path (r->section, field, sizeof field);
  const char *problem = p->problem != NULL ? p->problem : "invalid YAML";
  switch (p->error)
    {
    case YAML_MEMORY_ERROR:
      return mmm_error_set (r->error, MMM_ERROR_NOMEM, r->name, 0, 0, NULL, "out of memory");
    case YAML_READER_ERROR:
      {
        /* The reader reports a byte offset (bad UTF-8): turn it into a mark. */
        yaml_mark_t mark = { 0, 0, 0 };
        for (size_t i = 0; i < p->problem_offset && i < r->length; i++)
          if (r->text[i] == '\n')
            {
              mark.line++;
              mark.column = 0;
            }
          else
            mark.column++;
        return mmm_setup_reader_fail (r, MMM_ERROR_SYNTAX, &mark, field, "%s (byte %zu)", problem,
                                      p->problem_offset);
      }
    default:
      /* A key without its ':' is found only on the next line; the key's own
         line is the one to fix. */
      if (p->context != NULL && strcmp (p->context, "while scanning a simple key") == 0)
        return mmm_setup_reader_fail (r, MMM_ERROR_SYNTAX, &p->context_mark, field,
                                      "%s after this key (%s, stopped at line %zu, column %zu)",
                                      problem, p->context, p->problem_mark.line + 1,
                                      p->problem_mark.column + 1);
      if (p->context != NULL)
        return mmm_setup_reader_fail (r, MMM_ERROR_SYNTAX, &p->problem_mark, field,
                                      "%s (%s at line %zu, column %zu)", problem, p->context,
                                      p->context_mark.line + 1, p->context_mark.column + 1);
      return mmm_setup_reader_fail (r, MMM_ERROR_SYNTAX, &p->problem_mark, field, "%s", problem);
    }
}

static MmmStatus
mmm_setup_reader_next (MmmSetupReader *r, yaml_event_t *event)
{
  if (!yaml_parser_parse (&r->parser, event))
    return mmm_setup_reader_syntax_error (r);
  if (event->type == YAML_ALIAS_EVENT)
    {
      char field[MMM_ERROR_FIELD_MAX];
      MmmStatus status = mmm_setup_reader_fail (
          r, MMM_ERROR_UNSUPPORTED, &event->start_mark,
          mmm_setup_reader_section_path (r->section, field, sizeof field),
          "aliases (*%s) are not supported in setup files: write the value out",
          (const char *)event->data.alias.anchor);
      yaml_event_delete (event);
      return status;
    }
  return MMM_OK;
}

static const char *
mmm_setup_reader_event_name (const yaml_event_t *event)
{
  switch (event->type)
    {
    case YAML_MAPPING_START_EVENT: return "a mapping";
    case YAML_SEQUENCE_START_EVENT: return "a list";
    case YAML_SCALAR_EVENT: return "a single value";
    default: return "something else";
    }
}

typedef struct
{
  const char *text; /* NUL-terminated (libyaml adds the NUL) */
  size_t length;
  bool plain; /* unquoted and untagged: may be a number, bool or null */
  bool null;
} MmmSetupScalar;

static MmmSetupScalar
mmm_setup_scalar_of (const yaml_event_t *event)
{
  MmmSetupScalar s;
  s.text = (const char *)event->data.scalar.value;
  s.length = event->data.scalar.length;
  const char *tag = (const char *)event->data.scalar.tag;
  s.plain = event->data.scalar.style == YAML_PLAIN_SCALAR_STYLE
            && (tag == NULL || strcmp (tag, YAML_STR_TAG) != 0);
  s.null = s.plain
           && (s.length == 0 || strcmp (s.text, "~") == 0 || strcmp (s.text, "null") == 0
               || strcmp (s.text, "Null") == 0 || strcmp (s.text, "NULL") == 0);
  return s;
}

static bool
mmm_setup_parse_bool (const char *text, bool *value)
{
  static const char *const yes[] = { "true", "True", "TRUE" };
  static const char *const no[] = { "false", "False", "FALSE" };
  for (size_t i = 0; i < 3; i++)
    {
      if (strcmp (text, yes[i]) == 0)
        return *value = true, true;
      if (strcmp (text, no[i]) == 0)
        return *value = false, true;
    }
  return false;
}

static const char *
mmm_setup_enum_suggest (const MmmSetupEnumName *names, char *buf, size_t size)
{
  size_t used = 0;
  buf[0] = '\0';
  for (const MmmSetupEnumName *n = names; n->name != NULL && used < size; n++)
    {
      /* Aliases repeat a value given before: list canonical names only. */
      bool alias = false;
      for (const MmmSetupEnumName *m = names; m != n; m++)
        alias = alias || m->value == n->value;
      if (!alias)
        used += snprintf (buf + used, size - used, "%s%s", used ? ", " : "", n->name);
    }
  return buf;
}

/* Stores one scalar into the key's field, in SI. */
static MmmStatus
mmm_setup_reader_scalar (MmmSetupReader *r, MmmSetupKey key, const yaml_event_t *event)
{
  const MmmSetupKeyInfo *info = mmm_setup_key_info (key);
  const yaml_mark_t *mark = &event->start_mark;
  MmmSetupScalar s = mmm_setup_scalar_of (event);
  char path[MMM_ERROR_FIELD_MAX];
  mmm_setup_key_path (key, path, sizeof path);
  char *field = (char *)r->setup + info->offset;

  if (memchr (s.text, '\0', s.length) != NULL)
    return mmm_setup_reader_fail (r, MMM_ERROR_TYPE, mark, path, "contains a NUL character");
  if (s.null && info->kind != MMM_SETUP_KIND_STRING && info->kind != MMM_SETUP_KIND_TEXT)
    return mmm_setup_reader_fail (r, MMM_ERROR_MISSING, mark, path,
                                  "has no value (write one, or leave the key out for the "
                                  "default)");
  switch (info->kind)
    {
    case MMM_SETUP_KIND_VERSION:
      {
        long version = 0;
        if (!s.plain || !mmm_setup_parse_integer (s.text, &version))
          return mmm_setup_reader_fail (r, MMM_ERROR_TYPE, mark, path,
                                        "expected the format version %d, found '%s'",
                                        MMM_SETUP_FORMAT_VERSION, s.text);
        if (version != MMM_SETUP_FORMAT_VERSION)
          return mmm_setup_reader_fail (r, MMM_ERROR_UNSUPPORTED, mark, path,
                                        "format version %ld: this mmm reads version %d", version,
                                        MMM_SETUP_FORMAT_VERSION);
        return MMM_OK;
      }
    case MMM_SETUP_KIND_NUMBER:
      {
        double x;
        if (key == MMM_SETUP_KEY_RELAXATION && s.plain && strcmp (s.text, "auto") == 0)
          {
            r->setup->simulation.relaxation_auto = true; /* mmm-auto-range.h */
            return MMM_OK;
          }
        if (!s.plain)
          return mmm_setup_reader_fail (r, MMM_ERROR_TYPE, mark, path,
                                        "expected a number, found the quoted text '%s'", s.text);
        if (!mmm_setup_parse_number (s.text, &x))
          return mmm_setup_reader_fail (r, MMM_ERROR_TYPE, mark, path,
                                        "expected a number%s, found '%s'",
                                        mmm_setup_unit_name (info->unit), s.text);
        if (!isfinite (x))
          return mmm_setup_reader_fail (r, MMM_ERROR_RANGE, mark, path, "'%s' is too large",
                                        s.text);
        *(double *)field = mmm_setup_unit_to_si (info->unit, x);
        return MMM_OK;
      }
    case MMM_SETUP_KIND_INTEGER:
      {
        long n = 0;
        if (!s.plain || !mmm_setup_parse_integer (s.text, &n))
          return mmm_setup_reader_fail (r, MMM_ERROR_TYPE, mark, path,
                                        "expected a whole number, found '%s'", s.text);
        if (n < -2147483647L || n > 2147483647L)
          return mmm_setup_reader_fail (r, MMM_ERROR_RANGE, mark, path, "%ld is too large", n);
        *(int *)field = (int)n;
        return MMM_OK;
      }
    case MMM_SETUP_KIND_BOOL:
      if (!s.plain || !mmm_setup_parse_bool (s.text, (bool *)field))
        return mmm_setup_reader_fail (r, MMM_ERROR_TYPE, mark, path,
                                      "expected true or false, found '%s'", s.text);
      return MMM_OK;
    case MMM_SETUP_KIND_STRING:
      if (s.null)
        {
          field[0] = '\0';
          return MMM_OK;
        }
      if (s.length >= info->size)
        return mmm_setup_reader_fail (r, MMM_ERROR_RANGE, mark, path, "is longer than %zu bytes",
                                      info->size - 1);
      if (memchr (s.text, '\n', s.length) != NULL)
        return mmm_setup_reader_fail (r, MMM_ERROR_TYPE, mark, path, "must be a single line");
      memcpy (field, s.text, s.length + 1);
      return MMM_OK;
    case MMM_SETUP_KIND_TEXT:
      {
        char **notes = (char **)field;
        free (*notes);
        *notes = NULL;
        if (s.null)
          return MMM_OK;
        *notes = malloc (s.length + 1);
        if (*notes == NULL)
          return mmm_error_set (r->error, MMM_ERROR_NOMEM, r->name, 0, 0, NULL, "out of memory");
        memcpy (*notes, s.text, s.length + 1);
        return MMM_OK;
      }
    case MMM_SETUP_KIND_ENUM:
      for (const MmmSetupEnumName *n = info->names; n->name != NULL; n++)
        if (strcmp (n->name, s.text) == 0)
          {
            *(int *)field = n->value;
            return MMM_OK;
          }
      {
        char valid[256];
        return mmm_setup_reader_fail (r, MMM_ERROR_RANGE, mark, path,
                                      "unknown value '%s': expected one of %s", s.text,
                                      mmm_setup_enum_suggest (info->names, valid, sizeof valid));
      }
    case MMM_SETUP_KIND_MAP: break;
    }
  return MMM_OK;
}

static MmmStatus mmm_setup_reader_mapping (MmmSetupReader *r, MmmSetupSection section);

static MmmStatus
mmm_setup_reader_value (MmmSetupReader *r, MmmSetupKey key)
{
  const MmmSetupKeyInfo *info = mmm_setup_key_info (key);
  yaml_event_t event;
  MmmStatus status = mmm_setup_reader_next (r, &event);
  if (status != MMM_OK)
    return status;
  char path[MMM_ERROR_FIELD_MAX];
  mmm_setup_key_path (key, path, sizeof path);

  if (info->kind == MMM_SETUP_KIND_MAP)
    {
      if (event.type == YAML_MAPPING_START_EVENT)
        status = mmm_setup_reader_mapping (r, info->opens);
      else if (event.type == YAML_SCALAR_EVENT && mmm_setup_scalar_of (&event).null)
        status = MMM_OK; /* "drive:" with nothing under it: an empty section */
      else if (event.type == YAML_SCALAR_EVENT
               && (key == MMM_SETUP_KEY_DELTA || key == MMM_SETUP_KEY_BETA)
               && mmm_setup_scalar_of (&event).plain
               && strcmp ((const char *)event.data.scalar.value, "auto") == 0)
        {
          /* Chosen by a pre-scan before the run (mmm-auto-range.h). */
          if (key == MMM_SETUP_KEY_DELTA)
            r->setup->simulation.delta_auto = true;
          else
            r->setup->simulation.beta_auto = true;
        }
      else if (event.type == YAML_SCALAR_EVENT)
        status = mmm_setup_reader_fail (r, MMM_ERROR_TYPE, &event.start_mark, path,
                                        "expected a mapping of keys under '%s', found the value "
                                        "'%s'",
                                        info->name, (const char *)event.data.scalar.value);
      else
        status = mmm_setup_reader_fail (r, MMM_ERROR_TYPE, &event.start_mark, path,
                                        "expected a mapping of keys under '%s', found %s",
                                        info->name, mmm_setup_reader_event_name (&event));
    }
  else
    {
      r->marks->line[key] = (int)event.start_mark.line + 1;
      r->marks->column[key] = (int)event.start_mark.column + 1;
      if (event.type == YAML_SCALAR_EVENT)
        status = mmm_setup_reader_scalar (r, key, &event);
      else
        status = mmm_setup_reader_fail (r, MMM_ERROR_TYPE, &event.start_mark, path,
                                        "expected %s, found %s",
                                        info->kind == MMM_SETUP_KIND_NUMBER   ? "a number"
                                        : info->kind == MMM_SETUP_KIND_TEXT   ? "text"
                                        : info->kind == MMM_SETUP_KIND_STRING ? "text"
                                        : info->kind == MMM_SETUP_KIND_BOOL   ? "true or false"
                                        : info->kind == MMM_SETUP_KIND_ENUM   ? "a name"
                                                                              : "a single value",
                                        mmm_setup_reader_event_name (&event));
    }
  yaml_event_delete (&event);
  return status;
}

static MmmStatus
mmm_setup_reader_unknown_key (MmmSetupReader *r, MmmSetupSection section, const char *name,
                              const yaml_mark_t *mark)
{
  char section_path[MMM_ERROR_FIELD_MAX], field[MMM_ERROR_FIELD_MAX];
  mmm_setup_reader_section_path (section, section_path, sizeof section_path);
  /* The section path is at most ~40 characters; a long unknown name is cut. */
  snprintf (field, sizeof field, "%.60s%s%.60s", section_path, section_path[0] ? "." : "", name);
  const char *where = section_path[0] ? section_path : "the top level";

  MmmSetupKey elsewhere;
  const char *suggestion = mmm_setup_key_suggest (section, name, &elsewhere);
  if (suggestion != NULL)
    return mmm_setup_reader_fail (r, MMM_ERROR_UNKNOWN_KEY, mark, field,
                                  "unknown key '%s' in %s: did you mean '%s'?", name, where,
                                  suggestion);
  if (elsewhere != MMM_SETUP_KEY_COUNT)
    {
      char home[MMM_ERROR_FIELD_MAX];
      mmm_setup_reader_section_path (mmm_setup_key_info (elsewhere)->parent, home, sizeof home);
      return mmm_setup_reader_fail (r, MMM_ERROR_UNKNOWN_KEY, mark, field,
                                    "unknown key '%s' in %s: it belongs in %s", name, where,
                                    home[0] ? home : "the top level");
    }
  char valid[320];
  size_t used = 0;
  valid[0] = '\0';
  for (int k = 0; k < MMM_SETUP_KEY_COUNT && used < sizeof valid; k++)
    if (mmm_setup_key_info ((MmmSetupKey)k)->parent == section)
      used += snprintf (valid + used, sizeof valid - used, "%s%s", used ? ", " : "",
                        mmm_setup_key_info ((MmmSetupKey)k)->name);
  return mmm_setup_reader_fail (r, MMM_ERROR_UNKNOWN_KEY, mark, field,
                                "unknown key '%s' in %s (valid keys: %s)", name, where, valid);
}

/* Reads the pairs of a mapping whose MAPPING-START was just consumed. */
static MmmStatus
mmm_setup_reader_mapping (MmmSetupReader *r, MmmSetupSection section)
{
  MmmSetupSection outer = r->section;
  r->section = section;
  MmmStatus status = MMM_OK;
  for (;;)
    {
      yaml_event_t event;
      status = mmm_setup_reader_next (r, &event);
      if (status != MMM_OK)
        break;
      if (event.type == YAML_MAPPING_END_EVENT)
        {
          yaml_event_delete (&event);
          break;
        }
      char section_path[MMM_ERROR_FIELD_MAX];
      mmm_setup_reader_section_path (section, section_path, sizeof section_path);
      if (event.type != YAML_SCALAR_EVENT)
        {
          status = mmm_setup_reader_fail (r, MMM_ERROR_TYPE, &event.start_mark, section_path,
                                          "expected a key name, found %s",
                                          mmm_setup_reader_event_name (&event));
          yaml_event_delete (&event);
          break;
        }
      const char *name = (const char *)event.data.scalar.value;
      MmmSetupKey key = mmm_setup_key_find (section, name);
      if (key == MMM_SETUP_KEY_COUNT)
        status = mmm_setup_reader_unknown_key (r, section, name, &event.start_mark);
      else if (r->marks->line[key] != 0)
        {
          char path[MMM_ERROR_FIELD_MAX];
          status = mmm_setup_reader_fail (r, MMM_ERROR_DUPLICATE, &event.start_mark,
                                          mmm_setup_key_path (key, path, sizeof path),
                                          "duplicate key '%s' (first given at line %d)", name,
                                          r->marks->line[key]);
        }
      else
        {
          /* A section's mark is its key's; a value's is set where it is read. */
          r->marks->line[key] = (int)event.start_mark.line + 1;
          r->marks->column[key] = (int)event.start_mark.column + 1;
        }
      yaml_event_delete (&event);
      if (status == MMM_OK)
        status = mmm_setup_reader_value (r, key);
      if (status != MMM_OK)
        break;
    }
  r->section = outer;
  return status;
}

static MmmStatus
mmm_setup_reader_expect (MmmSetupReader *r, yaml_event_type_t type, const char *what)
{
  yaml_event_t event;
  MmmStatus status = mmm_setup_reader_next (r, &event);
  if (status != MMM_OK)
    return status;
  if (event.type != type)
    status = mmm_setup_reader_fail (r, MMM_ERROR_SYNTAX, &event.start_mark, NULL, "%s", what);
  yaml_event_delete (&event);
  return status;
}

static MmmStatus
mmm_setup_reader_document (MmmSetupReader *r)
{
  MmmStatus status = mmm_setup_reader_expect (r, YAML_STREAM_START_EVENT, "not a YAML stream");
  if (status != MMM_OK)
    return status;
  yaml_event_t event;
  status = mmm_setup_reader_next (r, &event);
  if (status != MMM_OK)
    return status;
  bool empty = event.type == YAML_STREAM_END_EVENT;
  yaml_event_delete (&event);
  if (empty)
    return mmm_error_set (r->error, MMM_ERROR_MISSING, r->name, 1, 1, "mmm_setup",
                          "the file is empty: a setup starts with 'mmm_setup: %d'",
                          MMM_SETUP_FORMAT_VERSION);

  status = mmm_setup_reader_next (r, &event);
  if (status != MMM_OK)
    return status;
  if (event.type != YAML_MAPPING_START_EVENT)
    status = mmm_setup_reader_fail (r, MMM_ERROR_TYPE, &event.start_mark, NULL,
                                    "a setup is a mapping of keys starting with 'mmm_setup: %d', "
                                    "found %s",
                                    MMM_SETUP_FORMAT_VERSION, mmm_setup_reader_event_name (&event));
  yaml_event_delete (&event);
  if (status == MMM_OK)
    status = mmm_setup_reader_mapping (r, MMM_SETUP_SECTION_ROOT);
  if (status == MMM_OK)
    status = mmm_setup_reader_expect (r, YAML_DOCUMENT_END_EVENT, "unexpected content");
  if (status == MMM_OK)
    status = mmm_setup_reader_expect (r, YAML_STREAM_END_EVENT,
                                      "a setup file holds one YAML document, this one has more");
  return status;
}

MmmStatus
mmm_setup_read_yaml (const char *text, size_t length, const char *name, MmmSetup *setup,
                     MmmSetupMarks *marks, MmmError *error)
{
  MmmSetupReader *r = calloc (1, sizeof *r);
  if (r == NULL || !yaml_parser_initialize (&r->parser))
    {
      free (r);
      return mmm_error_set (error, MMM_ERROR_NOMEM, name, 0, 0, NULL, "out of memory");
    }
  r->text = (const unsigned char *)(text != NULL ? text : "");
  r->length = text != NULL ? length : 0;
  r->name = name;
  r->setup = setup;
  r->marks = marks;
  r->section = MMM_SETUP_SECTION_ROOT;
  r->error = error;
  yaml_parser_set_input_string (&r->parser, r->text, r->length);
  MmmStatus status = mmm_setup_reader_document (r);
  yaml_parser_delete (&r->parser);
  free (r);
  return status;
}
