# Sourced by bench-sweep.sh and bench-full-model.sh: times several commands side by side, round by
# round (each round runs every contender once, one after the other), so that all of them see the
# same state of a noisy machine; a ratio is then taken within each round and its median reported
# beside the ratio of best times. Needs /usr/bin/time (Debian package time) for the peak RSS.
#
#   bench_setup             a scratch directory $bench_dir, removed on exit; $bench_out is the
#                           file each command writes (removed, and the previous one synced to
#                           disk, before each run)
#   bench_time NAME CMD...  runs CMD once, appending its wall time to NAME's list; the first time
#                           for NAME, runs it once more, untimed, under /usr/bin/time for its peak RSS
#   bench_best/bench_median NAME, bench_rss_mb NAME, bench_ratio NAME_A NAME_B (median over rounds
#   of A's time / B's), bench_best_ratio NAME_A NAME_B
#   bench_numpy_python      sets $numpy_python to a python3 that imports numpy, or empty
#   bench_check_lines N WHAT  exits unless $bench_out has N lines (WHAT names the run)

bench_setup() {
  [ -x /usr/bin/time ] || { echo "bench: needs /usr/bin/time (Debian package time)" >&2; exit 1; }
  bench_dir=$(mktemp -d)
  trap 'rm -rf "$bench_dir"' EXIT
  bench_out=$bench_dir/out
  declare -gA bench_walls=() bench_rss=()
}

# The clock is bash's $EPOCHREALTIME (bash 5), read without starting a process: two `date`
# processes and /usr/bin/time around the command added about 20 ms to every time (measured with
# `true`), 7 % of a 0.27 s sweep against 0.4 % of NumPy's 5 s, which biased the ratio. The peak RSS
# comes from a run of its own. The time still includes the command's own start: bash's fork and
# exec (about 3 ms for /bin/true), the dynamic loading, and the exit.
bench_fresh_out() {
  rm -f "$bench_out"
  sync  # the previous run's output is written back now, not during this run
}

bench_time() {
  local name=$1 start end kb
  shift
  [ -n "${EPOCHREALTIME:-}" ] || { echo "bench: needs bash 5 (\$EPOCHREALTIME)" >&2; exit 1; }
  bench_fresh_out
  start=${EPOCHREALTIME/,/.}  # the locale's decimal mark
  "$@" > /dev/null
  end=${EPOCHREALTIME/,/.}
  bench_walls[$name]+="$(awk -v s="$start" -v e="$end" 'BEGIN { printf "%.3f", e - s }') "
  if [ -z "${bench_rss[$name]:-}" ]; then
    bench_fresh_out
    /usr/bin/time -f '%M' -o "$bench_dir/rss" "$@" > /dev/null
    kb=$(tail -n 1 "$bench_dir/rss")
    bench_rss[$name]=$kb
  fi
  return 0
}

bench_list() { tr ' ' '\n' <<< "${bench_walls[$1]}" | grep .; }
bench_best() { bench_list "$1" | sort -g | head -n 1; }
bench_median() { bench_list "$1" | sort -g | awk '{ v[NR] = $1 } END { print (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'; }
bench_rss_mb() { awk -v kb="${bench_rss[$1]:-0}" 'BEGIN { printf "%.1f", kb / 1024 }'; }
bench_ratio() {
  paste <(bench_list "$1") <(bench_list "$2") | awk '{ print $1 / $2 }' | sort -g |
    awk '{ v[NR] = $1 } END { printf "%.1f", (NR % 2) ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2 }'
}
bench_best_ratio() { awk -v a="$(bench_best "$1")" -v b="$(bench_best "$2")" 'BEGIN { printf "%.1f", a / b }'; }

bench_numpy_python() {
  numpy_python=
  local py
  for py in python3 /usr/bin/python3; do
    if command -v "$py" > /dev/null && "$py" -c 'import numpy' 2> /dev/null; then numpy_python=$py; return; fi
  done
}

bench_check_lines() {
  local lines
  lines=$(wc -l < "$bench_out")
  [ "$lines" -eq "$1" ] || { echo "bench: $2: $lines lines written, expected $1" >&2; exit 1; }
}
