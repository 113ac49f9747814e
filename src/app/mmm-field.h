/* Table-driven binding between a panel's spin buttons and the numbers of the
 * setup, so a panel with forty inputs lists them once instead of writing forty
 * handlers. Each row names the template child by its offset in the panel's
 * instance struct (no string look-up) and the setup value by its offset in
 * MmmSetup, with the unit conversion between them. */
#pragma once

#include <gtk/gtk.h>

#include "mmm-document.h"
#include "mmm-units.h"

G_BEGIN_DECLS

typedef enum
{
  MMM_FIELD_DOUBLE = 0,
  MMM_FIELD_INT,
} MmmFieldType;

typedef struct
{
  gsize widget_offset; /* G_STRUCT_OFFSET (Panel, some_spin): a GtkSpinButton * member */
  gsize setup_offset;  /* offsetof (MmmSetup, car.mass_kg) */
  MmmFieldType type;
  MmmUnit unit;
  const char *key; /* the setup key mmm_setup_validate reports, for marks */
} MmmFieldSpec;

#define MMM_FIELD_SPIN(panel, setup, spin, member, field_type, field_unit, field_key)              \
  {                                                                                                \
    G_STRUCT_OFFSET (panel, spin), G_STRUCT_OFFSET (setup, member), field_type, field_unit,        \
        field_key                                                                                  \
  }

/* Connects "value-changed" of every row's spin button: the value is converted
 * to SI, written into document's setup and mmm_document_changed is called. */
void mmm_field_connect (gpointer panel, const MmmFieldSpec *specs, guint n_specs,
                        MmmDocument *document);

/* Shows the setup's values in every row, without writing them back. */
void mmm_field_load (gpointer panel, const MmmFieldSpec *specs, guint n_specs,
                     const MmmSetup *setup);

/* Marks the row whose key is `key` as invalid with `reason` as its tooltip.
 * Returns TRUE when this table has such a row. */
gboolean mmm_field_mark_invalid (gpointer panel, const MmmFieldSpec *specs, guint n_specs,
                                 const char *key, const char *reason);

/* The spin button of the row for setup key `key`, or NULL. */
GtkSpinButton *mmm_field_lookup (gpointer panel, const MmmFieldSpec *specs, guint n_specs,
                                 const char *key);

/* Removes every mark set by mmm_field_mark_invalid. */
void mmm_field_clear_marks (gpointer panel, const MmmFieldSpec *specs, guint n_specs);

/* Marks or unmarks one widget: the "error" style class plus the reason as its
 * tooltip (NULL reason = valid). Shared by panels for non-table inputs. */
void mmm_field_set_widget_invalid (GtkWidget *widget, const char *reason);

G_END_DECLS
