#!/usr/bin/env bash
# Runs every command of README.md as a reader would from a fresh clone: each ```sh block, and each
# ```text block that holds commands rather than output (its first line starts with `phugoid ` or
# `build/phugoid `; an output block follows a `<!-- $ phugoid ... -->` line). They run in a scratch
# directory that holds the repository's tracked files only (`git ls-files`; the whole configs/ and
# tests/ where REPOSITORY is not a git checkout), so a command that names a file the clone lacks
# fails, and whatever a command writes lands in that temporary directory. Both `build/phugoid` and
# `phugoid` (on PATH) are the built binary. The set-up blocks, which call scripts/ to build and test,
# are left to CI itself. Fails if any command fails (exit 4 of a sweep, some points without trim,
# counts as success).
# usage: readme_commands.sh PHUGOID_BINARY REPOSITORY
set -euo pipefail
bin=$1
repo=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
mkdir "$scratch/clone" "$scratch/bin" "$scratch/blocks"
if git -C "$repo" rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  tracked=()
  while IFS= read -r -d '' f; do
    [ -f "$repo/$f" ] && tracked+=("$f")  # not a file deleted in the working tree
  done < <(git -C "$repo" ls-files -z)
  (cd "$repo" && cp --parents -t "$scratch/clone" -- "${tracked[@]}")
else
  cp -R "$repo/configs" "$repo/tests" "$scratch/clone/"
fi
mkdir -p "$scratch/clone/build"
# The binary as the README calls it; a sweep's exit 4 (some points have no trim, every row still
# written) is a documented outcome of an example, not a failure.
for wrapper in "$scratch/clone/build/phugoid" "$scratch/bin/phugoid"; do
  cat > "$wrapper" <<WRAPPER
#!/usr/bin/env bash
"$bin" "\$@" && exit 0
code=\$?
[ "\$1" = sweep ] && [ \$code -eq 4 ] && exit 0
exit \$code
WRAPPER
  chmod +x "$wrapper"
done
# Each block to its own file: block-NN.sh for a ```sh block, block-NN.txt for a ```text block that is
# not the output of a checked command.
awk -v dir="$scratch/blocks" '
  /^```/ && inside { close(file); inside = 0; next }
  /^```sh$/   { n++; file = sprintf("%s/block-%02d.sh", dir, n); inside = 1; next }
  /^```text$/ { n++; inside = 1
                file = prev ~ /^<!-- \$ / ? "/dev/null" : sprintf("%s/block-%02d.txt", dir, n); next }
  inside      { print > file; next }
  /[^ ]/      { prev = $0 }
' "$repo/README.md"
ran=0
for block in "$scratch"/blocks/block-*; do
  if [[ $block == *.txt ]]; then
    grep -qE '^(build/)?phugoid ' <(head -n 1 "$block") || continue
  fi
  grep -qE '(^|[^.])phugoid' "$block" || continue
  grep -q 'scripts/' "$block" && continue
  ran=$((ran + 1))
  if ! (cd "$scratch/clone" && PATH="$scratch/bin:$PATH" bash -euo pipefail "$block" >/dev/null 2>"$scratch/err"); then
    echo "README ${block##*/} failed:" >&2
    cat "$block" "$scratch/err" >&2
    exit 1
  fi
done
[ "$ran" -ge 2 ] || { echo "only $ran README command blocks found" >&2; exit 1; }
echo "$ran README command blocks ran"
