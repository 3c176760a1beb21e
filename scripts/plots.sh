#!/usr/bin/env bash
# Draws phugoid's figures with gnuplot (Debian's gnuplot-nox) as SVG, PNG and PDF, from any directory,
# in the source tree (scripts/plots.sh) or installed (PREFIX/share/phugoid/scripts/plots.sh).
# usage: plots.sh [OPTIONS]                     every figure of the shipped configs (below)
#        plots.sh [OPTIONS] --response CASE.yaml [FILE ...] [RUN OPTIONS]
#        plots.sh [OPTIONS] --step CASE.yaml [FILE ...] --dalpha ANGLE|--dthrust X [RUN OPTIONS]
#        plots.sh [OPTIONS] --sweep FILE.csv
#   --response, --step and --sweep repeat and mix in one call; then only their figures are drawn.
# --response CASE.yaml [FILE ...]: the free response of one case (its files merged in order, as phugoid
#   merges them), linear and, when the case has an aircraft, nonlinear: OUT/CASE-response-speed-gamma,
#   -height and -modes (CASE: the first file's name without .yaml, then -N with --perturbation N).
# --step CASE.yaml [FILE ...]: the response to a step in angle of attack and/or thrust, linear and
#   nonlinear, with the linear new equilibrium X_ss dotted: OUT/CASE-step. A name that comes again in
#   one call gets -run2, -run3, ... (CASE-run2-step).
# RUN OPTIONS, after a --response or --step, go to phugoid for that case: --set KEY=VALUE (repeatable),
#   --perturbation N, --t-end TIME, --dt TIME, --tolerance X, and for --step --dalpha ANGLE ("0.5 deg")
#   and --dthrust X (0.1 is +10 %), e.g. --step my.yaml --dthrust 0.1 --set condition.altitude=3000.
# --sweep FILE.csv: the figures of a `phugoid sweep --format csv` file, whatever keys it varies:
#   OUT/FILE-s1, -a-T and -period, against the numeric varied key with the most values, one curve per
#   value of the other varied keys; a key varied with a unit ("condition.altitude=0,3000 ft") in that
#   unit, and the points of a curve of 12 or fewer marked.
# With no --response, --step or --sweep: the free response of each shipped case (speed and γ, height,
#   the two modes), a thrust step and an angle-of-attack step, the parameter studies of the notes'
#   §10.4 (phugoid sweep), the CG model's errors against the full model over speed (747 in approach)
#   and the 747's short-period level of MIL-F-8785C (Category C, Class III) over speed and altitude:
#   OUT/fq-747-approach-sp-level, its cells coloured by level, the line of CAP = 0.16 (Level 1's minimum).
# OPTIONS:
#   --phugoid PATH   the binary (default: PREFIX/bin/phugoid beside an installed plots.sh, else the
#                    source tree's build/phugoid, else phugoid on PATH)
#   --out DIR        the figures' folder (default: build/plots in the source tree, else ./phugoid-plots)
#   --formats LIST   some of svg,png,pdf (default: all three)
#   --lang en|pt     the labels' language (default: as phugoid --lang, from LANGUAGE, LC_ALL,
#                    LC_MESSAGES, LANG); Portuguese reads the catalog phugoid.mo in $PHUGOID_LOCALEDIR,
#                    beside the binary or beside this script (share/locale, build/locale)
#   --readme         (source tree, shipped configs) also copies the README's figures (SVG) to scripts/figures/
# Relative paths are taken from the current directory; the gnuplot scripts plot-*.gp are the ones
# beside this script. Exit status: 0 ok, 1 a file, the binary or gnuplot missing, 2 bad usage; a
# failing phugoid run's own status (3: no trim) with its message.
set -euo pipefail
here=$PWD
self=$(cd "$(dirname "$0")" && pwd)
# The source tree (scripts/ under a CMakeLists.txt) or an install tree (PREFIX/share/phugoid/scripts).
root=""
[ -f "$self/../CMakeLists.txt" ] && [ -f "$self/../src/i18n/pt_BR.po" ] && root=$(cd "$self/.." && pwd)
prefix=""
[ -z "$root" ] && [ "$(basename "$(dirname "$self")")" = phugoid ] && [ -x "$self/../../../bin/phugoid" ] &&
  prefix=$(cd "$self/../../.." && pwd)
usage() { echo "plots.sh: $*" >&2; exit 2; }
# abs PATH: PATH from the directory plots.sh was run from.
abs() { case $1 in /*) printf '%s' "$1" ;; *) printf '%s/%s' "$here" "$1" ;; esac; }
phugoid=""
out=""
readme=0
formats="svg,png,pdf"
sweeps=()
lang=""
# The cases of --response and --step, in order: run_kind[i] (response or step), the files, --set
# options, other case options (--perturbation, --dalpha, --dthrust) and time-grid options of run i as
# the words run_words[run_first[i] .. run_first[i] + run_count[i] - 1], each prefixed by f, s, c or g.
run_kind=()
run_first=()
run_count=()
run_words=()
while [ $# -gt 0 ]; do
  opt=$1
  case $opt in
    --phugoid|--out|--formats|--sweep|--lang|--set|--perturbation|--t-end|--dt|--tolerance|--dalpha|--dthrust)
      [ $# -ge 2 ] || usage "$opt needs a value (try --help)" ;;
  esac
  case $opt in
    --phugoid) phugoid=$2; shift 2 ;;
    --out) out=$(abs "$2"); shift 2 ;;
    --formats) formats=$2; shift 2 ;;
    --readme) readme=1; shift ;;
    --sweep) sweeps+=("$(abs "$2")"); shift 2 ;;
    --lang) lang=$2; shift 2 ;;
    --response|--step)
      shift
      [ $# -gt 0 ] && [[ $1 != --* ]] || usage "$opt needs a case file (YAML)"
      run_kind+=("${opt#--}"); run_first+=(${#run_words[@]}); run_count+=(0)
      while [ $# -gt 0 ] && [[ $1 != --* ]]; do
        [ "$1" != - ] || usage "$opt: plots.sh runs phugoid several times per case: give a file, not - (standard input)"
        run_words+=("f$(abs "$1")"); run_count[-1]=$((run_count[-1] + 1)); shift
      done ;;
    --set|--perturbation|--t-end|--dt|--tolerance|--dalpha|--dthrust)
      [ ${#run_kind[@]} -gt 0 ] || usage "$opt belongs to a case: put it after --response CASE.yaml or --step CASE.yaml"
      case $opt in
        --set) tag=s ;;
        --perturbation|--dalpha|--dthrust) tag=c ;;
        *) tag=g ;;
      esac
      [[ $opt != --dalpha && $opt != --dthrust ]] || [ "${run_kind[-1]}" = step ] ||
        usage "$opt is a step option: use it after --step CASE.yaml"
      run_words+=("$tag$opt" "$tag$2"); run_count[-1]=$((run_count[-1] + 2)); shift 2 ;;
    -h|--help) sed -n '2,/^set -euo pipefail$/{/^set -euo/d;s/^# \{0,1\}//;p}' "$0"; exit 0 ;;
    *) usage "unknown argument $opt (try --help)" ;;
  esac
done
for i in "${!run_kind[@]}"; do
  [ "${run_kind[i]}" = step ] || continue
  words=" ${run_words[*]:${run_first[i]}:${run_count[i]}} "
  [[ $words == *" c--dalpha "* || $words == *" c--dthrust "* ]] ||
    usage "--step ${run_words[run_first[i]]#f}: give the step, --dalpha ANGLE and/or --dthrust X"
done
user=$(( ${#run_kind[@]} + ${#sweeps[@]} ))
if [ "$readme" = 1 ]; then
  [ -n "$root" ] || usage "--readme writes the source tree's scripts/figures/: run the source tree's scripts/plots.sh"
  [ "$user" = 0 ] || usage "--readme draws the shipped configs' figures: not with --response, --step or --sweep"
fi
# The binary: --phugoid (a path, or a command on PATH), else the one beside an installed plots.sh,
# else the source tree's build, else phugoid on PATH; it must run unless only --sweep is given.
if [ -n "$phugoid" ]; then
  if [[ $phugoid == */* ]]; then phugoid=$(abs "$phugoid"); else phugoid=$(command -v "$phugoid" || printf '%s' "$phugoid"); fi
elif [ -n "$prefix" ]; then phugoid=$prefix/bin/phugoid
elif [ -n "$root" ] && [ -x "$root/build/phugoid" ]; then phugoid=$root/build/phugoid
else phugoid=$(command -v phugoid || true)
fi
if [ ${#run_kind[@]} -gt 0 ] || [ "$user" = 0 ]; then
  [ -n "$phugoid" ] ||
    { echo "plots.sh: no phugoid binary: none installed beside this script, none built (scripts/build.sh), none on PATH; pass --phugoid PATH" >&2; exit 1; }
  [ -f "$phugoid" ] && [ -x "$phugoid" ] || { echo "plots.sh: no phugoid binary at $phugoid (build it with scripts/build.sh, or pass --phugoid)" >&2; exit 1; }
fi
if [ -z "$out" ]; then
  if [ -n "$root" ]; then out=$root/build/plots; else out=$here/phugoid-plots; fi
fi
# The labels' language, chosen as phugoid chooses it; Portuguese from the phugoid catalog by the gettext
# command (gettext-base): $PHUGOID_LOCALEDIR, beside the binary (build/locale, PREFIX/share/locale) or
# beside this script (installed: PREFIX/share/locale; source tree: build/locale).
if [ -z "$lang" ]; then
  lang=en
  for v in "${LANGUAGE:-}" "${LC_ALL:-}" "${LC_MESSAGES:-}" "${LANG:-}"; do
    [ -n "$v" ] && { [[ $v == pt* ]] && lang=pt; break; }
  done
fi
case $lang in
  en) ;;
  pt|pt_BR) lang=pt ;;
  *) usage "unknown language $lang (en or pt)" ;;
esac
localedir=""
if [ "$lang" = pt ]; then
  bindir=""
  [ -n "$phugoid" ] && bindir=$(dirname "$phugoid")
  for d in "${PHUGOID_LOCALEDIR:-}" "${bindir:+$bindir/locale}" "${bindir:+$bindir/../share/locale}" "$self/../../locale" \
           "${root:+$root/build/locale}"; do
    [ -n "$d" ] && [ -s "$d/pt_BR/LC_MESSAGES/phugoid.mo" ] && { localedir=$(cd "$d" && pwd); break; }
  done
  command -v gettext >/dev/null || localedir=""
  [ -n "$localedir" ] ||
    { echo "plots.sh: warning: no Portuguese catalog phugoid.mo (or no gettext command): labels in English" >&2; lang=en; }
fi
# t TEXT: TEXT in the labels' language.
t() {
  if [ "$lang" = pt ]; then LC_ALL=C.UTF-8 LANGUAGE=pt_BR TEXTDOMAINDIR=$localedir gettext -d phugoid -- "$1"; else printf '%s' "$1"; fi
}
command -v gnuplot >/dev/null || { echo "plots.sh: gnuplot is not installed (scripts/install-deps.sh installs gnuplot-nox)" >&2; exit 1; }
for f in ${formats//,/ }; do
  case $f in
    svg) ;;
    png|pdf) gnuplot -e "set terminal" 2>&1 | grep -q "${f}cairo" ||
      { echo "plots.sh: this gnuplot has no ${f}cairo terminal (gnuplot-nox has it on Debian 12)" >&2; exit 1; } ;;
    *) usage "unknown format $f (svg, png, pdf)" ;;
  esac
done
[ "$readme" = 0 ] || [[ ",$formats," == *,svg,* ]] || usage "--readme needs svg in --formats"
for csv in "${sweeps[@]}"; do
  [ -f "$csv" ] && [ -r "$csv" ] || { echo "plots.sh: cannot read $csv" >&2; exit 1; }
done
for w in "${run_words[@]}"; do
  [[ $w != f* ]] || { [ -f "${w#f}" ] && [ -r "${w#f}" ]; } || { echo "plots.sh: cannot read ${w#f}" >&2; exit 1; }
done
for s in "$self"/plot-response.gp "$self"/plot-step.gp "$self"/plot-sweep-s1.gp; do
  [ -r "$s" ] || { echo "plots.sh: the gnuplot scripts are not beside plots.sh (no $s)" >&2; exit 1; }
done
mkdir -p "$out" 2>/dev/null && [ -w "$out" ] || { echo "plots.sh: cannot write the figures into $out (--out DIR)" >&2; exit 1; }
data=$(mktemp -d)
trap 'rm -rf "$data"' EXIT

# gp SCRIPT VARIABLES: runs a plotting script (beside plots.sh) once per format. VARIABLES is gnuplot code (-e).
gp() {
  local f
  for f in ${formats//,/ }; do gnuplot -e "fmt='$f'; lang='$lang'; localedir=$(gq "$localedir"); $2" "$self/$1"; done
}
# A text as a gnuplot single-quoted string ('' is a quote inside one).
gq() { printf "'%s'" "${1//\'/\'\'}"; }

# A value of the JSON object "steady_state": { ... } (keys one per line), or nothing when null.
steady() { sed -n '/"steady_state": {/,/}/p' "$1" | sed -n "s/.*\"$2\": \([-0-9.eE+]*\).*/\1/p"; }
# The shipped cases' names (their YAML name) that hold English words, in the labels' language.
names_en=("Airbus (linear model)" "Mirage III, constant density")
names_lang=("$(t 'Airbus (linear model)')" "$(t 'Mirage III, constant density')")
# The tool's own heading of a run (the case and its initial condition or step), without the command,
# in the labels' language (phugoid --lang), the case's name too.
heading() {
  local h i
  h=$("$phugoid" "$@" --format table --t-end 10 --dt 1 --lang "$lang" | head -n 1 | sed 's/^phugoid,\{0,1\} [^:]*: //')
  for i in "${!names_en[@]}"; do [[ $h == "${names_en[i]}"* ]] && h=${names_lang[i]}${h#"${names_en[i]}"}; done
  printf '%s\n' "$h"
}

# ---- phugoid sweep figures from any sweep CSV ----
# The CSV's fields, quoted or not (RFC 4180), into f[1..n]; returns n.
csv_awk='
function csvsplit(line, f,    n, i, c, q, cur) {
  if (index(line, "\"") == 0) return split(line, f, ",")
  n = 0; cur = ""; q = 0
  for (i = 1; i <= length(line); i++) {
    c = substr(line, i, 1)
    if (q) { if (c == "\"") { if (substr(line, i + 1, 1) == "\"") { cur = cur c; i++ } else q = 0 } else cur = cur c }
    else if (c == "\"") q = 1
    else if (c == ",") { f[++n] = cur; cur = "" }
    else cur = cur c
  }
  f[++n] = cur
  return n
}
function numeric(s) { return s ~ /^[-+]?([0-9]+\.?[0-9]*|\.[0-9]+)([eE][-+]?[0-9]+)?$/ }
'
# describe CSV: one line per varied key, "V<TAB>key<TAB>number of values<TAB>1 if all numeric", its
# values "D<TAB>key<TAB>value" in order, "U<TAB>key<TAB>column<TAB>unit" for a key varied with a
# unit (its values are then those of that column, in that unit), "F<TAB>column<TAB>value<TAB>1 if
# constant" for the columns of a title, and "N<TAB>rows<TAB>rows whose status is not ok". The varied
# keys are the columns before "name" (or, without a name column, those whose header has a dot).
describe() {
  awk -v OFS='\t' "$csv_awk"'
    NR == 1 {
      nh = csvsplit($0, h); first = 0
      for (i = 1; i <= nh; i++) if (h[i] == "name") { first = i; break }
      for (i = 1; i <= nh; i++) {
        if (first ? i < first : index(h[i], ".") > 0) { vary[i] = 1; isnum[i] = 1; nv[i] = 0 }
        if (h[i] ~ /^(name|n_V|n_rho|altitude_m|speed_mps|mach|status)$/) { fix[i] = 1; const[i] = 1 }
      }
      # "KEY_UNIT" beside a varied KEY is that key in the unit of its --vary (condition.altitude_ft):
      # not a key of its own, and the values to show ("_dot" ends a key: aircraft.CL_alpha_dot).
      for (i in vary) for (j in vary)
        if (i != j && index(h[i], h[j] "_") == 1 && substr(h[i], length(h[j]) + 2) != "dot") unit_of[j] = i
      for (j in unit_of) delete vary[unit_of[j]]
      for (j in unit_of) if (!(j in vary)) delete unit_of[j]
      next
    }
    $0 == "" { next }
    {
      csvsplit($0, f); rows++
      for (i in vary) {
        v = (i in unit_of) ? f[unit_of[i]] : f[i]
        if (!((i, v) in seen)) { seen[i, v] = 1; val[i, ++nv[i]] = v; if (!numeric(v)) isnum[i] = 0 }
      }
      for (i in fix) {
        if (rows == 1) fv[i] = f[i]
        else if (f[i] != fv[i]) const[i] = 0
        if (h[i] == "status" && f[i] != "ok") failed++
      }
    }
    END {
      for (i = 1; i <= nh; i++) if (i in vary) {
        print "V", h[i], nv[i], isnum[i]
        for (j = 1; j <= nv[i]; j++) print "D", h[i], val[i, j]
        if (i in unit_of) print "U", h[i], h[unit_of[i]], substr(h[unit_of[i]], length(h[i]) + 2)
      }
      for (i = 1; i <= nh; i++) if (i in fix) print "F", h[i], fv[i], const[i]
      print "N", rows + 0, failed + 0
    }' "$1"
}
# group CSV OUT XKEY GROUPKEYS: writes OUT, the rows of CSV in blocks (two blank lines apart, each
# with the header, for gnuplot's `index`), one block per combination of the GROUPKEYS (tab-separated
# column names) in order of first appearance; quoted fields lose their quotes and their commas
# become semicolons. Prints "G<TAB>points<TAB>values of the group keys" per block (points: its rows
# with a trim, status ok, or all its rows without a status column) and "L<TAB>1" when Lanchester's
# period differs between blocks at the same x.
group() {
  awk -v OFS='\t' -v out="$2" -v xkey="$3" -v gkeys="$4" "$csv_awk"'
    function clean(n, f,    i, s) { s = f[1]; for (i = 2; i <= n; i++) s = s "," f[i]; return s }
    NR == 1 {
      nh = csvsplit($0, h); ng = split(gkeys, gk, "\t")
      for (i = 1; i <= nh; i++) col[h[i]] = i
      header = clean(nh, h)
      next
    }
    $0 == "" { next }
    {
      n = csvsplit($0, f)
      for (i = 1; i <= n; i++) gsub(/,/, ";", f[i])
      key = ""
      for (j = 1; j <= ng; j++) key = key (j > 1 ? "\t" : "") f[col[gk[j]]]
      if (!(key in block)) { block[key] = ++nb; label[nb] = key; nrow[nb] = 0; npt[nb] = 0 }
      b = block[key]; rowtext[b, ++nrow[b]] = clean(n, f)
      if (!("status" in col) || f[col["status"]] == "ok") npt[b]++
      x = f[col[xkey]]; l = ("period_lanchester_s" in col) ? f[col["period_lanchester_s"]] : ""
      if (l != "") { if ((x in lan) && lan[x] != l) differs = 1; else lan[x] = l }
    }
    END {
      for (b = 1; b <= nb; b++) {
        if (b > 1) printf "\n\n" > out
        print header > out
        for (r = 1; r <= nrow[b]; r++) print rowtext[b, r] > out
        print "G", npt[b], label[b]
      }
      if (nb == 0) print header > out
      if (differs) print "L", 1
    }' "$1"
}
# unit_text NAME: the unit a KEY_UNIT column names (ASCII, phugoid units' `column`), as a reader
# writes it: kmh km/h, m2 m², per_deg /deg; ft, kt, deg as they are.
unit_text() {
  case $1 in
    mps) echo "m/s" ;; kmh) echo "km/h" ;; fps) echo "ft/s" ;; mps2) echo "m/s²" ;; fps2) echo "ft/s²" ;;
    m2) echo "m²" ;; ft2) echo "ft²" ;; per_*) echo "/${1#per_}" ;; *) echo "$1" ;;
  esac
}
# label_of KEY VALUE [UNIT]: the legend entry of KEY=VALUE, VALUE in UNIT when the sweep gave the
# key's values in a unit (condition.altitude_ft), else in SI units.
label_of() {
  local k=$1 v=${2//|//} u=${3:-}
  case $k in
    condition.altitude) echo "H = $v ${u:-m}" ;;
    condition.speed) echo "V = $v ${u:-m/s}" ;;
    condition.mach) echo "M = $v" ;;
    condition.isa_offset) echo "ISA $( [[ $v == -* ]] && echo "$v" || echo "+$v") ${u:-K}" ;;
    condition.gravity) echo "g = $v ${u:-m/s²}" ;;
    condition.atmosphere|aircraft.engine) [[ $v =~ ^[a-z_]+$ ]] && preset_name "$v" || echo "$v" ;;
    aircraft.mass) echo "m = $v ${u:-kg}" ;;
    aircraft.wing_area) echo "S = $v ${u:-m²}" ;;
    aircraft.CD0) echo "C_D0 = $v" ;;
    aircraft.CL0) echo "C_L0 = $v" ;;
    aircraft.CL_alpha) echo "C_Lα = $v ${u:-/rad}" ;;
    aircraft.k) echo "k = $v" ;;
    aircraft.thrust_angle) echo "α_F = $v ${u:-rad}" ;;
    aircraft.alpha_max) echo "α_max = $v ${u:-rad}" ;;
    aircraft.engine.n_V) echo "n_V = $v" ;;
    aircraft.engine.n_rho) echo "n_ρ = $v" ;;
    name) echo "$v" ;;
    *) echo "${k##*.} = $v${u:+ $u}" ;;
  esac
}
# against SYMBOL: "against SYMBOL" in the labels' language.
against() { printf "$(t 'against %s')" "$1"; }
axis_of() {  # axis_of KEY [UNIT]: "label|against what", the label in UNIT when given
  if [ -n "${2:-}" ]; then
    local a l
    a=$(axis_of "$1"); l=${a%%|*}
    l=${l% \[*\]}
    echo "$l [$2]|${a#*|}"
    return
  fi
  case $1 in
    condition.altitude|altitude_m) echo "$(t 'altitude H [m]')|$(t 'against the altitude')" ;;
    condition.speed|speed_mps) echo "$(t 'speed Vₑ [m/s]')|$(t 'against the speed')" ;;
    condition.mach|mach) echo "$(t 'Mach number M')|$(t 'against the Mach number')" ;;
    condition.isa_offset) echo "$(t 'ISA temperature offset ΔT [K]')|$(t 'against the ISA offset')" ;;
    condition.gravity) echo "g [m/s²]|$(against g)" ;;
    condition.atmosphere) echo "$(t 'atmosphere')|$(t 'against the atmosphere')" ;;
    aircraft.engine) echo "$(t 'engine')|$(t 'against the engine')" ;;
    aircraft.mass) echo "$(t 'mass m [kg]')|$(t 'against the mass')" ;;
    aircraft.wing_area) echo "$(t 'wing area S [m²]')|$(t 'against the wing area')" ;;
    aircraft.CD0) echo "C_D0|$(against C_D0)" ;;
    aircraft.CL0) echo "C_L0|$(against C_L0)" ;;
    aircraft.CL_alpha) echo "C_Lα [1/rad]|$(against C_Lα)" ;;
    aircraft.k) echo "$(t 'induced-drag factor k')|$(against k)" ;;
    aircraft.thrust_angle) echo "$(t 'thrust angle α_F [rad]')|$(against α_F)" ;;
    aircraft.alpha_max) echo "α_max [rad]|$(against α_max)" ;;
    aircraft.engine.n_V) echo "n_V|$(against n_V)" ;;
    aircraft.engine.n_rho) echo "n_ρ|$(against n_ρ)" ;;
    *) echo "$1|$(against "$1")" ;;
  esac
}
preset_name() {  # preset_name NAME: an engine or atmosphere preset in words
  case $1 in
    rocket) t 'rocket' ;;
    ramjet) t 'ramjet' ;;
    supersonic_jet) t 'supersonic jet' ;;
    subsonic_jet) t 'subsonic jet' ;;
    turbofan) t 'turbofan' ;;
    turboprop) t 'turboprop' ;;
    piston) t 'piston' ;;
    isa) echo "ISA" ;;
    constant_density) t 'constant density' ;;
    *) echo "${1//_/ }" ;;
  esac
  echo
}
engine_of() {  # engine_of N_V N_RHO: the preset's name, or the exponents
  case "$1 $2" in
    "0 0") preset_name rocket ;;
    "2 1") preset_name ramjet ;;
    "1 1") preset_name supersonic_jet ;;
    "0 1") preset_name subsonic_jet ;;
    "-0.5 1") preset_name turbofan ;;
    "-1 1") t 'turboprop or piston'; echo ;;
    *) echo "n_V = $1, n_ρ = $2" ;;
  esac
}

# sweep_figure KIND CSV OUT: KIND s1 (s1), engines (a and T) or period (exact and approximate T).
sweep_figure() {
  local kind=$1 csv=$2 dest=$3 line tag k n num v c i
  local -a keys=() numeric=() count=() gkeys=() gcols=()
  local -A fixed=() isconst=() values=() kcol=() kunit=()
  local rows=0 failed=0
  while IFS=$'\t' read -r tag k n num; do
    case $tag in
      V) keys+=("$k"); count+=("$n"); numeric+=("$num") ;;
      D) values[$k]+="${values[$k]:+$'\n'}$n" ;;
      U) kcol[$k]=$n; kunit[$k]=$(unit_text "$num") ;;
      F) fixed[$k]=$n; isconst[$k]=$num ;;
      N) rows=$k; failed=$n ;;
    esac
  done < <(describe "$csv")
  # kcol[KEY]: the column of a varied key's values, kunit[KEY] their unit when the sweep gave one: the
  # KEY_UNIT column beside KEY, or a KEY_UNIT column alone (--columns kept it and not KEY).
  local base
  for i in "${!keys[@]}"; do
    k=${keys[$i]}
    if [ -z "${kcol[$k]:-}" ] &&
       [[ $k =~ ^(condition\.(altitude|speed|isa_offset|gravity)|aircraft\.(mass|wing_area|thrust_angle|CL_alpha|alpha_max))_(.+)$ ]]; then
      base=${BASH_REMATCH[1]}
      keys[$i]=$base; kcol[$base]=$k; kunit[$base]=$(unit_text "${BASH_REMATCH[4]}"); values[$base]=${values[$k]:-}
      k=$base
    fi
    [ -n "${kcol[$k]:-}" ] || kcol[$k]=$k
  done
  local header
  header=$(head -n 1 "$csv")
  [[ $header == *,* ]] || { echo "plots.sh: $csv has no comma-separated header (--decimal-comma or --no-header?): no $kind figure" >&2; return 0; }
  case $kind in
    s1) need="s1" ;;
    engines) need="a period_s" ;;
    period) need="period_s period_approx_s period_lanchester_s" ;;
  esac
  for c in $need; do
    [[ ",$header," == *",$c,"* ]] || { echo "plots.sh: $csv has no column $c: no $kind figure" >&2; return 0; }
  done
  # x: the numeric varied key with the most values (the last of equals: it varies fastest);
  # without one, a text key (one tic per value); without varied keys, the speed, altitude or Mach.
  local x="" xcat=0 best=1
  for i in "${!keys[@]}"; do
    if [ "${numeric[$i]}" = 1 ] && [ "${count[$i]}" -ge "$best" ] && [ "${count[$i]}" -gt 1 ]; then
      x=${keys[$i]}; best=${count[$i]}
    fi
  done
  if [ -z "$x" ]; then
    for i in "${!keys[@]}"; do [ "${count[$i]}" -gt 1 ] && { x=${keys[$i]}; xcat=1; break; }; done
  fi
  if [ -z "$x" ]; then
    for c in speed_mps altitude_m mach; do
      [ -n "${isconst[$c]:-}" ] && [ "${isconst[$c]}" = 0 ] && { x=$c; break; }
    done
  fi
  [ -n "$x" ] || { echo "plots.sh: $csv: no varied column to plot against: no $kind figure" >&2; return 0; }
  # Curves: one per value of the other varied keys; keys with one value go to the title.
  local title_parts=()
  [ "${isconst[name]:-0}" = 1 ] && [ -n "${fixed[name]}" ] && title_parts+=("${fixed[name]}")
  local varies_engine=0
  for k in "${keys[@]}"; do [[ $k == aircraft.engine* ]] && varies_engine=1; done
  if [ $varies_engine = 0 ] && [ "${isconst[n_V]:-0}" = 1 ] && [ "${isconst[n_rho]:-0}" = 1 ] && [ -n "${fixed[n_V]}" ]; then
    title_parts+=("$(engine_of "${fixed[n_V]}" "${fixed[n_rho]}")")
  fi
  local varies_h=0 varies_v=0
  for k in "${keys[@]}"; do
    [ "$k" = condition.altitude ] && varies_h=1
    [[ $k == condition.speed || $k == condition.mach ]] && varies_v=1
  done
  [ $varies_h = 0 ] && [ "${isconst[altitude_m]:-0}" = 1 ] && [ -n "${fixed[altitude_m]}" ] && [ "$x" != altitude_m ] &&
    title_parts+=("H = ${fixed[altitude_m]} m")
  [ $varies_v = 0 ] && [ "${isconst[speed_mps]:-0}" = 1 ] && [ -n "${fixed[speed_mps]}" ] && [ "$x" != speed_mps ] &&
    title_parts+=("V = ${fixed[speed_mps]} m/s")
  for i in "${!keys[@]}"; do
    k=${keys[$i]}
    [ "$k" = "$x" ] && continue
    if [ "${count[$i]}" -gt 1 ]; then gkeys+=("$k"); gcols+=("${kcol[$k]}")
    else title_parts+=("$(label_of "$k" "${values[$k]}" "${kunit[$k]:-}")"); fi
  done
  local name="" part
  for part in "${title_parts[@]}"; do name+="${name:+, }$part"; done
  # The legend entries, their longest in bytes (as gnuplot measures a key) and each curve's points.
  local gk_tab lanchester_each=0 titles="" counts="" ng=0 gv keychars=8 len xcol=${kcol[$x]:-$x}
  gk_tab=$(IFS=$'\t'; echo "${gcols[*]}")
  local grouped
  grouped="$data/grouped-$kind-$(basename "$csv")"
  while IFS=$'\t' read -r -a line; do
    case ${line[0]} in
      G) ng=$((ng + 1))
         counts+="${counts:+|}${line[1]}"
         local entry=""
         for i in "${!gkeys[@]}"; do
           gv=${line[$((i + 2))]:-}
           entry+="${entry:+, }$(label_of "${gkeys[$i]}" "$gv" "${kunit[${gkeys[$i]}]:-}")"
         done
         titles+="${titles:+|}$entry"
         len=$(printf '%s' "$entry" | LC_ALL=C wc -c)
         [ "$len" -gt "$keychars" ] && keychars=$len
         [ ${#gkeys[@]} -eq 0 ] && titles="" ;;
      L) lanchester_each=1 ;;
    esac
  done < <(group "$csv" "$grouped" "$xcol" "$gk_tab")
  [ "$ng" -ge 1 ] || { echo "plots.sh: $csv has no rows: no $kind figure" >&2; return 0; }
  local axis xlabel xwhat note=""
  axis=$(axis_of "$x" "${kunit[$x]:-}"); xlabel=${axis%%|*}; xwhat=${axis#*|}
  [ "$failed" -gt 0 ] && note=$(printf "$(t '%s of %s points have no trim (status in the CSV) and are left out')" "$failed" "$rows")
  local script=plot-sweep-s1.gp
  [ "$kind" = engines ] && script=plot-sweep-engines.gp
  [ "$kind" = period ] && script=plot-sweep-period.gp
  gp "$script" "data=$(gq "$grouped"); out=$(gq "$dest"); xcol=$(gq "$xcol"); xcat=$xcat; xlabel=$(gq "$xlabel"); \
xwhat=$(gq "$xwhat"); ng=$ng; titles=$(gq "$titles"); counts=$(gq "$counts"); keychars=$keychars; name=$(gq "$name"); \
note=$(gq "$note"); lanchester_each=$lanchester_each"
}


# ---- phugoid response and phugoid step of a case ----
# load_run I: the case of run I into files, sets (--set options), copts (--perturbation, --dalpha,
# --dthrust) and gopts (--t-end, --dt, --tolerance).
load_run() {
  local w
  files=(); sets=(); copts=(); gopts=()
  for w in "${run_words[@]:${run_first[$1]}:${run_count[$1]}}"; do
    case ${w:0:1} in
      f) files+=("${w:1}") ;;
      s) sets+=("${w:1}") ;;
      c) copts+=("${w:1}") ;;
      g) gopts+=("${w:1}") ;;
    esac
  done
}
# nonlinear_run COMMAND ARGS...: phugoid COMMAND ARGS --nonlinear, or without --nonlinear for a case
# given as a linear_model (an A matrix has no nonlinear equations). A failure ends plots.sh with
# phugoid's message and status.
nonlinear_run() {
  local rc=0
  "$phugoid" "$@" --nonlinear 2>"$data/stderr" || rc=$?
  if [ $rc -ne 0 ] && grep -q -- '--nonlinear: .*linear_model' "$data/stderr"; then
    rc=0
    "$phugoid" "$@" 2>"$data/stderr" || rc=$?
  fi
  cat "$data/stderr" >&2
  [ $rc -eq 0 ] || { echo "plots.sh: phugoid $1 failed (exit status $rc) for ${files[*]}" >&2; exit $rc; }
}
runs=0
# response_figures OUT [NOTE]: OUT-speed-gamma, -height and -modes, the free response of the loaded
# case; NOTE follows the height figure's title.
response_figures() {
  local csv name
  runs=$((runs + 1)); csv=$data/response-$runs.csv
  nonlinear_run response "${files[@]}" "${sets[@]}" "${copts[@]}" "${gopts[@]}" --format csv --output "$csv"
  name=$(heading response "${files[@]}" "${sets[@]}" "${copts[@]}")
  gp plot-response.gp "csv=$(gq "$csv"); out=$(gq "$1"); name=$(gq "$name"); note=$(gq "${2:-}")"
}
# step_figures OUT: OUT, the step response of the loaded case, with the linear new equilibrium.
step_figures() {
  local csv json v h g ss="" title ve
  runs=$((runs + 1)); csv=$data/step-$runs.csv; json=$data/step-$runs.json
  nonlinear_run step "${files[@]}" "${sets[@]}" "${copts[@]}" "${gopts[@]}" --format csv --output "$csv"
  "$phugoid" step "${files[@]}" "${sets[@]}" "${copts[@]}" --format json --t-end 10 --dt 1 --output "$json"
  ve=$("$phugoid" analyze "${files[@]}" "${sets[@]}" --format csv |
       awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "speed_mps") c = i } NR == 2 { print $c }')
  v=$(steady "$json" V_hat)
  h=$(steady "$json" H_m)
  g=$(steady "$json" gamma_rad)
  [ -n "$v" ] && [ -n "$ve" ] && ss="$ss Vss=($v)*($ve);"
  [ -n "$h" ] && ss="$ss Hss=$h;"
  [ -n "$g" ] && ss="$ss Gss=($g)*180/pi;"
  title="$(heading step "${files[@]}" "${sets[@]}" "${copts[@]}")"$'\n'"$(t 'step response (dotted: the linear new equilibrium X_ss = −A⁻¹BU)')"
  gp plot-step.gp "csv=$(gq "$csv"); out=$(gq "$1"); name=$(gq "$title");$ss"
}
touch "$data/start"
# made: the figures this run wrote, one per line.
made() { find "$out" -maxdepth 1 -type f -newer "$data/start" | sort; }

if [ "$user" -gt 0 ]; then
  declare -A seen=()
  for i in "${!run_kind[@]}"; do
    load_run "$i"
    base=$(basename "${files[0]}"); base=${base%.yaml}; base=${base%.yml}
    for j in "${!copts[@]}"; do [ "${copts[j]}" = --perturbation ] && base=$base-${copts[j + 1]}; done
    kind=${run_kind[i]}
    n=$(( ${seen[$kind/$base]:-0} + 1 )); seen[$kind/$base]=$n
    [ "$n" -eq 1 ] || base=$base-run$n
    if [ "$kind" = response ]; then response_figures "$out/$base-response"; else step_figures "$out/$base-step"; fi
  done
  for csv in "${sweeps[@]}"; do
    base=$(basename "$csv" .csv)
    sweep_figure s1 "$csv" "$out/$base-s1"
    sweep_figure engines "$csv" "$out/$base-a-T"
    sweep_figure period "$csv" "$out/$base-period"
  done
  made
  exit 0
fi

# ---- the shipped configs (beside the scripts: the source tree's configs/, PREFIX/share/phugoid/configs) ----
configs=$self/../configs
[ -r "$configs/mirage-iii.yaml" ] || { echo "plots.sh: the shipped configs are not beside the scripts (no $configs/mirage-iii.yaml)" >&2; exit 1; }
# phugoid response: one set of figures per case with an aircraft (nonlinear too); the Airbus is given
# as a matrix: linear only, its three initial conditions (a), (b), (c).
sets=(); gopts=()
for case in mirage-iii mirage-iii-12km mirage-iii-constant-density; do
  files=("$configs/$case.yaml"); copts=()
  note=""
  [ "$case" = mirage-iii ] && note=" $(t "(the notes' Figure 1)")"
  response_figures "$out/$case-response" "$note"
done
for n in 1 2 3; do
  files=("$configs/airbus-linear.yaml"); copts=(--perturbation "$n")
  response_figures "$out/airbus-linear-$n-response"
done

# ---- phugoid step: +10 % thrust and +0.5 deg of angle of attack, Mirage III at sea level ----
files=("$configs/mirage-iii.yaml")
copts=(--dthrust 0.1); step_figures "$out/mirage-iii-step-thrust"
copts=(--dalpha "0.5 deg"); step_figures "$out/mirage-iii-step-alpha"

# ---- phugoid sweep (notes §10.4): s1 against V at several altitudes, a and T per engine, periods ----
# Exit code 4 is expected: the lowest speeds cannot be trimmed below alpha_max = 26 deg, and those
# rows are left out of the curves.
sweep() {  # sweep OUTPUT ARGS...
  local csv=$1
  shift
  "$phugoid" sweep "$configs/mirage-iii.yaml" "$@" --format csv --output "$csv" 2>/dev/null || [ $? -eq 4 ]
}
sweep "$data/altitudes.csv" --vary condition.altitude=0,3000,6000,9000,12000 --vary condition.speed=60:250:1
sweep "$data/engines.csv" --set condition.altitude=6000 \
  --vary aircraft.engine=rocket,ramjet,supersonic_jet,subsonic_jet,turbofan,turboprop --vary condition.speed=80:250:1
sweep "$data/periods.csv" --vary condition.altitude=0,12000 --vary condition.speed=60:250:1
sweep_figure s1 "$data/altitudes.csv" "$out/sweep-s1-vs-speed"
sweep_figure engines "$data/engines.csv" "$out/sweep-engines"
sweep_figure period "$data/periods.csv" "$out/sweep-period"

# ---- the full model: the CG model's period and damping-ratio errors against speed (747 in approach) ----
"$phugoid" sweep "$configs/boeing-747-approach.yaml" --vary condition.speed=85:140:0.5 \
  --columns speed_mps,period_error_cg,damping_ratio_error_cg --format csv --output "$data/full-errors-747.csv"
gp plot-full-errors.gp "data=$(gq "$data/full-errors-747.csv"); out=$(gq "$out/full-errors-747"); \
  name=$(gq "$(t 'Boeing 747 (CR-2144 FC2 data)'), $(t "sea level, ISA, jet law")")"

# ---- flying qualities: the short-period level (MIL-F-8785C) over speed and altitude (747, Category C) ----
# From 70 m/s: slower, above 7000 m, the trim angle of attack passes 30 deg, beyond the polar. The
# rows get a blank line where the altitude changes (a grid, for the contour line of CAP = 0.16, the
# Level 1 minimum of Category C).
"$phugoid" sweep "$configs/boeing-747-approach.yaml" --set flying_qualities.category=C --set flying_qualities.class=III \
  --vary condition.altitude=0:8000:250 --vary condition.speed=70:140:2.5 \
  --columns altitude_m,speed_mps,sp_level,cap_per_g_s2 --format csv --output "$data/fq-747.csv"
awk -F, 'NR > 2 && $1 != h { print "" } { print; h = $1 }' "$data/fq-747.csv" > "$data/fq-747-grid.csv"
gp plot-fq-level.gp "data=$(gq "$data/fq-747-grid.csv"); out=$(gq "$out/fq-747-approach-sp-level"); cap1=0.16; \
  name=$(gq "$(t 'Boeing 747 (CR-2144 FC2 data)'), $(t 'ISA, jet law, Category C, Class III')")"

# ---- the figures the README shows ----
if [ "$readme" = 1 ]; then
  mkdir -p "$root/scripts/figures"
  for f in mirage-iii-response-speed-gamma mirage-iii-response-height mirage-iii-response-modes \
           mirage-iii-step-thrust mirage-iii-step-alpha sweep-s1-vs-speed sweep-engines sweep-period full-errors-747 \
           fq-747-approach-sp-level; do
    cp "$out/$f.svg" "$root/scripts/figures/"
  done
fi

made
