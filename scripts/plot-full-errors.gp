# The CG model's phugoid period and damping-ratio errors against the full longitudinal model
# (docs/model.md, the full-model section), against the trim speed, from a `phugoid sweep --format csv`
# of a case with pitch data; columns taken by header name (speed_mps, period_error_cg,
# damping_ratio_error_cg). By hand:
#   gnuplot -e "data='sweep.csv'; out='full-errors'; name='Boeing 747, sea level'" scripts/plot-full-errors.gp
if (!exists("data") || !exists("out")) { print "usage: gnuplot -e \"data='sweep.csv'; out='prefix'\" plot-full-errors.gp"; exit status 2 }
if (!exists("name")) name = ""
if (!exists("fmt")) fmt = "svg"
dir = ""
do for [i = strlen(ARG0):1:-1] { if (dir eq "" && ARG0[i:i] eq "/") { dir = ARG0[1:i] } }
W = 900; H = 640
load dir . "plot-terminal.gp"

set datafile separator ","
set datafile columnheaders
set grid lc rgb "#dddddd"
set key top right opaque box lc rgb "#bbbbbb"
set autoscale xfix
set output out . "." . fmt
set multiplot layout 2,1 title name . "\n" . tr("the CG model's phugoid against the full model (relative error)")
set xlabel ""
set ylabel tr("period error [%]")
plot data using "speed_mps":(100 * column("period_error_cg")) with lines lw 2 lc rgb '#1f77b4' title '(T_CG − T)/T'
set xlabel "V_e [m/s]"
set ylabel tr("ζ error [%]")
plot data using "speed_mps":(100 * column("damping_ratio_error_cg")) with lines lw 2 lc rgb '#d62728' title '(ζ_CG − ζ)/ζ'
unset multiplot
unset output
