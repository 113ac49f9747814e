subdir('plot')
subdir('adapt')
mmm_config = configuration_data()
mmm_config.set_quoted('MMM_VERSION', meson.project_version())
mmm_config.set_quoted('MMM_INSTALLED_DATADIR', mmm_datadir)
mmm_config.set_quoted('MMM_SOURCE_DATADIR', meson.project_source_root() / 'data')
mmm_config.set_quoted('MMM_BUILD_ROOT', meson.project_build_root())
configure_file(output: 'mmm-config.h', configuration: mmm_config)

mmm_cli_sources = files(
  'main-cli.c',
  'mmm-data-path.c',
  'cli/cli-tyre.c',
  'cli/cli-csv.c',
  'cli/cli-bench.c',
  'cli/cli-bench-tyre.c',
  'cli/cli-bench-solver.c',
  'cli/cli-run.c',
  'cli/cli-run-output.c',
  'cli/cli-run-sidecar.c',
  'cli/cli-plots.c',
  'cli/cli-compare.c',
  'cli/cli-compare-table.c',
  'cli/cli-report.c',
  'cli/cli-tyre-plot.c',
  'cli/cli-bench-plot.c',
  'cli/cli-study.c',
  'cli/cli-bench-study.c',
)

mmm_cli = executable('mmm-cli', mmm_cli_sources,
  dependencies: [mmm_adapt_dep, mmm_core_dep, mmm_plot_dep, mmm_tir_dep, mmm_parallel_dep,
                 dependency('fontconfig'), mmm_study_runner_dep],
  include_directories: include_directories('.', 'cli'),
  install: true,
)

subdir('app')
