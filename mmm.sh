#!/usr/bin/env bash
# mmm: set up, build and run on a Debian 12 machine.
#
#   ./mmm.sh             install missing packages, build, run the main job on the bundled car
#   ./mmm.sh test        install missing packages, build, run every test (also under ASan/UBSan)
#   ./mmm.sh cli ARGS    build, then run mmm-cli with ARGS
#   ./mmm.sh gui ARGS    build, then run the desktop application with ARGS
set -euo pipefail

here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
cd "$here"

build_dir=build
asan_dir=build-asan

packages=(
  gcc meson ninja-build pkg-config
  libyaml-dev libcairo2-dev libpango1.0-dev libgtk-3-dev gettext
  xvfb xauth poppler-utils libxml2-utils desktop-file-utils appstream
  locales fonts-tlwg-loma-otf fonts-dejavu-core clang-format git
)

mmm_log () { printf 'mmm.sh: %s\n' "$*" >&2; }

mmm_install_packages () {
  local missing=()
  local p
  for p in "${packages[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
      missing+=("$p")
    fi
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  if [ "$(id -u)" -ne 0 ]; then
    mmm_log "missing Debian packages; install them with:"
    printf '  sudo apt-get install -y %s\n' "${missing[*]}" >&2
    exit 1
  fi
  mmm_log "installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

# mmm_build DIR [meson options...]: configure once, then build incrementally.
mmm_build () {
  local dir=$1; shift
  if [ ! -f "$dir/build.ninja" ]; then
    local wipe=()
    [ -d "$dir/meson-private" ] && wipe=(--wipe)  # an earlier setup failed half-way
    local log
    log=$(mktemp)
    if ! meson setup "${wipe[@]}" "$dir" --werror "$@" >"$log" 2>&1; then
      cat "$log" >&2
      rm -f "$log"
      mmm_log "meson setup of $dir failed (see above)"
      exit 1
    fi
    rm -f "$log"
  fi
  ninja -C "$dir" >/dev/null || { ninja -C "$dir"; mmm_log "build in $dir failed (see above)"; exit 1; }
}

# Runs meson test in DIR and prints its counts; returns non-zero on failure.
mmm_run_tests () {
  local dir=$1; shift
  local log status=0
  log=$(mktemp)
  meson test -C "$dir" --print-errorlogs --num-processes 2 "$@" | tee "$log" || status=$?
  local ok fail skip xfail
  ok=$(awk '/^Ok:/{print $2}' "$log"); fail=$(awk '/^Fail:/{print $2}' "$log")
  # A test that must fail (a screenshot of a missing setup) and does is a pass.
  xfail=$(awk '/^Expected Fail:/{print $3}' "$log")
  ok=$(( ${ok:-0} + ${xfail:-0} ))
  local xpass timeout
  xpass=$(awk '/^Unexpected Pass:/{print $3}' "$log"); timeout=$(awk '/^Timeout:/{print $2}' "$log")
  fail=$(( ${fail:-0} + ${xpass:-0} + ${timeout:-0} ))
  skip=$(awk '/^Skipped:/{print $2}' "$log")
  rm -f "$log"
  totals_ok=$(( totals_ok + ${ok:-0} )); totals_fail=$(( totals_fail + ${fail:-0} ))
  totals_skip=$(( totals_skip + ${skip:-0} ))
  return $status
}

# With a display: the desktop application on the bundled car, already solved.
# Without one (ssh, CI): solve the bundled car into out/ and print its KPIs.
mmm_main_job () {
  local setup="data/setups/fsae.yaml"
  if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] && [ -x "$build_dir/src/app/mmm" ]; then
    exec "$build_dir/src/app/mmm" --setup "$setup"
  fi
  "$build_dir/src/mmm-cli" run "$setup" --out out --plots png,pdf
  echo
  mmm_log "results of the bundled car in out/ (grid.csv, kpi.json, steady_state.csv, plots)"
}

command=${1:-run}
[ $# -gt 0 ] && shift

case "$command" in
  run)
    mmm_install_packages
    mmm_build "$build_dir"
    mmm_main_job
    ;;
  test)
    mmm_install_packages
    mmm_build "$build_dir"
    mmm_build "$asan_dir" -Db_sanitize=address,undefined -Db_lundef=false
    totals_ok=0; totals_fail=0; totals_skip=0
    status=0
    mmm_log "tests (release build)"
    mmm_run_tests "$build_dir" "$@" || status=1
    mmm_log "tests (AddressSanitizer + UndefinedBehaviorSanitizer)"
    ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
      mmm_run_tests "$asan_dir" "$@" || status=1
    echo "mmm: $totals_ok passed, $totals_fail failed, $totals_skip skipped"
    exit $status
    ;;
  cli)
    mmm_install_packages
    mmm_build "$build_dir"
    exec "$build_dir/src/mmm-cli" "$@"
    ;;
  gui)
    mmm_install_packages
    mmm_build "$build_dir"
    exec "$build_dir/src/app/mmm" "$@"
    ;;
  -h|--help|help)
    sed -n '2,8p' "$0" | sed 's/^# \{0,1\}//'
    ;;
  *)
    mmm_log "unknown command '$command' (try ./mmm.sh --help)"
    exit 2
    ;;
esac
