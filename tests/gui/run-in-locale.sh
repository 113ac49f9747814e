#!/bin/sh
# Runs a GUI test in a real locale (e.g. th_TH.UTF-8), under Xvfb.
#
#   run-in-locale.sh LOCALE LANGUAGE PROGRAM [ARGS...]
#
# CI machines often have only C.UTF-8 installed, and generating system
# locales needs root and changes the machine. So the locale is compiled with
# localedef into the build folder and used through LOCPATH; where localedef
# or its sources (package `locales`) are missing, the test falls back to
# LANG=C.UTF-8 with LANGUAGE=LANGUAGE, which still selects the translations
# (gettext ignores LANGUAGE only in the plain C locale).
set -eu
locale=$1
language=$2
shift 2
dir="${MMM_TEST_OUTPUT_DIR:-.}/locales"
mkdir -p "$dir"
if [ ! -d "$dir/$locale" ]; then
  localedef -i "${locale%.UTF-8}" -f UTF-8 "$dir/$locale" >/dev/null 2>&1 || rm -rf "$dir/$locale"
fi
if [ -d "$dir/$locale" ]; then
  LOCPATH="$dir"
  LANG="$locale"
  export LOCPATH
else
  echo "run-in-locale: $locale not available, using LANG=C.UTF-8 LANGUAGE=$language" >&2
  LANG=C.UTF-8
fi
LANGUAGE="$language"
MMM_TEST_LANGUAGE="$language"
export LANG LANGUAGE MMM_TEST_LANGUAGE
unset LC_ALL
exec xvfb-run -a -s "-screen 0 1600x1000x24" "$@"
