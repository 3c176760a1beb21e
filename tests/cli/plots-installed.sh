#!/usr/bin/env bash
# scripts.PlotsInstalled: plots.sh as installed (PREFIX/share/phugoid/scripts/plots.sh, beside its .gp
# scripts, PREFIX/bin/phugoid and PREFIX/share/locale), run from a user's folder whose path has spaces:
# the user's relative case files, sweep CSV and --out folder are taken from that folder, nothing is
# written into the install tree; --response CASE.yaml EXTRA.yaml (merged), --step with --dthrust and
# --set, --sweep and the default run draw complete figures titled from the case; the default binary
# is PREFIX/bin/phugoid (not a phugoid on PATH), and in a source tree its build/phugoid, else the
# phugoid on PATH; --lang pt and the gnuplot scripts run by hand with lang='pt' find the installed
# Portuguese catalog; bad usage exits 2.
# usage: tests/cli/plots-installed.sh PHUGOID [BUILD_DIR] (from the source tree); exit 77 (skipped)
#   without gnuplot. With BUILD_DIR the tree is made by `cmake --install BUILD_DIR`; without it, by
#   hand as CMakeLists.txt's install rules lay it out (the catalog compiled by msgfmt).
set -euo pipefail
phugoid=$1
build=${2:-}
command -v gnuplot >/dev/null || { echo "SKIPPED: gnuplot is not installed (scripts/install-deps.sh installs gnuplot-nox)"; exit 77; }
src=$PWD
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
unset PHUGOID_LOCALEDIR LANGUAGE LC_ALL LC_MESSAGES
export LANG=C.UTF-8
prefix="$tmp/install prefix"
if [ -n "$build" ]; then
  cmake --install "$build" --prefix "$prefix" >/dev/null
else
  mkdir -p "$prefix/bin" "$prefix/share/phugoid/scripts" "$prefix/share/phugoid/configs" "$prefix/share/locale/pt_BR/LC_MESSAGES"
  cp "$phugoid" "$prefix/bin/phugoid"
  cp scripts/plots.sh scripts/*.gp "$prefix/share/phugoid/scripts/"
  cp configs/*.yaml "$prefix/share/phugoid/configs/"
  msgfmt --check -o "$prefix/share/locale/pt_BR/LC_MESSAGES/phugoid.mo" src/i18n/pt_BR.po
fi
plots="$prefix/share/phugoid/scripts/plots.sh"
[ -x "$plots" ] || fail "not installed: $plots"
# A phugoid on PATH that only logs that it ran: the installed plots.sh must not use it.
mkdir -p "$tmp/path bin"
printf '#!/bin/sh\necho "$0" >> "%s/path-used"\nexec "%s" "$@"\n' "$tmp" "$prefix/bin/phugoid" > "$tmp/path bin/phugoid"
chmod +x "$tmp/path bin/phugoid"
export PATH="$tmp/path bin:$PATH"
# Runs plots.sh ARGS from the current folder; fails on a non-zero exit or any message from gnuplot.
run() {
  "$@" >"$tmp/log" 2>&1 || { cat "$tmp/log"; fail "$* exited non-zero"; }
  if grep -Ei "warning|error|line [0-9]+:" "$tmp/log" | grep -Ev '\.(svg|png|pdf)$'; then fail "a complaint (above) from $*"; fi
}
complete() {  # complete SVG...: each exists, is not empty and ends as an SVG ends
  local f
  for f in "$@"; do [ -s "$f" ] && grep -q '</svg>' "$f" || fail "no complete figure $f"; done
}
texts() { grep -oh '<text[^>]*>[^<]*</text>\|<tspan[^>]*>[^<]*</tspan>' "$@" | sed 's/<[^>]*>//g'; }
find "$prefix" | sort > "$tmp/installed-before"

user="$tmp/my work"
mkdir -p "$user/cases"
cp configs/mirage-iii.yaml "$user/cases/my mirage.yaml"
printf 'name: My Mirage\ncondition:\n  altitude: 2000 m\n' > "$user/cases/high.yaml"
cd "$user"

# The free response of the user's case, its two files merged, into a relative --out folder.
run "$plots" --formats svg --out "my figs" --response "cases/my mirage.yaml" cases/high.yaml
complete "my figs/my mirage-response-speed-gamma.svg" "my figs/my mirage-response-height.svg" "my figs/my mirage-response-modes.svg"
grep -q ">My Mirage, perturbation 1: ΔV = 2 m/s" "my figs/my mirage-response-height.svg" || fail "the response's title is not the merged case's heading"
grep -q ">nonlinear<" "my figs/my mirage-response-height.svg" || fail "no nonlinear curve for a case with an aircraft"
grep -q ">ΔH \[m\]<" "my figs/my mirage-response-height.svg" || fail "no ΔH axis label"
grep -q ">oscillatory (phugoid)<" "my figs/my mirage-response-modes.svg" || fail "no mode legend entry"
grep -q "my mirage-response-height.svg$" "$tmp/log" || fail "plots.sh does not list the figures it drew"
# A step with its options passed through, and run options for that case only.
run "$plots" --formats svg,png --out "my figs" --step "cases/my mirage.yaml" --dthrust 0.1 --set "condition.altitude=3000 m" --t-end "15 min"
complete "my figs/my mirage-step.svg"
[ "$(head -c 4 "my figs/my mirage-step.png" | od -An -c | tr -d ' ')" = "211PNG" ] || fail "no PNG of the step"
grep -q ">Mirage III: Δα = 0 deg, ΔF/F_e = +0.1, from trim<" "my figs/my mirage-step.svg" || fail "the step's title is not the tool's heading"
grep -q ">linear X_ss: " "my figs/my mirage-step.svg" || fail "no linear X_ss in the step's legend"
# The same case linear only (an A matrix), the perturbation in its figures' names.
cp "$src/configs/airbus-linear.yaml" cases/
run "$plots" --formats svg --out "my figs" --response cases/airbus-linear.yaml --perturbation 2
complete "my figs/airbus-linear-2-response-height.svg"
grep -q ">linear<" "my figs/airbus-linear-2-response-height.svg" || fail "no linear curve for the Airbus"
if grep -q ">nonlinear<" "my figs/airbus-linear-2-response-height.svg"; then fail "a nonlinear curve for a linear_model case"; fi
# A relative sweep file (the installed binary made it).
"$prefix/bin/phugoid" sweep "cases/my mirage.yaml" --vary condition.altitude=0,6000 --vary condition.speed=120:250:10 \
  --format csv --output "speeds sweep.csv"
run "$plots" --formats svg --out "my figs" --sweep "speeds sweep.csv"
complete "my figs/speeds sweep-s1.svg" "my figs/speeds sweep-a-T.svg" "my figs/speeds sweep-period.svg"
grep -q ">H = 6000 m<" "my figs/speeds sweep-s1.svg" || fail "no legend entry H = 6000 m"
grep -q ">speed Vₑ \[m/s\]<" "my figs/speeds sweep-s1.svg" || fail "no speed axis label"
# The shipped configs' figures by default, into ./phugoid-plots.
run "$plots" --formats svg
n=$(find phugoid-plots -name '*.svg' | wc -l)
[ "$n" -eq 25 ] || fail "the default run drew $n figures into ./phugoid-plots, not 25"
complete phugoid-plots/*.svg
grep -q "Figure 1" phugoid-plots/mirage-iii-response-height.svg || fail "the default run lost the notes' Figure 1"
# Portuguese, from the installed catalog.
run "$plots" --formats svg --out pt --lang pt --response "cases/my mirage.yaml"
grep -q "resposta livre: altitude" "pt/my mirage-response-height.svg" || fail "--lang pt: not Portuguese"
grep -q ">não linear<" "pt/my mirage-response-height.svg" || fail "--lang pt: no Portuguese legend"
[ ! -e "$tmp/path-used" ] || fail "the installed plots.sh ran the phugoid on PATH, not PREFIX/bin/phugoid"
find "$prefix" | sort > "$tmp/installed-after"
diff "$tmp/installed-before" "$tmp/installed-after" || fail "plots.sh wrote into the install tree (above)"

# The gnuplot scripts by hand, in Portuguese: the catalog is found beside them (PREFIX/share/locale).
"$prefix/bin/phugoid" response "cases/my mirage.yaml" --nonlinear --format csv --output "r.csv"
gnuplot -e "csv='r.csv'; out='by hand'; lang='pt'" "$prefix/share/phugoid/scripts/plot-response.gp" 2>"$tmp/log" ||
  { cat "$tmp/log"; fail "plot-response.gp by hand exited non-zero"; }
[ ! -s "$tmp/log" ] || { cat "$tmp/log"; fail "plot-response.gp by hand complained"; }
grep -q "resposta livre: altitude" "by hand-height.svg" || fail "plot-response.gp with lang='pt' did not find the installed catalog"
gnuplot -e "data='speeds sweep.csv'; out='sweep by hand'; lang='pt'" "$prefix/share/phugoid/scripts/plot-sweep-s1.gp" 2>"$tmp/log"
grep -q "a raiz aperiódica s1" "sweep by hand.svg" || fail "plot-sweep-s1.gp with lang='pt' did not find the installed catalog"

# Bad usage: exit 2 with a message.
usage() {
  local rc=0
  "$plots" "$@" >"$tmp/log" 2>&1 || rc=$?
  [ "$rc" -eq 2 ] && grep -q "^plots.sh: " "$tmp/log" || { cat "$tmp/log"; fail "plots.sh $* exited $rc, not 2 with a message"; }
}
usage --step "cases/my mirage.yaml"
usage --response "cases/my mirage.yaml" --dalpha "1 deg"
usage --set condition.altitude=0 --response "cases/my mirage.yaml"
usage --out
usage --no-such-option
"$plots" --help | grep -q -- "--step CASE.yaml" || fail "--help does not describe --step"
rc=0; "$plots" --formats svg --out x --response "cases/missing.yaml" >"$tmp/log" 2>&1 || rc=$?
[ "$rc" -eq 1 ] && grep -q "cannot read $user/cases/missing.yaml" "$tmp/log" || fail "a missing case file: exit $rc, $(cat "$tmp/log")"

# A source tree (scripts/ under CMakeLists.txt): its build/phugoid by default, else the phugoid on PATH.
tree="$tmp/source tree"
mkdir -p "$tree/scripts" "$tree/src/i18n" "$tree/build"
cp "$src/CMakeLists.txt" "$tree/"
cp "$src/src/i18n/pt_BR.po" "$tree/src/i18n/"
cp -r "$src/configs" "$tree/"
cp "$src"/scripts/plots.sh "$src"/scripts/*.gp "$tree/scripts/"
run "$tree/scripts/plots.sh" --formats svg --out "from path" --response "cases/my mirage.yaml"
complete "from path/my mirage-response-height.svg"
[ -s "$tmp/path-used" ] || fail "a source tree without build/phugoid did not use the phugoid on PATH"
rm "$tmp/path-used"
printf '#!/bin/sh\necho "$0" >> "%s/build-used"\nexec "%s" "$@"\n' "$tmp" "$prefix/bin/phugoid" > "$tree/build/phugoid"
chmod +x "$tree/build/phugoid"
run "$tree/scripts/plots.sh" --formats svg --out "from build" --step "cases/my mirage.yaml" --dalpha "0.5 deg"
complete "from build/my mirage-step.svg"
[ -s "$tmp/build-used" ] && [ ! -e "$tmp/path-used" ] || fail "a source tree with build/phugoid did not use it"
echo "installed plots.sh: the user's cases, sweeps and folders from any directory, in English and Portuguese"
