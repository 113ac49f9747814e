test('tir-reader',
  executable('test-tir-reader', 'test-tir-reader.c',
    dependencies: mmm_tir_dep, include_directories: mmm_test_inc),
  env: mmm_test_env, suite: 'unit')

test('file-read',
  executable('test-file', 'test-file.c',
    dependencies: mmm_tir_dep, include_directories: mmm_test_inc),
  env: mmm_test_env, suite: 'unit')

test('mf61-reference',
  executable('test-mf61-reference', 'test-mf61-reference.c',
    dependencies: mmm_tir_dep, include_directories: mmm_test_inc),
  env: mmm_test_env, suite: 'unit')

test('mf61',
  executable('test-mf61', 'test-mf61.c',
    dependencies: mmm_tir_dep, include_directories: mmm_test_inc),
  env: mmm_test_env, suite: 'unit')

test('mf61-math',
  executable('test-mf61-math', 'test-mf61-math.c',
    dependencies: mmm_tir_dep, include_directories: mmm_test_inc),
  env: mmm_test_env, suite: 'unit')

# mmm-cli tyre info|eval|curve end to end (reference CSVs, bad input, usage)
test('mf61-cli', find_program('test-mf61-cli.sh'),
  env: mmm_test_env, depends: mmm_cli, suite: 'unit')
