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
# under `localedir`), by GNU gettext; C.UTF-8 because a pt_BR locale need not be generated.
if (!exists("lang")) lang = "en"
if (!exists("localedir")) localedir = ""
tr(s) = lang eq "pt" ? system(sprintf("LC_ALL=C.UTF-8 LANGUAGE=pt_BR TEXTDOMAINDIR='%s' gettext -d phugoid -- \"%s\"", localedir, s)) : s
# Fixed left and right margins, so that the panels of a multiplot share their time or speed axis.
if (!exists("lm")) lm = 0.09
if (!exists("rm")) rm = 0.97
set lmargin at screen lm
set rmargin at screen rm
