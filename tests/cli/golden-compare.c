/* golden-compare: compares mmm-cli output with committed expectations, with
 * numeric tolerances rather than byte equality (STYLE.md, golden tests).
 *
 *   golden-compare kpi ACTUAL.json EXPECTED.csv [--update]
 *     Flattens the JSON into dotted keys ("limit.grip_g.value",
 *     "limit_car_state.fl.fz_n.value") and checks each key of EXPECTED.csv
 *     ("key,value[,abs_tol]" lines; # comments) against it: numbers to
 *     |a - e| <= abs_tol + rel_tol |e|, everything else exactly. Keys in the
 *     JSON that the file does not list are ignored, so new outputs do not
 *     break the test; a listed key that disappears does. --update rewrites
 *     EXPECTED.csv from ACTUAL.json: the same keys (every key, if the file is
 *     new), values at full precision, comments and per-key tolerances kept.
 *   golden-compare csv FILE.csv HEADER_FILE ROWS
 *     FILE.csv's first line equals HEADER_FILE's and ROWS data rows follow
 *     (ROWS < 0: any number).
 *
 * Options: --rel R (default 1e-6), --abs A (default 1e-9). Exit 0 when equal,
 * 1 on differences (each printed), 2 on bad usage or unreadable files. */
#include <errno.h>
#include <math.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define GC_KEY_MAX 512
#define GC_VALUE_MAX 512

typedef struct
{
  char key[GC_KEY_MAX];
  char value[GC_VALUE_MAX]; /* the JSON text: a number, true/false/null or a string unquoted */
  bool is_number;
  double number;
} GcEntry;

typedef struct
{
  GcEntry *entries;
  int n, cap;
} GcList;

typedef struct
{
  const char *text;
  size_t pos;
  const char *path; /* for messages */
  bool failed;
} GcParser;

/* Copies src into dst[size], cut short if it does not fit (keys and values
 * of mmm's output are far shorter than the buffers). */
static void
gc_copy (char *dst, size_t size, const char *src)
{
  size_t n = strlen (src);
  if (n >= size)
    n = size - 1;
  memcpy (dst, src, n);
  dst[n] = '\0';
}

static bool
gc_list_add (GcList *list, const char *key, const char *value, bool is_number)
{
  if (list->n == list->cap)
    {
      int cap = list->cap ? 2 * list->cap : 256;
      GcEntry *e = realloc (list->entries, (size_t)cap * sizeof *e);
      if (e == NULL)
        return false;
      list->entries = e;
      list->cap = cap;
    }
  GcEntry *e = &list->entries[list->n++];
  gc_copy (e->key, sizeof e->key, key);
  gc_copy (e->value, sizeof e->value, value);
  e->is_number = is_number;
  e->number = is_number ? strtod (value, NULL) : 0;
  return true;
}

static const GcEntry *
gc_list_find (const GcList *list, const char *key)
{
  for (int i = 0; i < list->n; i++)
    if (strcmp (list->entries[i].key, key) == 0)
      return &list->entries[i];
  return NULL;
}

static char *
gc_read_file (const char *path)
{
  FILE *f = fopen (path, "rb");
  if (f == NULL)
    {
      fprintf (stderr, "golden-compare: %s: %s\n", path, strerror (errno));
      return NULL;
    }
  size_t cap = 1 << 16, n = 0;
  char *buf = malloc (cap);
  while (buf != NULL)
    {
      if (n + 1 >= cap)
        {
          char *nb = realloc (buf, cap *= 2);
          if (nb == NULL)
            {
              free (buf);
              buf = NULL;
              break;
            }
          buf = nb;
        }
      size_t got = fread (buf + n, 1, cap - n - 1, f);
      n += got;
      if (got == 0)
        break;
    }
  fclose (f);
  if (buf != NULL)
    buf[n] = '\0';
  return buf;
}

static void
gc_skip_space (GcParser *p)
{
  while (p->text[p->pos] == ' ' || p->text[p->pos] == '\n' || p->text[p->pos] == '\t'
         || p->text[p->pos] == '\r')
    p->pos++;
}

static void
gc_fail (GcParser *p, const char *what)
{
  if (!p->failed)
    fprintf (stderr, "golden-compare: %s: offset %zu: %s\n", p->path, p->pos, what);
  p->failed = true;
}

/* A JSON string at p->pos into out (escapes other than \" and \\ kept as
 * written: mmm's output has none). */
static void
gc_parse_string (GcParser *p, char *out, size_t size)
{
  size_t n = 0;
  p->pos++; /* opening quote */
  while (p->text[p->pos] != '"')
    {
      char c = p->text[p->pos];
      if (c == '\0')
        {
          gc_fail (p, "unterminated string");
          return;
        }
      if (c == '\\' && p->text[p->pos + 1] != '\0')
        {
          p->pos++;
          c = p->text[p->pos];
        }
      if (n + 1 < size)
        out[n++] = c;
      p->pos++;
    }
  p->pos++;
  out[n] = '\0';
}

static void gc_parse_value (GcParser *p, const char *key, GcList *list);

static void
gc_join (char *out, size_t size, const char *prefix, const char *name)
{
  gc_copy (out, size, prefix);
  size_t n = strlen (out);
  if (n > 0 && n + 1 < size)
    out[n++] = '.';
  gc_copy (out + n, size - n, name);
}

static void
gc_parse_container (GcParser *p, const char *key, GcList *list, char close)
{
  p->pos++;
  gc_skip_space (p);
  int index = 0;
  while (!p->failed && p->text[p->pos] != close)
    {
      char name[GC_KEY_MAX], child[GC_KEY_MAX];
      if (close == '}')
        {
          if (p->text[p->pos] != '"')
            {
              gc_fail (p, "expected a member name");
              return;
            }
          gc_parse_string (p, name, sizeof name);
          gc_skip_space (p);
          if (p->text[p->pos] != ':')
            {
              gc_fail (p, "expected ':'");
              return;
            }
          p->pos++;
        }
      else
        snprintf (name, sizeof name, "%d", index);
      index++;
      gc_join (child, sizeof child, key, name);
      gc_parse_value (p, child, list);
      gc_skip_space (p);
      if (p->text[p->pos] == ',')
        {
          p->pos++;
          gc_skip_space (p);
        }
      else if (p->text[p->pos] != close)
        gc_fail (p, "expected ',' or the end of a container");
    }
  p->pos++;
}

static void
gc_parse_value (GcParser *p, const char *key, GcList *list)
{
  gc_skip_space (p);
  char c = p->text[p->pos];
  char value[GC_VALUE_MAX];
  if (c == '{')
    gc_parse_container (p, key, list, '}');
  else if (c == '[')
    gc_parse_container (p, key, list, ']');
  else if (c == '"')
    {
      gc_parse_string (p, value, sizeof value);
      if (!gc_list_add (list, key, value, false))
        gc_fail (p, "out of memory");
    }
  else
    {
      size_t start = p->pos;
      while (p->text[p->pos] != '\0' && strchr (",}] \n\r\t", p->text[p->pos]) == NULL)
        p->pos++;
      size_t len = p->pos - start;
      if (len == 0 || len >= sizeof value)
        {
          gc_fail (p, "expected a value");
          return;
        }
      memcpy (value, p->text + start, len);
      value[len] = '\0';
      char *end;
      strtod (value, &end);
      bool number = *end == '\0';
      if (!number && strcmp (value, "true") != 0 && strcmp (value, "false") != 0
          && strcmp (value, "null") != 0)
        gc_fail (p, "not a JSON value");
      else if (!gc_list_add (list, key, value, number))
        gc_fail (p, "out of memory");
    }
}

static bool
gc_load_json (const char *path, GcList *list)
{
  char *text = gc_read_file (path);
  if (text == NULL)
    return false;
  GcParser p = { text, 0, path, false };
  gc_parse_value (&p, "", list);
  gc_skip_space (&p);
  if (!p.failed && text[p.pos] != '\0')
    gc_fail (&p, "text after the value");
  free (text);
  return !p.failed;
}

/* One line of the expected file. */
typedef struct
{
  char line[GC_KEY_MAX + GC_VALUE_MAX + 64]; /* as read (comments, blank lines) */
  bool is_entry;
  char key[GC_KEY_MAX];
  char value[GC_VALUE_MAX];
  char tol_text[64]; /* "" when the line has no tolerance column */
} GcExpectedLine;

static bool
gc_is_number (const char *text)
{
  char *end;
  strtod (text, &end);
  return end != text && *end == '\0';
}

static int
gc_load_expected (const char *path, GcExpectedLine **lines_out, int *n_out)
{
  FILE *f = fopen (path, "r");
  *lines_out = NULL;
  *n_out = 0;
  if (f == NULL)
    return errno == ENOENT ? 0 : -1;
  GcExpectedLine *lines = NULL;
  int n = 0, cap = 0;
  char buf[sizeof lines->line];
  while (fgets (buf, sizeof buf, f) != NULL)
    {
      if (n == cap)
        {
          cap = cap ? 2 * cap : 256;
          GcExpectedLine *nl = realloc (lines, (size_t)cap * sizeof *nl);
          if (nl == NULL)
            {
              free (lines);
              fclose (f);
              return -1;
            }
          lines = nl;
        }
      GcExpectedLine *l = &lines[n++];
      memset (l, 0, sizeof *l);
      buf[strcspn (buf, "\r\n")] = '\0';
      gc_copy (l->line, sizeof l->line, buf);
      if (buf[0] == '#' || buf[0] == '\0')
        continue;
      char *c1 = strchr (buf, ',');
      if (c1 == NULL)
        {
          fprintf (stderr, "golden-compare: %s:%d: expected key,value[,abs_tol]\n", path, n);
          free (lines);
          fclose (f);
          return -1;
        }
      *c1 = '\0';
      /* A third column is a tolerance only after a number: text values
       * (the setup's name) may hold commas. */
      char *c2 = strrchr (c1 + 1, ',');
      if (c2 != NULL && gc_is_number (c2 + 1))
        {
          *c2 = '\0';
          if (gc_is_number (c1 + 1))
            gc_copy (l->tol_text, sizeof l->tol_text, c2 + 1);
          else
            *c2 = ',';
        }
      l->is_entry = true;
      gc_copy (l->key, sizeof l->key, buf);
      gc_copy (l->value, sizeof l->value, c1 + 1);
    }
  fclose (f);
  *lines_out = lines;
  *n_out = n;
  return 0;
}

/* The full-precision text of an actual entry for the expected file. */
static void
gc_format_value (const GcEntry *e, char *out, size_t size)
{
  if (e->is_number)
    snprintf (out, size, "%.17g", e->number);
  else
    gc_copy (out, size, e->value);
}

static int
gc_update (const char *expected_path, const GcList *actual, GcExpectedLine *lines, int n)
{
  char tmp_path[4096];
  snprintf (tmp_path, sizeof tmp_path, "%s.tmp", expected_path);
  FILE *f = fopen (tmp_path, "w");
  if (f == NULL)
    {
      fprintf (stderr, "golden-compare: %s: %s\n", tmp_path, strerror (errno));
      return 2;
    }
  char value[GC_VALUE_MAX];
  if (n == 0)
    {
      fprintf (f, "# key,value[,abs_tol]: expected KPIs, see tests/cli/meson.build\n");
      for (int i = 0; i < actual->n; i++)
        {
          gc_format_value (&actual->entries[i], value, sizeof value);
          fprintf (f, "%s,%s\n", actual->entries[i].key, value);
        }
    }
  for (int i = 0; i < n; i++)
    {
      const GcExpectedLine *l = &lines[i];
      const GcEntry *e = l->is_entry ? gc_list_find (actual, l->key) : NULL;
      if (!l->is_entry)
        fprintf (f, "%s\n", l->line);
      else if (e == NULL)
        fprintf (stderr, "golden-compare: dropping %s (no longer in the output)\n", l->key);
      else
        {
          gc_format_value (e, value, sizeof value);
          fprintf (f, "%s,%s%s%s\n", l->key, value, l->tol_text[0] ? "," : "", l->tol_text);
        }
    }
  if (fclose (f) != 0 || rename (tmp_path, expected_path) != 0)
    {
      fprintf (stderr, "golden-compare: %s: %s\n", expected_path, strerror (errno));
      return 2;
    }
  printf ("updated %s\n", expected_path);
  return 0;
}

static int
gc_compare_kpi (const char *actual_path, const char *expected_path, bool update, double rel_tol,
                double abs_tol)
{
  GcList actual = { 0 };
  if (!gc_load_json (actual_path, &actual))
    {
      free (actual.entries);
      return 2;
    }
  GcExpectedLine *lines = NULL;
  int n = 0;
  if (gc_load_expected (expected_path, &lines, &n) != 0)
    {
      fprintf (stderr, "golden-compare: cannot read %s\n", expected_path);
      free (actual.entries);
      return 2;
    }
  int status;
  if (update)
    status = gc_update (expected_path, &actual, lines, n);
  else if (n == 0)
    {
      fprintf (stderr, "golden-compare: %s is missing or empty (run with --update)\n",
               expected_path);
      status = 2;
    }
  else
    {
      int checked = 0, differ = 0;
      for (int i = 0; i < n; i++)
        {
          const GcExpectedLine *l = &lines[i];
          if (!l->is_entry)
            continue;
          checked++;
          const GcEntry *e = gc_list_find (&actual, l->key);
          if (e == NULL)
            {
              printf ("%s: missing from %s\n", l->key, actual_path);
              differ++;
              continue;
            }
          char *end;
          double want = strtod (l->value, &end);
          bool want_number = *end == '\0' && l->value[0] != '\0';
          if (want_number && e->is_number)
            {
              double tol = abs_tol + rel_tol * fabs (want);
              if (l->tol_text[0] != '\0')
                tol = strtod (l->tol_text, NULL) + rel_tol * fabs (want);
              if (!(fabs (e->number - want) <= tol))
                {
                  printf ("%s: %.17g, expected %.17g (difference %.3g, tolerance %.3g)\n", l->key,
                          e->number, want, e->number - want, tol);
                  differ++;
                }
            }
          else if (want_number != e->is_number || strcmp (e->value, l->value) != 0)
            {
              printf ("%s: '%s', expected '%s'\n", l->key, e->value, l->value);
              differ++;
            }
        }
      printf ("%d keys compared, %d differ\n", checked, differ);
      status = differ == 0 ? 0 : 1;
    }
  free (lines);
  free (actual.entries);
  return status;
}

static int
gc_compare_csv (const char *csv_path, const char *header_path, long rows)
{
  char *csv = gc_read_file (csv_path);
  char *header = gc_read_file (header_path);
  int status = 2;
  if (csv != NULL && header != NULL)
    {
      header[strcspn (header, "\r\n")] = '\0';
      size_t first = strcspn (csv, "\r\n");
      status = 0;
      if (strlen (header) != first || strncmp (csv, header, first) != 0)
        {
          printf ("%s: header differs\n  got      %.*s\n  expected %s\n", csv_path, (int)first, csv,
                  header);
          status = 1;
        }
      long lines = 0;
      for (const char *c = csv; *c != '\0'; c++)
        if (*c == '\n')
          lines++;
      if (csv[0] != '\0' && csv[strlen (csv) - 1] != '\n')
        lines++;
      if (rows >= 0 && lines - 1 != rows)
        {
          printf ("%s: %ld data rows, expected %ld\n", csv_path, lines - 1, rows);
          status = 1;
        }
      if (status == 0)
        printf ("%s: header and %ld rows as expected\n", csv_path, lines - 1);
    }
  free (csv);
  free (header);
  return status;
}

static int
gc_usage (void)
{
  fprintf (stderr, "usage: golden-compare kpi ACTUAL.json EXPECTED.csv [--update] [--rel R] "
                   "[--abs A]\n"
                   "       golden-compare csv FILE.csv HEADER_FILE ROWS\n");
  return 2;
}

int
main (int argc, char **argv)
{
  double rel_tol = 1e-6, abs_tol = 1e-9;
  bool update = false;
  const char *args[4];
  int n_args = 0;
  for (int i = 1; i < argc; i++)
    {
      if (strcmp (argv[i], "--update") == 0)
        update = true;
      else if (strcmp (argv[i], "--rel") == 0 && i + 1 < argc)
        rel_tol = strtod (argv[++i], NULL);
      else if (strcmp (argv[i], "--abs") == 0 && i + 1 < argc)
        abs_tol = strtod (argv[++i], NULL);
      else if (n_args < 4)
        args[n_args++] = argv[i];
      else
        return gc_usage ();
    }
  if (n_args == 3 && strcmp (args[0], "kpi") == 0)
    return gc_compare_kpi (args[1], args[2], update, rel_tol, abs_tol);
  if (n_args == 4 && strcmp (args[0], "csv") == 0)
    return gc_compare_csv (args[1], args[2], strtol (args[3], NULL, 10));
  return gc_usage ();
}
