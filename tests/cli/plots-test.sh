#!/usr/bin/env bash
# scripts.Plots: scripts/plots.sh draws every figure of the shipped configs in SVG, PNG and PDF, and
# the figures of sweeps over other keys (three altitudes, the speed alone, engines against Mach with
# --columns), each without a gnuplot error or warning, one curve per value of the other varied key;
# the 747's short-period level map has one cell per point of its sweep in its level's colour and a
# legend for Levels 1-3 and the CAP line;
# with --lang pt (or LANG=pt_BR.UTF-8) the titles (the tool's headings and the cases' names included), axes
# and legends are in Portuguese, without an English word left.
# usage: tests/cli/plots-test.sh PHUGOID (from the source tree); exit 77 (skipped) without gnuplot.
set -euo pipefail
phugoid=$1
command -v gnuplot >/dev/null || { echo "SKIPPED: gnuplot is not installed (scripts/install-deps.sh installs gnuplot-nox)"; exit 77; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
# Runs plots.sh with ARGS; fails on a non-zero exit or any message from gnuplot.
plots() {
  scripts/plots.sh "$@" >"$dir/log" 2>&1 || { cat "$dir/log"; fail "plots.sh $* exited non-zero"; }
  # (the listing of the figures at the end is not a message: full-errors-747.svg)
  if grep -Ei "warning|error|line [0-9]+:" "$dir/log" | grep -Ev '\.(svg|png|pdf)$'; then fail "gnuplot complained (above)"; fi
}
# A complete figure: an SVG ends with </svg>, a PNG starts with its signature, a PDF ends with %%EOF.
complete() {
  case $1 in
    *.svg) grep -q '</svg>' "$1" ;;
    *.png) [ "$(head -c 4 "$1" | od -An -c | tr -d ' ')" = "211PNG" ] ;;
    *.pdf) head -c 5 "$1" | grep -q '%PDF-' && tail -c 64 "$1" | grep -q '%%EOF' ;;
  esac || fail "empty or truncated: $1"
}

plots --phugoid "$phugoid" --out "$dir/all"
for ext in svg png pdf; do
  n=$(find "$dir/all" -name "*.$ext" | wc -l)
  echo "$n $ext figures"
  [ "$n" -eq 25 ] || fail "expected 25 $ext figures (6 cases x 3, 2 steps, 3 sweeps, the full model's errors, the short-period level), got $n"
done
for f in "$dir"/all/*; do complete "$f"; done
grep -q "(T_CG − T)/T" "$dir/all/full-errors-747.svg" || fail "full-errors-747.svg has no period-error curve"
# The short-period level map: a legend entry per level, the CAP line at Category C's Level 1 minimum,
# and one filled cell per point of the 33 x 29 grid (0:8000:250 m, 70:140:2.5 m/s) in its level's
# colour, as many of each level as the sweep's sp_level column has (Levels 1 and 2 only: the README's
# table, Level 1 at sea level and Level 2 from 3000 m), plus the key's sample; no cell below Level 3,
# so no such entry.
fq=$dir/all/fq-747-approach-sp-level.svg
for w in ">Level 1<" ">Level 2<" ">Level 3<" ">CAP = 0.16 1/(s² g)<" "short-period level (MIL-F-8785C)" ">speed Vₑ \[m/s\]<" \
         ">altitude H \[m\]<"; do
  grep -q "$w" "$fq" || fail "fq-747-approach-sp-level.svg has no $w"
done
if grep -q "below Level 3" "$fq"; then fail "a below-Level-3 entry in fq-747-approach-sp-level.svg"; fi
"$phugoid" sweep configs/boeing-747-approach.yaml --set flying_qualities.category=C --set flying_qualities.class=III \
  --vary condition.altitude=0:8000:250 --vary condition.speed=70:140:2.5 --columns altitude_m,speed_mps,sp_level \
  --format csv --output "$dir/fq.csv"
n1=$(awk -F, 'NR > 1 && $3 == "1"' "$dir/fq.csv" | wc -l); n2=$(awk -F, 'NR > 1 && $3 == "2"' "$dir/fq.csv" | wc -l)
awk -F, 'NR > 1 && $1 == 0 && $3 != "1" || NR > 1 && $1 >= 3000 && $3 != "2"' "$dir/fq.csv" | grep -q . &&
  fail "the 747's short period is not Level 1 at sea level and Level 2 from 3000 m (the README's table)"
[ $((n1 + n2)) -eq 957 ] || fail "the 747's sweep has $n1 + $n2 points of Levels 1 and 2, not 33 x 29 = 957"
green=$(grep -c "fill = 'rgb( 26, 152,  80)'" "$fq"); amber=$(grep -c "fill = 'rgb(240, 162,   2)'" "$fq")
[ "$green" -eq $((n1 + 1)) ] && [ "$amber" -eq $((n2 + 1)) ] ||
  fail "fq-747-approach-sp-level.svg: $green green and $amber amber cells and samples, not $((n1 + 1)) and $((n2 + 1))"
# Titles from the data: only the notes' case is the notes' Figure 1.
grep -q "Figure 1" "$dir/all/mirage-iii-response-height.svg" || fail "the notes' case lost its Figure 1 title"
if grep -l "Figure 1" "$dir"/all/*-height.svg | grep -v "/mirage-iii-response-height.svg"; then fail "Figure 1 on another case"; fi

"$phugoid" sweep configs/mirage-iii.yaml --vary condition.altitude=0,5000,10000 --vary condition.speed=100:250:5 \
  --format csv --output "$dir/altitudes.csv" || [ $? -eq 4 ]
"$phugoid" sweep configs/mirage-iii.yaml --vary condition.altitude=0,5000,10000 --format csv --output "$dir/only-altitude.csv"
"$phugoid" sweep configs/mirage-iii.yaml --vary condition.speed=120:250:10 --format csv --output "$dir/only-speed.csv"
"$phugoid" sweep configs/mirage-iii.yaml --vary aircraft.engine=rocket,turbofan --vary condition.mach=0.4:0.8:0.1 \
  --columns condition.mach,aircraft.engine,s1,a,period_s --format csv --output "$dir/no-altitude.csv"
plots --out "$dir/sweeps" --formats svg --sweep "$dir/altitudes.csv" --sweep "$dir/only-altitude.csv" \
  --sweep "$dir/only-speed.csv" --sweep "$dir/no-altitude.csv"
for f in altitudes-s1 altitudes-a-T altitudes-period only-altitude-s1 only-altitude-a-T only-altitude-period \
         only-speed-s1 only-speed-a-T only-speed-period no-altitude-s1 no-altitude-a-T; do
  [ -s "$dir/sweeps/$f.svg" ] || fail "no figure $f.svg"
  complete "$dir/sweeps/$f.svg"
done
# One legend entry per altitude of the sweep, and no other.
for h in 0 5000 10000; do grep -q ">H = $h m<" "$dir/sweeps/altitudes-s1.svg" || fail "no curve for H = $h m"; done
n=$(grep -c ">H = [0-9]* m<" "$dir/sweeps/altitudes-s1.svg")
[ "$n" -eq 3 ] || fail "altitudes-s1.svg has $n altitude legend entries, not 3"
grep -q ">turbofan<" "$dir/sweeps/no-altitude-a-T.svg" || fail "no turbofan curve"
grep -q "against the altitude" "$dir/sweeps/only-altitude-s1.svg" || fail "only-altitude-s1.svg is not against the altitude"

# Portuguese labels from the phugoid catalog, with --lang pt or a pt_BR locale that need not exist.
plots --phugoid "$phugoid" --out "$dir/pt" --formats svg --lang pt
grep -q "resposta livre: altitude (Figura 1 das notas)" "$dir/pt/mirage-iii-response-height.svg" || fail "no Portuguese title"
grep -q ">não linear<" "$dir/pt/mirage-iii-response-height.svg" || fail "no Portuguese legend"
grep -q ">velocidade Vₑ \[m/s\]<" "$dir/pt/sweep-engines.svg" || fail "no Portuguese axis label"
grep -q ">jato puro subsônico<" "$dir/pt/sweep-engines.svg" || fail "no Portuguese engine name"
# The titles too: the tool's own headings (phugoid --lang pt) and the shipped cases' names.
grep -q ">Mirage III, perturbação 1: ΔV = 2 m/s" "$dir/pt/mirage-iii-response-height.svg" || fail "response title not Portuguese"
grep -q ">Airbus (modelo linear), perturbação 1: " "$dir/pt/airbus-linear-1-response-modes.svg" || fail "Airbus title not Portuguese"
grep -q ">Mirage III, densidade constante, perturbação 1: " "$dir/pt/mirage-iii-constant-density-response-speed-gamma.svg" ||
  fail "constant-density title not Portuguese"
grep -q ">Mirage III: Δα = 0 deg, ΔF/F_e = +0.1, a partir do equilíbrio<" "$dir/pt/mirage-iii-step-thrust.svg" ||
  fail "step title not Portuguese"
grep -q ">Boeing 747 (dados do CR-2144 FC2), nível do mar, ISA, lei de jato<" "$dir/pt/full-errors-747.svg" ||
  fail "full-errors title not Portuguese"
for w in ">Boeing 747 (dados do CR-2144 FC2), ISA, lei de jato, Categoria C, Classe III<" \
         ">nível do período curto (MIL-F-8785C): o pior entre amortecimento e frequência<" ">Nível 1<" ">Nível 2<" ">Nível 3<" \
         ">velocidade Vₑ \[m/s\]<"; do
  grep -q "$w" "$dir/pt/fq-747-approach-sp-level.svg" || fail "fq-747-approach-sp-level.svg: no Portuguese $w"
done
# Every text of every Portuguese figure (titles, axes, legends, notes): no English word left.
english='perturbation|from|trim|response|step|model|density|data|sea|level|jet|law|equilibrium|free|height|speed|nonlinear|against|figure|modes|period|root|damping|error|dotted|new|the|of|and|points'
texts() { grep -oh '<text[^>]*>[^<]*</text>\|<tspan[^>]*>[^<]*</tspan>' "$@" | sed 's/<[^>]*>//g'; }
if texts "$dir"/pt/*.svg | grep -Ewi "$english"; then fail "English words left in a Portuguese figure (above)"; fi
[ "$(texts "$dir"/all/*.svg | grep -Ewic "$english")" -gt 50 ] || fail "the English check finds no English in the English figures"
LANG=pt_BR.UTF-8 plots --phugoid "$phugoid" --out "$dir/pt-env" --formats svg --sweep "$dir/only-altitude.csv"
grep -q "a raiz aperiódica s1 em função da altitude" "$dir/pt-env/only-altitude-s1.svg" || fail "LANG=pt_BR.UTF-8: not Portuguese"
echo "all figures complete, no gnuplot messages, in English and in Portuguese"
