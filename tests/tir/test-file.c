/* mmm_file_read_all: the whole file, NUL-terminated; errors that name the file and say why. */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "mmm-file.h"
#include "mmm-test.h"

int
main (void)
{
  /* in the test's working folder (the build folder under meson) */
  const char *path = "mmm-test-file.txt";
  const char *missing = "/nonexistent/mmm-test-file";
  char *text = NULL;
  unsigned long length = 1;
  MmmError error = { 0 };

  /* 70000 bytes: more than the first buffer, so it has to grow. */
  FILE *f = fopen (path, "wb");
  MMM_CHECK (f != NULL);
  if (f == NULL)
    return mmm_test_finish ();
  for (int i = 0; i < 70000; i++)
    fputc ('a' + i % 26, f);
  fclose (f);

  MMM_CHECK (mmm_file_read_all (path, 0, NULL, &text, &length, &error) == MMM_OK);
  MMM_CHECK (text != NULL && length == 70000 && text[70000] == '\0'
             && text[69999] == 'a' + 69999 % 26);
  free (text);

  MMM_CHECK (mmm_file_read_all (path, 65536, "a test file", &text, &length, &error)
             == MMM_ERROR_IO);
  MMM_CHECK (text == NULL && length == 0);
  MMM_CHECK_MSG (strcmp (error.message, "file is larger than 0.0625 MiB: not a test file") == 0,
                 "%s", error.message);
  MMM_CHECK (strcmp (error.file, path) == 0);

  MMM_CHECK (mmm_file_read_all (missing, 0, NULL, &text, &length, &error) == MMM_ERROR_IO);
  MMM_CHECK (text == NULL && strcmp (error.file, missing) == 0);
  MMM_CHECK_MSG (strncmp (error.message, "cannot open: ", 13) == 0, "%s", error.message);
  remove (path);
  return mmm_test_finish ();
}
