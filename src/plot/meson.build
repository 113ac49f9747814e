# Cairo/Pango renderers and view transforms: no GTK, no core/. Only mmm-error from tir/.
cairo_dep = dependency('cairo')
pangocairo_dep = dependency('pangocairo')

mmm_plot_sources = files(
  'mmm-plot-axes.c',
  'mmm-plot-bench.c',
  'mmm-plot-canvas.c',
  'mmm-plot-crosshair.c',
  'mmm-plot-curves.c',
  'mmm-plot-data.c',
  'mmm-plot-export.c',
  'mmm-plot-heatmap.c',
  'mmm-plot-legend.c',
  'mmm-plot-marks.c',
  'mmm-plot-mmd.c',
  'mmm-plot-mmd-overlay.c',
  'mmm-plot-steady.c',
  'mmm-plot-style.c',
  'mmm-plot-synth.c',
  'mmm-plot-view.c',
  'mmm-plot-xy.c',
)

mmm_plot_lib = static_library('mmm-plot', mmm_plot_sources,
  dependencies: [cairo_dep, pangocairo_dep, m_dep, mmm_tir_dep],
)

mmm_plot_dep = declare_dependency(
  link_with: mmm_plot_lib,
  include_directories: include_directories('.'),
  dependencies: [cairo_dep, pangocairo_dep, m_dep, mmm_tir_dep],
)
