#!/usr/bin/env bash
# The shell completions as a user meets them: a command after a global option, and the values of
# `--set aircraft.engine=` and `--vary condition.atmosphere=`, which must be the names the binary
# takes (its own message for an unknown one lists them). bash always; zsh where it is installed,
# its completion builtins replaced by functions that print what they are given.
# usage: completion.sh PHUGOID_BINARY REPOSITORY
set -euo pipefail
bin=$1
repo=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
mkdir "$scratch/bin"
ln -s "$bin" "$scratch/bin/phugoid"
export PATH="$scratch/bin:$PATH"
fail() { echo "$*" >&2; exit 1; }

# The names the binary takes, from its messages: "(presets: rocket, ramjet, ...; or give ...)".
presets=$({ phugoid analyze "$repo/configs/mirage-iii.yaml" --set aircraft.engine=x 2>&1 || true; } |
  sed -n 's/.*(presets: \([^;]*\);.*/\1/p' | tr -d ',')
models=$({ phugoid analyze "$repo/configs/mirage-iii.yaml" --set condition.atmosphere=x 2>&1 || true; } |
  sed -n 's/.*(models: \([^)]*\)).*/\1/p' | tr -d ',')
[ -n "$presets" ] && [ -n "$models" ] || fail "no preset or model names in the binary's messages"

# bash: COMP_LINE up to the cursor, split as bash splits it (at blanks and at COMP_WORDBREAKS' '=').
bash_complete() {
  bash -c '
    source "$1"; shift
    COMP_LINE=$1 COMP_POINT=${#1}
    read -r -a COMP_WORDS <<<"${1//=/ = }"
    [[ $1 == *" " || $1 == *= ]] && COMP_WORDS+=("")
    COMP_CWORD=$((${#COMP_WORDS[@]} - 1))
    _phugoid
    echo "${COMPREPLY[*]}"' _ "$repo/scripts/completion/phugoid.bash" "$1"
}
expect_bash() {
  local got
  got=$(bash_complete "$1")
  [ "$got" = "$2" ] || fail "bash: \`$1<TAB>\` gave \"$got\", expected \"$2\""
}
expect_bash "phugoid --strict an" "analyze"
expect_bash "phugoid --lang pt --strict st" "step"
expect_bash "phugoid --strict analyze x.yaml --for" "--format"
expect_bash "phugoid analyze x.yaml --set aircraft.engine=" "$presets"
expect_bash "phugoid analyze x.yaml --set aircraft.engine=turbo" "turbofan turboprop"
expect_bash "phugoid sweep x.yaml --vary condition.atmosphere=" "$models"
expect_bash "phugoid sweep x.yaml --vary aircraft.engine=rocket,su" "rocket,supersonic_jet rocket,subsonic_jet"
expect_bash "phugoid analyze x.yaml --set condition.atm" "condition.atmosphere="
expect_bash "phugoid import a" "avl"
expect_bash "phugoid import avl x.st --atmosphere c" "constant_density"
expect_bash "phugoid export m" "matlab"
expect_bash "phugoid export csv x.yaml --table " "matrices transfer_functions"
expect_bash "phugoid export json x.yaml --model " "all full cg etkin dimensional"
expect_bash "phugoid step x.yaml --model " "cg full etkin dimensional"
echo "bash completion checked"

if ! command -v zsh >/dev/null; then
  echo "zsh is not installed: its completion is not checked"
  exit 0
fi
# zsh: words and CURRENT as the completion system sets them; compadd, _describe, _values, compset
# and _files print what they would offer (functions come before builtins in zsh). Sourcing the
# file runs it, as zsh's autoloading does.
zsh_complete() {
  zsh -f -c '
    prefix=""
    compadd() { local -a w; while [[ $1 == -* && $1 != -- ]]; do [[ $1 == -S ]] && shift; shift; done
                [[ $1 == -- ]] && shift; for w in "$@"; do [[ $w == ${PREFIX}* ]] && print -r -- "$w"; done }
    _describe() { local -a c; c=("${(@P)2}"); for w in "${c[@]}"; do w=${w%%:*}; [[ $w == ${PREFIX}* ]] && print -r -- "$w"; done }
    _values() { shift; for w in "$@"; do [[ $w == ${PREFIX}* ]] && print -r -- "$w"; done }
    _files() { print -r -- "<files>" }
    compset() { [[ $1 == -P ]] && PREFIX=${PREFIX##${~2}}; return 0 }
    words=(${(z)1}); [[ $1 == *" " ]] && words+=("")
    CURRENT=${#words}; PREFIX=${words[CURRENT]}
    source "$2"; true' _ "$1" "$repo/scripts/completion/_phugoid" | tr '\n' ' ' | sed 's/ $//'
}
expect_zsh() {
  local got
  got=$(zsh_complete "$1")
  [ "$got" = "$2" ] || fail "zsh: \`$1<TAB>\` gave \"$got\", expected \"$2\""
}
expect_zsh "phugoid an" "analyze"
expect_zsh "phugoid --strict an" "analyze"
expect_zsh "phugoid --lang pt sw" "sweep"
expect_zsh "phugoid --strict analyze x.yaml --for" "--format"
expect_zsh "phugoid analyze x.yaml --set aircraft.engine=" "$presets"
expect_zsh "phugoid sweep x.yaml --vary condition.atmosphere=con" "constant_density"
expect_zsh "phugoid sweep x.yaml --vary aircraft.engine=rocket,turbo" "turbofan turboprop"
expect_zsh "phugoid import a" "avl"
expect_zsh "phugoid import avl x.st --atmosphere i" "isa"
expect_zsh "phugoid export p" "python"
expect_zsh "phugoid export csv x.yaml --table t" "transfer_functions"
echo "zsh completion checked"
