#include "mmm-setup-io.h"

#include <stdlib.h>
#include <string.h>

#include "mmm-data-path.h"
#include "mmm-gerror.h"
#include "mmm-setup-yaml.h"

gboolean
mmm_setup_io_load (const char *path, MmmSetup *setup, GError **error)
{
  MmmError core_error = { 0 };

  if (mmm_setup_load_file (path, setup, &core_error) != MMM_OK)
    {
      mmm_gerror_from_core (error, &core_error);
      return FALSE;
    }
  return TRUE;
}

gboolean
mmm_setup_io_save (const MmmSetup *setup, const char *path, GError **error)
{
  MmmError core_error = { 0 };

  if (mmm_setup_save_file (setup, path, &core_error) != MMM_OK)
    {
      mmm_gerror_from_core (error, &core_error);
      return FALSE;
    }
  return TRUE;
}

gboolean
mmm_setup_io_validate (const MmmSetup *setup, char **key_out, GError **error)
{
  MmmError core_error = { 0 };

  if (key_out != NULL)
    *key_out = NULL;
  if (mmm_setup_validate (setup, &core_error) == MMM_OK)
    return TRUE;
  if (key_out != NULL)
    *key_out = g_strdup (core_error.field);
  /* Values may have been edited since loading: no file or line, but the key. */
  mmm_gerror_from_core (error, &core_error);
  return FALSE;
}

static void
mmm_setup_io_rebase_tyre (MmmTyreSpec *tyre, const char *from_dir, const char *to_dir)
{
  if (tyre->tir_file[0] == '\0')
    return;
  g_autofree char *absolute = g_canonicalize_filename (tyre->tir_file, from_dir);
  const char *stored = absolute;
  gsize n = to_dir != NULL ? strlen (to_dir) : 0;

  if (to_dir != NULL && strncmp (absolute, to_dir, n) == 0 && absolute[n] == G_DIR_SEPARATOR)
    stored = absolute + n + 1;
  g_strlcpy (tyre->tir_file, stored, sizeof tyre->tir_file);
}

void
mmm_setup_io_rebase_tyres (MmmSetup *setup, const char *from_dir, const char *to_dir)
{
  g_autofree char *to = to_dir != NULL ? g_canonicalize_filename (to_dir, NULL) : NULL;

  mmm_setup_io_rebase_tyre (&setup->car.tyre_front, from_dir, to);
  mmm_setup_io_rebase_tyre (&setup->car.tyre_rear, from_dir, to);
  /* Both vehicles' tyres: a setup keeps the other type's inputs for switching back. */
  mmm_setup_io_rebase_tyre (&setup->sidecar.front.tyre, from_dir, to);
  mmm_setup_io_rebase_tyre (&setup->sidecar.rear.tyre, from_dir, to);
  mmm_setup_io_rebase_tyre (&setup->sidecar.side.tyre, from_dir, to);
}

gboolean
mmm_setup_io_load_template (const char *name, MmmSetup *setup)
{
  char path[4096];
  g_autofree char *relative = g_build_filename ("setups", name, NULL);

  mmm_data_path (relative, path, sizeof path);
  if (!mmm_setup_io_load (path, setup, NULL))
    {
      mmm_setup_init (setup);
      return FALSE;
    }
  g_autofree char *dir = g_path_get_dirname (path);
  mmm_setup_io_rebase_tyres (setup, dir, NULL);
  setup->name[0] = '\0';
  setup->path[0] = '\0';
  free (setup->notes);
  setup->notes = NULL;
  return TRUE;
}

void
mmm_setup_io_new_from_template (MmmSetup *setup)
{
  mmm_setup_io_load_template ("fsae.yaml", setup);
}
