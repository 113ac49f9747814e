/* The GtkApplication: command-line options (--setup, --screenshot, --size),
 * app-wide actions and accelerators, the style sheet, About. */
#pragma once

#include <gtk/gtk.h>

G_BEGIN_DECLS

#define MMM_APPLICATION_ID "org.mmm.Mmm"

#define MMM_TYPE_APPLICATION (mmm_application_get_type ())
G_DECLARE_FINAL_TYPE (MmmApplication, mmm_application, MMM, APPLICATION, GtkApplication)

MmmApplication *mmm_application_new (void);

/* Exit status decided by the application (screenshot mode: 0 when the image
 * was written, 1 on a load, solve or write error). */
int mmm_application_get_exit_status (MmmApplication *self);

G_END_DECLS
