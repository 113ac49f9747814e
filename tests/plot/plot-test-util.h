/* Helpers of the plot tests: image surfaces, pixel reads, output paths. */
#pragma once

#include <cairo.h>
#include <fontconfig/fontconfig.h>
#include <pango/pangocairo.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct
{
  double r, g, b, a; /* straight (not premultiplied) 0..1 */
} TestPixel;

static inline cairo_surface_t *
test_surface (int width, int height)
{
  return cairo_image_surface_create (CAIRO_FORMAT_ARGB32, width, height);
}

static inline TestPixel
test_pixel (cairo_surface_t *surface, int x, int y)
{
  cairo_surface_flush (surface);
  int w = cairo_image_surface_get_width (surface), h = cairo_image_surface_get_height (surface);
  if (x < 0 || y < 0 || x >= w || y >= h)
    return (TestPixel){ 0, 0, 0, 0 };
  const unsigned char *data = cairo_image_surface_get_data (surface);
  int stride = cairo_image_surface_get_stride (surface);
  uint32_t p = *(const uint32_t *)(data + (size_t)y * stride + 4 * (size_t)x);
  double a = ((p >> 24) & 0xff) / 255.0;
  if (a == 0.0)
    return (TestPixel){ 0, 0, 0, 0 };
  return (TestPixel){ ((p >> 16) & 0xff) / 255.0 / a, ((p >> 8) & 0xff) / 255.0 / a,
                      (p & 0xff) / 255.0 / a, a };
}

/* Where a test writes its pictures: $MMM_PLOT_OUT_DIR (the build folder) or ".". */
static inline void
test_out_path (char *buf, size_t size, const char *name)
{
  const char *dir = getenv ("MMM_PLOT_OUT_DIR");
  snprintf (buf, size, "%s/%s", dir && *dir ? dir : ".", name);
}

static inline void
test_write_png (cairo_surface_t *surface, const char *name)
{
  char path[4096];
  test_out_path (path, sizeof path, name);
  if (cairo_surface_write_to_png (surface, path) != CAIRO_STATUS_SUCCESS)
    fprintf (stderr, "cannot write %s\n", path);
}

/* Dark, opaque pixels (text, lines) in the rectangle. */
static inline long
test_count_dark (cairo_surface_t *surface, int x0, int y0, int x1, int y1)
{
  long n = 0;
  for (int y = y0; y < y1; y++)
    for (int x = x0; x < x1; x++)
      {
        TestPixel p = test_pixel (surface, x, y);
        n += p.a > 0.5 && p.r + p.g + p.b < 1.2;
      }
  return n;
}

/* Frees the process-wide font caches (Pango's font map, cairo's and fontconfig's static data)
 * so LeakSanitizer reports only what the plot code itself leaked. */
static inline void
test_release_fonts (void)
{
  pango_cairo_font_map_set_default (NULL);
  cairo_debug_reset_static_data ();
  FcFini ();
}
