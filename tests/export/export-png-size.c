/* export-png-size FILE.png: prints "WIDTH HEIGHT" of a PNG read back with cairo; exits 1 when
 * cairo cannot read it (not a PNG, truncated). */
#include <cairo.h>
#include <stdio.h>

int
main (int argc, char **argv)
{
  if (argc != 2)
    {
      fprintf (stderr, "usage: export-png-size FILE.png\n");
      return 2;
    }
  cairo_surface_t *s = cairo_image_surface_create_from_png (argv[1]);
  int status = cairo_surface_status (s) == CAIRO_STATUS_SUCCESS ? 0 : 1;
  if (status == 0)
    printf ("%d %d\n", cairo_image_surface_get_width (s), cairo_image_surface_get_height (s));
  else
    fprintf (stderr, "%s: %s\n", argv[1], cairo_status_to_string (cairo_surface_status (s)));
  cairo_surface_destroy (s);
  return status;
}
