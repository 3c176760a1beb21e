#!/usr/bin/env bash
# An interrupted `sweep --output` removes its temporary file and leaves the previous file as it was,
# and ends with the signal's exit status.
# usage: sweep_interrupt.sh PHUGOID SIGNAL (INT, TERM or HUP); run from the source directory.
set -u
exe=$1
signal=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "sweep_interrupt ($signal): $*" >&2; exit 1; }

printf 'the previous file\n1,2,3\n' > "$dir/int.csv"
cp "$dir/int.csv" "$dir/reference"
# Job control on: a background job of a script would otherwise start with SIGINT ignored.
set -m
# 4 million points, 313 MB: minutes of work, stopped after a fraction of a second.
"$exe" sweep configs/mirage-iii.yaml --vary condition.altitude=0:3999:1 --vary condition.speed=150:299.85:0.15 \
  --precision 9 --threads 2 --output "$dir/int.csv" 2>"$dir/err" &
pid=$!
for ((i = 0; i < 300; i++)); do
  temps=("$dir"/int.csv.tmp-*)
  [ -e "${temps[0]}" ] && [ -s "${temps[0]}" ] && break
  sleep 0.1
done
[ -s "${temps[0]}" ] || { kill -s KILL $pid; fail "no temporary file being written after 30 s"; }
kill -s "$signal" $pid
wait $pid
status=$?
expected=$((128 + $(kill -l "$signal")))
[ $status -eq $expected ] || fail "exit status $status, expected $expected ($(cat "$dir/err"))"
left=("$dir"/*.tmp-*)
[ ! -e "${left[0]}" ] || fail "temporary file left behind: ${left[*]}"
cmp -s "$dir/reference" "$dir/int.csv" || fail "the previous file was changed"
exit 0
