#!/usr/bin/env bash
# phugoid identify and simulate-flight-test as a user runs them: the shipped flight test, and every
# refusal and error of a bad recording or case, each with its exit status and located message.
# usage: identify.sh PHUGOID REPO
set -u
exe=$1 repo=$2
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
failures=0
check() {  # check NAME EXPECTED_EXIT SUBSTRING ARGS...
  local name=$1 code=$2 text=$3
  shift 3
  local out rc
  out=$("$exe" "$@" 2>&1 </dev/null)
  rc=$?
  if [ "$rc" -ne "$code" ] || [[ "$out" != *"$text"* ]]; then
    echo "FAIL $name: exit $rc (expected $code), expected to find: $text"
    printf '%s\n' "$out" | head -20
    failures=$((failures + 1))
  else
    echo "ok   $name"
  fi
}
case_file=$repo/configs/lab-airplane-flight.yaml
csv=$repo/configs/lab-airplane-run1.csv
# A copy of the shipped case and record in the scratch folder, to break.
cp "$csv" "$tmp/run.csv"
sed 's|file: lab-airplane-run1.csv|file: run.csv|' "$case_file" > "$tmp/case.yaml"

check shipped 0 "Level 1: the whole 95 % interval of zeta" identify "$case_file" --format table
check shipped_json 0 '"ci_covers": "measurement_noise"' identify "$case_file" --format json
check shipped_summary 0 "joint,ls,speed+altitude+pitch,0.2263" identify "$case_file" --format csv
check fit_table 0 "t_s,speed_mps_measured,speed_mps_fitted,speed_mps_baseline,speed_mps_residual" identify "$case_file" --format csv --table fit
check comparison 0 "cg,0.2263" identify "$case_file" --format csv --table comparison
check auto_window 0 '"source": "auto"' identify "$case_file" --set flight_test.window=auto --format json
check peaks_method 0 '"method": "peaks"' identify "$case_file" --method peaks --format json
check output_error 2 "output-error is not implemented yet" identify "$case_file" --method output-error

# File line n of the CSV (line 1 is the header) holds t = (n - 2) / 10 s.
awk -F, 'BEGIN {OFS = ","} NR == 501 {$3 = "nan"} {print}' "$csv" > "$tmp/run.csv"
check nan_in_window 2 'run.csv:501:3: altitude (column "altitude_ft") is missing at t = 49.9 s, inside the window [0 s, 200 s]' identify "$tmp/case.yaml"
awk -F, 'BEGIN {OFS = ","} NR == 801 {$4 = "-2.58e-304"} {print}' "$csv" > "$tmp/run.csv"
check placeholder_in_window 2 'run.csv:801:4: pitch (column "pitch_deg") is missing at t = 79.9 s' identify "$tmp/case.yaml"
awk -F, 'BEGIN {OFS = ","} NR >= 2 && NR <= 4 {$4 = "-2.58e-304"} {print}' "$csv" > "$tmp/run.csv"
check placeholder_outside_ignored 0 '"missing_ignored": 3' identify "$tmp/case.yaml" --set 'flight_test.window=[1 s, 200 s]' --format json
awk -F, 'BEGIN {OFS = ","} NR == 1001 {$1 = "99.75"} {print}' "$csv" > "$tmp/run.csv"
check time_goes_back 2 'run.csv:1001:1: time 99.75 s is not after 99.8 s (line 1000): time must increase strictly' identify "$tmp/case.yaml"
awk -F, 'BEGIN {OFS = ","} NR == 1001 {$1 = "99.8"} {print}' "$csv" > "$tmp/run.csv"
check time_repeated 2 'run.csv:1001:1: time 99.8 s is not after 99.8 s' identify "$tmp/case.yaml"
awk 'NR == 301 {$0 = $0 ",1"} {print}' "$csv" > "$tmp/run.csv"
check field_count 2 'run.csv:301:1: 7 fields, where the header has 6' identify "$tmp/case.yaml"
awk -F, 'BEGIN {OFS = ";"} {$1 = $1; print}' "$csv" | sed '11s/^\([^;]*\);[^;]*;/\1;12,5;/' > "$tmp/run-semicolon.csv"
check decimal_comma_hint 2 'speed (column "speed_kt"): expected a number, got "12,5" (set flight_test.decimal_comma: true' identify "$tmp/case.yaml" --set flight_test.file="$tmp/run-semicolon.csv"
cp "$csv" "$tmp/run.csv"
check missing_column 2 'flight_test.columns.speed: ' identify "$tmp/case.yaml" --set flight_test.columns.speed=tas_kt
check missing_column_names 2 'has no column "tas_kt"' identify "$tmp/case.yaml" --set flight_test.columns.speed=tas_kt
sed 's/units: {time: s, speed: kt, altitude: ft,/units: {time: s, speed: kt,/' "$tmp/case.yaml" > "$tmp/no-unit.yaml"
check missing_unit 2 'flight_test.units.altitude: altitude is mapped to column "altitude_ft" but has no unit' identify "$tmp/no-unit.yaml"
sed 's/, elevator: elevator_deg}/}/; s/, elevator: deg}/}/' "$tmp/case.yaml" > "$tmp/no-elevator.yaml"
check auto_without_elevator 2 'window: auto needs the elevator column (flight_test.columns.elevator)' identify "$tmp/no-elevator.yaml" --set flight_test.window=auto
check window_outside 2 'flight_test.window: the window [0 s, 300 s] is outside the data' identify "$tmp/case.yaml" --set 'flight_test.window=[0 s, 300 s]'
check unmapped_channel 2 'flight_test.channels[1]: expected speed, altitude or pitch, got "alpha"' identify "$tmp/case.yaml" --set 'flight_test.channels=[alpha]'
check too_few_cycles 5 'identification refused: too_few_cycles: the window holds 1.3 cycles' identify "$tmp/case.yaml" --set 'flight_test.window=[0 s, 36 s]'
check few_cycles_warning 0 'warning: few_cycles: only 2.2 cycles in the window' identify "$tmp/case.yaml" --set 'flight_test.window=[0 s, 60 s]' --format csv
check strict_refuses 5 'identification refused: a warning under --strict' --strict identify "$tmp/case.yaml" --set 'flight_test.window=[0 s, 60 s]' --format csv
check no_flight_test 2 'missing required key "flight_test"' identify "$repo/configs/mirage-iii.yaml"
check unreadable 1 'cannot read' identify "$tmp/case.yaml" --set flight_test.file=/nonexistent/run.csv

if command -v gnuplot >/dev/null; then
  check plot 0 "" identify "$case_file" --format csv --plot "$tmp/fit.svg"
  if [ -s "$tmp/fit.svg" ] && grep -q "<svg" "$tmp/fit.svg"; then echo "ok   plot_written"; else echo "FAIL plot_written"; failures=$((failures + 1)); fi
fi
check plot_extension 2 '--plot: expected a file ending in .svg, .png or .pdf, got "fit.gif"' identify "$case_file" --format csv --plot fit.gif

# layout: columns, a folder of one file per quantity (with and without a header line, .csv and .txt
# left off), gives the same estimates as the table.
mkdir "$tmp/cols"
cut -d, -f1 "$csv" > "$tmp/cols/time.csv"
cut -d, -f2 "$csv" > "$tmp/cols/tas.csv"
cut -d, -f3 "$csv" | tail -n +2 > "$tmp/cols/alt.txt"
cut -d, -f4 "$csv" > "$tmp/cols/theta.csv"
cut -d, -f5 "$csv" > "$tmp/cols/aoa.csv"
cat > "$tmp/cols.yaml" <<YAML
flight_test:
  file: cols
  columns: {time: time, speed: tas, altitude: alt, pitch: theta, alpha: aoa}
  units: {time: s, speed: kt, altitude: ft, pitch: deg, alpha: deg}
  channels: [speed, altitude, pitch]
  window: [0 s, 200 s]
YAML
"$exe" identify "$case_file" --format csv > "$tmp/table.csv"
"$exe" identify "$tmp/cols.yaml" --format csv > "$tmp/columns.csv" 2>/dev/null
if cmp -s "$tmp/table.csv" "$tmp/columns.csv"; then echo "ok   columns_layout_same"; else echo "FAIL columns_layout_same"; diff "$tmp/table.csv" "$tmp/columns.csv" | head -5; failures=$((failures + 1)); fi
check columns_layout_json 0 '"layout": "columns"' identify "$tmp/cols.yaml" --format json
check lanchester_without_model 0 'lanchester,0.2245' identify "$tmp/cols.yaml" --format csv --table comparison
head -n 1500 "$tmp/cols/tas.csv" > "$tmp/cols/short.csv"
check columns_unequal 2 'the column files have different numbers of values: ' identify "$tmp/cols.yaml" --set flight_test.columns.speed=short
check columns_missing_file 2 'has no file "nope" (nor with .csv or .txt)' identify "$tmp/cols.yaml" --set flight_test.columns.speed=nope
sed '700s/.*/nan/' "$csv" | cut -d, -f4 > "$tmp/cols/theta.csv"
check columns_nan_located 2 'theta.csv:700:1: pitch (column "theta.csv") is missing at t = 69.8 s' identify "$tmp/cols.yaml"

# simulate-flight-test: --case writes a ready case whose identification finds the linear model's roots.
check simulate 0 "" simulate-flight-test "$repo/configs/lab-airplane.yaml" --set simulate.model=linear --seed 3 --output "$tmp/sim.csv" --case "$tmp/sim.yaml" --truth "$tmp/truth.json"
check simulate_round_trip 0 "Level 1" identify "$tmp/sim.yaml" --format table
check simulate_perturbation 0 "time_s,speed_mps" simulate-flight-test "$repo/configs/mirage-iii.yaml" --set simulate.duration=60 --set simulate.start=perturbation
check simulate_perturbation_missing 2 'simulate.perturbation: start: perturbation 3 of a case with 1 perturbations' simulate-flight-test "$repo/configs/mirage-iii.yaml" --set simulate.duration=60 --set simulate.start=perturbation --set simulate.perturbation=3
check simulate_no_simulate 2 'missing required key "simulate"' simulate-flight-test "$repo/configs/mirage-iii.yaml"
"$exe" simulate-flight-test "$repo/configs/lab-airplane.yaml" --seed 3 > "$tmp/a.csv"
"$exe" simulate-flight-test "$repo/configs/lab-airplane.yaml" --seed 3 > "$tmp/b.csv"
if cmp -s "$tmp/a.csv" "$tmp/b.csv"; then echo "ok   simulate_reproducible"; else echo "FAIL simulate_reproducible"; failures=$((failures + 1)); fi
exit $((failures > 0))
