/* Exports through cairo's image, SVG and PDF surfaces. */
#include "mmm-plot-export.h"

#include <cairo-pdf.h>
#include <cairo-svg.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <strings.h>

#include "mmm-plot-curves.h"
#include "mmm-plot-mmd.h"
#include "mmm-plot-steady.h"

#define MMM_PLOT_EXPORT_MAX_SIZE 32768

static const char *const mmm_plot_format_names[MMM_PLOT_FORMAT_COUNT] = { "png", "svg", "pdf" };

const char *
mmm_plot_format_name (MmmPlotFormat format)
{
  return format >= 0 && format < MMM_PLOT_FORMAT_COUNT ? mmm_plot_format_names[format] : "";
}

MmmStatus
mmm_plot_format_from_name (const char *name, MmmPlotFormat *format, MmmError *error)
{
  const char *ext = name ? strrchr (name, '.') : NULL;
  const char *word = ext ? ext + 1 : name;
  for (int i = 0; word && i < MMM_PLOT_FORMAT_COUNT; i++)
    if (strcasecmp (word, mmm_plot_format_names[i]) == 0)
      {
        *format = (MmmPlotFormat)i;
        return MMM_OK;
      }
  return mmm_error_set (error, MMM_ERROR_UNSUPPORTED, NULL, 0, 0, "format",
                        "unknown plot format \"%s\" (expected png, svg or pdf)", name ? name : "");
}

void
mmm_plot_draw (const MmmPlotSource *src, cairo_t *cr, int width, int height)
{
  MmmPlotView view;
  if (src->view)
    view = *src->view;
  else
    {
      mmm_plot_view_init (&view);
      switch (src->kind)
        {
        case MMM_PLOT_KIND_MMD: mmm_plot_mmd_autoscale (src->diagram, &view); break;
        case MMM_PLOT_KIND_CURVES: mmm_plot_curves_autoscale (src->curves, &view); break;
        case MMM_PLOT_KIND_SI:
        case MMM_PLOT_KIND_DELTA:
        case MMM_PLOT_KIND_BETA:
        case MMM_PLOT_KIND_COUNT:
        default: mmm_plot_steady_autoscale (src->kind, src->diagram, &view); break;
        }
    }
  switch (src->kind)
    {
    case MMM_PLOT_KIND_MMD:
      mmm_plot_draw_mmd (src->diagram, &view, src->style, cr, width, height);
      break;
    case MMM_PLOT_KIND_CURVES:
      mmm_plot_draw_curves (src->curves, &view, src->style, cr, width, height);
      break;
    case MMM_PLOT_KIND_SI:
    case MMM_PLOT_KIND_DELTA:
    case MMM_PLOT_KIND_BETA:
    case MMM_PLOT_KIND_COUNT:
    default:
      mmm_plot_draw_steady (src->kind, src->diagram, &view, src->style, cr, width, height);
      break;
    }
}

static MmmStatus
mmm_plot_export_cairo_error (MmmError *error, const char *path, cairo_status_t status)
{
  MmmStatus st = status == CAIRO_STATUS_NO_MEMORY ? MMM_ERROR_NOMEM : MMM_ERROR_IO;
  return mmm_error_set (error, st, path, 0, 0, NULL, "cannot write the plot: %s",
                        cairo_status_to_string (status));
}

/* Draws src on surface, finishes it, and reports the first cairo error. */
static MmmStatus
mmm_plot_export_surface (const MmmPlotSource *src, cairo_surface_t *surface, const char *path,
                         int width, int height, MmmError *error)
{
  cairo_status_t status = cairo_surface_status (surface);
  if (status == CAIRO_STATUS_SUCCESS)
    {
      cairo_t *cr = cairo_create (surface);
      mmm_plot_draw (src, cr, width, height);
      cairo_show_page (cr);
      status = cairo_status (cr);
      cairo_destroy (cr);
    }
  cairo_surface_finish (surface);
  if (status == CAIRO_STATUS_SUCCESS)
    status = cairo_surface_status (surface);
  return status == CAIRO_STATUS_SUCCESS ? MMM_OK
                                        : mmm_plot_export_cairo_error (error, path, status);
}

MmmStatus
mmm_plot_export (const MmmPlotSource *src, MmmPlotFormat format, const char *path, int width,
                 int height, MmmError *error)
{
  if (!src || !path || !*path)
    return mmm_error_set (error, MMM_ERROR_MISSING, NULL, 0, 0, "path",
                          "no plot or no output file given");
  if (width < 1 || height < 1 || width > MMM_PLOT_EXPORT_MAX_SIZE
      || height > MMM_PLOT_EXPORT_MAX_SIZE)
    return mmm_error_set (error, MMM_ERROR_RANGE, path, 0, 0, "size",
                          "plot size %d × %d outside 1 … %d", width, height,
                          MMM_PLOT_EXPORT_MAX_SIZE);
  if (src->kind < 0 || src->kind >= MMM_PLOT_KIND_COUNT)
    return mmm_error_set (error, MMM_ERROR_RANGE, path, 0, 0, "kind", "unknown plot kind %d",
                          (int)src->kind);

  cairo_surface_t *surface = NULL;
  MmmStatus st;
  switch (format)
    {
    case MMM_PLOT_FORMAT_PNG:
      {
        surface = cairo_image_surface_create (CAIRO_FORMAT_ARGB32, width, height);
        cairo_status_t status = cairo_surface_status (surface);
        if (status == CAIRO_STATUS_SUCCESS)
          {
            cairo_t *cr = cairo_create (surface);
            mmm_plot_draw (src, cr, width, height);
            status = cairo_status (cr);
            cairo_destroy (cr);
          }
        if (status == CAIRO_STATUS_SUCCESS)
          status = cairo_surface_write_to_png (surface, path);
        st = status == CAIRO_STATUS_SUCCESS ? MMM_OK
                                            : mmm_plot_export_cairo_error (error, path, status);
        break;
      }
    case MMM_PLOT_FORMAT_SVG:
      surface = cairo_svg_surface_create (path, width, height);
      /* Pixels, not points: a 1280 × 800 plot opens in a browser at 1280 × 800. */
      cairo_svg_surface_set_document_unit (surface, CAIRO_SVG_UNIT_PX);
      st = mmm_plot_export_surface (src, surface, path, width, height, error);
      break;
    case MMM_PLOT_FORMAT_PDF:
      surface = cairo_pdf_surface_create (path, width, height);
      cairo_pdf_surface_set_metadata (surface, CAIRO_PDF_METADATA_CREATOR, "mmm");
      st = mmm_plot_export_surface (src, surface, path, width, height, error);
      break;
    case MMM_PLOT_FORMAT_COUNT:
    default:
      return mmm_error_set (error, MMM_ERROR_UNSUPPORTED, path, 0, 0, "format",
                            "unknown plot format %d", (int)format);
    }
  cairo_surface_destroy (surface);
  return st;
}

MmmStatus
mmm_plot_export_pdf_pages (const char *path, const char *title, double width_pt, double height_pt,
                           int n_pages, MmmPlotPageFunc draw, void *user_data, MmmError *error)
{
  if (!path || !*path || !draw)
    return mmm_error_set (error, MMM_ERROR_MISSING, NULL, 0, 0, "path",
                          "no output file or no page function given");
  if (n_pages < 1 || !isfinite (width_pt) || !isfinite (height_pt) || width_pt < 1.0
      || height_pt < 1.0 || width_pt > MMM_PLOT_EXPORT_MAX_SIZE
      || height_pt > MMM_PLOT_EXPORT_MAX_SIZE)
    return mmm_error_set (error, MMM_ERROR_RANGE, path, 0, 0, "pages",
                          "%d pages of %g × %g pt: need at least one page of 1 … %d pt", n_pages,
                          width_pt, height_pt, MMM_PLOT_EXPORT_MAX_SIZE);
  cairo_surface_t *surface = cairo_pdf_surface_create (path, width_pt, height_pt);
  cairo_status_t status = cairo_surface_status (surface);
  bool cancelled = false;
  if (status == CAIRO_STATUS_SUCCESS)
    {
      cairo_pdf_surface_set_metadata (surface, CAIRO_PDF_METADATA_CREATOR, "mmm");
      if (title)
        cairo_pdf_surface_set_metadata (surface, CAIRO_PDF_METADATA_TITLE, title);
      cairo_t *cr = cairo_create (surface);
      for (int p = 0; p < n_pages && status == CAIRO_STATUS_SUCCESS && !cancelled; p++)
        {
          /* Each page starts from a clean state whatever the previous one left. */
          cairo_save (cr);
          cancelled = !draw (cr, width_pt, height_pt, p, user_data);
          cairo_restore (cr);
          cairo_show_page (cr);
          status = cairo_status (cr);
        }
      cairo_destroy (cr);
    }
  cairo_surface_finish (surface);
  if (status == CAIRO_STATUS_SUCCESS)
    status = cairo_surface_status (surface);
  cairo_surface_destroy (surface);
  if (cancelled)
    {
      remove (path);
      return mmm_error_set (error, MMM_ERROR_CANCELLED, path, 0, 0, NULL,
                            "the report was cancelled");
    }
  return status == CAIRO_STATUS_SUCCESS ? MMM_OK
                                        : mmm_plot_export_cairo_error (error, path, status);
}
