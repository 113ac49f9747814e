# CLI tests. 'golden': mmm-cli run on the bundled car against committed
# expectations in expected/, with numeric tolerances (golden-compare.c), not
# byte equality. 'unit': the multi-threaded grid run of mmm-cli.
#
# Regenerating the expected files after an intended change of the physics or
# the solver (review the diff of expected/fsae-kpi.csv before committing it):
#   MMM_GOLDEN_UPDATE=1 meson test -C BUILD golden-fsae
# or by hand:
#   tests/cli/test-golden.sh BUILD/tests/cli/golden-compare tests/cli/expected --update
# (with MMM_CLI and MMM_DATADIR set as in tests/meson.build). --update keeps the
# keys, comments and per-key tolerances (third column) of fsae-kpi.csv and
# rewrites the values at full precision.
golden_compare = executable('golden-compare', 'golden-compare.c',
  dependencies: m_dep, native: false)

test('golden-fsae', find_program('test-golden.sh'),
  args: [golden_compare, meson.current_source_dir() / 'expected'],
  env: mmm_test_env, depends: [mmm_cli, golden_compare], suite: 'golden',
  timeout: 120)

test('parallel', executable('test-parallel', 'test-parallel.c',
    dependencies: [mmm_parallel_dep, mmm_core_dep], include_directories: mmm_test_inc),
  env: mmm_test_env, suite: 'unit')
