#!/usr/bin/env bash
# Runs every ```sh block of README.md that calls build/phugoid (the set-up blocks, which call
# scripts/, are left to CI itself) with the built binary, in a scratch directory that sees the
# repository's configs/ and tests/, and fails if any command fails (exit 4 of a sweep, some points
# without trim, counts as success).
# usage: readme_commands.sh PHUGOID_BINARY REPOSITORY
set -euo pipefail
bin=$1
repo=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
ln -s "$repo/configs" "$scratch/configs"
ln -s "$repo/tests" "$scratch/tests"
mkdir "$scratch/build"
# build/phugoid as the README calls it; a sweep's exit 4 (some points have no trim, every row still
# written) is a documented outcome of an example, not a failure.
cat > "$scratch/build/phugoid" <<WRAPPER
#!/usr/bin/env bash
"$bin" "\$@" && exit 0
code=\$?
[ "\$1" = sweep ] && [ \$code -eq 4 ] && exit 0
exit \$code
WRAPPER
chmod +x "$scratch/build/phugoid"
awk -v dir="$scratch" '
  /^```sh$/ { n++; file = sprintf("%s/block-%02d.sh", dir, n); inside = 1; next }
  /^```/    { if (inside) close(file); inside = 0; next }
  inside    { print > file }
' "$repo/README.md"
ran=0
for block in "$scratch"/block-*.sh; do
  grep -q 'build/phugoid' "$block" || continue
  grep -q 'scripts/' "$block" && continue
  ran=$((ran + 1))
  if ! (cd "$scratch" && bash -euo pipefail "$block" >/dev/null 2>"$scratch/err"); then
    echo "README ${block##*/} failed:" >&2
    cat "$block" "$scratch/err" >&2
    exit 1
  fi
done
[ "$ran" -ge 2 ] || { echo "only $ran README command blocks found" >&2; exit 1; }
echo "$ran README command blocks ran"
