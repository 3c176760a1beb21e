# The response to a step in angle of attack and thrust from `phugoid step --nonlinear --format csv`:
#   <out>.svg  ΔV, ΔH and γ against time, linear solid, nonlinear dashed, and the linear new
#              equilibrium X_ss dotted (pass Vss, Hss in m/s and m; omit them when A is singular).
# usage: gnuplot -e "csv='s.csv'; out='build/plots/step'; name='...'; Vss=10; Hss=1041.6" scripts/plot-step.gp
if (!exists("csv") || !exists("out")) { print "usage: gnuplot -e \"csv='s.csv'; out='prefix'; name='title'\" plot-step.gp"; exit status 2 }
if (!exists("name")) name = ""

set datafile separator ","
set datafile columnheaders
set terminal svg size 900,900 dynamic noenhanced font "sans,12" background rgb "white"
set grid lc rgb "#dddddd"
set key bottom right opaque box lc rgb "#bbbbbb"
header = system(sprintf("head -n 1 '%s'", csv))
nonlinear = strstrt(header, "dV_mps_nonlinear") > 0

set output out . ".svg"
set multiplot layout 3,1 title name
set xlabel ""
set ylabel "ΔV [m/s]"
if (exists("Vss")) { set arrow 1 from graph 0, first Vss to graph 1, first Vss nohead dt 3 lw 1.5 lc rgb "#2ca02c" }
if (nonlinear) {
  plot csv using "t_s":"dV_mps" with lines lw 2 lc rgb "#1f77b4" title "linear", \
       ""  using "t_s":"dV_mps_nonlinear" with lines lw 2 dt 2 lc rgb "#d62728" title "nonlinear"
} else {
  plot csv using "t_s":"dV_mps" with lines lw 2 lc rgb "#1f77b4" title "linear"
}
unset arrow 1
set ylabel "ΔH [m]"
if (exists("Hss")) { set arrow 2 from graph 0, first Hss to graph 1, first Hss nohead dt 3 lw 1.5 lc rgb "#2ca02c" }
if (nonlinear) {
  plot csv using "t_s":"dH_m" with lines lw 2 lc rgb "#1f77b4" title "linear", \
       ""  using "t_s":"dH_m_nonlinear" with lines lw 2 dt 2 lc rgb "#d62728" title "nonlinear"
} else {
  plot csv using "t_s":"dH_m" with lines lw 2 lc rgb "#1f77b4" title "linear"
}
unset arrow 2
set xlabel "t [s]"
set ylabel "γ [deg]"
if (nonlinear) {
  plot csv using "t_s":"gamma_deg" with lines lw 2 lc rgb "#1f77b4" title "linear", \
       ""  using "t_s":"gamma_deg_nonlinear" with lines lw 2 dt 2 lc rgb "#d62728" title "nonlinear"
} else {
  plot csv using "t_s":"gamma_deg" with lines lw 2 lc rgb "#1f77b4" title "linear"
}
unset multiplot
unset output
