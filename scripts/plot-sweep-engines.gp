# The phugoid's damping a and period T against the speed for each engine type (notes §10.4), from
#   phugoid sweep configs/mirage-iii.yaml --set condition.altitude=6000
#     --vary aircraft.engine=rocket,ramjet,supersonic_jet,subsonic_jet,turbofan,turboprop
#     --vary condition.speed=80:250:1 --format csv
# usage: gnuplot -e "data='sweep.csv'; output='engines.svg'" scripts/plot-sweep-engines.gp
set terminal svg size 860,720 dynamic noenhanced font "sans,12" background rgb "white"
set output output
set datafile separator comma
engines = "rocket ramjet supersonic_jet subsonic_jet turbofan turboprop"
set multiplot layout 2,1 title "Mirage III at 6000 m: the phugoid a ± ib for each thrust law F ∝ V^n_V ρ^n_ρ"
set grid
set key outside right top box
set ylabel "damping a [1/s]"
set format x ""
plot for [e in engines] data using "speed_mps":(strcol("aircraft.engine") eq e ? column("a") : NaN) \
     with lines linewidth 2 title e
set format x "%g"
set xlabel "speed Vₑ [m/s]"
set ylabel "period T = 2π/b [s]"
set key outside right top box
plot for [e in engines] data using "speed_mps":(strcol("aircraft.engine") eq e ? column("period_s") : NaN) \
     with lines linewidth 2 title e
unset multiplot
