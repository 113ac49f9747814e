#include "cli-csv.h"

#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "mmm-file.h"

static MmmStatus
mmm_cli_csv_slurp (const char *path, char **text, size_t *length, MmmError *error)
{
  unsigned long n = 0;
  MmmStatus status = strcmp (path, "-") == 0
                         ? mmm_file_read_stream (stdin, path, 0, NULL, text, &n, error)
                         : mmm_file_read_all (path, 0, NULL, text, &n, error);
  *length = n;
  return status;
}

/* A growable array of cell pointers. */
typedef struct
{
  char **items;
  size_t n, capacity;
} MmmCliCsvCells;

static int
mmm_cli_csv_cells_push (MmmCliCsvCells *cells, char *cell)
{
  if (cells->n == cells->capacity)
    {
      size_t capacity = cells->capacity ? 2 * cells->capacity : 1024;
      char **grown = realloc (cells->items, capacity * sizeof *grown);
      if (grown == NULL)
        return 0;
      cells->items = grown;
      cells->capacity = capacity;
    }
  cells->items[cells->n++] = cell;
  return 1;
}

/* Splits the line [start, end) in place into cells appended to *cells.
 * Returns the number of cells, or -1 for an unterminated quote, -2 for no memory. */
static int
mmm_cli_csv_split_line (char *start, char *end, MmmCliCsvCells *cells)
{
  int count = 0;
  char *p = start;
  for (;;)
    {
      char *cell = p, *write = p;
      if (p < end && *p == '"')
        {
          p++;
          for (;;)
            {
              if (p >= end)
                return -1;
              if (*p == '"')
                {
                  if (p + 1 < end && p[1] == '"')
                    {
                      *write++ = '"';
                      p += 2;
                      continue;
                    }
                  p++;
                  break;
                }
              *write++ = *p++;
            }
          /* text after the closing quote, up to the comma, is kept as is */
          while (p < end && *p != ',')
            *write++ = *p++;
        }
      else
        {
          while (p < end && *p != ',')
            p++;
          write = p;
        }
      int more = p < end; /* stopped at a comma */
      *write = '\0';
      if (!mmm_cli_csv_cells_push (cells, cell))
        return -2;
      count++;
      if (!more)
        return count;
      p++;
    }
}

static int
mmm_cli_csv_blank (const char *start, const char *end)
{
  for (const char *p = start; p < end; p++)
    if (!isspace ((unsigned char)*p))
      return 0;
  return 1;
}

MmmStatus
mmm_cli_csv_read (const char *path, MmmCliCsv *csv, MmmError *error)
{
  memset (csv, 0, sizeof *csv);
  csv->name = path;
  char *text = NULL;
  size_t length = 0;
  MmmStatus status = mmm_cli_csv_slurp (path, &text, &length, error);
  if (status != MMM_OK)
    return status;

  MmmCliCsvCells cells = { 0 };
  int *row_line = NULL;
  size_t row_capacity = 0;
  int n_columns = -1, n_rows = 0, line = 0, header_line = 0;
  char *p = text;
  /* A UTF-8 byte-order mark, as some spreadsheets write, is not part of a name */
  if (length >= 3 && memcmp (p, "\xEF\xBB\xBF", 3) == 0)
    p += 3;
  char *text_end = text + length;
  while (p < text_end && status == MMM_OK)
    {
      char *eol = memchr (p, '\n', (size_t)(text_end - p));
      char *next = eol != NULL ? eol + 1 : text_end;
      char *end = eol != NULL ? eol : text_end;
      if (end > p && end[-1] == '\r')
        end--;
      line++;
      if (!mmm_cli_csv_blank (p, end))
        {
          int n = mmm_cli_csv_split_line (p, end, &cells);
          if (n == -2)
            status = mmm_error_set (error, MMM_ERROR_NOMEM, path, line, 0, NULL, "out of memory");
          else if (n == -1)
            status = mmm_error_set (error, MMM_ERROR_SYNTAX, path, line, 0, NULL,
                                    "a quoted cell is not closed on its line");
          else if (n_columns < 0)
            {
              n_columns = n;
              header_line = line;
            }
          else if (n != n_columns)
            status = mmm_error_set (error, MMM_ERROR_SYNTAX, path, line, 0, NULL,
                                    "%d cells, but the header (line %d) has %d", n, header_line,
                                    n_columns);
          else
            {
              if ((size_t)n_rows == row_capacity)
                {
                  row_capacity = row_capacity ? 2 * row_capacity : 256;
                  int *grown = realloc (row_line, row_capacity * sizeof *grown);
                  if (grown == NULL)
                    status = mmm_error_set (error, MMM_ERROR_NOMEM, path, line, 0, NULL,
                                            "out of memory");
                  else
                    row_line = grown;
                }
              if (status == MMM_OK)
                row_line[n_rows++] = line;
            }
        }
      p = next;
    }
  if (status == MMM_OK && n_columns < 0)
    status = mmm_error_set (error, MMM_ERROR_MISSING, path, 0, 0, NULL, "empty: no header line");
  if (status != MMM_OK)
    {
      free (cells.items);
      free (row_line);
      free (text);
      memset (csv, 0, sizeof *csv);
      return status;
    }
  csv->text = text;
  csv->n_columns = n_columns;
  csv->n_rows = n_rows;
  csv->header = cells.items;
  csv->cells = cells.items + n_columns;
  csv->row_line = row_line;
  csv->header_line = header_line;
  return MMM_OK;
}

void
mmm_cli_csv_clear (MmmCliCsv *csv)
{
  free (csv->header); /* the cells share this allocation */
  free (csv->row_line);
  free (csv->text);
  memset (csv, 0, sizeof *csv);
}

int
mmm_cli_csv_column (const MmmCliCsv *csv, const char *name)
{
  for (int i = 0; i < csv->n_columns; i++)
    {
      const char *h = csv->header[i];
      while (isspace ((unsigned char)*h))
        h++;
      size_t len = strlen (h);
      while (len > 0 && isspace ((unsigned char)h[len - 1]))
        len--;
      if (len == strlen (name) && strncmp (h, name, len) == 0)
        return i;
    }
  return -1;
}

int
mmm_cli_csv_parse_double (const char *text, double *value)
{
  char *end;
  errno = 0;
  double v = strtod (text, &end);
  if (end == text)
    return 0;
  while (isspace ((unsigned char)*end))
    end++;
  if (*end != '\0')
    return 0;
  /* Underflow to a denormal or zero is fine; overflow to infinity is not a number we can use */
  if (errno == ERANGE && isinf (v))
    return 0;
  *value = v;
  return 1;
}

void
mmm_cli_csv_write_cell (FILE *out, const char *text)
{
  size_t len = strlen (text);
  int quote = strpbrk (text, ",\"\r\n") != NULL
              || (len > 0
                  && (isspace ((unsigned char)text[0]) || isspace ((unsigned char)text[len - 1])));
  if (!quote)
    {
      fputs (text, out);
      return;
    }
  fputc ('"', out);
  for (const char *p = text; *p; p++)
    {
      if (*p == '"')
        fputc ('"', out);
      fputc (*p, out);
    }
  fputc ('"', out);
}
