#!/usr/bin/env bash
# The example files imported as a user would, each case analysed (also under --strict); the AVL case
# byte for byte the expected one; warnings on stderr only; nothing on stdout when refused.
# usage: import.sh PHUGOID_BINARY IMPORT_EXAMPLES_DIR
set -euo pipefail
bin=$1
dir=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }
cd "$dir"
"$bin" import avl pelican.st --run pelican.run --mass pelican.mass >"$scratch/pelican.yaml" 2>"$scratch/err"
cmp -s "$scratch/pelican.yaml" pelican.expected.yaml || fail "pelican.yaml differs from pelican.expected.yaml"
grep -q "^phugoid import: warning: moments transferred" "$scratch/err" || fail "no transfer warning on stderr"
"$bin" --strict analyze "$scratch/pelican.yaml" --format csv >/dev/null
"$bin" import avl pelican-mrf.st pelican.run pelican.mass --output "$scratch/mrf.yaml" 2>/dev/null
"$bin" --strict analyze "$scratch/mrf.yaml" --format csv >/dev/null
"$bin" import vspaero kestrel.stab --length-unit m --alpha 3deg --set aircraft.mass="8.1 kg" \
  --set aircraft.pitch_inertia="1.9 kg m^2" --set aircraft.engine=turboprop >"$scratch/kestrel.yaml" 2>/dev/null
"$bin" --strict analyze "$scratch/kestrel.yaml" --format csv >/dev/null
"$bin" import datcom wren-for006.dat --alpha 2deg --set aircraft.mass="1100 kg" \
  --set aircraft.pitch_inertia="1800 kg m^2" --set aircraft.engine=piston >"$scratch/wren.yaml" 2>/dev/null
"$bin" --strict analyze "$scratch/wren.yaml" --format csv >/dev/null
# A refusal writes nothing on stdout and names the file and line.
set +e
out=$("$bin" import vspaero kestrel-alpha.stab --length-unit m --alpha 5deg --set aircraft.mass=8 \
  --set aircraft.pitch_inertia=2 --set aircraft.engine=turboprop 2>"$scratch/err")
code=$?
set -e
[ "$code" -eq 2 ] || fail "exit $code for an angle not in the file"
[ -z "$out" ] || fail "stdout not empty on a refusal"
grep -q "kestrel-alpha.stab:11: --alpha 5deg: no block at that angle of attack (AoA 2, 3, 4 deg)" "$scratch/err" ||
  fail "unexpected message: $(cat "$scratch/err")"
echo "import: the example files imported and analysed"
