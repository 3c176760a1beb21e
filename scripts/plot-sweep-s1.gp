# The aperiodic root s1 against the speed for several altitudes (notes §10.4), from the CSV of
#   phugoid sweep configs/mirage-iii.yaml --vary condition.altitude=0,3000,6000,9000,12000
#     --vary condition.speed=60:250:1 --format csv
# The low-speed end of each curve is where the trim reaches alpha_max (rows with status no_trim
# have empty fields, which gnuplot skips).
# usage: gnuplot -e "data='sweep.csv'; output='s1.svg'" scripts/plot-sweep-s1.gp
set terminal svg size 860,480 dynamic noenhanced font "sans,12" background rgb "white"
set output output
set datafile separator comma
set title "Mirage III, subsonic jet: the aperiodic root s1 against the speed"
set xlabel "speed Vₑ [m/s]"
set ylabel "s1 [1/s]"
set grid
set key outside right top box
plot for [h in "0 3000 6000 9000 12000"] data \
     using "speed_mps":(column("condition.altitude") == real(h) ? column("s1") : NaN) \
     with lines linewidth 2 title sprintf("H = %s m", h)
