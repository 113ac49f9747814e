# Helpers of the export tests (sourced by bash). Needs MMM_CLI, MMM_DATADIR,
# MMM_EXPORT_PNG_SIZE; MMM_PDFINFO and MMM_XMLLINT may be empty (those checks skip).
set -u
fails=0
export LC_ALL=C.UTF-8

fail () {
  echo "FAIL: $*" >&2
  fails=$((fails + 1))
}

setup="$MMM_DATADIR/setups/fsae.yaml"
work=$(mktemp -d "${MMM_EXPORT_OUT_DIR:-/tmp}/export-test.XXXXXX")
trap 'rm -rf "$work"' EXIT

# A variant of the bundled car with 10 % less rear grip (tyre path made absolute so the file
# may live anywhere).
make_variant () {
  sed -e 's/^name: .*/name: FSAE rear grip -10%/' \
      -e "s|tir_file: \.\./tyres/|tir_file: $MMM_DATADIR/tyres/|" "$setup" |
    awk '/^    rear:/ { rear = 1 } rear && /friction_scale:/ { sub(/friction_scale: *1/, "friction_scale: 0.9"); rear = 0 } { print }' >"$1"
  grep -q 'friction_scale: 0.9' "$1" || fail "variant: could not change the rear friction scale"
}

check_png () { # FILE W H
  local size
  if ! size=$("$MMM_EXPORT_PNG_SIZE" "$1"); then
    fail "$1: not a readable PNG"
  elif [ "$size" != "$2 $3" ]; then
    fail "$1: size $size, expected $2 $3"
  fi
}

check_svg () { # FILE W H
  [ -s "$1" ] || { fail "$1 missing"; return; }
  if [ -n "$MMM_XMLLINT" ]; then
    "$MMM_XMLLINT" --noout "$1" || fail "$1: not well-formed XML"
  fi
  grep -q "<svg[^>]* width=\"$2\(px\)\?\"" "$1" || fail "$1: width is not $2"
  grep -q "<svg[^>]* height=\"$3\(px\)\?\"" "$1" || fail "$1: height is not $3"
}

pdf_field () { # FILE FIELD
  "$MMM_PDFINFO" "$1" 2>/dev/null | sed -n "s/^$2: *//p"
}

check_pdf () { # FILE PAGES W_PT H_PT
  [ -s "$1" ] || { fail "$1 missing"; return; }
  head -c 5 "$1" | grep -q '%PDF-' || fail "$1: no PDF header"
  [ -n "$MMM_PDFINFO" ] || return 0
  local pages size
  pages=$(pdf_field "$1" Pages)
  size=$(pdf_field "$1" 'Page size')
  [ "$pages" = "$2" ] || fail "$1: $pages pages, expected $2"
  case "$size" in
    "$3 x $4 pts"*) ;;
    *) fail "$1: page size '$size', expected $3 x $4 pts" ;;
  esac
}

finish () {
  if [ "$fails" -ne 0 ]; then
    echo "$fails check(s) failed" >&2
    exit 1
  fi
  echo "all checks passed"
  exit 0
}
