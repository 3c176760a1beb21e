#!/usr/bin/env bash
# The man page as `man` shows it: no troff warning (a line troff cannot fill, a bad character), and
# its FILES section names every shipped case with its name.
# usage: manpage.sh PHUGOID_1 REPOSITORY
set -euo pipefail
page=$1
repo=$2
warnings=$(MANWIDTH=80 man --warnings -E UTF-8 -l "$page" 2>&1 >/dev/null)
[ -z "$warnings" ] || { echo "troff warnings in $page:" >&2; echo "$warnings" >&2; exit 1; }
files=$(MANWIDTH=200 man -E UTF-8 -l "$page" 2>/dev/null | sed -n '/^FILES/,/^EXAMPLES/p' | tr -s ' \n' ' ')
for f in "$repo"/configs/*.yaml; do
  name=$(sed -n 's/^name: *//p' "$f" | head -n 1)
  grep -qF "$(basename "$f")${name:+ ($name)}" <<<"$files" ||
    { echo "the man page's FILES lacks $(basename "$f") ($name): $files" >&2; exit 1; }
done
for installed in bin/phugoid share/phugoid/scripts/ share/bash-completion/completions/phugoid share/zsh/vendor-completions/_phugoid share/doc/phugoid/; do
  grep -qF "$installed" <<<"$files" || { echo "the man page's FILES lacks $installed" >&2; exit 1; }
done
echo "the man page renders cleanly and lists the shipped cases"
