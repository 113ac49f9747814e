# Studies (docs/study-format.md): set-by-path and derived parameters, spring
# and bar roll stiffness, automatic ranges, the study reader's errors, and the
# variant runner against single runs.
foreach t : ['study-path', 'study-springs', 'study-auto-range', 'study-run']
  test(t, executable('test-' + t, 'test-' + t + '.c',
      dependencies: [mmm_study_runner_dep, mmm_core_dep], include_directories: mmm_test_inc),
    env: mmm_test_env, suite: 'unit', timeout: 300)
endforeach
