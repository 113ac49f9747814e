/* Status codes and the error record shared by every mmm library.
 *
 * Errors are reported the way libyaml reports a problem: a status plus a mark
 * (file, line, column) and the field concerned, so the user can go straight to
 * the offending text. The GUI converts this to a GError once, at its boundary. */
#pragma once

#include <stdarg.h>

typedef enum
{
  MMM_OK = 0,
  MMM_ERROR_IO,          /* file could not be opened or read */
  MMM_ERROR_SYNTAX,      /* text that is not valid in the file format */
  MMM_ERROR_MISSING,     /* a required value is absent */
  MMM_ERROR_TYPE,        /* a value of the wrong type (text where a number belongs) */
  MMM_ERROR_DUPLICATE,   /* a key given twice */
  MMM_ERROR_UNKNOWN_KEY, /* a key mmm does not know, where unknown keys are an error */
  MMM_ERROR_RANGE,       /* a value outside its valid range */
  MMM_ERROR_UNSUPPORTED, /* valid but not supported (FITTYP, units) */
  MMM_ERROR_NOMEM,       /* out of memory */
  MMM_ERROR_NUMERIC,     /* the numerics could not produce a result */
  MMM_ERROR_CANCELLED,   /* the caller's progress callback asked to stop */
} MmmStatus;

#define MMM_ERROR_PATH_MAX 1024
#define MMM_ERROR_FIELD_MAX 128
#define MMM_ERROR_MESSAGE_MAX 512

typedef struct
{
  MmmStatus status;
  char file[MMM_ERROR_PATH_MAX];       /* file the problem is in, "" if none */
  int line;                            /* 1-based, 0 if not known */
  int column;                          /* 1-based, 0 if not known */
  char field[MMM_ERROR_FIELD_MAX];     /* key or field name, "" if none */
  char message[MMM_ERROR_MESSAGE_MAX]; /* human-readable, without the mark */
} MmmError;

/* Fills *error (when error is not NULL) and returns status, so callers can write
 * `return mmm_error_set (error, MMM_ERROR_RANGE, ...);`. file and field may be NULL. */
MmmStatus mmm_error_set (MmmError *error, MmmStatus status, const char *file, int line, int column,
                         const char *field, const char *format, ...)
    __attribute__ ((format (printf, 7, 8)));

void mmm_error_clear (MmmError *error);

/* Writes "file:line:column: field: message" (parts that are unknown left out)
 * into buf, always NUL-terminated. Returns buf. */
char *mmm_error_format (const MmmError *error, char *buf, unsigned long size);

/* A short English name for a status ("syntax error", "missing value", ...). */
const char *mmm_status_name (MmmStatus status);
