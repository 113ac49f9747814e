# mmm-cli report: a 6-page A4 landscape PDF (setup, KPI zones, four plots).
. "$(dirname "$0")/export-lib.sh"

"$MMM_CLI" report "$setup" --quiet --out "$work/report.pdf" || fail "report failed"
check_pdf "$work/report.pdf" 6 841.89 595.28
if [ -n "$MMM_PDFINFO" ]; then
  pdf_field "$work/report.pdf" Title | grep -q 'FSAE car' || fail "report title metadata"
fi
# The text of the pages, when pdftotext is around: the setup, the zones and a plot title.
if command -v pdftotext >/dev/null 2>&1; then
  pdftotext -layout "$work/report.pdf" "$work/report.txt"
  for text in 'FSAE car (typical, 2025)' 'Mass and geometry' 'Notes' 'Typical Formula SAE car' \
    '1. Corner entry' '4. Max steady state' '7. Ride and roll' 'Yaw moment diagram' 'page 6 of 6'; do
    grep -qF "$text" "$work/report.txt" || fail "report has no '$text'"
  done
fi
"$MMM_CLI" report "$setup" --quiet --speed-kph 50 --out "$work/r50.pdf" || fail "report at 50 km/h"
check_pdf "$work/r50.pdf" 6 841.89 595.28
finish
