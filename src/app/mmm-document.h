/* The setup a window edits: one MmmSetup, the file it belongs to and whether it
 * has unsaved edits. Panels write into it and call mmm_document_changed; the
 * window listens to "changed" (re-validate, live re-run) and "replaced" (a new
 * or opened setup: panels reload every widget). */
#pragma once

#include <glib-object.h>

#include "mmm-setup.h"

G_BEGIN_DECLS

#define MMM_TYPE_DOCUMENT (mmm_document_get_type ())
G_DECLARE_FINAL_TYPE (MmmDocument, mmm_document, MMM, DOCUMENT, GObject)

MmmDocument *mmm_document_new (void);

/* The current setup, owned by the document; valid until the next edit. */
const MmmSetup *mmm_document_get_setup (MmmDocument *self);

/* Writable access for panels; follow every write with mmm_document_changed. */
MmmSetup *mmm_document_edit (MmmDocument *self);

/* Marks the setup modified and emits "changed". */
void mmm_document_changed (MmmDocument *self);

/* Replaces the setup by *setup (its contents are moved in and *setup is left
 * zeroed), remembers path (NULL for an unsaved setup), clears "modified" and
 * emits "replaced". */
void mmm_document_take_setup (MmmDocument *self, MmmSetup *setup, const char *path);

/* The file of the setup, NULL when never saved. */
const char *mmm_document_get_path (MmmDocument *self);
void mmm_document_set_path (MmmDocument *self, const char *path);

gboolean mmm_document_get_modified (MmmDocument *self);
void mmm_document_set_modified (MmmDocument *self, gboolean modified);

/* A name for titles: the file's base name, or "Untitled setup". */
char *mmm_document_dup_display_name (MmmDocument *self);

G_END_DECLS
