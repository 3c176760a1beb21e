# The response to a step in angle of attack and thrust from `phugoid step [--nonlinear] --format csv`,
# columns taken by header name:
#   <out>.<fmt>  ΔV, ΔH and γ against time, linear solid, nonlinear dashed, and the linear new
#                equilibrium X_ss dotted (pass Vss, Hss, Gss in m/s, m and deg; omit one that does not
#                exist, as when A is singular).
# usage: gnuplot -e "csv='s.csv'; out='build/plots/step'; name='Mirage III: ΔF/F_e = +0.1'; Vss=10; Hss=1041.6; Gss=0; fmt='svg'" plot-step.gp
if (!exists("csv") || !exists("out")) { print "usage: gnuplot -e \"csv='s.csv'; out='prefix'; name='title'\" plot-step.gp"; exit status 2 }
if (!exists("name")) name = ""
dir = ""
do for [i = strlen(ARG0):1:-1] { if (dir eq "" && ARG0[i:i] eq "/") { dir = ARG0[1:i] } }
W = 900; H = 900
load dir . "plot-terminal.gp"

set datafile separator ","
set datafile columnheaders
set grid lc rgb "#dddddd"
set key right opaque box lc rgb "#bbbbbb"
# The key goes away from where the linear curve of column c settles (X_ss = v): to the bottom when v
# lies in the upper half of the curve's range, else to the top. (It also writes a steady -0 as 0.)
key = "v = (v == 0 ? 0 : v); stats csv using c nooutput; \
  if (v == v && STATS_max > STATS_min && (v - STATS_min) > 0.5 * (STATS_max - STATS_min)) { set key bottom } else { set key top }"
set autoscale xfix
set autoscale yfix
set offsets 0, 0, graph 0.06, graph 0.06
header = system(sprintf("head -n 1 '%s'", csv))
nonlinear = strstrt("," . header . ",", ",dV_mps_nonlinear,") > 0

L_linear = tr("linear")
L_nonlinear = tr("nonlinear")
lin = "with lines lw 2 lc rgb '#1f77b4' title L_linear"
non = "with lines lw 2 dt 2 lc rgb '#d62728' title L_nonlinear"
L_Vss = tr("linear X_ss: %.4g m/s")
L_Hss = tr("linear X_ss: %.5g m")
L_Gss = tr("linear X_ss: %.4g deg")
ss = "with lines lw 1.5 dt 3 lc rgb '#2ca02c'"
set macros

set output out . "." . fmt
set multiplot layout 3,1 title name
set xlabel ""
set ylabel "ΔV [m/s]"
v = exists("Vss") ? Vss : NaN
c = "dV_mps"
@key
if (nonlinear) {
  if (v == v) { plot csv using "t_s":"dV_mps" @lin, "" using "t_s":"dV_mps_nonlinear" @non, v @ss title sprintf(L_Vss, v) } \
  else { plot csv using "t_s":"dV_mps" @lin, "" using "t_s":"dV_mps_nonlinear" @non }
} else {
  if (v == v) { plot csv using "t_s":"dV_mps" @lin, v @ss title sprintf(L_Vss, v) } else { plot csv using "t_s":"dV_mps" @lin }
}
set ylabel "ΔH [m]"
v = exists("Hss") ? Hss : NaN
c = "dH_m"
@key
if (nonlinear) {
  if (v == v) { plot csv using "t_s":"dH_m" @lin, "" using "t_s":"dH_m_nonlinear" @non, v @ss title sprintf(L_Hss, v) } \
  else { plot csv using "t_s":"dH_m" @lin, "" using "t_s":"dH_m_nonlinear" @non }
} else {
  if (v == v) { plot csv using "t_s":"dH_m" @lin, v @ss title sprintf(L_Hss, v) } else { plot csv using "t_s":"dH_m" @lin }
}
set xlabel "t [s]"
set ylabel "γ [deg]"
v = exists("Gss") ? Gss : NaN
c = "gamma_deg"
@key
if (nonlinear) {
  if (v == v) { plot csv using "t_s":"gamma_deg" @lin, "" using "t_s":"gamma_deg_nonlinear" @non, v @ss title sprintf(L_Gss, v) } \
  else { plot csv using "t_s":"gamma_deg" @lin, "" using "t_s":"gamma_deg_nonlinear" @non }
} else {
  if (v == v) { plot csv using "t_s":"gamma_deg" @lin, v @ss title sprintf(L_Gss, v) } else { plot csv using "t_s":"gamma_deg" @lin }
}
unset multiplot
unset output
