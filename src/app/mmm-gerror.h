/* The one place where the core's MmmError becomes a GError (STYLE.md: convert
 * once, at the GUI boundary). The GError code is the MmmStatus; the message
 * keeps the mark "file:line:column: field: message" so dialogs name line and key. */
#pragma once

#include <glib.h>

#include "mmm-error.h"

#define MMM_GERROR (mmm_gerror_quark ())

GQuark mmm_gerror_quark (void);

/* Sets *error from the core record (no-op when error is NULL). */
void mmm_gerror_from_core (GError **error, const MmmError *core_error);
