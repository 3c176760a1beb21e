# The terminal for every plot-*.gp: fmt = svg (default), png or pdf, at W x H pixels (PDF: W/100 x H/100
# inches, fonts scaled to match), white background, UTF-8 text without enhanced-text markup.
# usage (from another script): W = 900; H = 640; load dir . "plot-terminal.gp"; then set output out . "." . fmt
if (!exists("fmt")) fmt = "svg"
if (fmt eq "svg") {
  set terminal svg size W,H dynamic noenhanced font "sans,12" background rgb "white"
} else { if (fmt eq "png") {
  set terminal pngcairo size W,H noenhanced font "sans,10" background rgb "white"
} else { if (fmt eq "pdf") {
  set terminal pdfcairo size (W/100.0),(H/100.0) noenhanced font "sans,7.5" background rgb "white"
} else {
  print sprintf("unknown fmt '%s' (svg, png or pdf)", fmt); exit status 2
} } }
# tr(s): the label s in the language `lang` (plots.sh --lang: en, or pt with the phugoid catalog
# under `localedir`), by GNU gettext; C.UTF-8 because a pt_BR locale need not be generated. Run by
# hand with lang='pt' and no localedir, the catalog is looked for in $PHUGOID_LOCALEDIR and beside
# the scripts: PREFIX/share/locale when they are installed in PREFIX/share/phugoid/scripts, the
# source tree's build/locale when they are its scripts/.
if (!exists("lang")) lang = "en"
if (!exists("localedir")) localedir = ""
if (lang eq "pt" && localedir eq "") {
  localedir = system(sprintf("for d in \"$PHUGOID_LOCALEDIR\" '%s../../locale' '%s../build/locale'; do \
    [ -n \"$d\" ] && [ -s \"$d/pt_BR/LC_MESSAGES/phugoid.mo\" ] && { cd \"$d\" && pwd; break; }; done; true", dir, dir))
  if (localedir eq "") { print "warning: no Portuguese catalog phugoid.mo beside the scripts (set PHUGOID_LOCALEDIR, or localedir='DIR'): labels in English" }
}
tr(s) = lang eq "pt" ? system(sprintf("LC_ALL=C.UTF-8 LANGUAGE=pt_BR TEXTDOMAINDIR='%s' gettext -d phugoid -- \"%s\"", localedir, s)) : s
# Fixed left and right margins, so that the panels of a multiplot share their time or speed axis.
if (!exists("lm")) lm = 0.09
if (!exists("rm")) rm = 0.97
set lmargin at screen lm
set rmargin at screen rm
