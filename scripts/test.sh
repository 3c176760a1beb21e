#!/usr/bin/env bash
# The test command of the README and CI: installs the dependencies, builds with warnings as
# errors (GCC, Release), runs every test (GoogleTest and the binary's CLI tests) through CTest, then
# does the same in a build with AddressSanitizer and UndefinedBehaviorSanitizer (clang), builds the
# sweep's multi-threaded tests with ThreadSanitizer (clang) and runs them, then fuzzes the case
# loader for about a minute: PHUGOID_FUZZ_RUNS executions from a fixed seed (default 40000, 0 to
# skip), reproducible from one machine to the next. Fails if no test ran. Each stage prints its
# wall-clock and CPU time. PHUGOID_SKIP_SANITIZERS=1 skips the ASan+UBSan and TSan stages.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/install-deps.sh
jobs=$(nproc)

# stage NAME COMMAND...: runs COMMAND and prints its wall-clock time and its CPU time (user + sys,
# children included: the figure that does not depend on what else the machine runs).
stage() {
  local name=$1
  shift
  local TIMEFORMAT="== time of $name: %R s wall, %U s user + %S s sys"
  time "$@"
}

# run_suite DIR TARGET CMAKE_ARGS...: configures DIR, builds TARGET (all: everything) and runs its
# tests.
run_suite() {
  local dir=$1 target=$2
  shift 2
  echo "== configure and build: $dir ($*)"
  cmake -S . -B "$dir" -DPHUGOID_WERROR=ON "$@"
  cmake --build "$dir" --parallel "$jobs" --target "$target"
  echo "== test: $dir"
  ctest --test-dir "$dir" --output-on-failure --no-tests=error --parallel "$jobs"
}

stage release run_suite build all -DCMAKE_BUILD_TYPE=Release
if [ "${PHUGOID_SKIP_SANITIZERS:-0}" != 1 ]; then
  # AddressSanitizer + UndefinedBehaviorSanitizer, with clang: its -O0 compiles this tree in 333 s
  # of CPU where GCC's took 756 (GCC 12.2 and clang 14, measured on this code). -g1: line tables
  # only, all a sanitizer's stack trace reads (function, file:line). (The fuzzer keeps its own -O2
  # tree below: in this one at -O0 its 40000 runs took 289 s instead of 35 s, more than the second
  # build of the libraries costs.)
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    stage asan+ubsan run_suite build-sanitize all -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Debug \
      -DCMAKE_CXX_FLAGS_DEBUG=-g1 -DPHUGOID_SANITIZE=ON
  # ThreadSanitizer: the libraries and the sweep's multi-threaded tests alone (phugoid_tsan_tests:
  # the runner, and the sweep command on as many threads as there are cores or --threads N), with
  # clang at -O0: its tests take 5 s there (1.5 s at -O1), and the build 35 s of CPU less.
  TSAN_OPTIONS=halt_on_error=1:second_deadlock_stack=1 \
    stage tsan run_suite build-tsan phugoid_tsan_tests -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Debug \
      -DCMAKE_CXX_FLAGS_DEBUG=-g1 -DPHUGOID_TSAN=ON
fi
export PHUGOID_FUZZ_RUNS=${PHUGOID_FUZZ_RUNS:-40000}
if [ "$PHUGOID_FUZZ_RUNS" != 0 ]; then
  echo "== fuzz: $PHUGOID_FUZZ_RUNS runs"
  stage fuzz scripts/fuzz.sh
fi
