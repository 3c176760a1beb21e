# The phugoid's damping a and period T = 2π/b against a varied key, one curve per value of the other
# varied keys, e.g. per engine type (notes §10.4), from a `phugoid sweep --format csv` file; columns
# are taken by header name. The variables are those of plot-sweep-s1.gp; by hand:
#   gnuplot -e "data='sweep.csv'; out='engines'" scripts/plot-sweep-engines.gp
if (!exists("data") || !exists("out")) { print "usage: gnuplot -e \"data='sweep.csv'; out='prefix'\" plot-sweep-engines.gp"; exit status 2 }
dir = ""
do for [i = strlen(ARG0):1:-1] { if (dir eq "" && ARG0[i:i] eq "/") { dir = ARG0[1:i] } }
W = 900; H = 760
load dir . "plot-sweep-common.gp"
load dir . "plot-terminal.gp"
set output out . "." . fmt

set multiplot layout 2,1 title figtitle(tr("the phugoid a ± ib"))
set ylabel tr("damping a [1/s]")
set xlabel ""
plot for [i = 1:ng] data index (i - 1) using (X(0)):(column("a")) @xt with @style linewidth 2 linecolor i title T(i)
set xlabel xlabel
set ylabel tr("period T = 2π/b [s]")
plot for [i = 1:ng] data index (i - 1) using (X(0)):(column("period_s")) @xt with @style linewidth 2 linecolor i title T(i)
unset multiplot
unset output
