#!/bin/sh
# mmm-cli tyre, end to end: 'tyre eval' on MFeval's reference CSVs reproduces
# the reference values; 'tyre info' and 'tyre curve' run on the bundled tyre;
# bad CSV input is reported with file, line and column, and exits 1; bad usage
# exits 2. Needs MMM_CLI and MMM_DATADIR (tests/meson.build sets them); the
# reference part is skipped when MMM_TIR_REFERENCE_DIR has no reference files.
set -u
LC_ALL=C
export LC_ALL

cli=${MMM_CLI:?MMM_CLI is not set}
tyre=${MMM_DATADIR:?MMM_DATADIR is not set}/tyres/fsae-10in-slick.tir
refdir=${MMM_TIR_REFERENCE_DIR:-}
if [ ! -x "$cli" ]; then
  echo "mmm-cli is not built: $cli" >&2
  exit 1
fi
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT

failures=0
checks=0
fail () {
  echo "FAIL: $*" >&2
  failures=$((failures + 1))
}
check () { # check DESCRIPTION COMMAND... : the command must succeed
  checks=$((checks + 1))
  desc=$1
  shift
  "$@" || fail "$desc"
}

# expect_exit STATUS PATTERN DESCRIPTION -- ARGS: runs mmm-cli ARGS, wants the
# exit status and PATTERN (grep -E) somewhere in its stderr
expect_exit () {
  want=$1 pattern=$2 desc=$3
  shift 4
  checks=$((checks + 1))
  "$cli" "$@" >"$tmp/stdout" 2>"$tmp/stderr"
  got=$?
  if [ "$got" -ne "$want" ]; then
    fail "$desc: exit $got, expected $want"
  elif [ -n "$pattern" ] && ! grep -Eq -- "$pattern" "$tmp/stderr"; then
    fail "$desc: stderr lacks /$pattern/:"
    cat "$tmp/stderr" >&2
  fi
}

# compare_reference REF OUT: every reference row reproduced. Forces and moments
# to 1e-6 relative or 1e-3 absolute; t, Mzr, mux, muy, Kya and Kxk to 1e-6
# relative with small floors, where the reference is not nan; every other
# column copied through exactly.
compare_reference () {
  awk -F, '
    function abs (x) { return x < 0 ? -x : x }
    FNR == 1 && NR == 1 { nref = NF; for (i = 1; i <= NF; i++) refcol[$i] = i; next }
    NR == FNR { for (i = 1; i <= NF; i++) ref[FNR, i] = $i; nrows = FNR; next }
    FNR == 1 {
      if (NF != nref) { print "output has " NF " columns, reference " nref; bad++ }
      for (i = 1; i <= NF; i++) {
        name[i] = $i
        if (!($i in refcol)) { print "output column " $i " not in the reference"; bad++ }
      }
      split("Fx Fy Mx My Mz", forces, " ")
      for (k in forces) floor[forces[k]] = 1e-3
      floor["t"] = 1e-8; floor["Mzr"] = 1e-5; floor["mux"] = 1e-9; floor["muy"] = 1e-9
      floor["Kya"] = 1e-3; floor["Kxk"] = 1e-3
      next
    }
    {
      rows++
      for (i = 1; i <= NF; i++) {
        r = ref[FNR, refcol[name[i]]]
        if (name[i] in floor) {
          if (r == "nan") continue
          tol = 1e-6 * abs (r + 0); if (tol < floor[name[i]]) tol = floor[name[i]]
          if (!(abs ($i - r) <= tol)) { print "line " FNR ": " name[i] " = " $i ", reference " r; bad++ }
        } else if ($i != r) {
          print "line " FNR ": " name[i] " not copied: " $i " vs " r; bad++
        }
      }
    }
    END {
      if (rows != nrows - 1) { print rows " rows out, " nrows - 1 " in the reference"; bad++ }
      exit bad > 0
    }' "$1" "$2"
}

# ---- tyre eval on the reference CSVs ------------------------------------
n_ref=0
for stem in FSAE_Defaults MagicFormula61_Parameters; do
  tir="$refdir/$stem.tir"
  csv="$refdir/reference_$stem.csv"
  if [ -z "$refdir" ] || [ ! -f "$tir" ] || [ ! -f "$csv" ]; then
    echo "note: reference files for $stem absent, 'tyre eval' reference check skipped"
    continue
  fi
  n_ref=$((n_ref + 1))
  expect_exit 0 "" "tyre eval $stem" -- tyre eval "$tir" --in "$csv" --out "$tmp/$stem.csv"
  check "tyre eval $stem reproduces MFeval" compare_reference "$csv" "$tmp/$stem.csv"
  # --out - is standard output, byte for byte the same
  checks=$((checks + 1))
  "$cli" tyre eval "$tir" --in "$csv" --out - >"$tmp/stdout.csv" 2>/dev/null \
    && cmp -s "$tmp/stdout.csv" "$tmp/$stem.csv" || fail "tyre eval $stem --out -"
  expect_exit 0 "" "tyre eval $stem --limits --mirror" -- tyre eval "$tir" --in "$csv" \
    --out "$tmp/mirror.csv" --limits --mirror
done

# ---- tyre info, curve -----------------------------------------------------
expect_exit 0 "" "tyre info bundled" -- tyre info "$tyre"
check "tyre info names the model" grep -q "FITTYP 61" "$tmp/stdout"
check "tyre info lists the defaults" grep -q "^Defaults:" "$tmp/stdout"
expect_exit 0 "" "tyre info --help" -- tyre info --help

expect_exit 0 "" "tyre curve bundled" -- tyre curve "$tyre" --out "$tmp/curve.csv"
check "tyre curve header" sh -c "head -1 '$tmp/curve.csv' | grep -qx 'sweep,fz_n,camber_deg,pressure_kpa,alpha_deg,kappa,fx_n,fy_n,mz_nm'"
check "tyre curve rows: 3 loads x (61 + 61)" sh -c "[ \$(wc -l < '$tmp/curve.csv') -eq 367 ]"
expect_exit 0 "" "tyre curve options" -- tyre curve "$tyre" --fz 300,700 --camber -2 --pressure 90
check "tyre curve --fz rows" sh -c "[ \$(wc -l < '$tmp/stdout') -eq 245 ]"
check "tyre curve alpha > 0 gives Fy < 0" sh -c "awk -F, '\$1 == \"lateral\" && \$5 == 5 && \$8 >= 0 { bad = 1 } END { exit bad }' '$tmp/stdout'"

# ---- bad CSV: file, line and column named, exit 1 ---------------------------
printf 'Fz,kappa,alpha_rad,gamma_rad,Vx\n700,0,0.1,0,15\n' >"$tmp/no-p.csv"
expect_exit 1 "no-p\\.csv:1: P: required column missing" "missing column" \
  -- tyre eval "$tyre" --in "$tmp/no-p.csv" --out "$tmp/x.csv"
printf 'Fz,kappa,alpha_rad,gamma_rad,Vx,P\n700,0,0.1,0,15,83000\n\n700,0,abc,0,15,83000\n' >"$tmp/text.csv"
expect_exit 1 "text\\.csv:4: alpha_rad: not a number: 'abc'" "non-numeric cell" \
  -- tyre eval "$tyre" --in "$tmp/text.csv" --out "$tmp/x.csv"
printf 'Fz,kappa,alpha_rad,gamma_rad,Vx,P\r\n700,0,0.1,0,15,83000\r\n700,0,0.1,0,15\r\n' >"$tmp/short.csv"
expect_exit 1 "short\\.csv:3: 5 cells, but the header \\(line 1\\) has 6" "wrong number of cells" \
  -- tyre eval "$tyre" --in "$tmp/short.csv" --out "$tmp/x.csv"
expect_exit 1 "nowhere\\.csv" "unreadable CSV" \
  -- tyre eval "$tyre" --in "$tmp/nowhere.csv" --out "$tmp/x.csv"
# A good small file, columns in another order, extra column copied
printf 'label,P,Vx,gamma_rad,alpha_rad,kappa,Fz\n"a, b",0,15,0,0.0087266,0,700\n' >"$tmp/good.csv"
expect_exit 0 "" "good CSV" -- tyre eval "$tyre" --in "$tmp/good.csv"
check "good CSV: header" grep -qx 'label,P,Vx,gamma_rad,alpha_rad,kappa,Fz,Fx,Fy,Mx,My,Mz,t,Mzr,mux,muy,Kya,Kxk' "$tmp/stdout"
check "good CSV: quoted label kept, Fy < 0" sh -c "grep -q '^\"a, b\",0,15,0,0.0087266,0,700,[^,]*,-' '$tmp/stdout'"

# ---- bad usage: exit 2; bad .tir: exit 1 -----------------------------------
expect_exit 2 "Usage" "no subcommand" -- tyre
expect_exit 2 "Usage" "unknown subcommand" -- tyre frobnicate
expect_exit 2 "Usage" "eval without --in" -- tyre eval "$tyre"
expect_exit 2 "Usage" "unknown option" -- tyre eval "$tyre" --in "$tmp/good.csv" --bogus
expect_exit 2 "Usage" "curve bad --fz" -- tyre curve "$tyre" --fz 700,abc
expect_exit 1 "^mmm-cli: .*missing\\.tir" "missing .tir" -- tyre info "$tmp/missing.tir"
printf '[MODEL]\nFITTYP = 61\n' >"$tmp/broken.tir"
expect_exit 1 "^mmm-cli: .*broken\\.tir" "incomplete .tir" -- tyre info "$tmp/broken.tir"

echo "$checks checks, $failures failed ($n_ref reference files)"
[ "$failures" -eq 0 ]
