/* Atomic saving: the saved file reads back to the same setup, no temp file is
 * left behind, a replaced file keeps its permissions, and a failed save
 * (folder not writable, disk full, target a folder) leaves the old file as it
 * was. */
#include <dirent.h>
#include <math.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/stat.h>
#include <unistd.h>

#include "test-setup-common.h"

/* Names in dir other than . and .., joined with spaces. */
static int
list_dir (const char *dir, char *names, size_t size)
{
  int n = 0;
  size_t used = 0;
  names[0] = '\0';
  DIR *d = opendir (dir);
  if (d == NULL)
    return -1;
  struct dirent *e;
  while ((e = readdir (d)) != NULL)
    {
      if (strcmp (e->d_name, ".") == 0 || strcmp (e->d_name, "..") == 0)
        continue;
      n++;
      if (used < size)
        used += snprintf (names + used, size - used, "%s ", e->d_name);
    }
  closedir (d);
  return n;
}

static char *
read_all (const char *path)
{
  FILE *f = fopen (path, "rb");
  if (f == NULL)
    return NULL;
  char *text = malloc (1 << 16);
  if (text != NULL)
    text[fread (text, 1, (1 << 16) - 1, f)] = '\0';
  fclose (f);
  return text;
}

static void
write_text (const char *path, const char *text)
{
  FILE *f = fopen (path, "wb");
  MMM_CHECK (f != NULL);
  if (f != NULL)
    {
      fputs (text, f);
      fclose (f);
    }
}

int
main (void)
{
  char source[1024], buf[1200];
  setup_test_path ("car/linear.yaml", source, sizeof source);
  MmmSetup setup, again;
  MmmError error;
  MMM_CHECK_MSG (mmm_setup_load_file (source, &setup, &error) == MMM_OK, "%s",
                 mmm_error_format (&error, buf, sizeof buf));

  const char *tmp = getenv ("TMPDIR");
  char dir[1024], target[1200], names[1024];
  snprintf (dir, sizeof dir, "%s/mmm-setup-save-XXXXXX", tmp != NULL ? tmp : "/tmp");
  if (mkdtemp (dir) == NULL)
    MMM_TEST_SKIP ("cannot create a temp folder");
  snprintf (target, sizeof target, "%s/car.yaml", dir);

  /* A new file: complete, alone in its folder, the same setup when read. */
  MMM_CHECK (mmm_setup_save_file (&setup, target, &error) == MMM_OK);
  MMM_CHECK_MSG (list_dir (dir, names, sizeof names) == 1, "folder holds: %s", names);
  MMM_CHECK_MSG (mmm_setup_load_file (target, &again, &error) == MMM_OK, "%s",
                 mmm_error_format (&error, buf, sizeof buf));
  MMM_CHECK (setup_test_compare (stderr, &setup, &again) == 0);
  MMM_CHECK (strcmp (again.path, target) == 0);
  mmm_setup_clear (&again);
  char *text = NULL, *on_disk = read_all (target);
  MMM_CHECK (mmm_setup_save_string (&setup, &text, &error) == MMM_OK);
  MMM_CHECK (text != NULL && on_disk != NULL && strcmp (text, on_disk) == 0);
  free (on_disk);

  /* Replacing keeps the file's permissions. */
  MMM_CHECK (chmod (target, 0640) == 0);
  setup.car.mass_kg = 290;
  MMM_CHECK (mmm_setup_save_file (&setup, target, &error) == MMM_OK);
  struct stat st;
  MMM_CHECK (stat (target, &st) == 0 && (st.st_mode & 0777) == 0640);
  on_disk = read_all (target);
  MMM_CHECK (on_disk != NULL && strstr (on_disk, "mass_kg: 290\n") != NULL);
  free (on_disk);
  MMM_CHECK_MSG (list_dir (dir, names, sizeof names) == 1, "folder holds: %s", names);

  /* Disk full (a file size limit): the write fails after the temp file was
     created; the old file stays and the temp file is gone. */
  write_text (target, "old contents\n");
  struct rlimit saved, small = { 200, 200 };
  MMM_CHECK (getrlimit (RLIMIT_FSIZE, &saved) == 0);
  small.rlim_max = saved.rlim_max;
  signal (SIGXFSZ, SIG_IGN);
  MMM_CHECK (setrlimit (RLIMIT_FSIZE, &small) == 0);
  MmmStatus status = mmm_setup_save_file (&setup, target, &error);
  setrlimit (RLIMIT_FSIZE, &saved);
  MMM_CHECK_MSG (status == MMM_ERROR_IO, "save under a 200-byte limit: %s",
                 mmm_status_name (status));
  MMM_CHECK (strcmp (error.file, target) == 0);
  on_disk = read_all (target);
  MMM_CHECK (on_disk != NULL && strcmp (on_disk, "old contents\n") == 0);
  free (on_disk);
  MMM_CHECK_MSG (list_dir (dir, names, sizeof names) == 1, "folder holds: %s", names);

  /* The target is a folder: rename fails, nothing is left behind. */
  char folder[1300];
  snprintf (folder, sizeof folder, "%s/folder.yaml", dir);
  MMM_CHECK (mkdir (folder, 0755) == 0);
  MMM_CHECK (mmm_setup_save_file (&setup, folder, &error) == MMM_ERROR_IO);
  MMM_CHECK (stat (folder, &st) == 0 && S_ISDIR (st.st_mode));
  MMM_CHECK_MSG (list_dir (dir, names, sizeof names) == 2, "folder holds: %s", names);
  rmdir (folder);

  /* A folder that does not exist, and one that cannot be written. */
  char missing[1300];
  snprintf (missing, sizeof missing, "%s/no/such/folder/car.yaml", dir);
  MMM_CHECK (mmm_setup_save_file (&setup, missing, &error) == MMM_ERROR_IO);
  MMM_CHECK (strstr (error.message, "cannot create") != NULL);
  if (geteuid () != 0) /* root writes anywhere */
    {
      MMM_CHECK (chmod (dir, 0555) == 0);
      MMM_CHECK (mmm_setup_save_file (&setup, target, &error) == MMM_ERROR_IO);
      MMM_CHECK (chmod (dir, 0755) == 0);
      on_disk = read_all (target);
      MMM_CHECK (on_disk != NULL && strcmp (on_disk, "old contents\n") == 0);
      free (on_disk);
    }
  else
    printf ("running as root: the read-only folder case is covered by the size limit\n");

  /* A setup that cannot be written (not finite) does not touch the file. */
  setup.car.cg_height_m = INFINITY;
  MMM_CHECK (mmm_setup_save_file (&setup, target, &error) == MMM_ERROR_RANGE);
  on_disk = read_all (target);
  MMM_CHECK (on_disk != NULL && strcmp (on_disk, "old contents\n") == 0);
  free (on_disk);
  MMM_CHECK_MSG (list_dir (dir, names, sizeof names) == 1, "folder holds: %s", names);

  unlink (target);
  rmdir (dir);
  free (text);
  mmm_setup_clear (&setup);
  return mmm_test_finish ();
}
