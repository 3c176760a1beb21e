#!/usr/bin/env bash
# Produces every figure for the shipped configs (SVG, gnuplot from Debian's gnuplot-nox):
#   the free response of each case (speed and γ, height, the two modes; linear and nonlinear),
#   the responses to a thrust step and an angle-of-attack step (linear and nonlinear),
#   and the parameter studies of §10.4 from phugoid sweep.
# usage: scripts/plots.sh [--phugoid PATH] [--out DIR] [--readme]
#   defaults: build/phugoid, build/plots; --readme also copies the README's figures to scripts/figures/.
# Other plotting scripts add their lines below (one section each).
set -euo pipefail
cd "$(dirname "$0")/.."
phugoid=build/phugoid
out=build/plots
readme=0
while [ $# -gt 0 ]; do
  case $1 in
    --phugoid) phugoid=$2; shift 2 ;;
    --out) out=$2; shift 2 ;;
    --readme) readme=1; shift ;;
    -h|--help) sed -n '2,7p' "$0"; exit 0 ;;
    *) echo "plots.sh: unknown argument $1 (try --help)" >&2; exit 2 ;;
  esac
done
command -v gnuplot >/dev/null || { echo "plots.sh: gnuplot is not installed (scripts/install-deps.sh installs gnuplot-nox)" >&2; exit 1; }
[ -x "$phugoid" ] || { echo "plots.sh: no phugoid binary at $phugoid (build it with scripts/build.sh, or pass --phugoid)" >&2; exit 1; }
mkdir -p "$out"
data=$(mktemp -d)
trap 'rm -rf "$data"' EXIT

# A value of the JSON object "steady_state": { ... } (keys one per line), or nothing when null.
steady() { sed -n '/"steady_state": {/,/}/p' "$1" | sed -n "s/.*\"$2\": \([-0-9.eE+]*\).*/\1/p"; }

# ---- phugoid response: one set of figures per case with an aircraft (nonlinear too) ----
for case in mirage-iii mirage-iii-12km mirage-iii-constant-density; do
  "$phugoid" response "configs/$case.yaml" --nonlinear --format csv --output "$data/$case.csv"
  name=$("$phugoid" response "configs/$case.yaml" --format json --t-end 1 | sed -n 's/^  "name": "\(.*\)",$/\1/p')
  gnuplot -e "csv='$data/$case.csv'; out='$out/$case-response'; name='$name'" scripts/plot-response.gp
done
# The Airbus is given as a matrix: linear only, its three initial conditions (a), (b), (c).
for n in 1 2 3; do
  "$phugoid" response configs/airbus-linear.yaml --perturbation $n --format csv --output "$data/airbus-$n.csv"
  gnuplot -e "csv='$data/airbus-$n.csv'; out='$out/airbus-linear-$n-response'; name='Airbus (linear model), initial condition $n'" \
    scripts/plot-response.gp
done

# ---- phugoid step: +10 % thrust and +0.5 deg of angle of attack, Mirage III at sea level ----
step_plot() {  # step_plot NAME TITLE ARGS...
  local name=$1 title=$2
  shift 2
  "$phugoid" step configs/mirage-iii.yaml "$@" --nonlinear --format csv --output "$data/$name.csv"
  "$phugoid" step configs/mirage-iii.yaml "$@" --format json --t-end 1 --output "$data/$name.json"
  local v h ss=""
  v=$(steady "$data/$name.json" V_hat)
  h=$(steady "$data/$name.json" H_m)
  [ -n "$v" ] && ss="$ss Vss=$v*200;"
  [ -n "$h" ] && ss="$ss Hss=$h;"
  gnuplot -e "csv='$data/$name.csv'; out='$out/$name'; name='$title';$ss" scripts/plot-step.gp
}
step_plot mirage-iii-step-thrust "Mirage III, sea level: thrust +10 % (dotted: the linear X_ss)" --dthrust 0.1
step_plot mirage-iii-step-alpha "Mirage III, sea level: angle of attack +0.5 deg (dotted: the linear X_ss)" --dalpha "0.5 deg"

# ---- phugoid sweep (notes §10.4): s1 against V at several altitudes, a and T per engine, periods ----
# Exit code 4 is expected: the lowest speeds cannot be trimmed below alpha_max = 26 deg, and those
# rows are left out of the curves.
sweep() {  # sweep OUTPUT ARGS...
  local csv=$1
  shift
  "$phugoid" sweep configs/mirage-iii.yaml "$@" --format csv --output "$csv" 2>/dev/null || [ $? -eq 4 ]
}
sweep "$data/altitudes.csv" --vary condition.altitude=0,3000,6000,9000,12000 --vary condition.speed=60:250:1
sweep "$data/engines.csv" --set condition.altitude=6000 \
  --vary aircraft.engine=rocket,ramjet,supersonic_jet,subsonic_jet,turbofan,turboprop --vary condition.speed=80:250:1
gnuplot -e "data='$data/altitudes.csv'; output='$out/sweep-s1-vs-speed.svg'" scripts/plot-sweep-s1.gp
gnuplot -e "data='$data/engines.csv'; output='$out/sweep-engines.svg'" scripts/plot-sweep-engines.gp
gnuplot -e "data='$data/altitudes.csv'; output='$out/sweep-period.svg'" scripts/plot-sweep-period.gp

# ---- the figures the README shows ----
if [ "$readme" = 1 ]; then
  mkdir -p scripts/figures
  for f in mirage-iii-response-speed-gamma mirage-iii-response-height mirage-iii-response-modes \
           mirage-iii-step-thrust mirage-iii-step-alpha sweep-s1-vs-speed sweep-engines sweep-period; do
    cp "$out/$f.svg" scripts/figures/
  done
fi

ls "$out"/*.svg
