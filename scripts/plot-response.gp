# The free response from `phugoid response [--nonlinear] --format csv`, columns taken by header name:
#   <out>-speed-gamma.<fmt>  ΔV and γ against time (the notes' "Velocidade e ângulo de trajetória")
#   <out>-height.<fmt>       ΔH against time
#   <out>-modes.<fmt>        the aperiodic and oscillatory parts of ΔV and ΔH
# Linear solid, nonlinear dashed (when the CSV has the *_nonlinear columns).
# usage: gnuplot -e "csv='r.csv'; out='build/plots/mirage'; name='Mirage III, ΔV = 2 m/s'; fmt='svg'" plot-response.gp
#   name: the case and its initial condition (plots.sh takes it from the tool's own heading);
#   note: optional text after the height figure's title, e.g. " (the notes' Figure 1)"; fmt: svg, png or pdf.
if (!exists("csv") || !exists("out")) { print "usage: gnuplot -e \"csv='r.csv'; out='prefix'; name='title'\" plot-response.gp"; exit status 2 }
if (!exists("name")) name = ""
if (!exists("note")) note = ""
dir = ""
do for [i = strlen(ARG0):1:-1] { if (dir eq "" && ARG0[i:i] eq "/") { dir = ARG0[1:i] } }
W = 900; H = 640
load dir . "plot-terminal.gp"

set datafile separator ","
set datafile columnheaders
set grid lc rgb "#dddddd"
set key top right opaque box lc rgb "#bbbbbb"
set autoscale xfix
set autoscale yfix
set offsets 0, 0, graph 0.06, graph 0.06

header = system(sprintf("head -n 1 '%s'", csv))
has(c) = strstrt("," . header . ",", "," . c . ",") > 0
nonlinear = has("dV_mps_nonlinear")

# One panel: the linear column c and, when present, its nonlinear twin.
L_linear = tr("linear")
L_nonlinear = tr("nonlinear")
lin = "with lines lw 2 lc rgb '#1f77b4' title L_linear"
non = "with lines lw 2 dt 2 lc rgb '#d62728' title L_nonlinear"
set macros

set output out . "-speed-gamma." . fmt
set multiplot layout 2,1 title name . "\n" . tr("free response: speed and flight-path angle")
set xlabel ""
set ylabel "ΔV [m/s]"
if (nonlinear) { plot csv using "t_s":"dV_mps" @lin, "" using "t_s":"dV_mps_nonlinear" @non } else { plot csv using "t_s":"dV_mps" @lin }
set xlabel "t [s]"
set ylabel "γ [deg]"
if (nonlinear) { plot csv using "t_s":"gamma_deg" @lin, "" using "t_s":"gamma_deg_nonlinear" @non } else { plot csv using "t_s":"gamma_deg" @lin }
unset multiplot

set output out . "-height." . fmt
set title name . "\n" . tr("free response: height") . note
set ylabel "ΔH [m]"
if (nonlinear) { plot csv using "t_s":"dH_m" @lin, "" using "t_s":"dH_m_nonlinear" @non } else { plot csv using "t_s":"dH_m" @lin }
unset title

set output out . "-modes." . fmt
set multiplot layout 2,1 title name . "\n" . tr("the two modes: aperiodic A exp(s1 t) and oscillatory exp(at) (B cos bt + C sin bt)")
set xlabel ""
set ylabel "ΔV [m/s]"
plot csv using "t_s":"dV_mps" with lines lw 2 lc rgb "#444444" title tr("total"), \
     ""  using "t_s":"dV_mps_aperiodic" with lines lw 2 lc rgb "#2ca02c" title tr("aperiodic"), \
     ""  using "t_s":"dV_mps_oscillatory" with lines lw 2 lc rgb "#9467bd" title tr("oscillatory (phugoid)")
set xlabel "t [s]"
set ylabel "ΔH [m]"
plot csv using "t_s":"dH_m" with lines lw 2 lc rgb "#444444" title tr("total"), \
     ""  using "t_s":"dH_m_aperiodic" with lines lw 2 lc rgb "#2ca02c" title tr("aperiodic"), \
     ""  using "t_s":"dH_m_oscillatory" with lines lw 2 lc rgb "#9467bd" title tr("oscillatory (phugoid)")
unset multiplot
unset output
