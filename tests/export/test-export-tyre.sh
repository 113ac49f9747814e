# mmm-cli tyre curve --plot: Fy–α, Mz–α and Fx–κ files at the requested loads.
. "$(dirname "$0")/export-lib.sh"

tir="$MMM_DATADIR/tyres/fsae-10in-slick.tir"
"$MMM_CLI" tyre curve "$tir" --fz 500,1000,1500 --plot "$work/curves.png" >"$work/stdout.csv" ||
  fail "tyre curve --plot png failed"
for q in fy mz fx; do
  check_png "$work/curves-$q.png" 1280 800
done
[ ! -s "$work/stdout.csv" ] || fail "--plot without --out still wrote CSV to stdout"

"$MMM_CLI" tyre curve "$tir" --plot "$work/c.svg" --size 900x600 --out "$work/c.csv" ||
  fail "tyre curve --plot svg --out failed"
for q in fy mz fx; do
  check_svg "$work/c-$q.svg" 900 600
done
[ "$(wc -l <"$work/c.csv")" = $((1 + 3 * 2 * 61)) ] || fail "CSV beside the plot is incomplete"

"$MMM_CLI" tyre curve "$tir" --plot "$work/p.pdf" >/dev/null || fail "tyre curve --plot pdf"
for q in fy mz fx; do
  check_pdf "$work/p-$q.pdf" 1 1280 800
done
finish
