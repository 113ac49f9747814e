#include "mmm-i18n.h"

#include <glib.h>
#include <glib/gi18n.h>
#include <locale.h>

#include "mmm-config.h"

void
mmm_i18n_init (void)
{
  const char *dir = g_getenv ("MMM_LOCALEDIR");
  g_autofree char *exe = g_file_read_link ("/proc/self/exe", NULL);
  g_autofree char *build_po = g_build_filename (MMM_BUILD_ROOT, "po", NULL);

  setlocale (LC_ALL, "");
  if (dir == NULL || dir[0] == '\0')
    dir = exe != NULL && g_str_has_prefix (exe, MMM_BUILD_ROOT "/") ? build_po : MMM_LOCALEDIR;
  bindtextdomain (GETTEXT_PACKAGE, dir);
  bind_textdomain_codeset (GETTEXT_PACKAGE, "UTF-8");
  textdomain (GETTEXT_PACKAGE);
}
