# The notes' figures of the free response from `phugoid response --nonlinear --format csv`:
#   <out>-speed-gamma.svg  ΔV and γ against time (the notes' "Velocidade e ângulo de trajetória")
#   <out>-height.svg       ΔH against time (the notes' Figure 1)
#   <out>-modes.svg        the aperiodic and oscillatory parts of ΔV and ΔH
# Linear solid, nonlinear dashed (when the CSV has the *_nonlinear columns).
# usage: gnuplot -e "csv='r.csv'; out='build/plots/mirage'; name='Mirage III'" scripts/plot-response.gp
if (!exists("csv") || !exists("out")) { print "usage: gnuplot -e \"csv='r.csv'; out='prefix'; name='title'\" plot-response.gp"; exit status 2 }
if (!exists("name")) name = ""

set datafile separator ","
set datafile columnheaders
set terminal svg size 900,640 dynamic noenhanced font "sans,12" background rgb "white"
set grid lc rgb "#dddddd"
set key top right opaque box lc rgb "#bbbbbb"
set xlabel "t [s]"

# Does the CSV have the nonlinear columns? (its header line, read once)
header = system(sprintf("head -n 1 '%s'", csv))
nonlinear = strstrt(header, "dV_mps_nonlinear") > 0

set output out . "-speed-gamma.svg"
set multiplot layout 2,1 title name . ": free response, speed and flight-path angle"
set ylabel "ΔV [m/s]"
if (nonlinear) {
  plot csv using "t_s":"dV_mps" with lines lw 2 lc rgb "#1f77b4" title "linear", \
       ""  using "t_s":"dV_mps_nonlinear" with lines lw 2 dt 2 lc rgb "#d62728" title "nonlinear"
} else {
  plot csv using "t_s":"dV_mps" with lines lw 2 lc rgb "#1f77b4" title "linear"
}
set ylabel "γ [deg]"
if (nonlinear) {
  plot csv using "t_s":"gamma_deg" with lines lw 2 lc rgb "#1f77b4" title "linear", \
       ""  using "t_s":"gamma_deg_nonlinear" with lines lw 2 dt 2 lc rgb "#d62728" title "nonlinear"
} else {
  plot csv using "t_s":"gamma_deg" with lines lw 2 lc rgb "#1f77b4" title "linear"
}
unset multiplot

set output out . "-height.svg"
set title name . ": free response, height (the notes' Figure 1)"
set ylabel "ΔH [m]"
if (nonlinear) {
  plot csv using "t_s":"dH_m" with lines lw 2 lc rgb "#1f77b4" title "linear", \
       ""  using "t_s":"dH_m_nonlinear" with lines lw 2 dt 2 lc rgb "#d62728" title "nonlinear"
} else {
  plot csv using "t_s":"dH_m" with lines lw 2 lc rgb "#1f77b4" title "linear"
}
unset title

set output out . "-modes.svg"
set multiplot layout 2,1 title name . ": the two modes, aperiodic A exp(s1 t) and oscillatory exp(at) (B cos bt + C sin bt)"
set ylabel "ΔV [m/s]"
plot csv using "t_s":"dV_mps" with lines lw 2 lc rgb "#444444" title "total", \
     ""  using "t_s":"dV_mps_aperiodic" with lines lw 2 lc rgb "#2ca02c" title "aperiodic", \
     ""  using "t_s":"dV_mps_oscillatory" with lines lw 2 lc rgb "#9467bd" title "oscillatory (phugoid)"
set ylabel "ΔH [m]"
plot csv using "t_s":"dH_m" with lines lw 2 lc rgb "#444444" title "total", \
     ""  using "t_s":"dH_m_aperiodic" with lines lw 2 lc rgb "#2ca02c" title "aperiodic", \
     ""  using "t_s":"dH_m_oscillatory" with lines lw 2 lc rgb "#9467bd" title "oscillatory (phugoid)"
unset multiplot
unset output
