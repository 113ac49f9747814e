# Tests of the vehicle model, solver and KPIs.
mmm_core_model_tests = [
  'model-linear',
  'model-geometry',
  'model-symmetry',
  'solver',
  'solver-low-speed',
  'drive',
  'kpi',
  'sidecar-mirror',
  'sidecar-loads',
  'sidecar-kpi',
]

# Tests of setup files (YAML).
mmm_core_setup_tests = [
  'setup-roundtrip',
  'setup-errors',
  'setup-range',
  'setup-tyres',
  'setup-save',
  'setup-fsae',
  'sidecar-setup',
]

foreach t : mmm_core_model_tests + mmm_core_setup_tests
  test(t, executable('test-' + t, 'test-' + t + '.c',
      dependencies: mmm_core_dep, include_directories: mmm_test_inc),
    env: mmm_test_env, suite: 'unit', timeout: 120)
endforeach
