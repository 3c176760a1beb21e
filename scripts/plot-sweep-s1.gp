# The aperiodic root s1 against a varied key, one curve per value of the other varied keys (notes
# §10.4), from a `phugoid sweep --format csv` file; columns are taken by header name.
# scripts/plots.sh --sweep CSV works out the variables below from the file (and groups its rows);
# by hand, a sweep over the speed alone (its rows are one curve) plots as it is:
#   gnuplot -e "data='sweep.csv'; out='s1'" scripts/plot-sweep-s1.gp
# Variables: data, out (path without extension), fmt (svg, png, pdf), xcol (the x column's header,
# default speed_mps), xlabel, xcat (1: x is text, one tic per value), ng (curves: data's blocks,
# `index` 0..ng-1), titles (their legend entries, separated by "|"), keychars (the longest entry's
# bytes; default: measured), counts (each curve's points, "|"-separated: 12 or fewer are marked;
# default: each block's rows), name (the case, engine and fixed values, for the title), note (a
# second line of the title).
# Rows without a trim (status no_trim) have empty fields, which gnuplot skips.
if (!exists("data") || !exists("out")) { print "usage: gnuplot -e \"data='sweep.csv'; out='prefix'\" plot-sweep-s1.gp"; exit status 2 }
dir = ""
do for [i = strlen(ARG0):1:-1] { if (dir eq "" && ARG0[i:i] eq "/") { dir = ARG0[1:i] } }
W = 900; H = 520
load dir . "plot-sweep-common.gp"
load dir . "plot-terminal.gp"

set title figtitle(tr("the aperiodic root s1"))
set xlabel xlabel
set ylabel "s1 [1/s]"
do for [pass = 1:2] {
  @begin
  plot for [i = 1:ng] data index (i - 1) using (X(0)):(column("s1")) @xt with @style linewidth 2 linecolor i title T(i)
  @measure
}
unset output
