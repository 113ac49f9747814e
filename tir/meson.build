mmm_tir_sources = files(
  'mmm-error.c',
  'mmm-tir-reader.c',
  'mmm-mf61.c',
)

mmm_tir_lib = static_library('mmm-tir', mmm_tir_sources,
  dependencies: [m_dep],
)

mmm_tir_dep = declare_dependency(
  link_with: mmm_tir_lib,
  include_directories: include_directories('.'),
  dependencies: [m_dep],
)
