#include "mmm-data-path.h"

#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "mmm-config.h"

static int
mmm_data_path_running_from_build_tree (void)
{
  char exe[PATH_MAX];
  ssize_t n = readlink ("/proc/self/exe", exe, sizeof exe - 1);
  if (n <= 0)
    return 0;
  exe[n] = '\0';
  char root[PATH_MAX];
  if (realpath (MMM_BUILD_ROOT, root) == NULL)
    return 0;
  size_t len = strlen (root);
  return strncmp (exe, root, len) == 0 && exe[len] == '/';
}

const char *
mmm_data_dir (void)
{
  const char *env = getenv ("MMM_DATADIR");
  if (env != NULL && env[0] != '\0')
    return env;
  if (mmm_data_path_running_from_build_tree ())
    return MMM_SOURCE_DATADIR;
  return MMM_INSTALLED_DATADIR;
}

char *
mmm_data_path (const char *relative, char *buf, unsigned long size)
{
  snprintf (buf, size, "%s/%s", mmm_data_dir (), relative);
  return buf;
}
