# mmm-cli run --plots: the four plots in every format, at the default and a given size.
. "$(dirname "$0")/export-lib.sh"

"$MMM_CLI" run "$setup" --quiet --out "$work/a" --plots png,svg,pdf >/dev/null ||
  fail "run --plots png,svg,pdf failed"
for stem in mmd stability_index delta_ay beta_ay; do
  check_png "$work/a/$stem.png" 1280 800
  check_svg "$work/a/$stem.svg" 1280 800
  check_pdf "$work/a/$stem.pdf" 1 1280 800
done
[ -s "$work/a/grid.csv" ] && [ -s "$work/a/kpi.json" ] || fail "run no longer writes its CSV/JSON"

"$MMM_CLI" run "$setup" --quiet --out "$work/b" --plots PNG --size 640x480 >/dev/null ||
  fail "run --plots PNG --size 640x480 failed"
for stem in mmd stability_index delta_ay beta_ay; do
  check_png "$work/b/$stem.png" 640 480
  [ ! -e "$work/b/$stem.svg" ] || fail "svg written without being asked for"
done

# Without --plots: no plot files (the run's output is unchanged).
"$MMM_CLI" run "$setup" --quiet --out "$work/c" >/dev/null || fail "run without --plots failed"
[ ! -e "$work/c/mmd.png" ] || fail "mmd.png written without --plots"
finish
