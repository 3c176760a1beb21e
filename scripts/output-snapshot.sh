#!/usr/bin/env bash
# Writes the outputs of a fixed set of commands into one folder, one file per command (stdout,
# stderr and exit code), so that a refactor can be checked byte for byte against the binary it
# started from:
#   scripts/output-snapshot.sh build/phugoid /tmp/before   # before the change
#   scripts/output-snapshot.sh build/phugoid /tmp/after    # after it
#   diff -r /tmp/before /tmp/after
# The set: analyze of every shipped case in table, CSV and JSON; response and step of each in
# every model it accepts (linear and nonlinear); a sweep of each in CSV and JSON.
set -uo pipefail
if [ $# -ne 2 ]; then
  echo "usage: $0 PHUGOID_BINARY OUTPUT_DIR" >&2
  exit 2
fi
bin=$(realpath "$1")
out=$2
root=$(cd "$(dirname "$0")/.." && pwd)
mkdir -p "$out"
cd "$root"

n=0
run() {
  local name=$1
  shift
  n=$((n + 1))
  local file="$out/$(printf '%03d' "$n")-$name"
  {
    echo "\$ phugoid $*"
    "$bin" "$@" 2>"$file.stderr"
    echo "exit $?"
  } >"$file.stdout"
}

for config in configs/*.yaml; do
  case=$(basename "$config" .yaml)
  [ "$case" = mirage-iii-aircraft ] && config="configs/mirage-iii-aircraft.yaml configs/sea-level-200mps.yaml"
  [ "$case" = sea-level-200mps ] && continue
  # shellcheck disable=SC2086 # $config may be two files
  for format in table csv json; do
    run "$case-analyze-$format" analyze $config --format "$format"
    for model in cg full; do
      run "$case-response-$model-$format" response $config --model "$model" --nonlinear --format "$format"
      run "$case-step-alpha-$model-$format" step $config --model "$model" --dalpha "1 deg" --nonlinear --format "$format"
      run "$case-step-thrust-$model-$format" step $config --model "$model" --dthrust 0.1 --format "$format"
    done
    run "$case-step-elevator-$format" step $config --model full --delevator "-1 deg" --nonlinear --format "$format"
    run "$case-response-etkin-$format" response $config --model etkin --set "perturbations=[{dV: 10 ft/s}]" \
      --format "$format"
  done
  for format in csv json; do
    run "$case-sweep-speed-$format" sweep $config --vary "condition.speed=100:300:50" --format "$format"
    run "$case-sweep-altitude-$format" sweep $config --vary "condition.altitude=0:12000:3000" --format "$format"
  done
done
echo "$n commands written to $out"
