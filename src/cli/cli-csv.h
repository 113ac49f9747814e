/* Small CSV tables for mmm-cli: read a whole file into memory, look columns up
 * by name, write cells back.
 *
 * The dialect is the one spreadsheet and MATLAB/Octave exports use: one record
 * per line (LF or CRLF), comma separated, optional double quotes around a cell
 * ("" inside quotes is a quote), no newlines inside cells. Blank lines are
 * skipped. */
#pragma once

#include <stdio.h>

#include "mmm-error.h"

typedef struct
{
  char *text;       /* owned: the file's bytes, cut into NUL-terminated cells */
  int n_columns;    /* cells per record, from the header */
  int n_rows;       /* records after the header */
  char **header;    /* owned array of n_columns names (pointing into text) */
  char **cells;     /* owned array of n_rows * n_columns cells, row-major */
  int *row_line;    /* owned: the 1-based file line of each record */
  int header_line;  /* the 1-based file line of the header */
  const char *name; /* file name for messages ("-" is standard input) */
} MmmCliCsv;

/* Reads path ("-" for standard input). Every record must have as many cells as
 * the header: otherwise returns MMM_ERROR_SYNTAX with the line in *error. On
 * error *csv is left empty (nothing to free). */
MmmStatus mmm_cli_csv_read (const char *path, MmmCliCsv *csv, MmmError *error);

void mmm_cli_csv_clear (MmmCliCsv *csv);

/* Index of the column called name, or -1. */
int mmm_cli_csv_column (const MmmCliCsv *csv, const char *name);

static inline const char *
mmm_cli_csv_cell (const MmmCliCsv *csv, int row, int column)
{
  return csv->cells[(long)row * csv->n_columns + column];
}

/* Parses a numeric cell: a whole number in C syntax, spaces around allowed,
 * "nan" and "inf" accepted as strtod does. Returns 0 when the text is not one. */
int mmm_cli_csv_parse_double (const char *text, double *value);

/* Writes one cell, quoting it when it holds a comma, a quote or spaces at an end. */
void mmm_cli_csv_write_cell (FILE *out, const char *text);
