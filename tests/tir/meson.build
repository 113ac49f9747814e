test('tir-reader',
  executable('test-tir-reader', 'test-tir-reader.c',
    dependencies: mmm_tir_dep, include_directories: mmm_test_inc),
  env: mmm_test_env, suite: 'unit')
