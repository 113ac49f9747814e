# Test suites: 'unit' (no display), 'golden' (CLI output against committed
# expectations), 'gui' (the real window under Xvfb). Each area has its folder.
mmm_test_inc = include_directories('.')
mmm_test_env = environment()
mmm_test_env.set('MMM_TIR_REFERENCE_DIR', reference_dir)
mmm_test_env.set('MMM_SOURCE_ROOT', meson.project_source_root())
mmm_test_env.set('MMM_DATADIR', meson.project_source_root() / 'data')
mmm_test_env.set('MMM_CLI', mmm_cli.full_path())

subdir('tir')
subdir('core')
subdir('cli')
subdir('gui')
subdir('plot')
subdir('export')
subdir('study')

# STYLE.md: CI checks formatting.
test('format', find_program('bash'), args: [files('check-format.sh')],
  env: mmm_test_env, suite: 'style')
