/* Exports: PNG read back at its size, SVG well-formed at its size (xmllint when installed),
 * PDF page count and size (pdfinfo when installed), multi-page PDFs, and errors. */
#include "mmm-test.h"

#include <string.h>

#include "mmm-plot.h"
#include "plot-test-util.h"

/* Runs a command and returns its standard output (at most size − 1 bytes) or "" . */
static int
test_run (const char *cmd, char *out, size_t size)
{
  out[0] = '\0';
  FILE *p = popen (cmd, "r");
  if (!p)
    return -1;
  size_t n = fread (out, 1, size - 1, p);
  out[n] = '\0';
  return pclose (p);
}

static bool
test_have (const char *env)
{
  const char *v = getenv (env);
  return v && *v;
}

/* Pages and the size of page 1 (pt) as pdfinfo reports them; false without pdfinfo. */
static bool
test_pdfinfo (const char *path, int *pages, double *w, double *h)
{
  if (!test_have ("MMM_PDFINFO"))
    return false;
  char cmd[8192], out[8192];
  snprintf (cmd, sizeof cmd, "'%s' '%s' 2>&1", getenv ("MMM_PDFINFO"), path);
  MMM_CHECK (test_run (cmd, out, sizeof out) == 0);
  const char *p = strstr (out, "Pages:");
  const char *s = strstr (out, "Page size:");
  MMM_CHECK_MSG (p && s, "pdfinfo said: %s", out);
  if (!p || !s)
    return false;
  *pages = atoi (p + 6);
  MMM_CHECK (sscanf (s + 10, " %lf x %lf", w, h) == 2);
  return true;
}

static void
test_single (const MmmPlotSource *src, const char *stem, int w, int h)
{
  char path[4096], name[256];
  MmmError err = { 0 };

  snprintf (name, sizeof name, "%s.png", stem);
  test_out_path (path, sizeof path, name);
  MMM_CHECK (mmm_plot_export (src, MMM_PLOT_FORMAT_PNG, path, w, h, &err) == MMM_OK);
  cairo_surface_t *png = cairo_image_surface_create_from_png (path);
  MMM_CHECK (cairo_surface_status (png) == CAIRO_STATUS_SUCCESS);
  MMM_CHECK (cairo_image_surface_get_width (png) == w && cairo_image_surface_get_height (png) == h);
  /* An opaque page, not a transparent one. */
  MMM_CHECK (test_pixel (png, 1, 1).a == 1.0);
  cairo_surface_destroy (png);

  snprintf (name, sizeof name, "%s.svg", stem);
  test_out_path (path, sizeof path, name);
  MMM_CHECK (mmm_plot_export (src, MMM_PLOT_FORMAT_SVG, path, w, h, &err) == MMM_OK);
  FILE *f = fopen (path, "rb");
  MMM_CHECK (f != NULL);
  if (f)
    {
      char head[1024] = "";
      size_t n = fread (head, 1, sizeof head - 1, f);
      head[n] = '\0';
      fclose (f);
      char want[128];
      snprintf (want, sizeof want, "width=\"%dpx\" height=\"%dpx\"", w, h);
      MMM_CHECK_MSG (strncmp (head, "<?xml", 5) == 0 && strstr (head, "<svg"), "%s: %.80s", path,
                     head);
      MMM_CHECK_MSG (strstr (head, want) != NULL, "%s has no %s", path, want);
    }
  if (test_have ("MMM_XMLLINT"))
    {
      char cmd[8192], out[4096];
      snprintf (cmd, sizeof cmd, "'%s' --noout '%s' 2>&1", getenv ("MMM_XMLLINT"), path);
      MMM_CHECK_MSG (test_run (cmd, out, sizeof out) == 0, "xmllint: %s", out);
    }

  snprintf (name, sizeof name, "%s.pdf", stem);
  test_out_path (path, sizeof path, name);
  MMM_CHECK (mmm_plot_export (src, MMM_PLOT_FORMAT_PDF, path, w, h, &err) == MMM_OK);
  int pages;
  double pw, ph;
  if (test_pdfinfo (path, &pages, &pw, &ph))
    {
      MMM_CHECK (pages == 1);
      MMM_CHECK_CLOSE (pw, w, 0, 0.5);
      MMM_CHECK_CLOSE (ph, h, 0, 0.5);
    }
}

typedef struct
{
  MmmPlotSource sources[3];
  int calls;
  int stop_at;
} TestReport;

static bool
test_page_cb (cairo_t *cr, double width_pt, double height_pt, int page, void *user_data)
{
  TestReport *r = user_data;
  r->calls++;
  if (page == r->stop_at)
    return false;
  mmm_plot_draw (&r->sources[page % 3], cr, (int)width_pt, (int)height_pt);
  return true;
}

static void
test_report (MmmPlotSource sources[3])
{
  char path[4096];
  MmmError err = { 0 };
  TestReport r = { { sources[0], sources[1], sources[2] }, 0, -1 };
  test_out_path (path, sizeof path, "report.pdf");
  /* A4 landscape. */
  MMM_CHECK (
      mmm_plot_export_pdf_pages (path, "mmm report", 841.89, 595.28, 4, test_page_cb, &r, &err)
      == MMM_OK);
  MMM_CHECK (r.calls == 4);
  int pages;
  double pw, ph;
  if (test_pdfinfo (path, &pages, &pw, &ph))
    {
      MMM_CHECK_MSG (pages == 4, "%d pages", pages);
      MMM_CHECK_CLOSE (pw, 841.89, 0, 0.5);
      MMM_CHECK_CLOSE (ph, 595.28, 0, 0.5);
    }
  /* Cancelled on page 2: an error, and no half-written file left behind. */
  test_out_path (path, sizeof path, "report-cancelled.pdf");
  r.calls = 0;
  r.stop_at = 1;
  MMM_CHECK (mmm_plot_export_pdf_pages (path, NULL, 595.0, 842.0, 3, test_page_cb, &r, &err)
             == MMM_ERROR_CANCELLED);
  MMM_CHECK (r.calls == 2);
  FILE *f = fopen (path, "rb");
  MMM_CHECK (f == NULL);
  if (f)
    fclose (f);
  MMM_CHECK (mmm_plot_export_pdf_pages (path, NULL, 595.0, 842.0, 0, test_page_cb, &r, &err)
             == MMM_ERROR_RANGE);
}

static void
test_errors (const MmmPlotSource *src)
{
  MmmError err = { 0 };
  MMM_CHECK (mmm_plot_export (src, MMM_PLOT_FORMAT_PNG, "/nonexistent-dir/x.png", 100, 100, &err)
             == MMM_ERROR_IO);
  MMM_CHECK (strstr (err.file, "nonexistent") != NULL && err.message[0] != '\0');
  MMM_CHECK (mmm_plot_export (src, MMM_PLOT_FORMAT_PDF, "/nonexistent-dir/x.pdf", 100, 100, &err)
             == MMM_ERROR_IO);
  MMM_CHECK (mmm_plot_export (src, MMM_PLOT_FORMAT_SVG, "/nonexistent-dir/x.svg", 100, 100, &err)
             == MMM_ERROR_IO);
  MMM_CHECK (mmm_plot_export (src, MMM_PLOT_FORMAT_PNG, "x.png", 0, 100, &err) == MMM_ERROR_RANGE);
  MMM_CHECK (mmm_plot_export (src, MMM_PLOT_FORMAT_PNG, "", 10, 10, &err) == MMM_ERROR_MISSING);
  MMM_CHECK (mmm_plot_export (src, MMM_PLOT_FORMAT_COUNT, "x.png", 10, 10, &err)
             == MMM_ERROR_UNSUPPORTED);
  MmmPlotFormat fmt;
  MMM_CHECK (mmm_plot_format_from_name ("SVG", &fmt, &err) == MMM_OK && fmt == MMM_PLOT_FORMAT_SVG);
  MMM_CHECK (mmm_plot_format_from_name ("out/mmd.pdf", &fmt, &err) == MMM_OK
             && fmt == MMM_PLOT_FORMAT_PDF);
  MMM_CHECK (mmm_plot_format_from_name ("jpeg", &fmt, &err) == MMM_ERROR_UNSUPPORTED);
  MMM_CHECK (mmm_plot_kind_from_name ("beta") == MMM_PLOT_KIND_BETA);
  MMM_CHECK (mmm_plot_kind_from_name ("nope") == MMM_PLOT_KIND_COUNT);
  MMM_CHECK (strcmp (mmm_plot_kind_name (MMM_PLOT_KIND_MMD), "mmd") == 0);
}

int
main (void)
{
  MmmPlotSynth synth;
  MMM_CHECK (mmm_plot_synth_init (&synth, 21, 17, 100.0 / 3.6, 1.0));
  MmmPlotDiagram d = { .runs = &synth.run, .n_runs = 1 };
  double x[3] = { 0, 1, 2 }, y[3] = { 0, 1, 0 };
  MmmPlotSeries series = { "triangle", x, y, 3 };
  MmmPlotCurves curves = {
    .title = "curves", .x_label = "x (m)", .y_label = "y (m)", .series = &series, .n_series = 1
  };
  MmmPlotSource sources[3] = {
    { .kind = MMM_PLOT_KIND_MMD, .diagram = &d },
    { .kind = MMM_PLOT_KIND_SI, .diagram = &d },
    { .kind = MMM_PLOT_KIND_CURVES, .curves = &curves },
  };
  test_single (&sources[0], "export-mmd", 1280, 800);
  test_single (&sources[1], "export-si", 1000, 700);
  test_single (&sources[2], "export-curves", 640, 480);
  test_report (sources);
  test_errors (&sources[0]);
  mmm_plot_synth_clear (&synth);
  test_release_fonts ();
  return mmm_test_finish ();
}
