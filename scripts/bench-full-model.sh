#!/usr/bin/env bash
# Times the 10^6-point full-model sweep: the Boeing 747 in power approach (configs/boeing-747-approach.yaml)
# over altitude 0:9990:10 m x speed 100:299.8:0.2 m/s, 8 columns, 9 significant digits, to a file,
# with --threads 1 and 2, beside scripts/full_model_numpy.py, the same sweep vectorized with NumPy
# (ISA, CG trim by Newton, the 5x5 A, numpy.linalg.eigvals on the batch, modes sorted by modulus).
# Prints best and median wall time of RUNS runs, max RSS, and the NumPy/phugoid ratio, with the
# machine's load (measure on a quiet machine). Needs /usr/bin/time and a python3 with numpy
# (Debian python3-numpy) for the comparison.
# usage: scripts/bench-full-model.sh [PHUGOID (default build/phugoid)] [RUNS (default 3)]
set -euo pipefail
cd "$(dirname "$0")/.."
exe=${1:-build/phugoid}
runs=${2:-3}
[ -x "$exe" ] || { echo "bench-full-model: no executable $exe (run scripts/build.sh)" >&2; exit 1; }
[ -x /usr/bin/time ] || { echo "bench-full-model: needs /usr/bin/time (Debian package time)" >&2; exit 1; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
columns=altitude_m,speed_mps,s1_full,natural_frequency_full_rad_s,damping_ratio_full,period_full_s,sp_natural_frequency_rad_s,sp_damping_ratio
echo "machine: $(nproc) cores; load average $(cut -d' ' -f1-3 /proc/loadavg)"

# Runs "$@" RUNS times; sets best, median (s) and rss (MB, the largest).
measure() {
  local walls=() run
  rss=0
  for ((run = 1; run <= runs; run++)); do
    rm -f "$dir/out.csv"
    sync
    /usr/bin/time -f '%e %M' -o "$dir/time" "$@" > /dev/null
    read -r wall kb < "$dir/time"
    walls+=("$wall")
    rss=$(awk -v a="$rss" -v b="$kb" 'BEGIN { m = b / 1024; print (m > a ? m : a) }')
  done
  best=$(printf '%s\n' "${walls[@]}" | sort -g | head -n 1)
  median=$(printf '%s\n' "${walls[@]}" | sort -g | sed -n "$(((runs + 1) / 2))p")
  lines=$(wc -l < "$dir/out.csv")
}

for threads in 1 2; do
  measure "$exe" sweep configs/boeing-747-approach.yaml --vary condition.altitude=0:9990:10 \
    --vary condition.speed=100:299.8:0.2 --columns "$columns" --precision 9 --threads "$threads" --output "$dir/out.csv"
  printf 'phugoid sweep --threads %d: best %.2f s, median %.2f s, max RSS %.1f MB, %d lines\n' "$threads" "$best" "$median" "$rss" "$lines"
  [ "$threads" = 2 ] && phugoid_best=$best
done

python=
for py in python3 /usr/bin/python3; do
  if command -v "$py" > /dev/null && "$py" -c 'import numpy' 2> /dev/null; then python=$py; break; fi
done
if [ -z "$python" ]; then
  echo "NumPy: not found (apt-get install python3-numpy); comparison skipped"
  exit 0
fi
measure "$python" scripts/full_model_numpy.py "$dir/out.csv"
printf 'NumPy (eigvals on the batch): best %.2f s, median %.2f s, max RSS %.1f MB, %d lines\n' "$best" "$median" "$rss" "$lines"
awk -v n="$best" -v p="$phugoid_best" 'BEGIN { printf "NumPy / phugoid (--threads 2, best): %.1fx\n", n / p }'
