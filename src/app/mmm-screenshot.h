/* A PNG of a window as it is on screen, for --screenshot and the GUI tests. */
#pragma once

#include <gtk/gtk.h>

G_BEGIN_DECLS

/* Renders window (realized, allocated) into a PNG at path. */
gboolean mmm_screenshot_save (GtkWidget *window, const char *path, GError **error);

G_END_DECLS
