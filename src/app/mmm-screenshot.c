#include "mmm-screenshot.h"

#include <glib/gi18n.h>

gboolean
mmm_screenshot_save (GtkWidget *window, const char *path, GError **error)
{
  g_return_val_if_fail (GTK_IS_WINDOW (window) && gtk_widget_get_realized (window), FALSE);

  /* Lay out pending changes (new KPI texts) now, as the next frame would:
   * drawing needs a current allocation. */
  gtk_container_check_resize (GTK_CONTAINER (window));
  int width = gtk_widget_get_allocated_width (window);
  int height = gtk_widget_get_allocated_height (window);
  /* Drawing the widget tree, rather than reading the X server back, gives the
   * same picture whether or not the window is covered or on screen. */
  cairo_surface_t *surface = cairo_image_surface_create (CAIRO_FORMAT_ARGB32, width, height);
  cairo_t *cr = cairo_create (surface);
  gtk_widget_draw (window, cr);
  cairo_destroy (cr);
  cairo_status_t status = cairo_surface_write_to_png (surface, path);
  cairo_surface_destroy (surface);
  if (status != CAIRO_STATUS_SUCCESS)
    {
      g_set_error (error, G_IO_ERROR, G_IO_ERROR_FAILED, _ ("Could not write %s: %s"), path,
                   cairo_status_to_string (status));
      return FALSE;
    }
  return TRUE;
}
