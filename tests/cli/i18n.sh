#!/usr/bin/env bash
# The Portuguese catalog and the binary's choice of language, as a user meets them:
#   the msgids of src/i18n/pt_BR.po and phugoid.pot are exactly the strings the sources and the plotting
#   scripts mark for translation (src/i18n/extract.sh), every one translated; LANG=pt_BR.UTF-8 (no pt_BR locale need be generated), LANG=C and
#   no LANG at all choose the language as documented; analyze, response and step print Portuguese labels;
#   the CSV and JSON are the same bytes in each.
# usage: tests/cli/i18n.sh PHUGOID (from the source tree)
set -euo pipefail
phugoid=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

bash src/i18n/extract.sh "$dir/sources.pot"
msgcmp src/i18n/pt_BR.po "$dir/sources.pot" || fail "a string marked tr() in the sources has no translation in pt_BR.po"
msgcmp --use-untranslated "$dir/sources.pot" src/i18n/pt_BR.po || fail "pt_BR.po has a msgid the sources no longer use"
msgcmp --use-untranslated src/i18n/phugoid.pot "$dir/sources.pot" &&
  msgcmp --use-untranslated "$dir/sources.pot" src/i18n/phugoid.pot || fail "src/i18n/phugoid.pot is stale (see src/i18n/README.md)"
stats=$(msgfmt --check --statistics -o /dev/null src/i18n/pt_BR.po 2>&1)
[[ $stats =~ ^[0-9]+\ translated\ messages\.$ ]] || fail "pt_BR.po is not complete: $stats"

unset LANGUAGE LC_ALL LC_MESSAGES
report() { "$phugoid" analyze configs/mirage-iii.yaml --format table "$@"; }
english=$(env -u LANG "$phugoid" analyze configs/mirage-iii.yaml --format table)
grep -q "^Roots (stable)" <<<"$english" || fail "no LANG: not English"
[ "$(LANG=C report)" = "$english" ] || fail "LANG=C: not English"
[ "$(LANG=C.UTF-8 report)" = "$english" ] || fail "LANG=C.UTF-8: not English"
LANG=pt_BR.UTF-8 report | grep -q "^Raízes (estáveis)" || fail "LANG=pt_BR.UTF-8: not Portuguese"
LANGUAGE=pt_BR LANG=C report | grep -q "^Raízes (estáveis)" || fail "LANGUAGE=pt_BR: not Portuguese"
LANG=C report --lang pt | grep -q "período T = 2π/b" || fail "--lang pt: not Portuguese"
[ "$(LANG=pt_BR.UTF-8 report --lang en)" = "$english" ] || fail "--lang en does not override LANG=pt_BR.UTF-8"
for format in csv json; do
  LANG=C "$phugoid" analyze configs/navion.yaml --format $format > "$dir/en.$format"
  LANG=pt_BR.UTF-8 "$phugoid" analyze configs/navion.yaml --format $format > "$dir/pt.$format"
  "$phugoid" analyze configs/navion.yaml --format $format --lang pt > "$dir/lang-pt.$format"
  cmp "$dir/en.$format" "$dir/pt.$format" && cmp "$dir/en.$format" "$dir/lang-pt.$format" || fail "$format differs by language"
done
# response and step: Portuguese headings and labels, the CSV and JSON the same bytes.
pt=$(LANG=C "$phugoid" response configs/mirage-iii.yaml --format table --lang pt)
[[ $pt == "phugoid, resposta: Mirage III"* ]] && grep -q "^Excursões máximas" <<<"$pt" || fail "response --lang pt: not Portuguese"
pt=$(LANG=pt_BR.UTF-8 "$phugoid" step configs/mirage-iii.yaml --dthrust 0.1 --format table)
[[ $pt == "phugoid, degrau: Mirage III"* ]] && grep -q "^Novo equilíbrio X_ss" <<<"$pt" || fail "step, LANG=pt_BR.UTF-8: not Portuguese"
for run in "response configs/mirage-iii.yaml --nonlinear" "step configs/mirage-iii.yaml --dthrust 0.1 --nonlinear"; do
  for format in csv json; do
    # shellcheck disable=SC2086 # the words of $run are the arguments
    LANG=C "$phugoid" $run --format $format > "$dir/en.$format"
    # shellcheck disable=SC2086
    LANG=pt_BR.UTF-8 "$phugoid" $run --format $format > "$dir/pt.$format"
    cmp "$dir/en.$format" "$dir/pt.$format" || fail "${run%% *} $format differs by language"
  done
done
set +e
"$phugoid" analyze configs/mirage-iii.yaml --lang xx > "$dir/out" 2> "$dir/err"
code=$?
set -e
[ $code -eq 2 ] && grep -qe '--lang: expected en, pt or pt_BR, got "xx"' "$dir/err" || fail "--lang xx: exit $code, $(cat "$dir/err")"
# System errors (strerror) stay English and UTF-8 where no pt_BR locale is generated, not glibc's
# Portuguese spelt in ASCII ("Arquivo ou diret?rio inexistente").
set +e
LANG=pt_BR.UTF-8 "$phugoid" analyze "$dir/does-not-exist.yaml" > "$dir/out" 2> "$dir/err"
code=$?
set -e
[ $code -eq 1 ] && grep -qx "phugoid: error: cannot read $dir/does-not-exist.yaml: No such file or directory" "$dir/err" &&
  iconv -f UTF-8 -t UTF-8 "$dir/err" > /dev/null || fail "LANG=pt_BR.UTF-8, a missing file: exit $code, $(cat "$dir/err")"
echo "catalog complete, language chosen as documented, CSV and JSON identical (analyze, response, step)"
