project('mmm', 'c',
  version: '0.1.0',
  license: 'GPL-3.0-or-later',
  meson_version: '>= 0.63',
  default_options: [
    'c_std=c11',
    'warning_level=2',
    'buildtype=debugoptimized',
  ],
)

cc = meson.get_compiler('c')
add_project_arguments(
  '-D_POSIX_C_SOURCE=200809L',
  '-D_DEFAULT_SOURCE',
  cc.get_supported_arguments([
    '-Wshadow',
    '-Wstrict-prototypes',
    '-Wmissing-prototypes',
    '-Wno-unused-parameter',
    '-Wformat=2',
    '-Wundef',
  ]),
  language: 'c',
)

m_dep = cc.find_library('m', required: true)
yaml_dep = dependency('yaml-0.1')
threads_dep = dependency('threads')

reference_dir = get_option('tir_reference_dir')
if not reference_dir.startswith('/')
  reference_dir = meson.project_source_root() / reference_dir
endif

mmm_datadir = get_option('prefix') / get_option('datadir') / 'mmm'

subdir('tir')
subdir('core')
subdir('data')
subdir('src')
subdir('tests')

subdir('po')
