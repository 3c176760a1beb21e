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
L_title = figtitle(tr("the phugoid a ± ib"))
L_a = tr("damping a [1/s]")
L_T = tr("period T = 2π/b [s]")

do for [pass = 1:2] {
  @begin
  set multiplot layout 2,1 title L_title
  set ylabel L_a
  set xlabel ""
  plot for [i = 1:ng] data index (i - 1) using (X(0)):(column("a")) @xt with @style linewidth 2 linecolor i title T(i)
  @measure
  set xlabel xlabel
  set ylabel L_T
  plot for [i = 1:ng] data index (i - 1) using (X(0)):(column("period_s")) @xt with @style linewidth 2 linecolor i title T(i)
  @measure
  unset multiplot
}
unset output
