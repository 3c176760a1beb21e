#!/usr/bin/env bash
# Runs the phugoid binary and checks its exit code and that stdout+stderr contain a substring.
# usage: expect.sh PHUGOID EXIT_CODE SUBSTRING ARGS...
set -u
exe=$1 expected_code=$2 expected_text=$3
shift 3
out=$("$exe" "$@" 2>&1 </dev/null)
code=$?
status=0
if [ "$code" -ne "$expected_code" ]; then
  echo "FAIL: exit code $code, expected $expected_code"
  status=1
fi
case "$out" in
  *"$expected_text"*) ;;
  *) echo "FAIL: output does not contain: $expected_text"; status=1 ;;
esac
if [ "$status" -ne 0 ]; then
  echo "--- command: $exe $*"
  echo "--- output:"
  printf '%s\n' "$out"
fi
exit $status
