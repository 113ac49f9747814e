# core: vehicle model, solver, KPIs (mmm_core_model_sources) and setups
# (mmm_core_setup_sources). Plain C11; libyaml only for the setup files.
mmm_core_model_sources = files(
  'mmm-car-model.c',
  'mmm-sidecar-model.c',
  'mmm-tyre-adapter.c',
  'mmm-drive.c',
  'mmm-vehicle-model.c',
  'mmm-solver.c',
  'mmm-grid.c',
  'mmm-steady-state.c',
  'mmm-sidecar-trim.c',
  'mmm-sidecar-kpi.c',
  'mmm-kpi-grid.c',
  'mmm-kpi.c',
  'mmm-auto-range.c',
)

mmm_core_setup_sources = files(
  'mmm-setup.c',
  'mmm-setup-yaml.c',
  'mmm-setup-number.c',
  'mmm-setup-reader.c',
  'mmm-setup-load.c',
  'mmm-setup-validate.c',
  'mmm-setup-writer.c',
  'mmm-setup-sidecar.c',
  'mmm-setup-path.c',
  'mmm-edit-distance.c',
  'mmm-roll-springs.c',
  'mmm-study.c',
  'mmm-study-reader.c',
)

mmm_core_lib = static_library('mmm-core',
  mmm_core_model_sources + mmm_core_setup_sources,
  dependencies: [mmm_tir_dep, yaml_dep, m_dep],
)

mmm_core_dep = declare_dependency(
  link_with: mmm_core_lib,
  include_directories: include_directories('.'),
  dependencies: [mmm_tir_dep, yaml_dep, m_dep],
)
