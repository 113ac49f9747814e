# The bridge between the core's results and the plot library, and the one
# "run a setup" pipeline that mmm-cli (run, compare, report) and the GUI share.
# Plain C11: no GLib, no GTK. The report's pages are here too, so the GUI
# writes the same PDF as `mmm-cli report`.
mmm_adapt_sources = files(
  'mmm-adapt-plot.c',
  'mmm-kpi-list.c',
  'mmm-report-pages.c',
  'mmm-results.c',
  'mmm-results-csv.c',
  'mmm-results-json.c',
  'mmm-run.c',
)

mmm_adapt_lib = static_library('mmm-adapt', mmm_adapt_sources,
  # '..': mmm-config.h (the version in the report's footer), configured in src/.
  include_directories: include_directories('..'),
  dependencies: [mmm_core_dep, mmm_plot_dep, m_dep],
)

mmm_adapt_dep = declare_dependency(
  link_with: mmm_adapt_lib,
  include_directories: include_directories('.'),
  dependencies: [mmm_core_dep, mmm_plot_dep, m_dep],
)

# The grid run on several threads (pthreads; the core stays thread-free), for
# mmm-cli, the GUI and tests/cli: a library of its own, outside mmm-adapt, so
# that only its users link pthreads.
mmm_parallel_lib = static_library('mmm-parallel', 'mmm-parallel.c',
  dependencies: [mmm_core_dep, threads_dep],
)
mmm_parallel_dep = declare_dependency(
  link_with: mmm_parallel_lib,
  include_directories: include_directories('.'),
  dependencies: [mmm_core_dep, threads_dep],
)

# A study's variants on a thread pool, their KPIs, study.csv and plots
# (mmm-study-runner.h): for mmm-cli study and bench, the GUI's Study window
# and tests/study. Plain C11 + pthreads, no GLib.
mmm_study_runner_lib = static_library('mmm-study-runner',
  'mmm-study-run.c', 'mmm-study-kpi.c', 'mmm-study-csv.c', 'mmm-study-plots.c',
  dependencies: [mmm_adapt_dep, mmm_parallel_dep, threads_dep],
)
mmm_study_runner_dep = declare_dependency(
  link_with: mmm_study_runner_lib,
  include_directories: include_directories('.'),
  dependencies: [mmm_adapt_dep, mmm_parallel_dep, threads_dep],
)
