/* What the scenarios of test-gui share (test-gui.c, test-gui-sidecar.c). */
#pragma once

#include <gtk/gtk.h>

#include "mmm-window.h"

#define TEST_WIDTH 1366
#define TEST_HEIGHT 768
#define TEST_TIMEOUT_S 120

extern int test_failures;

#define CHECK(cond, ...)                                                                           \
  do                                                                                               \
    {                                                                                              \
      if (!(cond))                                                                                 \
        {                                                                                          \
          test_failures++;                                                                         \
          g_printerr ("%s:%d: check failed: %s: ", __FILE__, __LINE__, #cond);                     \
          g_printerr (__VA_ARGS__);                                                                \
          g_printerr ("\n");                                                                       \
        }                                                                                          \
    }                                                                                              \
  while (0)

typedef struct
{
  MmmWindow *window;
  int results;  /* "result-changed" emissions */
  int failures; /* "run-failed" emissions */
} TestState;

/* Iterates the main loop until *counter exceeds before, or the timeout. */
gboolean test_wait_for_count (const int *counter, int before, double timeout_s);
void test_pump (double seconds);
cairo_surface_t *test_render (GtkWidget *widget);
/* Fraction of pixels that differ between two renderings of one widget. */
double test_difference (cairo_surface_t *a, cairo_surface_t *b);
void test_save_failure_image (cairo_surface_t *surface, const char *name);
/* name in the test output folder (free with g_free). */
char *test_output_path (const char *name);
/* Saves a screenshot as name and checks the N–Ay diagram's gradients in it. */
void test_screenshot_shows_diagram (MmmWindow *window, const char *name);
/* Checks that the window's frame, header bar included, fits TEST_WIDTH × TEST_HEIGHT. */
void test_window_fits_screen (MmmWindow *window);

/* test-gui-sidecar.c */
void test_sidecar_scenario (TestState *state);
