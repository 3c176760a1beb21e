#!/usr/bin/env bash
# Times the 10^6-point full-model sweep: the Boeing 747 in power approach (configs/boeing-747-approach.yaml)
# over altitude 0:9990:10 m x speed 100:299.8:0.2 m/s, 8 columns, 9 significant digits, to a file,
# with --threads 1 and 2, beside scripts/full_model_numpy.py, the same sweep vectorized with NumPy
# (ISA, CG trim by Newton, the 5x5 A, numpy.linalg.eigvals on the batch, modes sorted by modulus).
# The three run side by side, one after the other in each of RUNS rounds, so that all see the same
# state of the machine. Prints best and median wall time of each, max RSS, and the NumPy/phugoid
# ratio (its median over the rounds and the ratio of best times), with the machine's load (measure
# on a quiet machine). Needs /usr/bin/time and a python3 with numpy (Debian python3-numpy) for the
# comparison.
# usage: scripts/bench-full-model.sh [PHUGOID (default build/phugoid)] [RUNS (default 3)]
set -euo pipefail
cd "$(dirname "$0")/.."
exe=${1:-build/phugoid}
runs=${2:-3}
[ -x "$exe" ] || { echo "bench-full-model: no executable $exe (run scripts/build.sh)" >&2; exit 1; }
source scripts/bench-common.sh
bench_setup
columns=altitude_m,speed_mps,s1_full,natural_frequency_full_rad_s,damping_ratio_full,period_full_s,sp_natural_frequency_rad_s,sp_damping_ratio
echo "machine: $(nproc) cores; load average $(cut -d' ' -f1-3 /proc/loadavg)"

bench_numpy_python
[ -z "$numpy_python" ] && echo "NumPy: not found (apt-get install python3-numpy); comparison skipped"

for ((run = 1; run <= runs; run++)); do
  if [ -n "$numpy_python" ]; then
    bench_time numpy "$numpy_python" scripts/full_model_numpy.py "$bench_out"
    bench_check_lines 1000001 NumPy
  fi
  for threads in 1 2; do
    bench_time "threads$threads" "$exe" sweep configs/boeing-747-approach.yaml --vary condition.altitude=0:9990:10 \
      --vary condition.speed=100:299.8:0.2 --columns "$columns" --precision 9 --threads "$threads" --output "$bench_out"
    bench_check_lines 1000001 "--threads $threads"
  done
done

for threads in 1 2; do
  printf 'phugoid sweep --threads %d: best %.2f s, median %.2f s of %d, max RSS %s MB\n' "$threads" \
    "$(bench_best "threads$threads")" "$(bench_median "threads$threads")" "$runs" "$(bench_rss_mb "threads$threads")"
done
[ -z "$numpy_python" ] && exit 0
printf 'NumPy (eigvals on the batch): best %.2f s, median %.2f s of %d, max RSS %s MB\n' \
  "$(bench_best numpy)" "$(bench_median numpy)" "$runs" "$(bench_rss_mb numpy)"
echo "NumPy / phugoid (--threads 2): $(bench_ratio numpy threads2)x (median of the $runs rounds), $(bench_best_ratio numpy threads2)x (best times)"
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
