# Bad input to the export commands: a clear message and the documented exit status
# (1: the work failed, 2: bad usage), and no half-written output.
. "$(dirname "$0")/export-lib.sh"

expect () { # STATUS PATTERN COMMAND...
  local want=$1 pattern=$2
  shift 2
  "$@" >"$work/out.txt" 2>"$work/err.txt"
  local got=$?
  [ "$got" = "$want" ] || fail "'$*' exited $got, expected $want ($(head -2 "$work/err.txt"))"
  grep -qi -- "$pattern" "$work/err.txt" || fail "'$*': stderr lacks '$pattern': $(cat "$work/err.txt")"
}

missing="$work/no-such-setup.yaml"
expect 1 'no-such-setup.yaml' "$MMM_CLI" run "$missing" --out "$work/o" --plots png
expect 2 'unknown format .gif' "$MMM_CLI" run "$setup" --out "$work/o" --plots png,gif
expect 2 '--size needs WIDTHxHEIGHT' "$MMM_CLI" run "$setup" --out "$work/o" --plots png --size 12x
expect 2 '--size needs WIDTHxHEIGHT' "$MMM_CLI" run "$setup" --out "$work/o" --plots png --size 0x800
expect 2 '--plots needs a value' "$MMM_CLI" run "$setup" --out "$work/o" --plots
[ ! -e "$work/o" ] || fail "bad usage still created the output folder"

expect 1 'no-such-setup.yaml' "$MMM_CLI" compare "$setup" "$missing" --out "$work/c"
expect 2 'needs --out' "$MMM_CLI" compare "$setup" "$setup"
expect 2 'needs a variant' "$MMM_CLI" compare "$setup" --out "$work/c"
expect 2 '--speed-kph needs' "$MMM_CLI" compare "$setup" "$setup" --speed-kph 40,-3 --out "$work/c"
expect 2 'unknown format .jpeg' "$MMM_CLI" compare "$setup" "$setup" --plots jpeg --out "$work/c"
expect 2 '--size needs' "$MMM_CLI" compare "$setup" "$setup" --size big --out "$work/c"
[ ! -e "$work/c/compare.csv" ] || fail "a failed compare left compare.csv"

expect 1 'no-such-setup.yaml' "$MMM_CLI" report "$missing" --out "$work/r.pdf"
expect 2 'must end in .pdf' "$MMM_CLI" report "$setup" --out "$work/r.png"
expect 2 'needs --out' "$MMM_CLI" report "$setup"
expect 2 '--speed-kph needs' "$MMM_CLI" report "$setup" --speed-kph fast --out "$work/r.pdf"
expect 1 'cannot write' "$MMM_CLI" report "$setup" --quiet --out "$work/no/such/dir/r.pdf"
[ ! -e "$work/r.pdf" ] || fail "a failed report left r.pdf"

tir="$MMM_DATADIR/tyres/fsae-10in-slick.tir"
expect 2 'must end in .png, .svg or .pdf\|needs a file ending' "$MMM_CLI" tyre curve "$tir" --plot "$work/t.bmp"
expect 2 '--size needs' "$MMM_CLI" tyre curve "$tir" --plot "$work/t.png" --size 100
finish
