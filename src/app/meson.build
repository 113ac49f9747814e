# The GTK 3 application: every GUI source in one static library that the
# `mmm` executable and the GUI tests link (STYLE.md: zathura's layout).
# Built only when GTK is found (meson option `gui`, decided in data/app).
if not mmm_gui_enabled
  subdir_done()
endif

gnome = import('gnome')

mmm_app_resources = gnome.compile_resources('mmm-resources',
  meson.project_source_root() / 'ui' / 'mmm.gresource.xml',
  source_dir: [meson.project_source_root() / 'ui',
               meson.project_source_root() / 'data' / 'app' / 'icons'],
  c_name: 'mmm',
)

mmm_app_sources = files(
  'mmm-application.c',
  'mmm-document.c',
  'mmm-field.c',
  'mmm-gerror.c',
  'mmm-i18n.c',
  'mmm-kpi-panel.c',
  'mmm-kpi-rows.c',
  'mmm-kpi-sidecar.c',
  'mmm-plot-area.c',
  'mmm-plot-panel.c',
  'mmm-plot-strings.c',
  'mmm-result.c',
  'mmm-result-export.c',
  'mmm-run-job.c',
  'mmm-runner.c',
  'mmm-screenshot.c',
  'mmm-setup-io.c',
  'mmm-sidecar-panel.c',
  'mmm-simulation-panel.c',
  'mmm-status-panel.c',
  'mmm-study-job.c',
  'mmm-study-names.c',
  'mmm-study-param.c',
  'mmm-study-plot.c',
  'mmm-study-window.c',
  'mmm-study-window-open.c',
  'mmm-study-window-table.c',
  'mmm-tyre-editor.c',
  'mmm-units.c',
  'mmm-vehicle-panel.c',
  'mmm-window.c',
  'mmm-window-files.c',
  'mmm-window-vehicle.c',
) + files('../mmm-data-path.c')

mmm_app_c_args = [
  '-DGETTEXT_PACKAGE="mmm"',
  '-DMMM_LOCALEDIR="@0@"'.format(get_option('prefix') / get_option('localedir')),
  '-DG_LOG_DOMAIN="mmm"',
  '-DGLIB_VERSION_MIN_REQUIRED=GLIB_VERSION_2_74',
  '-DGDK_DISABLE_DEPRECATED',
  '-DGTK_DISABLE_DEPRECATED',
]

mmm_app_inc = include_directories('.', '..')

# mmm-parallel (src/adapt): the grid's lines on every core, shared with mmm-cli (GLib-free).
mmm_app_deps = [mmm_gtk_dep, mmm_adapt_dep, mmm_parallel_dep, mmm_core_dep, mmm_plot_dep,
                mmm_tir_dep, threads_dep, m_dep,
                # the Study window's KPI names and variant KPIs, shared with mmm-cli study
                mmm_study_runner_dep]

mmm_app_lib = static_library('mmm-app', mmm_app_sources,
  c_args: mmm_app_c_args,
  include_directories: mmm_app_inc,
  dependencies: mmm_app_deps,
)

mmm_app_dep = declare_dependency(
  link_with: mmm_app_lib,
  # Compiled into each executable, not the library: a static library's
  # unreferenced object (and the constructor that registers the resource)
  # would be dropped by the linker.
  sources: mmm_app_resources,
  include_directories: mmm_app_inc,
  dependencies: mmm_app_deps,
  compile_args: mmm_app_c_args,
)

mmm_gui = executable('mmm', '../main-gui.c',
  dependencies: mmm_app_dep,
  install: true,
)
