# The exact phugoid period against its approximations (notes §10.4): 2π/√(g(2g/V²−ρ_H)) and
# Lanchester's π√2 V/g ≈ 0.45 V, from
#   phugoid sweep configs/mirage-iii.yaml --vary condition.altitude=0,12000
#     --vary condition.speed=60:250:1 --format csv
# usage: gnuplot -e "data='sweep.csv'; output='period.svg'" scripts/plot-sweep-period.gp
set terminal svg size 860,480 dynamic noenhanced font "sans,12" background rgb "white"
set output output
set datafile separator comma
set title "Mirage III, subsonic jet: the phugoid period and its approximations"
set xlabel "speed Vₑ [m/s]"
set ylabel "period [s]"
set grid
set key top left box opaque
at(h, c) = column("condition.altitude") == h ? column(c) : NaN
plot for [h in "0 12000"] data using "speed_mps":(at(real(h), "period_s")) \
       with lines linewidth 2.5 title sprintf("exact 2π/b, H = %s m", h), \
     for [h in "0 12000"] data using "speed_mps":(at(real(h), "period_approx_s")) \
       with lines linewidth 1.5 dashtype 2 title sprintf("2π/√(g(2g/V²−ρ_H)), H = %s m", h), \
     data using "speed_mps":(at(0, "period_lanchester_s")) \
       with lines linewidth 1.5 dashtype 3 linecolor "black" title "Lanchester π√2 V/g (any H)"
