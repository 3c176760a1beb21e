#!/usr/bin/env bash
# scripts.PlotsSweepLayout: the figures of plots.sh --sweep as a reader sees them (read from the SVG's
# geometry): the key of a sweep over five altitudes, and of one over six engines, sits in its own
# margin, clear of the plot's frame, with its longest entry inside its box and the canvas; a sweep
# given in feet and knots has its legend, title and x axis in ft and kt (also when --columns kept only
# the _ft column), not in metres; a curve of 12 points or fewer has its points marked, a longer one
# not; the y label is drawn for y tics of 7 characters (-0.0015).
# usage: tests/cli/plots-sweep-layout.sh PHUGOID (from the source tree); exit 77 (skipped) without gnuplot.
set -euo pipefail
phugoid=$1
command -v gnuplot >/dev/null || { echo "SKIPPED: gnuplot is not installed (scripts/install-deps.sh installs gnuplot-nox)"; exit 77; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
sweep() {  # sweep OUTPUT ARGS...: a sweep of the Mirage III (exit 4, some points without trim, is fine)
  local csv=$1
  shift
  "$phugoid" sweep configs/mirage-iii.yaml "$@" --format csv --output "$dir/$csv" 2>/dev/null || [ $? -eq 4 ]
}
sweep altitudes.csv --vary condition.altitude=0,3000,6000,9000,12000 --vary condition.speed=60:250:1
sweep engines.csv --set condition.altitude=6000 \
  --vary aircraft.engine=rocket,ramjet,supersonic_jet,subsonic_jet,turbofan,turboprop --vary condition.speed=80:250:1
sweep feet.csv --vary "condition.altitude=0,10000,20000 ft" --vary "condition.speed=200:480:10 kt"
sweep feet-only.csv --vary "condition.altitude=0,10000,20000 ft" --vary "condition.speed=200:480:10 kt" \
  --columns condition.altitude_ft,condition.speed_kt,s1,a,period_s
sweep one-altitude.csv --vary "condition.altitude=10000 ft" --vary "condition.speed=200:480:10 kt"
sweep few.csv --vary condition.altitude=0,3000,6000 --vary condition.speed=150:250:50
scripts/plots.sh --out "$dir/figs" --formats svg --sweep "$dir/altitudes.csv" --sweep "$dir/engines.csv" \
  --sweep "$dir/feet.csv" --sweep "$dir/feet-only.csv" --sweep "$dir/one-altitude.csv" --sweep "$dir/few.csv" >"$dir/log" 2>&1 ||
  { cat "$dir/log"; fail "plots.sh exited non-zero"; }
if grep -Ei "warning|error|line [0-9]+:" "$dir/log" | grep -Ev '\.svg$'; then fail "gnuplot complained (above)"; fi
for f in altitudes-s1 altitudes-a-T altitudes-period engines-s1 engines-a-T feet-s1 feet-a-T feet-period feet-only-s1 \
         one-altitude-s1 few-s1 few-a-T few-period; do
  [ -s "$dir/figs/$f.svg" ] && grep -q '</svg>' "$dir/figs/$f.svg" || fail "no complete figure $f.svg"
done

# rects SVG: "xmin xmax ymin ymax" of each closed rectangle drawn (the plots' frames, the keys' boxes).
rects() {
  grep -o "M[0-9.]*,[0-9.]* L[0-9.]*,[0-9.]* L[0-9.]*,[0-9.]* L[0-9.]*,[0-9.]* L[0-9.]*,[0-9.]* Z" "$1" |
    awk -F'[ ML,Z]+' '{
      x0 = x1 = $2; y0 = y1 = $3
      for (i = 4; i <= 8; i += 2) { if ($i < x0) x0 = $i; if ($i > x1) x1 = $i; if ($(i + 1) < y0) y0 = $(i + 1); if ($(i + 1) > y1) y1 = $(i + 1) }
      print x0, x1, y0, y1 }' |
    sort -u
}
width() { sed -n 's/^ *viewBox="0 0 \([0-9]*\) [0-9]*".*/\1/p' "$1" | head -n 1; }
# key_clear SVG ENTRY: the key's boxes lie right of every frame and inside the canvas, and ENTRY (the
# longest, right-aligned at the sample) starts inside its box and right of the frames, at 7.8 px a
# character (12 px DejaVu Sans is narrower: 6.4 px on average, 7.6 px a digit).
key_clear() {
  local svg=$1 entry=$2 w frame_right key_left key_right x start
  w=$(width "$svg")
  frame_right=$(rects "$svg" | awk -v w="$w" '$1 < w / 4 && $2 > m { m = $2 } END { print m + 0 }')
  key_left=$(rects "$svg" | awk -v w="$w" '$1 > w / 2 && (m == "" || $1 < m) { m = $1 } END { print m }')
  key_right=$(rects "$svg" | awk -v w="$w" '$1 > w / 2 && $2 > m { m = $2 } END { print m + 0 }')
  [ -n "$key_left" ] || fail "$svg: no key box outside the plot"
  awk -v k="$key_left" -v f="$frame_right" 'BEGIN { exit !(k > f + 4) }' ||
    fail "$(basename "$svg"): the key's box (from x = $key_left) overlaps the plot's frame (to x = $frame_right)"
  awk -v k="$key_right" -v w="$w" 'BEGIN { exit !(k <= w) }' || fail "$(basename "$svg"): the key's box leaves the canvas"
  x=$( { grep -B1 ">$entry</text>" "$svg" || true; } | sed -n 's/.*translate(\([0-9.]*\),.*/\1/p' | sort -n | head -n 1)
  [ -n "$x" ] || fail "$(basename "$svg"): no legend entry $entry"
  start=$(awk -v x="$x" -v n="${#entry}" 'BEGIN { print x - 7.8 * n }')
  awk -v s="$start" -v k="$key_left" -v f="$frame_right" 'BEGIN { exit !(s > k + 2 && s > f + 4) }' ||
    fail "$(basename "$svg"): the entry \"$entry\" (from x ≈ $start) is not inside the key's box (from x = $key_left) clear of the frame (x = $frame_right)"
}
key_clear "$dir/figs/altitudes-s1.svg" "H = 12000 m"
key_clear "$dir/figs/altitudes-a-T.svg" "H = 12000 m"
key_clear "$dir/figs/engines-a-T.svg" "supersonic jet"
key_clear "$dir/figs/engines-s1.svg" "supersonic jet"
key_clear "$dir/figs/feet-s1.svg" "H = 20000 ft"
# Both panels of a and T: two frames, two keys.
[ "$(rects "$dir/figs/engines-a-T.svg" | awk '$1 > 450' | wc -l)" -eq 2 ] || fail "engines-a-T.svg: not one key per panel"

# Feet and knots as the sweep gave them: the legend, the x axis and its tics (up to 480 kt, not 247 m/s).
for f in feet-s1 feet-a-T feet-period feet-only-s1; do
  for h in 0 10000 20000; do grep -q ">\(exact 2π/b, \)\{0,1\}H = $h ft<" "$dir/figs/$f.svg" || fail "$f.svg: no legend entry H = $h ft"; done
  if grep -q ">H = [0-9.]* m<\|H = 3048 m\|H = 6096 m" "$dir/figs/$f.svg"; then fail "$f.svg: a legend entry in metres"; fi
  grep -q ">speed Vₑ \[kt\]<" "$dir/figs/$f.svg" || fail "$f.svg: the x axis is not in kt"
  grep -q "<text> 450</text>" "$dir/figs/$f.svg" || fail "$f.svg: no x tic at 450 kt"
done
grep -q "Mirage III, subsonic jet, H = 10000 ft: the aperiodic root s1 against the speed" "$dir/figs/one-altitude-s1.svg" ||
  fail "one-altitude-s1.svg: the fixed altitude is not in the title in ft"

# Few points marked (point symbols: <use> of a gnuplot point), many points not.
marks() { grep -c "<use xlink:href='#gpPt[0-9]*' transform=" "$1" || true; }
[ "$(marks "$dir/figs/few-s1.svg")" -ge 9 ] || fail "few-s1.svg: the 3 x 3 points are not marked"
[ "$(marks "$dir/figs/few-a-T.svg")" -ge 18 ] || fail "few-a-T.svg: the 3 x 3 points of each panel are not marked"
[ "$(marks "$dir/figs/few-period.svg")" -ge 18 ] || fail "few-period.svg: the exact and approximate periods' points are not marked"
for f in altitudes-s1 altitudes-a-T altitudes-period engines-a-T feet-s1; do
  [ "$(marks "$dir/figs/$f.svg")" -eq 0 ] || fail "$f.svg: a curve of many points is marked"
done

# The y label beside tics of 7 characters (gnuplot leaves out a label that does not fit the margin).
grep -q "<text>-0.0015</text>" "$dir/figs/feet-s1.svg" || fail "feet-s1.svg: the y tics are not the 7-character ones this test is about"
grep -q ">s1 \[1/s\]<" "$dir/figs/feet-s1.svg" || fail "feet-s1.svg: no y label"
grep -q ">damping a \[1/s\]<" "$dir/figs/few-a-T.svg" || fail "few-a-T.svg: no y label on the damping panel"
echo "sweep figures: keys clear of the frames, units as given, few points marked, y labels drawn"
