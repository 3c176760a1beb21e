#!/usr/bin/env bash
# Builds the libFuzzer target (clang, AddressSanitizer + UndefinedBehaviorSanitizer) and runs it
# over the case loader, the quantity parser and the analysis for a given time.
# usage: scripts/fuzz.sh [SECONDS (default 60)] [extra libFuzzer flags]
#        PHUGOID_FUZZ_RUNS=N scripts/fuzz.sh   (CI: N executions from a fixed seed, so that a run is
#        reproducible: the same corpus and binary give the same inputs on every machine)
# New interesting inputs go to tests/fuzz/corpus; a crashing input is written to
# tests/fuzz/regressions/ (commit it: the ordinary test suite replays every file there).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
scripts/install-deps.sh

# -g1: line tables, all that a crash's stack trace reads (function, file:line), and cheaper to
# compile than the full debug information of RelWithDebInfo's -g.
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O2 -g1 -DNDEBUG" \
  -DPHUGOID_FUZZ=ON -DPHUGOID_BUILD_TESTS=OFF -DPHUGOID_WERROR=ON >/dev/null
cmake --build build-fuzz --target phugoid_fuzz --parallel "$(nproc)"

# Seeds: the fuzz corpus, the shipped configs and the bad-input corpus. Only the first is written to.
mkdir -p tests/fuzz/corpus tests/fuzz/regressions
new_units=tests/fuzz/corpus
if [ -n "${PHUGOID_FUZZ_RUNS:-}" ]; then
  limit=(-runs="$PHUGOID_FUZZ_RUNS" -seed=1)
  what="$PHUGOID_FUZZ_RUNS runs from seed 1"
  new_units=$(mktemp -d)  # the committed corpus stays as it is, so every such run is the same
else
  limit=(-max_total_time="$seconds")
  what="${seconds} s"
fi
log=$(mktemp)
status=0
ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 \
  build-fuzz/tests/fuzz/phugoid_fuzz "${limit[@]}" -max_len=4096 -timeout=10 -rss_limit_mb=2048 \
  -artifact_prefix=tests/fuzz/regressions/ -print_final_stats=1 "$@" \
  "$new_units" tests/fuzz/corpus configs tests/bad-input >"$log" 2>&1 || status=$?
[ "$new_units" = tests/fuzz/corpus ] || rm -rf "$new_units"
grep -E "^#[0-9]+.*(DONE|pulse)|stat::number_of_executed_units|stat::peak_rss_mb|ERROR|SUMMARY" "$log" | tail -n 8
if [ "$status" -ne 0 ]; then
  tail -n 60 "$log"
  echo "fuzz: FAILED (exit $status); the input is in tests/fuzz/regressions/"
  rm -f "$log"
  exit 1
fi
rm -f "$log"
echo "fuzz: no crash in $what"
