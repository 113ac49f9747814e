/* Writing setup files with libyaml's emitter, in the schema's key order
 * (mmm-setup-yaml.c), and saving them atomically.
 *
 * Numbers are written in the file's units as the shortest decimal that reads
 * back to the same double, so a setup survives load -> save -> load exactly
 * and a value typed as "70" stays "70". A key that does not matter for the
 * setup (a linear tyre's stiffness on an MF6.1 tyre) is left out only while it
 * holds its default, so nothing the user set is lost. */
#include "mmm-setup-schema.h"
#include "mmm-setup-yaml.h"

#include <errno.h>
#include <fcntl.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>
#include <sys/stat.h>
#include <unistd.h>
#include <yaml.h>

/* libyaml cannot emit comments; this one line tells a reader of a saved file
   where the format is described and that hand-written comments are gone. */
#define MMM_SETUP_HEADER                                                                           \
  "# mmm setup file, format described in mmm's docs/setup-format.md.\n"                            \
  "# Written by mmm: comments in the file are not kept when it saves.\n"

typedef struct
{
  char *data;
  size_t length;
  size_t capacity;
} MmmSetupBuffer;

typedef struct
{
  yaml_emitter_t emitter;
  MmmSetupBuffer buffer;
  const MmmSetup *setup;
  MmmSetup defaults;
  MmmError *error;
  MmmStatus status; /* first failure */
  MmmSetupKey key;  /* key being written, for messages */
} MmmSetupWriter;

static int
mmm_setup_buffer_write_cb (void *data, unsigned char *bytes, size_t size)
{
  MmmSetupBuffer *b = data;
  if (b->length + size + 1 > b->capacity)
    {
      size_t capacity = b->capacity ? b->capacity : 8192;
      while (capacity < b->length + size + 1)
        capacity *= 2;
      char *grown = realloc (b->data, capacity);
      if (grown == NULL)
        return 0;
      b->data = grown;
      b->capacity = capacity;
    }
  memcpy (b->data + b->length, bytes, size);
  b->length += size;
  b->data[b->length] = '\0';
  return 1;
}

/* Emits an event; libyaml takes the event (and frees it) even when it fails. */
static bool
mmm_setup_writer_emit (MmmSetupWriter *w, yaml_event_t *event, int initialized)
{
  if (w->status != MMM_OK)
    {
      if (initialized)
        yaml_event_delete (event);
      return false;
    }
  if (!initialized || !yaml_emitter_emit (&w->emitter, event))
    {
      /* An event that cannot be built holds text that is not UTF-8 (libyaml
         checks it); the emitter fails on memory, or on text it cannot write. */
      char path[MMM_ERROR_FIELD_MAX];
      mmm_setup_key_path (w->key, path, sizeof path);
      if (!initialized)
        w->status = mmm_error_set (w->error, MMM_ERROR_RANGE, NULL, 0, 0, path,
                                   "is not valid UTF-8 text");
      else if (w->emitter.error == YAML_EMITTER_ERROR)
        w->status = mmm_error_set (w->error, MMM_ERROR_RANGE, NULL, 0, 0, path,
                                   "cannot be written: %s", w->emitter.problem);
      else
        w->status = mmm_error_set (w->error, MMM_ERROR_NOMEM, NULL, 0, 0, NULL, "out of memory");
      return false;
    }
  return true;
}

static bool
mmm_setup_writer_scalar (MmmSetupWriter *w, const char *text, yaml_scalar_style_t style)
{
  yaml_event_t event;
  int ok = yaml_scalar_event_initialize (&event, NULL, NULL, (yaml_char_t *)text,
                                         (int)strlen (text), 1, 1, style);
  return mmm_setup_writer_emit (w, &event, ok);
}

/* A string that YAML readers would take for a number, a date, a boolean or
   null when unquoted ("2025", "1.5", "2025-06-01", "yes", "~"), or that is
   empty, is written quoted; other strings stay plain where YAML allows. */
static bool
mmm_setup_string_needs_quotes (const char *text)
{
  static const char *const words[] = { "y",   "yes",  "n", "no",   "true",  "false", "on",
                                       "off", "null", "~", ".inf", "-.inf", "+.inf", ".nan" };
  if (text[0] == '\0')
    return true;
  for (size_t i = 0; i < sizeof words / sizeof words[0]; i++)
    if (strcasecmp (text, words[i]) == 0)
      return true;
  /* Number-like: a digit, sign or dot first and only characters of YAML 1.1
     numbers (hex, octal, sexagesimal, exponents) and dates after it. */
  if (strchr ("0123456789+-.", text[0]) == NULL)
    return false;
  return strspn (text, "0123456789abcdefABCDEFxXoO+-._:") == strlen (text);
}

static bool
mmm_setup_writer_fail (MmmSetupWriter *w, MmmStatus status, MmmSetupKey key, const char *message)
{
  char path[MMM_ERROR_FIELD_MAX];
  w->status = mmm_error_set (w->error, status, NULL, 0, 0,
                             mmm_setup_key_path (key, path, sizeof path), "%s", message);
  return false;
}

static bool
mmm_setup_writer_value (MmmSetupWriter *w, MmmSetupKey key)
{
  const MmmSetupKeyInfo *info = mmm_setup_key_info (key);
  const char *field = (const char *)w->setup + info->offset;
  char text[64];
  switch (info->kind)
    {
    case MMM_SETUP_KIND_VERSION:
      snprintf (text, sizeof text, "%d", MMM_SETUP_FORMAT_VERSION);
      return mmm_setup_writer_scalar (w, text, YAML_PLAIN_SCALAR_STYLE);
    case MMM_SETUP_KIND_NUMBER:
      {
        double x = *(const double *)field;
        if (!isfinite (x))
          return mmm_setup_writer_fail (w, MMM_ERROR_RANGE, key, "is not a finite number");
        mmm_setup_format_number (x, info->unit, text, sizeof text);
        return mmm_setup_writer_scalar (w, text, YAML_PLAIN_SCALAR_STYLE);
      }
    case MMM_SETUP_KIND_INTEGER:
      snprintf (text, sizeof text, "%d", *(const int *)field);
      return mmm_setup_writer_scalar (w, text, YAML_PLAIN_SCALAR_STYLE);
    case MMM_SETUP_KIND_BOOL:
      return mmm_setup_writer_scalar (w, *(const bool *)field ? "true" : "false",
                                      YAML_PLAIN_SCALAR_STYLE);
    case MMM_SETUP_KIND_STRING:
      if (memchr (field, '\0', info->size) == NULL)
        return mmm_setup_writer_fail (w, MMM_ERROR_RANGE, key, "is not NUL-terminated");
      return mmm_setup_writer_scalar (w, field,
                                      mmm_setup_string_needs_quotes (field)
                                          ? YAML_SINGLE_QUOTED_SCALAR_STYLE
                                          : YAML_ANY_SCALAR_STYLE);
    case MMM_SETUP_KIND_TEXT:
      return mmm_setup_writer_scalar (w, *(char *const *)field, YAML_LITERAL_SCALAR_STYLE);
    case MMM_SETUP_KIND_ENUM:
      {
        const char *name = mmm_setup_enum_name (w->setup, key);
        if (name == NULL)
          return mmm_setup_writer_fail (w, MMM_ERROR_RANGE, key, "holds an invalid value");
        return mmm_setup_writer_scalar (w, name, YAML_PLAIN_SCALAR_STYLE);
      }
    case MMM_SETUP_KIND_MAP: break;
    }
  return false;
}

static bool
mmm_setup_writer_section (MmmSetupWriter *w, MmmSetupSection section, bool flow)
{
  yaml_event_t event;
  int ok = yaml_mapping_start_event_initialize (
      &event, NULL, NULL, 1, flow ? YAML_FLOW_MAPPING_STYLE : YAML_BLOCK_MAPPING_STYLE);
  if (!mmm_setup_writer_emit (w, &event, ok))
    return false;
  for (int k = 0; k < MMM_SETUP_KEY_COUNT; k++)
    {
      MmmSetupKey key = (MmmSetupKey)k;
      const MmmSetupKeyInfo *info = mmm_setup_key_info (key);
      if (info->parent != section || !mmm_setup_key_applies (key, w->setup->vehicle_type))
        continue;
      /* A section that does not matter (a sidecar's corner weights when its
         CG is given) would come back with its required keys missing. */
      if (info->kind == MMM_SETUP_KIND_MAP && !mmm_setup_key_is_used (w->setup, key))
        continue;
      w->key = key;
      if (info->kind == MMM_SETUP_KIND_TEXT
          && *(char *const *)((const char *)w->setup + info->offset) == NULL)
        continue;
      if (info->kind != MMM_SETUP_KIND_MAP && info->kind != MMM_SETUP_KIND_VERSION
          && !mmm_setup_key_is_used (w->setup, key)
          && mmm_setup_key_is_default (w->setup, &w->defaults, key))
        continue;
      if (!mmm_setup_writer_scalar (w, info->name, YAML_PLAIN_SCALAR_STYLE))
        return false;
      /* Ranges and p_r left to the pre-scan (mmm-auto-range.h). */
      const MmmSimulation *sim = &w->setup->simulation;
      if ((key == MMM_SETUP_KEY_DELTA && sim->delta_auto)
          || (key == MMM_SETUP_KEY_BETA && sim->beta_auto)
          || (key == MMM_SETUP_KEY_RELAXATION && sim->relaxation_auto))
        {
          if (!mmm_setup_writer_scalar (w, "auto", YAML_PLAIN_SCALAR_STYLE))
            return false;
          continue;
        }
      bool written = info->kind == MMM_SETUP_KIND_MAP
                         ? mmm_setup_writer_section (w, info->opens, info->flow)
                         : mmm_setup_writer_value (w, key);
      if (!written)
        return false;
    }
  ok = yaml_mapping_end_event_initialize (&event);
  return mmm_setup_writer_emit (w, &event, ok);
}

static MmmStatus
mmm_setup_writer_run (void *data)
{
  MmmSetupWriter *w = data;
  yaml_event_t event;
  int ok = yaml_stream_start_event_initialize (&event, YAML_UTF8_ENCODING);
  if (mmm_setup_writer_emit (w, &event, ok))
    {
      ok = yaml_document_start_event_initialize (&event, NULL, NULL, NULL, 1);
      mmm_setup_writer_emit (w, &event, ok);
    }
  if (w->status == MMM_OK && mmm_setup_writer_section (w, MMM_SETUP_SECTION_ROOT, false))
    {
      ok = yaml_document_end_event_initialize (&event, 1);
      if (mmm_setup_writer_emit (w, &event, ok))
        {
          ok = yaml_stream_end_event_initialize (&event);
          mmm_setup_writer_emit (w, &event, ok);
        }
    }
  if (w->status == MMM_OK && !yaml_emitter_flush (&w->emitter))
    w->status = mmm_error_set (w->error, MMM_ERROR_NOMEM, NULL, 0, 0, NULL,
                               "cannot write the setup: out of memory");
  return w->status;
}

MmmStatus
mmm_setup_save_string (const MmmSetup *setup, char **text, MmmError *error)
{
  *text = NULL;
  MmmSetupWriter *w = calloc (1, sizeof *w);
  if (w == NULL || !yaml_emitter_initialize (&w->emitter))
    {
      free (w);
      return mmm_error_set (error, MMM_ERROR_NOMEM, NULL, 0, 0, NULL, "out of memory");
    }
  w->setup = setup;
  w->error = error;
  mmm_setup_init (&w->defaults);
  if (!mmm_setup_buffer_write_cb (&w->buffer, (unsigned char *)MMM_SETUP_HEADER,
                                  strlen (MMM_SETUP_HEADER)))
    w->status = mmm_error_set (error, MMM_ERROR_NOMEM, NULL, 0, 0, NULL, "out of memory");
  yaml_emitter_set_output (&w->emitter, mmm_setup_buffer_write_cb, &w->buffer);
  yaml_emitter_set_unicode (&w->emitter, 1);
  yaml_emitter_set_indent (&w->emitter, 2);
  yaml_emitter_set_width (&w->emitter, -1); /* never fold long names or paths */
  yaml_emitter_set_break (&w->emitter, YAML_LN_BREAK);

  MmmStatus status = w->status;
  if (status == MMM_OK)
    status = mmm_setup_with_c_locale (mmm_setup_writer_run, w, error);
  yaml_emitter_delete (&w->emitter);
  if (status == MMM_OK)
    *text = w->buffer.data;
  else
    free (w->buffer.data);
  free (w);
  return status;
}

static MmmStatus
mmm_setup_save_fail (MmmError *error, const char *path, const char *what, int errnum)
{
  return mmm_error_set (error, MMM_ERROR_IO, path, 0, 0, NULL, "%s: %s", what, strerror (errnum));
}

static MmmStatus
mmm_setup_write_all (int fd, const char *text, size_t length, const char *path, MmmError *error)
{
  while (length > 0)
    {
      ssize_t n = write (fd, text, length);
      if (n < 0 && errno == EINTR)
        continue;
      if (n <= 0)
        return mmm_setup_save_fail (error, path, "cannot write", n < 0 ? errno : ENOSPC);
      text += n;
      length -= (size_t)n;
    }
  return MMM_OK;
}

MmmStatus
mmm_setup_save_file (const MmmSetup *setup, const char *path, MmmError *error)
{
  char *text = NULL;
  MmmStatus status = mmm_setup_save_string (setup, &text, error);
  if (status != MMM_OK)
    return status;

  /* The temp file sits beside the target so that rename() is atomic (same
     file system); O_EXCL with the pid and a counter keeps concurrent savers
     apart without any shared state. */
  char dir[MMM_ERROR_PATH_MAX], temp[MMM_ERROR_PATH_MAX + 64];
  const char *slash = strrchr (path, '/');
  const char *base = slash != NULL ? slash + 1 : path;
  if (slash == NULL)
    snprintf (dir, sizeof dir, ".");
  else if (slash == path)
    snprintf (dir, sizeof dir, "/");
  else
    snprintf (dir, sizeof dir, "%.*s", (int)(slash - path), path);
  if (strlen (path) >= MMM_ERROR_PATH_MAX || base[0] == '\0')
    {
      free (text);
      return mmm_error_set (error, MMM_ERROR_IO, path, 0, 0, NULL, "not a file path");
    }

  int fd = -1;
  for (int attempt = 0; attempt < 100 && fd < 0; attempt++)
    {
      snprintf (temp, sizeof temp, "%s/.%s.%ld-%d.tmp", dir, base, (long)getpid (), attempt);
      fd = open (temp, O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
      if (fd < 0 && errno != EEXIST)
        break;
    }
  if (fd < 0)
    {
      status = mmm_setup_save_fail (error, path, "cannot create a file in its folder", errno);
      free (text);
      return status;
    }

  /* Replacing a file keeps its permissions; a new one gets 0666 less umask. */
  struct stat st;
  if (stat (path, &st) == 0 && S_ISREG (st.st_mode))
    (void)fchmod (fd, st.st_mode & 07777);

  status = mmm_setup_write_all (fd, text, strlen (text), path, error);
  free (text);
  if (status == MMM_OK && fsync (fd) != 0)
    status = mmm_setup_save_fail (error, path, "cannot sync", errno);
  if (close (fd) != 0 && status == MMM_OK)
    status = mmm_setup_save_fail (error, path, "cannot write", errno);
  if (status == MMM_OK && rename (temp, path) != 0)
    status = mmm_setup_save_fail (error, path, "cannot replace", errno);
  if (status != MMM_OK)
    {
      unlink (temp);
      return status;
    }

  /* Make the rename itself durable; a folder that cannot be synced (some
     network file systems) still has the complete file. */
  int dir_fd = open (dir, O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (dir_fd >= 0)
    {
      (void)fsync (dir_fd);
      close (dir_fd);
    }
  return MMM_OK;
}
