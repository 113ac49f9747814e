# mmm-cli compare: compare.csv's rows and deltas, the overlaid plots, the terminal table.
. "$(dirname "$0")/export-lib.sh"

# column N of the row with key K (CSV cells of compare.csv never hold commas in these columns
# except quoted names in the header, which this does not read)
csv_cell () { # FILE KEY COLUMN
  awk -F, -v key="$2" -v col="$3" '$1 == key { print $col }' "$1"
}

# The baseline against itself: every delta is exactly 0 (or empty when unavailable).
"$MMM_CLI" compare "$setup" "$setup" --quiet --out "$work/self" >"$work/self.txt" ||
  fail "compare baseline baseline failed"
csv="$work/self/compare.csv"
[ -s "$csv" ] || fail "compare.csv missing"
head -1 "$csv" | grep -q '^key,zone,kpi,unit,' || fail "compare.csv header: $(head -1 "$csv")"
head -1 "$csv" | grep -q ',note$' || fail "compare.csv has no note column"
rows=$(($(wc -l <"$csv") - 1))
[ "$rows" -ge 60 ] || fail "compare.csv has $rows rows, expected one per scalar KPI (>= 60)"
for key in corner_entry.control_nm_per_deg limit.grip_g limit.balance_nm max_steady_state.ay_g max_yaw_moment.max.n_nm \
  ride_and_roll.roll_gradient_deg_per_g ride_and_roll.understeer_gradient_road_deg_per_g \
  limit_car_state.fl.fy_n max_yaw_moment.max.yaw_acceleration_radps2; do
  [ "$(awk -F, -v k="$key" '$1 == k' "$csv" | wc -l)" = 1 ] || fail "no single row $key"
done
# Same setup twice: the columns get told apart by file and number.
head -1 "$csv" | grep -q '#2' || fail "duplicate setups not told apart in the header"
# key,zone,kpi,unit,base,variant,delta,note: the delta column is 7 (no quoted commas in the
# labels); every delta is 0 or empty.
bad=$(awk -F, 'NR > 1 && $7 != "" && $7 != "0" { print $1 "=" $7 }' "$csv")
[ -z "$bad" ] || fail "baseline vs itself has nonzero deltas: $bad"
[ "$(csv_cell "$csv" limit.grip_g 7)" = 0 ] || fail "limit.grip_g delta is not 0"
grep -q '^  \[1\] .*(baseline)' "$work/self.txt" || fail "terminal table has no run legend"
grep -q '^2\. Limit behaviour' "$work/self.txt" || fail "terminal table has no zone 2"
for stem in mmd stability_index delta_ay beta_ay; do
  check_png "$work/self/$stem.png" 1280 800
done

# A variant with less rear grip: grip changes, the roll stiffness does not.
make_variant "$work/variant.yaml"
"$MMM_CLI" compare "$setup" "$work/variant.yaml" --quiet --out "$work/var" --plots png,svg \
  --size 800x600 >"$work/var.txt" || fail "compare baseline variant failed"
csv="$work/var/compare.csv"
base=$(csv_cell "$csv" limit.grip_g 5)
var=$(csv_cell "$csv" limit.grip_g 6)
delta=$(csv_cell "$csv" limit.grip_g 7)
awk -v d="$delta" 'BEGIN { exit !(d + 0 < -0.01) }' ||
  fail "grip delta '$delta' is not clearly negative (base $base, variant $var)"
awk -v b="$base" -v v="$var" -v d="$delta" 'BEGIN { e = v - b - d; exit !(e < 1e-8 && e > -1e-8) }' ||
  fail "grip delta $delta is not variant - baseline ($var - $base)"
[ "$(csv_cell "$csv" ride_and_roll.roll_stiffness_front_nm_per_deg 7)" = 0 ] ||
  fail "front roll stiffness changed with the rear tyre's grip"
for stem in mmd stability_index delta_ay beta_ay; do
  check_png "$work/var/$stem.png" 800 600
  check_svg "$work/var/$stem.svg" 800 600
done

# Two speeds: four runs, each variant against the baseline at its speed.
"$MMM_CLI" compare "$setup" "$work/variant.yaml" --speed-kph 40,80 --quiet --out "$work/sp" \
  >"$work/sp.txt" || fail "compare at two speeds failed"
head -1 "$work/sp/compare.csv" | grep -q '@ 40 km/h.*@ 80 km/h' ||
  fail "speeds not in the column names: $(head -1 "$work/sp/compare.csv")"
grep -q '\[4\] .*80 km/h (against \[3\])' "$work/sp.txt" ||
  fail "the 80 km/h variant is not compared with the 80 km/h baseline"
# key..unit, [1] base@40, [2] var@40, delta, [3] base@80, [4] var@80, delta, note = 11 fields
# per row (quoted cells, such as the note naming runs at the grid's edge, taken out).
[ "$(sed 's/"[^"]*"//g' "$work/sp/compare.csv" | awk -F, '$1 == "limit.grip_g" { print NF }')" = 11 ] ||
  fail "two speeds: expected 11 columns in limit.grip_g's row"
# The sidecar: both sides (left.*, right.*) and its extras, the per-side understeer gradient
# exactly as `mmm-cli run` writes it in kpi.json, and the grid-edge note naming every run.
sidecar="$MMM_DATADIR/setups/sidecar.yaml"
"$MMM_CLI" compare "$sidecar" "$sidecar" --quiet --out "$work/sc" >"$work/sc.txt" ||
  fail "compare sidecar sidecar failed"
"$MMM_CLI" run "$sidecar" --quiet --out "$work/sc-run" >/dev/null || fail "run sidecar failed"
csv="$work/sc/compare.csv"
for key in left.limit.grip_g right.limit.grip_g left_right_grip_ratio.limit \
  tip_limit.left_turn.ay_g tip_limit.right_turn.ay_g straight_line_trim.delta_deg \
  straight_line_trim.pull_n_nm right.ride_and_roll.understeer_gradient_road_deg_per_g; do
  [ "$(awk -F, -v k="$key" '$1 == k' "$csv" | wc -l)" = 1 ] || fail "sidecar: no single row $key"
done
json_ug () { # SIDE: understeer_gradient_road_deg_per_g of kpi.json's side
  awk -v side="\"$1\": {" 'index($0, side) { in_side = 1 }
    in_side && /"understeer_gradient_road_deg_per_g"/ { sub(/.*"value": /, ""); sub(/}.*/, ""); print; exit }' \
    "$work/sc-run/kpi.json"
}
for side in left right; do
  a=$(json_ug "$side")
  b=$(csv_cell "$csv" "$side.ride_and_roll.understeer_gradient_road_deg_per_g" 5)
  [ -n "$a" ] && [ "$a" = "$b" ] || fail "sidecar $side understeer gradient: run '$a', compare '$b'"
done
grep -q '^2\. Limit behaviour (right turns)' "$work/sc.txt" || fail "sidecar table: no right turns"
edge=$(grep -m1 'at_grid_edge: ' "$csv")
case "$edge" in
  *"sidecar.yaml), "*"sidecar.yaml #2)"*) ;;
  *) fail "the grid-edge note does not name every run: $edge" ;;
esac
grep -q '^  \* the KPI.s point lies on the run.s grid edge' "$work/sc.txt" ||
  fail "the table has no grid-edge footnote"
finish
