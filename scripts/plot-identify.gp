# The joint fit of phugoid identify: for each channel, the measured samples, the fitted model and its
# baseline above, the residual below. From a `phugoid identify CASE --table fit --format csv` file;
# `phugoid identify CASE --plot fit.svg` runs this same script (compiled into the binary). By hand:
#   gnuplot -e "data='fit.csv'; out='fit.svg'; channels='speed altitude pitch'" scripts/plot-identify.gp
# Options: title='...'; lang='pt' (Portuguese labels); the terminal follows out's extension
# (.svg, .png, .pdf).
if (!exists("data") || !exists("out")) { print "usage: gnuplot -e \"data='fit.csv'; out='fit.svg'\" plot-identify.gp"; exit status 2 }
if (!exists("channels")) channels = "speed altitude pitch"
if (!exists("title")) title = ""
if (!exists("lang")) lang = "en"
ext = out[strlen(out) - 3:strlen(out)]
n = words(channels)
W = 420 * n + 120; H = 640
if (ext eq ".png") { set terminal pngcairo size W, H font "DejaVu Sans,10" } else { if (ext eq ".pdf") { set terminal pdfcairo size (W / 96.0), (H / 96.0) font "DejaVu Sans,8" } else { set terminal svg size W, H dynamic font "DejaVu Sans,11" } }
pt = (lang eq "pt")
label(c) = c eq "speed" ? (pt ? "velocidade [m/s]" : "speed [m/s]") : c eq "altitude" ? (pt ? "altitude [m]" : "altitude [m]") : (pt ? "arfagem [graus]" : "pitch [deg]")
column_of(c) = c eq "speed" ? "speed_mps" : c eq "altitude" ? "altitude_m" : "pitch_deg"
set datafile separator ","
set datafile columnheaders
set grid lc rgb "#dddddd"
set key top right opaque box lc rgb "#bbbbbb" font ",9"
set autoscale xfix
set output out
set multiplot layout 2, n title title
do for [i = 1:n] {
  c = word(channels, i)
  q = column_of(c)
  set xlabel ""
  set ylabel label(c)
  plot data using "t_s":q."_measured" with points pt 7 ps 0.15 lc rgb "#7f7f7f" title (pt ? "medido" : "measured"), \
       data using "t_s":q."_fitted" with lines lw 2 lc rgb "#1f77b4" title (pt ? "ajuste" : "fit"), \
       data using "t_s":q."_baseline" with lines lw 1 dt 2 lc rgb "#2ca02c" title (pt ? "linha de base" : "baseline")
}
unset key
do for [i = 1:n] {
  c = word(channels, i)
  q = column_of(c)
  set xlabel (pt ? "t [s]" : "t [s]")
  set ylabel (pt ? "resíduo" : "residual")
  plot data using "t_s":q."_residual" with lines lw 1 lc rgb "#d62728" notitle, 0 with lines lc rgb "#000000" notitle
}
unset multiplot
unset output
