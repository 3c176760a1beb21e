#!/usr/bin/env bash
# `phugoid COMMAND --help` runs for every subcommand that `phugoid --help` lists (so a new one is
# covered without a change here): exit 0, a non-empty text on stdout, nothing on stderr, and a
# usage line naming the subcommand.
# usage: subcommand_help.sh PHUGOID
set -u
exe=$1
help=$("$exe" --help) || { echo "FAIL: phugoid --help exits $?"; exit 1; }
# The names under "Subcommands:", up to the blank line that ends the section.
mapfile -t commands < <(printf '%s\n' "$help" | awk '/^Subcommands:/ { inside = 1; next } inside && /^$/ { exit } inside && /^  [a-z]/ { print $1 }')
status=0
# The commands of the interface, so that a help text the parse above misreads does not pass empty.
for expected in analyze atmosphere response step sweep columns keys units init; do
  printf '%s\n' "${commands[@]}" | grep -qx "$expected" || { echo "FAIL: phugoid --help does not list $expected"; status=1; }
done
err=$(mktemp)
trap 'rm -f "$err"' EXIT
for c in "${commands[@]}"; do
  out=$("$exe" "$c" --help 2>"$err" </dev/null)
  code=$?
  if [ "$code" -ne 0 ]; then
    echo "FAIL: phugoid $c --help exits $code"; status=1
  elif [ -z "$out" ]; then
    echo "FAIL: phugoid $c --help prints nothing"; status=1
  elif [ -s "$err" ]; then
    echo "FAIL: phugoid $c --help writes to stderr: $(cat "$err")"; status=1
  elif ! printf '%s\n' "$out" | grep -q "^Usage: .*phugoid $c\b"; then
    echo "FAIL: phugoid $c --help has no usage line naming '$c':"; printf '%s\n' "$out" | head -n 5; status=1
  fi
done
[ "$status" -eq 0 ] && echo "phugoid COMMAND --help runs for the ${#commands[@]} subcommands: ${commands[*]}"
exit $status
