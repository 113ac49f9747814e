#!/bin/sh
# Golden test of mmm-cli run on the bundled car (data/setups/fsae.yaml):
# kpi.json against tests/cli/expected/fsae-kpi.csv with numeric tolerances
# (golden-compare), grid.csv's header and row count, steady_state.csv's
# header, the thread count not mattering, and the error path (a broken setup
# exits 1 with FILE:LINE in the message).
#
# Usage: test-golden.sh GOLDEN_COMPARE EXPECTED_DIR [--update]
# --update (or MMM_GOLDEN_UPDATE=1 in the environment) rewrites the expected
# KPI file from this build's output instead of comparing; see meson.build.
set -u
LC_ALL=C
export LC_ALL

compare=${1:?usage: test-golden.sh GOLDEN_COMPARE EXPECTED_DIR [--update]}
expected=${2:?usage: test-golden.sh GOLDEN_COMPARE EXPECTED_DIR [--update]}
update=${3:-}
[ "${MMM_GOLDEN_UPDATE:-0}" = 1 ] && update=--update
cli=${MMM_CLI:?MMM_CLI is not set}
datadir=${MMM_DATADIR:?MMM_DATADIR is not set}
setup=$datadir/setups/fsae.yaml

tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT
failures=0
fail () {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}

# The run, on two threads and on one: the files must not differ at all.
"$cli" run "$setup" --out "$tmp/out" --quiet --threads 2 >"$tmp/table.txt" 2>"$tmp/stderr" \
  || { cat "$tmp/stderr" >&2; fail "mmm-cli run $setup"; }
"$cli" run "$setup" --out "$tmp/serial" --quiet --threads 1 >/dev/null 2>&1 \
  || fail "mmm-cli run --threads 1"
for f in grid.csv steady_state.csv kpi.json; do
  cmp -s "$tmp/out/$f" "$tmp/serial/$f" || fail "$f differs between 1 and 2 threads"
done

if [ -n "$update" ]; then
  "$compare" kpi "$tmp/out/kpi.json" "$expected/fsae-kpi.csv" --update || exit 1
  head -n 1 "$tmp/out/grid.csv" >"$expected/fsae-grid-header.txt"
  head -n 1 "$tmp/out/steady_state.csv" >"$expected/fsae-steady-state-header.txt"
  exit 0
fi

"$compare" kpi "$tmp/out/kpi.json" "$expected/fsae-kpi.csv" || fail "kpi.json differs"
# 33 x 25 = 825 points: the setup's grid, -80:5:80 x -6:0.5:6
"$compare" csv "$tmp/out/grid.csv" "$expected/fsae-grid-header.txt" 825 \
  || fail "grid.csv header or rows"
"$compare" csv "$tmp/out/steady_state.csv" "$expected/fsae-steady-state-header.txt" -1 \
  || fail "steady_state.csv header"
grep -q "^FSAE car (typical, 2025) at 70.0 km/h: 33 x 25 points" "$tmp/table.txt" \
  || fail "the printed table's title line"

# Error path: a setup with a bad value and one with a YAML structure error.
# Each must exit 1 and name the file and the line (and column) of the fault.
sed -e 's/^\(    mass_kg:\) 280 /\1 -280/' -e "s|\.\./tyres/|$datadir/tyres/|" "$setup" \
  >"$tmp/broken-mass.yaml"
sed -e 's/^  geometry:$/  geometry: [/' -e "s|\.\./tyres/|$datadir/tyres/|" "$setup" \
  >"$tmp/broken-syntax.yaml"
mass_line=$(grep -n '^    mass_kg: -280' "$tmp/broken-mass.yaml" | cut -d: -f1)
syntax_line=$(grep -n '^  geometry: \[' "$tmp/broken-syntax.yaml" | cut -d: -f1)
[ -n "$mass_line" ] && [ -n "$syntax_line" ] || fail "could not build the broken setups"
for case in "broken-mass.yaml:$mass_line" "broken-syntax.yaml:$syntax_line"; do
  file=${case%%:*}
  line=${case#*:}
  "$cli" run "$tmp/$file" --out "$tmp/bad" --quiet >/dev/null 2>"$tmp/stderr"
  status=$?
  [ "$status" = 1 ] || fail "$file: exit status $status, expected 1"
  grep -Eq "$file:$line(:[0-9]+)?: " "$tmp/stderr" \
    || fail "$file: the message does not name $file:$line: $(cat "$tmp/stderr")"
done
# Bad usage is 2, not 1.
"$cli" run "$setup" --threads 0 >/dev/null 2>&1
[ $? = 2 ] || fail "--threads 0 is bad usage (exit 2)"

# The summary counts the valid points that extrapolate a tyre; kpi.json says what bounds the
# limit.
grep -q "825 valid ([0-9]* with a tyre input outside its .tir range: extrapolated)" "$tmp/table.txt" \
  || fail "the summary line does not count extrapolated points: $(head -1 "$tmp/table.txt")"
grep -Eq '"limited_by": "(rollover|wheel lift|grid edge|tyre saturation)"' "$tmp/out/kpi.json" \
  || fail "kpi.json has no limit.limited_by"
# A reversed range names MIN <= MAX, not STEP.
"$cli" run "$setup" --delta 10:1:-10 --out "$tmp/bad" >/dev/null 2>"$tmp/stderr"
[ $? = 2 ] || fail "--delta 10:1:-10 is bad usage (exit 2)"
grep -q "MIN <= MAX" "$tmp/stderr" || fail "--delta 10:1:-10: $(cat "$tmp/stderr")"
# A command-line grid gets the file's grid-size guard (401 x 25 > 200000 is not,
# 16001 x 25 is).
"$cli" run "$setup" --delta -80:0.01:80 --out "$tmp/bad" --quiet >/dev/null 2>"$tmp/stderr"
[ $? = 1 ] || fail "--delta -80:0.01:80 (400 025 points) must be refused"
grep -q "more than 200000" "$tmp/stderr" || fail "--delta -80:0.01:80: $(cat "$tmp/stderr")"
"$cli" run --help | grep -q -- "--quiet " || fail "--help explains --quiet"

[ "$failures" = 0 ] && echo "golden: all checks passed"
[ "$failures" = 0 ]
