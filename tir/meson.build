mmm_tir_sources = files(
  'mmm-error.c',
  'mmm-file.c',
  'mmm-tir-reader.c',
  'mmm-mf61.c',
)

# -fno-math-errno: sqrt becomes one instruction (no errno path); results are
# unchanged, since sqrt is correctly rounded either way.
mmm_tir_lib = static_library('mmm-tir', mmm_tir_sources,
  c_args: cc.get_supported_arguments('-fno-math-errno'),
  dependencies: [m_dep],
)

mmm_tir_dep = declare_dependency(
  link_with: mmm_tir_lib,
  include_directories: include_directories('.'),
  dependencies: [m_dep],
)
