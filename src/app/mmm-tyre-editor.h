/* The tyres of one axle of a car, or one wheel of a sidecar: .tir file,
 * inflation pressure, friction scale and mirroring. Edits that MmmTyreSpec
 * inside the document's setup. */
#pragma once

#include <gtk/gtk.h>

#include "mmm-document.h"

G_BEGIN_DECLS

/* Which MmmTyreSpec an editor edits: a car's axle or a sidecar's wheel. */
typedef enum
{
  MMM_AXLE_FRONT = 0,     /* car.tyre_front */
  MMM_AXLE_REAR,          /* car.tyre_rear */
  MMM_AXLE_SIDECAR_FRONT, /* sidecar.front.tyre */
  MMM_AXLE_SIDECAR_REAR,  /* sidecar.rear.tyre */
  MMM_AXLE_SIDECAR_SIDE,  /* sidecar.side.tyre */
} MmmAxle;

#define MMM_TYPE_TYRE_EDITOR (mmm_tyre_editor_get_type ())
G_DECLARE_FINAL_TYPE (MmmTyreEditor, mmm_tyre_editor, MMM, TYRE_EDITOR, GtkGrid)

GtkWidget *mmm_tyre_editor_new (MmmDocument *document, MmmAxle axle);

/* Shows the axle's values from the document's setup. */
void mmm_tyre_editor_load (MmmTyreEditor *self);

/* Reads a .tir file and assigns it to the axle. On failure nothing changes,
 * the chooser is marked invalid with the reason and *error is set. */
gboolean mmm_tyre_editor_load_tir (MmmTyreEditor *self, const char *path, GError **error);

/* Marks the file chooser invalid (reason) or valid (NULL). */
void mmm_tyre_editor_mark_file (MmmTyreEditor *self, const char *reason);

G_END_DECLS
