/* One plot to a PNG, SVG or PDF file, and multi-page PDF documents (the report).
 *
 * The same renderers draw the widget, the files and the tests; these functions only pick the
 * cairo surface. Sizes: PNG in pixels; SVG in px (CSS pixels, so 1280×800 opens at that size);
 * PDF in points (1/72 in). Errors come back as a status and, when error is not NULL, a
 * message naming the file. */
#pragma once

#include <cairo.h>
#include <stdbool.h>

#include "mmm-error.h"
#include "mmm-plot-axes.h"

typedef enum
{
  MMM_PLOT_FORMAT_PNG = 0,
  MMM_PLOT_FORMAT_SVG,
  MMM_PLOT_FORMAT_PDF,
  MMM_PLOT_FORMAT_COUNT,
} MmmPlotFormat;

/* What to draw: a kind of plot and its data. All pointers borrowed. */
typedef struct
{
  MmmPlotKind kind;
  const MmmPlotDiagram *diagram; /* MMD, SI, DELTA, BETA */
  const MmmPlotCurves *curves;   /* CURVES */
  const MmmPlotView *view;       /* NULL: autoscaled to the data */
  const MmmPlotStyle *style;     /* NULL: defaults */
} MmmPlotSource;

/* Draws src into cr on a width × height page (any surface): the renderer for src->kind. */
void mmm_plot_draw (const MmmPlotSource *src, cairo_t *cr, int width, int height);

/* "png", "svg", "pdf" (any case), or a path ending in one of them after a dot. */
MmmStatus mmm_plot_format_from_name (const char *name, MmmPlotFormat *format, MmmError *error);
const char *mmm_plot_format_name (MmmPlotFormat format);

/* Writes src to path (created or replaced). width and height in 1..32768. */
MmmStatus mmm_plot_export (const MmmPlotSource *src, MmmPlotFormat format, const char *path,
                           int width, int height, MmmError *error);

/* Draws page (0-based) of a document on a width_pt × height_pt page. Returns false to stop;
 * the export then fails with MMM_ERROR_CANCELLED and the partial file is removed. */
typedef bool (*MmmPlotPageFunc) (cairo_t *cr, double width_pt, double height_pt, int page,
                                 void *user_data);

/* A PDF of n_pages pages (≥ 1), each drawn by draw; title (may be NULL) goes in its metadata. */
MmmStatus mmm_plot_export_pdf_pages (const char *path, const char *title, double width_pt,
                                     double height_pt, int n_pages, MmmPlotPageFunc draw,
                                     void *user_data, MmmError *error);
