#!/usr/bin/env bash
# Times the whole sweep of issue 4: the Mirage III over altitude 0:14985:15 x speed 150:299.85:0.15
# (10^6 points), 19 columns, 9 significant digits, to a file, with --threads 1 and 2, and beside it
# the same sweep as a vectorized NumPy script (when a python3 with numpy is found; Debian package
# python3-numpy). The three run side by side, one after the other in each of RUNS rounds, so that
# all see the same state of the machine. Prints the best and median wall time of each, the maximum
# resident set size and points per second, and the NumPy/phugoid ratio: its median over the rounds
# and the ratio of best times, with the machine's core count and load (measure on a quiet machine:
# load average well below 1).
# usage: scripts/bench-sweep.sh [PHUGOID (default build/phugoid)] [RUNS (default 5)]
set -euo pipefail
cd "$(dirname "$0")/.."
exe=${1:-build/phugoid}
runs=${2:-5}
[ -x "$exe" ] || { echo "bench-sweep: no executable $exe (run scripts/build.sh)" >&2; exit 1; }
source scripts/bench-common.sh
bench_setup
columns=altitude_m,speed_mps,alpha_deg,CL,CD,thrust_N,E_prime,rho_H_per_m,A1,A2,A3,s1,a,b,period_s,s1_approx,a_approx,b_approx,period_lanchester_s
points=1000000

echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ *//'); load average $(cut -d' ' -f1-3 /proc/loadavg)"
echo "sweep: configs/mirage-iii.yaml, altitude 0:14985:15 x speed 150:299.85:0.15 = $points points, 19 columns, --precision 9, to a file"

bench_numpy_python
if [ -n "$numpy_python" ]; then
  cat > "$bench_dir/sweep_numpy.py" <<'PYTHON'
# The same sweep as a user would vectorize it with NumPy: ISA, Newton trim, A, A1..A3, the roots by
# Newton on the cubic and deflation, the approximations, 19 columns to 9 digits; the Mirage III
# data of configs/mirage-iii.yaml are written in.
import sys
import numpy as np

out = sys.argv[1]
g = 9.80665; R = 287.05287; m = 7400.0; S = 36.0; CLa = 0.03846153846153846 * 180 / np.pi; CD0 = 0.015; k = 0.4
n_V, n_rho = 0.0, 1.0
H = np.repeat(np.arange(1000) * 15.0, 1000)
V = np.tile(150.0 + np.arange(1000) * 0.15, 1000)
# ISA, troposphere and lower stratosphere (the grid stops at 14 985 m)
T11, p11 = 216.65, 101325.0 * (216.65 / 288.15) ** (g / (R * 0.0065))
tropo = H < 11000.0
T = np.where(tropo, 288.15 - 0.0065 * H, T11)
p = np.where(tropo, 101325.0 * (T / 288.15) ** (g / (R * 0.0065)), p11 * np.exp(-g * (H - 11000.0) / (R * T11)))
rho = p / (R * T)
rho_H = np.where(tropo, -(g / R - 0.0065) / T, -(g / R) / T)
# trim: C_L + C_D tan(alpha) = m g / (q S), Newton from the lift-only guess
W = m * g / (0.5 * rho * V * V * S)
alpha = W / CLa
for _ in range(8):
    CL = CLa * alpha; CD = CD0 + k * CL * CL; t = np.tan(alpha); c = np.cos(alpha)
    f = CL + CD * t - W
    fp = CLa + 2 * k * CL * CLa * t + CD / (c * c)
    alpha = alpha - f / fp
CL = CLa * alpha; CD = CD0 + k * CL * CL; t = np.tan(alpha)
thrust = 0.5 * rho * V * V * S * CD / np.cos(alpha)
E = CL / CD + t
gVE = g / (V * E)
U_V = (n_V - 2) * gVE; U_H = (n_rho - 1) * rho_H * gVE; U_g = -g / V
G_V = 2 * g / V + (n_V - 2) * gVE * t; G_H = rho_H * (g / V + (n_rho - 1) * gVE * t)
A1 = -U_V; A2 = -V * G_H - U_g * G_V; A3 = V * (U_V * G_H - U_H * G_V)
# roots: Newton on the cubic from -A3/A2, deflation, the quadratic's complex pair
s1 = -A3 / A2
for _ in range(6):
    s1 = s1 - (((s1 + A1) * s1 + A2) * s1 + A3) / ((3 * s1 + 2 * A1) * s1 + A2)
P = A1 + s1; Q = A2 + s1 * P
a = -0.5 * P; b = 0.5 * np.sqrt(np.maximum(4 * Q - P * P, 0.0))
period = 2 * np.pi / b
ratio = A3 / A2; a_ap = 0.5 * (ratio - A1); b_ap = np.sqrt(A2 + 2 * a_ap * ratio - a_ap * a_ap)
table = np.column_stack([H, V, np.degrees(alpha), CL, CD, thrust, E, rho_H, A1, A2, A3, s1, a, b, period,
                         -ratio, a_ap, b_ap, np.pi * np.sqrt(2) * V / g])
header = "altitude_m,speed_mps,alpha_deg,CL,CD,thrust_N,E_prime,rho_H_per_m,A1,A2,A3,s1,a,b,period_s,s1_approx,a_approx,b_approx,period_lanchester_s"
np.savetxt(out, table, fmt="%.9g", delimiter=",", header=header, comments="")
PYTHON
else
  echo "NumPy: no python3 with numpy (Debian package python3-numpy): not compared"
fi

for ((run = 1; run <= runs; run++)); do
  if [ -n "$numpy_python" ]; then
    bench_time numpy "$numpy_python" "$bench_dir/sweep_numpy.py" "$bench_out"
    bench_check_lines $((points + 1)) NumPy
  fi
  for threads in 1 2; do
    bench_time "threads$threads" "$exe" sweep configs/mirage-iii.yaml \
      --vary condition.altitude=0:14985:15 --vary condition.speed=150:299.85:0.15 \
      --columns "$columns" --precision 9 --threads "$threads" --output "$bench_out"
    bench_check_lines $((points + 1)) "--threads $threads"
    size=$(stat -c %s "$bench_out")
  done
done

report() {
  awk -v what="$1" -v best="$(bench_best "$2")" -v median="$(bench_median "$2")" -v rss="$(bench_rss_mb "$2")" \
      -v n="$points" -v size="$size" -v runs="$runs" 'BEGIN {
    printf "%s: wall %.3f s best, %.3f s median of %d; max RSS %.1f MB; %.2f M points/s (best); %.0f MB written\n",
           what, best, median, runs, rss, n / best / 1e6, size / 1e6 }'
}
[ -n "$numpy_python" ] && report "NumPy ($("$numpy_python" -c 'import numpy; print(numpy.__version__)'))" numpy
for threads in 1 2; do
  report "--threads $threads" "threads$threads"
  [ -n "$numpy_python" ] &&
    echo "  NumPy / phugoid: $(bench_ratio numpy "threads$threads")x (median of the $runs rounds), $(bench_best_ratio numpy "threads$threads")x (best times)"
done
echo "load average after: $(cut -d' ' -f1-3 /proc/loadavg)"
