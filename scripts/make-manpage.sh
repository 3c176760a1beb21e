#!/usr/bin/env bash
# Writes the man page phugoid(1) to stdout from the binary's own texts: `phugoid --help`, each
# command's `--help`, and `phugoid keys` (the case-file reference) when the binary has it. So the
# page says exactly what --help says, and cannot drift from it.
# usage: scripts/make-manpage.sh PHUGOID_BINARY [VERSION]
set -euo pipefail
bin=$1
version=${2:-$("$bin" --version | head -n 1 | awk '{print $NF}')}
configs=$(cd "$(dirname "$0")/../configs" && pwd)

# roff-escape a text: backslashes, and a leading . or ' that roff would take for a request.
esc() { sed -e 's/\\/\\e/g' -e "s/^\\([.']\\)/\\\\\\&\\1/"; }
# A help text verbatim (no filling), indented as printed.
verbatim() { printf '.nf\n'; esc; printf '.fi\n'; }
# A command's --help as man text: its description and usage as paragraphs, each option of the
# "Positionals:"/"Options:" lists as a tagged paragraph (name, then its filled description; CLI11
# puts a long name's description on the next, deeper-indented line), examples verbatim.
command_help() {
  # A comma-separated list (CSV columns) is one word to troff, longer than a line: \: lets it break
  # after each comma, invisibly.
  esc | sed 's/,\([^ ]\)/,\\:\1/g' | awk '
    function flush() { if (tag != "") { printf ".TP\n.B %s\n%s\n", tag, desc; tag = ""; desc = "" } }
    /^(Positionals|Options):$/ { flush(); printf ".PP\n%s\n", $0; list = 1; next }
    /^Examples:$/ { flush(); list = 0; printf ".PP\nExamples:\n.nf\n"; ex = 1; next }
    ex && /^  / { sub(/^  /, ""); print; next }
    ex { printf ".fi\n"; ex = 0 }
    list && /^  [^ ]/ {
      flush(); line = $0; sub(/^  /, "", line)
      n = match(line, /   +/)
      if (n) { tag = substr(line, 1, n - 1); desc = substr(line, n + RLENGTH) } else { tag = line; desc = "" }
      next
    }
    list && /^     +[^ ]/ { line = $0; sub(/^ +/, "", line); desc = desc (desc == "" ? "" : " ") line; next }
    /^$/ { flush(); list = 0; next }
    { flush(); list = 0; printf ".PP\n%s\n", $0 }
    END { flush(); if (ex) printf ".fi\n" }'
}

top=$("$bin" --help)
commands=$(printf '%s\n' "$top" | awk '/^Subcommands:/ {on = 1; next} on && /^  [a-z]/ {print $1} on && /^$/ {on = 0}')
summary=$(printf '%s\n' "$top" | head -n 1 | sed 's/^phugoid: //')

cat <<ROFF
.TH PHUGOID 1 "" "phugoid $version" "User Commands"
.\" Ragged right, unhyphenated: a line broken inside a list of CSV columns has no spaces to
.\" stretch, and a name or a key is not to be split.
.ad l
.nh
.SH NAME
phugoid \\- quantitative study of an airplane's phugoid (long-period) motion
.SH SYNOPSIS
.B phugoid
.I COMMAND
.RI [ OPTIONS ]
.I FILE...
.SH DESCRIPTION
ROFF
printf '%s\n' "$summary" | esc
cat <<'ROFF'
.PP
A case is an aircraft and a level-flight condition written in YAML (several files are merged in
order; \fB\-\-set\fR KEY=VALUE overrides a key). Quantities are SI numbers or strings with a unit,
such as "7400 kg" or "30000 ft". Output is a table on a terminal, CSV when piped or redirected, or
JSON (\fB\-\-format\fR).
ROFF
printf '%s\n' "$top" | sed -n '/^Options:$/,/^$/p' | command_help
printf '.SH COMMANDS\n'
for c in $commands; do
  printf '.SS %s\n' "$c"
  "$bin" "$c" --help | command_help
done
if "$bin" keys --format table >/dev/null 2>&1; then
  printf '.SH CASE FILE KEYS\n'
  "$bin" keys --format table | verbatim
fi
if "$bin" units >/dev/null 2>&1; then
  printf '.SH UNITS\n'
  "$bin" units | verbatim
fi
cat <<'ROFF'
.SH WARNINGS
Input that is accepted but probably not meant is warned about on standard error, worded as an
input error; \fB\-\-strict\fR makes each an error (exit status 2) before anything is written. The
same checks apply to a value from a case file, \fB\-\-set\fR or \fB\-\-vary\fR (every value of a
sweep; one warning per \fB\-\-vary\fR), and to the trim of every command:
.TP
.B a bare number implausible in SI units
an angle beyond 35 deg, a lift-curve slope outside 1 to 10 /rad, \fB\-\-dalpha\fR beyond 10 deg,
where the usual unit (deg, /deg) would make it plausible
.TP
.B a trim above 30 deg with no alpha_max
linear lift and a parabolic drag do not hold there
.TP
.B a flight Mach number beyond the polar
above 0.7 without Mach derivatives (the polar is incompressible), above 1 with CL_M, CD_M or Cm_M
(linear corrections about the trim Mach; the models are subsonic)
.PP
A sweep warns of its trims once per kind after its rows (how many points, the extent, the first
point); under \fB\-\-strict\fR it trims every point before writing any.
.SH EXIT STATUS
.TP
.B 0
success
.TP
.B 1
a run-time failure: a file cannot be read or written
.TP
.B 2
bad command line or bad input (a message on standard error, with file:line:col and the key)
.TP
.B 3
the case has no trim (infeasible flight condition); the CSV or JSON record is still written
.TP
.B 4
\fBphugoid sweep\fR finished with some points failed; every row is still written
.SH ENVIRONMENT
.TP
.B LANGUAGE, LC_ALL, LC_MESSAGES, LANG
the first that is set chooses the reports' language when \fB\-\-lang\fR is not given: Brazilian
Portuguese when it starts with pt (pt_BR.UTF-8), else English
.TP
.B PHUGOID_LOCALEDIR
the directory of pt_BR/LC_MESSAGES/phugoid.mo, instead of share/locale beside the binary
.SH FILES
Under the installation prefix:
.TP
.I bin/phugoid
the program
.TP
.I share/locale/pt_BR/LC_MESSAGES/phugoid.mo
the Brazilian Portuguese catalog (GNU gettext) of the reports' labels
.TP
.I share/phugoid/configs/
example cases:
ROFF
# The shipped cases as they are, each with its name: the list cannot go stale.
for f in "$configs"/*.yaml; do
  name=$(sed -n 's/^name: *//p' "$f" | head -n 1)
  printf '%s%s\n' "$(basename "$f")" "${name:+ ($name)}"
done | esc | sed '$!s/$/;/'
cat <<'ROFF'
.TP
.I share/phugoid/scripts/
\fBplots.sh\fR, which draws the figures of the responses, steps and sweeps, and its gnuplot scripts
.TP
.I share/bash-completion/completions/phugoid, share/zsh/vendor-completions/_phugoid
bash and zsh completion of the commands, options, case-file keys and option values
.TP
.I share/doc/phugoid/
README.md (the manual, with worked examples), model.md (the equations and the reference values),
export.md (what \fBphugoid export\fR writes) and LICENSE
.SH EXAMPLES
.nf
phugoid analyze share/phugoid/configs/mirage-iii.yaml
phugoid analyze mirage.yaml \-\-set condition.altitude="30000 ft" \-\-format json
phugoid sweep mirage.yaml \-\-vary condition.speed=100:300:10 \-\-output sweep.csv
phugoid import avl plane.st \-\-run plane.run \-\-mass plane.mass > plane.yaml
phugoid export octave navion.yaml \-\-output navion.m && octave \-\-no\-gui \-q navion.m
.fi
.SH SEE ALSO
.BR gnuplot (1),
.BR octave (1)
ROFF
