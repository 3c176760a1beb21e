#!/usr/bin/env bash
# Times the whole sweep of issue 4: the Mirage III over altitude 0:14985:15 x speed 150:299.85:0.15
# (10^6 points), 19 columns, 9 significant digits, to a file, with --threads 1 and 2. Prints the
# best and median wall time of RUNS runs, the maximum resident set size and points per second,
# with the machine's core count and load (measure on a quiet machine: load average well below 1).
# usage: scripts/bench-sweep.sh [PHUGOID (default build/phugoid)] [RUNS (default 5)]
set -euo pipefail
cd "$(dirname "$0")/.."
exe=${1:-build/phugoid}
runs=${2:-5}
[ -x "$exe" ] || { echo "bench-sweep: no executable $exe (run scripts/build.sh)" >&2; exit 1; }
[ -x /usr/bin/time ] || { echo "bench-sweep: needs /usr/bin/time (Debian package time)" >&2; exit 1; }

dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
columns=altitude_m,speed_mps,alpha_deg,CL,CD,thrust_N,E_prime,rho_H_per_m,A1,A2,A3,s1,a,b,period_s,s1_approx,a_approx,b_approx,period_lanchester_s
points=1000000

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'); load average $(cut -d' ' -f1-3 /proc/loadavg)"
echo "sweep: configs/mirage-iii.yaml, altitude 0:14985:15 x speed 150:299.85:0.15 = $points points, 19 columns, --precision 9, to a file"
for threads in 1 2; do
  walls=()
  rss_max=0
  for ((run = 1; run <= runs; run++)); do
    rm -f "$dir/sweep.csv"
    sync  # the previous run's 234 MB is written back now, not during this run
    /usr/bin/time -v -o "$dir/time" "$exe" sweep configs/mirage-iii.yaml \
      --vary condition.altitude=0:14985:15 --vary condition.speed=150:299.85:0.15 \
      --columns "$columns" --precision 9 --threads "$threads" --output "$dir/sweep.csv"
    wall=$(sed -n 's/.*Elapsed (wall clock) time (h:mm:ss or m:ss): //p' "$dir/time" | awk -F: '{ s = 0; for (i = 1; i <= NF; i++) s = s * 60 + $i; print s }')
    rss=$(sed -n 's/.*Maximum resident set size (kbytes): //p' "$dir/time")
    walls+=("$wall")
    [ "$rss" -gt "$rss_max" ] && rss_max=$rss
  done
  rows=$(wc -l < "$dir/sweep.csv")
  [ "$rows" -eq $((points + 1)) ] || { echo "bench-sweep: $rows lines written, expected $((points + 1))" >&2; exit 1; }
  size=$(stat -c %s "$dir/sweep.csv")
  sorted=$(printf '%s\n' "${walls[@]}" | sort -g)
  best=$(head -n 1 <<<"$sorted")
  median=$(sed -n "$(((runs + 1) / 2))p" <<<"$sorted")
  awk -v t="$threads" -v best="$best" -v median="$median" -v rss="$rss_max" -v n="$points" -v size="$size" -v runs="$runs" 'BEGIN {
    printf "--threads %d: wall %.3f s best, %.3f s median of %d; max RSS %.1f MB; %.2f M points/s (best); %.0f MB written\n",
           t, best, median, runs, rss / 1024, n / best / 1e6, size / 1e6 }'
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
