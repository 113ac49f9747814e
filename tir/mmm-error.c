#include "mmm-error.h"

#include <stdio.h>
#include <string.h>

static void
mmm_error_copy_string (char *dst, size_t size, const char *src)
{
  if (src == NULL)
    src = "";
  snprintf (dst, size, "%s", src);
}

MmmStatus
mmm_error_set (MmmError *error, MmmStatus status, const char *file, int line, int column,
               const char *field, const char *format, ...)
{
  if (error == NULL)
    return status;
  error->status = status;
  mmm_error_copy_string (error->file, sizeof error->file, file);
  mmm_error_copy_string (error->field, sizeof error->field, field);
  error->line = line;
  error->column = column;
  va_list args;
  va_start (args, format);
  vsnprintf (error->message, sizeof error->message, format, args);
  va_end (args);
  return status;
}

void
mmm_error_clear (MmmError *error)
{
  if (error != NULL)
    memset (error, 0, sizeof *error);
}

char *
mmm_error_format (const MmmError *error, char *buf, unsigned long size)
{
  if (size == 0)
    return buf;
  buf[0] = '\0';
  size_t used = 0;
  if (error->file[0] != '\0')
    {
      if (error->line > 0 && error->column > 0)
        used += snprintf (buf, size, "%s:%d:%d: ", error->file, error->line, error->column);
      else if (error->line > 0)
        used += snprintf (buf, size, "%s:%d: ", error->file, error->line);
      else
        used += snprintf (buf, size, "%s: ", error->file);
    }
  if (used < size && error->field[0] != '\0')
    used += snprintf (buf + used, size - used, "%s: ", error->field);
  if (used < size)
    snprintf (buf + used, size - used, "%s", error->message);
  return buf;
}

const char *
mmm_status_name (MmmStatus status)
{
  switch (status)
    {
    case MMM_OK: return "ok";
    case MMM_ERROR_IO: return "cannot read file";
    case MMM_ERROR_SYNTAX: return "syntax error";
    case MMM_ERROR_MISSING: return "missing value";
    case MMM_ERROR_TYPE: return "wrong type";
    case MMM_ERROR_DUPLICATE: return "duplicate key";
    case MMM_ERROR_UNKNOWN_KEY: return "unknown key";
    case MMM_ERROR_RANGE: return "out of range";
    case MMM_ERROR_UNSUPPORTED: return "unsupported";
    case MMM_ERROR_NOMEM: return "out of memory";
    case MMM_ERROR_NUMERIC: return "numerical failure";
    case MMM_ERROR_CANCELLED: return "cancelled";
    }
  return "unknown error";
}
