#!/usr/bin/env bash
# `cmake --install` into a scratch prefix, then the installed files as a user meets them: the binary
# runs a shipped example case, in Portuguese too with the installed catalog, `man -l` renders the
# page, bash completion completes a command and an option.
# usage: install.sh BUILD_DIR
set -euo pipefail
build=$1
prefix=$(mktemp -d)
trap 'rm -rf "$prefix"' EXIT
cmake --install "$build" --prefix "$prefix" >/dev/null

"$prefix/bin/phugoid" analyze "$prefix/share/phugoid/configs/mirage-iii.yaml" --format csv | grep -q ',0.0816234'
"$prefix/bin/phugoid" analyze "$prefix/share/phugoid/configs/mirage-iii.yaml" --format table --lang pt |
  grep -q "^Raízes (estáveis)" || { echo "the installed binary does not print Portuguese with --lang pt" >&2; exit 1; }
# It reads the catalog under its own prefix (../share/locale), before the build tree's: a marked copy shows.
mo="$prefix/share/locale/pt_BR/LC_MESSAGES/phugoid.mo"
msgunfmt "$mo" | sed 's/^msgstr "Raízes ({})"/msgstr "Raízes instaladas ({})"/' | msgfmt -o "$mo.marked" -
mv "$mo.marked" "$mo"
"$prefix/bin/phugoid" analyze "$prefix/share/phugoid/configs/mirage-iii.yaml" --format table --lang pt |
  grep -q "^Raízes instaladas (estáveis)" || { echo "the installed binary does not read the installed catalog" >&2; exit 1; }
for f in share/locale/pt_BR/LC_MESSAGES/phugoid.mo share/man/man1/phugoid.1 share/bash-completion/completions/phugoid share/zsh/vendor-completions/_phugoid \
         share/phugoid/scripts/plots.sh share/phugoid/scripts/plot-response.gp share/doc/phugoid/README.md; do
  [ -s "$prefix/$f" ] || { echo "not installed: $f" >&2; exit 1; }
done
page=$(MANWIDTH=80 man -l "$prefix/share/man/man1/phugoid.1" 2>/dev/null)
for section in NAME SYNOPSIS DESCRIPTION COMMANDS "EXIT STATUS"; do
  grep -q "^$section" <<<"$page" || { echo "the man page has no $section section" >&2; exit 1; }
done
grep -q -- '--vary' <<<"$page" || { echo "the man page lacks the sweep options" >&2; exit 1; }

completions=$(PATH="$prefix/bin:$PATH" bash -c '
  source "$1"
  COMP_WORDS=(phugoid an); COMP_CWORD=1; _phugoid; echo "${COMPREPLY[*]}"
  COMP_WORDS=(phugoid sweep --thr); COMP_CWORD=2; _phugoid; echo "${COMPREPLY[*]}"' _ \
  "$prefix/share/bash-completion/completions/phugoid")
[ "$completions" = $'analyze\n--threads' ] || { echo "bash completion gave: $completions" >&2; exit 1; }
echo "installed and checked under $prefix"
