#!/usr/bin/env bash
# Writes the template of every translatable label to OUT (default src/i18n/phugoid.pot): the C++
# sources' tr("..."), trf("...", ...) and tr_later("..."), plots.sh's t '...' and the gnuplot scripts' tr("...")
# (read as Python, whose strings and # comments gnuplot's resemble).
# usage: src/i18n/extract.sh [OUT] (from the repository's root)
set -euo pipefail
out=${1:-src/i18n/phugoid.pot}
common=(--from-code=UTF-8 --no-location --package-name=phugoid --msgid-bugs-address="" -o "$out")
xgettext "${common[@]}" --language=C++ -k -ktr -ktrf -ktr_if:2 -ktr_later src/io/*.cpp src/cli/*.cpp
xgettext "${common[@]}" --join-existing --language=Shell -k -kt scripts/plots.sh
xgettext "${common[@]}" --join-existing --language=Python -k -ktr scripts/*.gp
