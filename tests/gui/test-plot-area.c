/* The plot widget's interactions under Xvfb, with synthetic pointer events:
 * hover reads out the nearest point, scroll zooms, drag pans, double-click
 * resets. Checked by comparing renderings, not by their look. */
#include <gtk/gtk.h>
#include <string.h>

#include "mmm-i18n.h"
#include "mmm-plot-area.h"
#include "mmm-run.h"

static int failures;

#define CHECK(cond, ...)                                                                           \
  do                                                                                               \
    {                                                                                              \
      if (!(cond))                                                                                 \
        {                                                                                          \
          failures++;                                                                              \
          g_printerr ("%s:%d: check failed: %s: ", __FILE__, __LINE__, #cond);                     \
          g_printerr (__VA_ARGS__);                                                                \
          g_printerr ("\n");                                                                       \
        }                                                                                          \
    }                                                                                              \
  while (0)

static void
pump (void)
{
  for (int i = 0; i < 50 && g_main_context_iteration (NULL, FALSE); i++)
    ;
}

static cairo_surface_t *
render (GtkWidget *widget)
{
  cairo_surface_t *s
      = cairo_image_surface_create (CAIRO_FORMAT_ARGB32, gtk_widget_get_allocated_width (widget),
                                    gtk_widget_get_allocated_height (widget));
  cairo_t *cr = cairo_create (s);
  gtk_widget_draw (widget, cr);
  cairo_destroy (cr);
  cairo_surface_flush (s);
  return s;
}

static gboolean
same (cairo_surface_t *a, cairo_surface_t *b)
{
  int h = cairo_image_surface_get_height (a);
  int stride = cairo_image_surface_get_stride (a);

  return cairo_image_surface_get_width (a) == cairo_image_surface_get_width (b)
         && h == cairo_image_surface_get_height (b)
         && memcmp (cairo_image_surface_get_data (a), cairo_image_surface_get_data (b),
                    (size_t)stride * h)
                == 0;
}

static GdkEvent *
pointer_event (GtkWidget *widget, GdkEventType type, double x, double y)
{
  GdkEvent *event = gdk_event_new (type);
  GdkSeat *seat = gdk_display_get_default_seat (gtk_widget_get_display (widget));

  gdk_event_set_device (event, gdk_seat_get_pointer (seat));
  switch (type)
    {
    case GDK_MOTION_NOTIFY:
      event->motion.window = g_object_ref (gtk_widget_get_window (widget));
      event->motion.x = x;
      event->motion.y = y;
      break;
    case GDK_BUTTON_PRESS:
    case GDK_2BUTTON_PRESS:
    case GDK_BUTTON_RELEASE:
      event->button.window = g_object_ref (gtk_widget_get_window (widget));
      event->button.x = x;
      event->button.y = y;
      event->button.button = GDK_BUTTON_PRIMARY;
      break;
    case GDK_SCROLL:
      event->scroll.window = g_object_ref (gtk_widget_get_window (widget));
      event->scroll.x = x;
      event->scroll.y = y;
      event->scroll.direction = GDK_SCROLL_UP;
      break;
    default: break;
    }
  return event;
}

static void
send (GtkWidget *widget, GdkEventType type, double x, double y)
{
  GdkEvent *event = pointer_event (widget, type, x, y);
  gtk_widget_event (widget, event);
  gdk_event_free (event);
  pump ();
}

int
main (int argc, char **argv)
{
  char setup_path[4096];
  MmmRunResult run;
  MmmError error = { 0 };

  mmm_i18n_init ();
  gtk_init (&argc, &argv);
  g_snprintf (setup_path, sizeof setup_path, "%s/setups/fsae.yaml", g_getenv ("MMM_DATADIR"));
  if (mmm_run_setup_file (setup_path, NULL, &run, &error) != MMM_OK)
    {
      g_printerr ("cannot run %s: %s\n", setup_path, error.message);
      return 1;
    }
  g_autoptr (GError) result_error = NULL;
  g_autoptr (MmmResult) result = mmm_result_new (&run, NULL, 0.0, &result_error);
  if (result == NULL)
    {
      g_printerr ("cannot make the result: %s\n", result_error->message);
      return 1;
    }

  GtkWidget *window = gtk_window_new (GTK_WINDOW_TOPLEVEL);
  GtkWidget *area = mmm_plot_area_new (MMM_PLOT_KIND_MMD);
  gtk_window_set_default_size (GTK_WINDOW (window), 800, 600);
  gtk_container_add (GTK_CONTAINER (window), area);
  gtk_widget_show_all (window);
  mmm_plot_area_set_results (MMM_PLOT_AREA (area), result, NULL);
  for (int i = 0; i < 20; i++)
    {
      g_usleep (10000);
      pump ();
    }
  int w = gtk_widget_get_allocated_width (area), h = gtk_widget_get_allocated_height (area);
  CHECK (w > 300 && h > 200, "area %d × %d", w, h);

  cairo_surface_t *home = render (area);

  /* Hover: the read-out names the nearest grid point. */
  send (area, GDK_MOTION_NOTIFY, w * 0.5, h * 0.5);
  const char *readout = mmm_plot_area_get_readout (MMM_PLOT_AREA (area));
  CHECK (g_str_has_prefix (readout, "δ ") && strstr (readout, "N·m") != NULL, "readout '%s'",
         readout);

  /* Scroll zooms about the pointer. */
  send (area, GDK_SCROLL, w * 0.5, h * 0.5);
  send (area, GDK_SCROLL, w * 0.5, h * 0.5);
  cairo_surface_t *zoomed = render (area);
  CHECK (!same (home, zoomed), "scrolling did not zoom");

  /* Drag pans. */
  send (area, GDK_BUTTON_PRESS, w * 0.5, h * 0.5);
  send (area, GDK_MOTION_NOTIFY, w * 0.5 + 60, h * 0.5 + 40);
  send (area, GDK_BUTTON_RELEASE, w * 0.5 + 60, h * 0.5 + 40);
  cairo_surface_t *panned = render (area);
  CHECK (!same (zoomed, panned), "dragging did not pan");

  /* Double-click resets; leaving removes the crosshair, so the picture is home's. */
  send (area, GDK_BUTTON_PRESS, w * 0.5, h * 0.5);
  send (area, GDK_2BUTTON_PRESS, w * 0.5, h * 0.5);
  send (area, GDK_BUTTON_RELEASE, w * 0.5, h * 0.5);
  GdkEvent *leave = gdk_event_new (GDK_LEAVE_NOTIFY);
  leave->crossing.window = g_object_ref (gtk_widget_get_window (area));
  gtk_widget_event (area, leave);
  gdk_event_free (leave);
  pump ();
  cairo_surface_t *reset = render (area);
  CHECK (same (home, reset), "double-click did not return to the home view");
  CHECK (mmm_plot_area_get_readout (MMM_PLOT_AREA (area))[0] == '\0', "read-out after leaving");

  cairo_surface_destroy (home);
  cairo_surface_destroy (zoomed);
  cairo_surface_destroy (panned);
  cairo_surface_destroy (reset);
  gtk_widget_destroy (window);
  g_print ("plot-area: %d failed checks\n", failures);
  return failures == 0 ? 0 : 1;
}
