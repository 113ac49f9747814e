#include "mmm-document.h"

#include <string.h>

#include <glib/gi18n.h>

struct _MmmDocument
{
  GObject parent_instance;

  MmmSetup setup;
  char *path;
  gboolean modified;
};

G_DEFINE_FINAL_TYPE (MmmDocument, mmm_document, G_TYPE_OBJECT)

enum
{
  PROP_0,
  PROP_PATH,
  PROP_MODIFIED,
  N_PROPS
};

enum
{
  SIGNAL_CHANGED,
  SIGNAL_REPLACED,
  N_SIGNALS
};

static GParamSpec *mmm_document_props[N_PROPS];
static guint mmm_document_signals[N_SIGNALS];

static void
mmm_document_finalize (GObject *object)
{
  MmmDocument *self = MMM_DOCUMENT (object);

  mmm_setup_clear (&self->setup);
  g_free (self->path);
  G_OBJECT_CLASS (mmm_document_parent_class)->finalize (object);
}

static void
mmm_document_get_property (GObject *object, guint prop_id, GValue *value, GParamSpec *pspec)
{
  MmmDocument *self = MMM_DOCUMENT (object);

  switch (prop_id)
    {
    case PROP_PATH: g_value_set_string (value, self->path); break;
    case PROP_MODIFIED: g_value_set_boolean (value, self->modified); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
    }
}

static void
mmm_document_set_property (GObject *object, guint prop_id, const GValue *value, GParamSpec *pspec)
{
  MmmDocument *self = MMM_DOCUMENT (object);

  switch (prop_id)
    {
    case PROP_PATH: mmm_document_set_path (self, g_value_get_string (value)); break;
    case PROP_MODIFIED: mmm_document_set_modified (self, g_value_get_boolean (value)); break;
    default: G_OBJECT_WARN_INVALID_PROPERTY_ID (object, prop_id, pspec);
    }
}

static void
mmm_document_class_init (MmmDocumentClass *klass)
{
  GObjectClass *object_class = G_OBJECT_CLASS (klass);

  object_class->finalize = mmm_document_finalize;
  object_class->get_property = mmm_document_get_property;
  object_class->set_property = mmm_document_set_property;

  mmm_document_props[PROP_PATH]
      = g_param_spec_string ("path", NULL, NULL, NULL,
                             G_PARAM_READWRITE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  mmm_document_props[PROP_MODIFIED]
      = g_param_spec_boolean ("modified", NULL, NULL, FALSE,
                              G_PARAM_READWRITE | G_PARAM_EXPLICIT_NOTIFY | G_PARAM_STATIC_STRINGS);
  g_object_class_install_properties (object_class, N_PROPS, mmm_document_props);

  mmm_document_signals[SIGNAL_CHANGED] = g_signal_new (
      "changed", G_TYPE_FROM_CLASS (klass), G_SIGNAL_RUN_LAST, 0, NULL, NULL, NULL, G_TYPE_NONE, 0);
  mmm_document_signals[SIGNAL_REPLACED]
      = g_signal_new ("replaced", G_TYPE_FROM_CLASS (klass), G_SIGNAL_RUN_LAST, 0, NULL, NULL, NULL,
                      G_TYPE_NONE, 0);
}

static void
mmm_document_init (MmmDocument *self)
{
  mmm_setup_init (&self->setup);
}

MmmDocument *
mmm_document_new (void)
{
  return g_object_new (MMM_TYPE_DOCUMENT, NULL);
}

const MmmSetup *
mmm_document_get_setup (MmmDocument *self)
{
  g_return_val_if_fail (MMM_IS_DOCUMENT (self), NULL);
  return &self->setup;
}

MmmSetup *
mmm_document_edit (MmmDocument *self)
{
  g_return_val_if_fail (MMM_IS_DOCUMENT (self), NULL);
  return &self->setup;
}

void
mmm_document_changed (MmmDocument *self)
{
  g_return_if_fail (MMM_IS_DOCUMENT (self));
  mmm_document_set_modified (self, TRUE);
  g_signal_emit (self, mmm_document_signals[SIGNAL_CHANGED], 0);
}

void
mmm_document_take_setup (MmmDocument *self, MmmSetup *setup, const char *path)
{
  g_return_if_fail (MMM_IS_DOCUMENT (self));
  g_return_if_fail (setup != NULL);

  mmm_setup_clear (&self->setup);
  self->setup = *setup;
  /* The notes pointer now belongs to the document: leave the caller nothing to free. */
  memset (setup, 0, sizeof *setup);

  mmm_document_set_path (self, path);
  mmm_document_set_modified (self, FALSE);
  g_signal_emit (self, mmm_document_signals[SIGNAL_REPLACED], 0);
}

const char *
mmm_document_get_path (MmmDocument *self)
{
  g_return_val_if_fail (MMM_IS_DOCUMENT (self), NULL);
  return self->path;
}

void
mmm_document_set_path (MmmDocument *self, const char *path)
{
  g_return_if_fail (MMM_IS_DOCUMENT (self));
  if (g_strcmp0 (self->path, path) == 0)
    return;
  g_free (self->path);
  self->path = g_strdup (path);
  g_object_notify_by_pspec (G_OBJECT (self), mmm_document_props[PROP_PATH]);
}

gboolean
mmm_document_get_modified (MmmDocument *self)
{
  g_return_val_if_fail (MMM_IS_DOCUMENT (self), FALSE);
  return self->modified;
}

void
mmm_document_set_modified (MmmDocument *self, gboolean modified)
{
  g_return_if_fail (MMM_IS_DOCUMENT (self));
  modified = !!modified;
  if (self->modified == modified)
    return;
  self->modified = modified;
  g_object_notify_by_pspec (G_OBJECT (self), mmm_document_props[PROP_MODIFIED]);
}

char *
mmm_document_dup_display_name (MmmDocument *self)
{
  g_return_val_if_fail (MMM_IS_DOCUMENT (self), NULL);
  if (self->path != NULL)
    return g_path_get_basename (self->path);
  if (self->setup.name[0] != '\0')
    return g_strdup (self->setup.name);
  return g_strdup (_ ("Untitled setup"));
}
