#!/usr/bin/env bash
# The test command of the README and CI: installs the dependencies, builds with warnings as
# errors, runs every test (GoogleTest and the binary's CLI tests) through CTest, then does the
# same in a build with AddressSanitizer and UndefinedBehaviorSanitizer, then fuzzes the case
# loader for about a minute: PHUGOID_FUZZ_RUNS executions from a fixed seed (default 40000, 0 to
# skip), reproducible from one machine to the next. Fails if no test ran.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
jobs=$(nproc)

run_suite() {
  local dir=$1
  shift
  echo "== configure and build: $dir ($*)"
  cmake -S . -B "$dir" -DPHUGOID_WERROR=ON "$@"
  cmake --build "$dir" --parallel "$jobs"
  echo "== test: $dir"
  ctest --test-dir "$dir" --output-on-failure --no-tests=error --parallel "$jobs"
}

run_suite build -DCMAKE_BUILD_TYPE=Release
if [ "${PHUGOID_SKIP_SANITIZERS:-0}" != 1 ]; then
  # -g1: line tables only, which is all a sanitizer's stack trace reads (function, file:line); the
  # full debug information made each file of this, the longest build of the run, 8-20 % slower to
  # compile (measured on three).
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    run_suite build-sanitize -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_FLAGS_DEBUG=-g1 -DPHUGOID_SANITIZE=ON
fi
export PHUGOID_FUZZ_RUNS=${PHUGOID_FUZZ_RUNS:-40000}
if [ "$PHUGOID_FUZZ_RUNS" != 0 ]; then
  echo "== fuzz: $PHUGOID_FUZZ_RUNS runs"
  scripts/fuzz.sh
fi
