/* Whole files into memory: a doubling buffer, one fread loop. */
#include "mmm-file.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>

MmmStatus
mmm_file_read_stream (FILE *file, const char *name, unsigned long max_bytes, const char *kind,
                      char **text, unsigned long *length, MmmError *error)
{
  char *buf = NULL;
  size_t used = 0, capacity = 0;
  MmmStatus status = MMM_OK;

  *text = NULL;
  *length = 0;
  for (;;)
    {
      /* room for at least one more byte and the NUL */
      if (capacity - used < 2)
        {
          size_t grown_capacity = capacity ? 2 * capacity : 65536;
          char *grown = realloc (buf, grown_capacity);
          if (grown == NULL)
            {
              status = mmm_error_set (error, MMM_ERROR_NOMEM, name, 0, 0, NULL, "out of memory");
              break;
            }
          buf = grown;
          capacity = grown_capacity;
        }
      size_t n = fread (buf + used, 1, capacity - used - 1, file);
      used += n;
      if (max_bytes > 0 && used > max_bytes)
        {
          double mib = max_bytes / (1024.0 * 1024.0);
          status = mmm_error_set (error, MMM_ERROR_IO, name, 0, 0, NULL,
                                  "file is larger than %.4g MiB%s%s", mib,
                                  kind != NULL ? ": not " : "", kind != NULL ? kind : "");
          break;
        }
      if (n == 0)
        {
          if (ferror (file))
            status = mmm_error_set (error, MMM_ERROR_IO, name, 0, 0, NULL, "read error: %s",
                                    strerror (errno));
          break;
        }
    }
  if (status != MMM_OK)
    {
      free (buf);
      return status;
    }
  buf[used] = '\0';
  *text = buf;
  *length = used;
  return MMM_OK;
}

MmmStatus
mmm_file_read_all (const char *path, unsigned long max_bytes, const char *kind, char **text,
                   unsigned long *length, MmmError *error)
{
  *text = NULL;
  *length = 0;
  FILE *file = fopen (path, "rb");
  if (file == NULL)
    return mmm_error_set (error, MMM_ERROR_IO, path, 0, 0, NULL, "cannot open: %s",
                          strerror (errno));
  MmmStatus status = mmm_file_read_stream (file, path, max_bytes, kind, text, length, error);
  fclose (file);
  return status;
}
