/* Shared by the study tests: the bundled files' paths and a setup's text. */
#pragma once

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mmm-test.h"

/* MMM_DATADIR/relative into buf, or skip the test when it is not set. */
static inline const char *
study_test_data (const char *relative, char *buf, size_t size)
{
  const char *dir = getenv ("MMM_DATADIR");
  if (dir == NULL)
    MMM_TEST_SKIP ("MMM_DATADIR is not set (run through meson test)");
  snprintf (buf, size, "%s/%s", dir, relative);
  return buf;
}

/* The whole file as a malloc'ed string. */
static inline char *
study_test_read (const char *path)
{
  FILE *f = fopen (path, "rb");
  if (f == NULL)
    return NULL;
  char *text = calloc (1, 1 << 20);
  if (text != NULL)
    fread (text, 1, (1 << 20) - 1, f);
  fclose (f);
  return text;
}

/* text with the first occurrence of from replaced by to (malloc'ed). */
static inline char *
study_test_replace (const char *text, const char *from, const char *to)
{
  const char *at = strstr (text, from);
  if (at == NULL)
    return NULL;
  size_t n = strlen (text) - strlen (from) + strlen (to) + 1;
  char *out = malloc (n);
  snprintf (out, n, "%.*s%s%s", (int)(at - text), text, to, at + strlen (from));
  return out;
}
