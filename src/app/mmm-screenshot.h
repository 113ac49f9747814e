#pragma once

#include <gtk/gtk.h>

G_BEGIN_DECLS

/* Saves the window's frame (header bar and content, without the client-side
 * shadow or resize border) as a PNG at path. */
gboolean mmm_screenshot_save (GtkWidget *window, const char *path, GError **error);

/* The window's frame in its own coordinates: the header bar and the content,
 * without the client-side shadow or resize border that GTK adds around them.
 * Needs a current allocation. */
void mmm_screenshot_get_frame (GtkWidget *window, GdkRectangle *frame);

/* Sets the default size so that the frame (header bar included, shadow
 * excluded) is width × height px: GTK 3's default size leaves out the
 * client-side title bar. Call before the window is shown. */
void mmm_screenshot_set_outer_size (GtkWindow *window, int width, int height);

G_END_DECLS
