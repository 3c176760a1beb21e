#!/usr/bin/env bash
# The exported Octave script as a user runs it: the case on standard input, the script through
# --output, `octave --no-gui -q model.m` printing the damp table of each model, whose frequencies
# are analyze's (the phugoid's and the short period's natural frequencies, to damp's 3 digits).
# Exit 77 (skipped) when octave or its control package is not installed.
# usage: export.sh PHUGOID
set -euo pipefail
bin=$1
if ! octave --no-gui -q --eval "pkg load control" >/dev/null 2>&1; then
  echo "octave with its control package is not installed (Debian: octave, octave-control): skipped"
  exit 77
fi
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
"$bin" export octave - --output "$scratch/model.m" < configs/navion.yaml
out=$(cd "$scratch" && octave --no-gui -q model.m 2>&1)
fail() { echo "FAIL: $*"; printf '%s\n' "$out"; exit 1; }
# the full model's phugoid, short period and height root, and the CG model's phugoid (analyze: omega_n
# 0.215909 and 3.57292 rad/s, the height root -9.33684e-4 1/s; the CG model's omega_n 0.260224 rad/s)
for row in "2.16e-01" "3.57e+00" "9.34e-04" "2.60e-01"; do
  grep -q -- "$row" <<<"$out" || fail "no $row in the damp tables"
done
[ "$(grep -c 'Pole' <<<"$out")" -eq 2 ] || fail "not two damp tables (full, cg)"
echo "the exported script runs in octave and prints both damp tables"
