#include "mmm-screenshot.h"

#include <glib/gi18n.h>

void
mmm_screenshot_get_frame (GtkWidget *window, GdkRectangle *frame)
{
  g_return_if_fail (GTK_IS_WINDOW (window) && frame != NULL);

  *frame = (GdkRectangle){ 0, 0, gtk_widget_get_allocated_width (window),
                           gtk_widget_get_allocated_height (window) };
  GtkWidget *child = gtk_bin_get_child (GTK_BIN (window));
  if (child == NULL || !gtk_widget_get_visible (child))
    return;
  int cx = 0, cy = 0;
  gtk_widget_translate_coordinates (child, window, 0, 0, &cx, &cy);
  int top = cy;
  GtkWidget *titlebar = gtk_window_get_titlebar (GTK_WINDOW (window));
  if (titlebar != NULL && gtk_widget_get_visible (titlebar))
    {
      int tx = 0, ty = 0;
      gtk_widget_translate_coordinates (titlebar, window, 0, 0, &tx, &ty);
      top = MIN (ty, cy);
    }
  *frame = (GdkRectangle){ cx, top, gtk_widget_get_allocated_width (child),
                           cy + gtk_widget_get_allocated_height (child) - top };
}

void
mmm_screenshot_set_outer_size (GtkWindow *window, int width, int height)
{
  g_return_if_fail (GTK_IS_WINDOW (window));

  GtkWidget *titlebar = gtk_window_get_titlebar (window);
  int titlebar_height = 0;
  if (titlebar != NULL && gtk_widget_get_visible (titlebar))
    gtk_widget_get_preferred_height (titlebar, NULL, &titlebar_height);
  gtk_window_set_default_size (window, width, MAX (1, height - titlebar_height));
}

gboolean
mmm_screenshot_save (GtkWidget *window, const char *path, GError **error)
{
  g_return_val_if_fail (GTK_IS_WINDOW (window) && gtk_widget_get_realized (window), FALSE);

  /* Lay out pending changes (new KPI texts) now, as the next frame would:
   * drawing needs a current allocation. */
  gtk_container_check_resize (GTK_CONTAINER (window));
  GdkRectangle frame;
  mmm_screenshot_get_frame (window, &frame);
  /* Drawing the widget tree, rather than reading the X server back, gives the
   * same picture whether or not the window is covered or on screen. */
  cairo_surface_t *surface
      = cairo_image_surface_create (CAIRO_FORMAT_ARGB32, frame.width, frame.height);
  cairo_t *cr = cairo_create (surface);
  cairo_translate (cr, -frame.x, -frame.y);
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
