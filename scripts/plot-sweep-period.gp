# The exact phugoid period 2π/b against its approximations (notes §10.4), 2π/√(g(2g/V²−ρ_H)) and
# Lanchester's π√2 V/g ≈ 0.45 V, against a varied key, one colour per value of the other varied keys,
# from a `phugoid sweep --format csv` file; columns are taken by header name. The variables are those
# of plot-sweep-s1.gp, and lanchester_each = 1 draws Lanchester's period for every curve (when the
# speed or g differs between them; otherwise once, from the first). By hand:
#   gnuplot -e "data='sweep.csv'; out='period'" scripts/plot-sweep-period.gp
if (!exists("data") || !exists("out")) { print "usage: gnuplot -e \"data='sweep.csv'; out='prefix'\" plot-sweep-period.gp"; exit status 2 }
if (!exists("lanchester_each")) lanchester_each = 0
dir = ""
do for [i = strlen(ARG0):1:-1] { if (dir eq "" && ARG0[i:i] eq "/") { dir = ARG0[1:i] } }
W = 900; H = 520
load dir . "plot-sweep-common.gp"
set key inside top left box opaque width 1
keyout = 0
rm = 0.97
load dir . "plot-terminal.gp"

set title figtitle(tr("the phugoid period and its approximations"))
set xlabel xlabel
set ylabel tr("period [s]")
# Legend: the curve's own entry, or the kind of curve alone when there is a single one.
K(i, what) = T(i) eq "" ? what : what . ", " . T(i)
L_exact = tr("exact 2π/b")
L_same = tr(" (the same for every curve)")
nl = lanchester_each ? ng : 1
# The approximations of a curve with few points marked too (open circles).
approx = (few && !xcat) ? "linespoints pointtype (M(i) ? 6 : -1) pointsize 0.7" : "lines"
do for [pass = 1:2] {
  @begin
  plot for [i = 1:ng] data index (i - 1) using (X(0)):(column("period_s")) @xt \
         with @style linewidth 2.5 linecolor i title K(i, L_exact), \
       for [i = 1:ng] data index (i - 1) using (X(0)):(column("period_approx_s")) @xt \
         with @approx linewidth 1.5 dashtype 2 linecolor i title K(i, "2π/√(g(2g/V²−ρ_H))"), \
       for [i = 1:nl] data index (i - 1) using (X(0)):(column("period_lanchester_s")) @xt \
         with lines linewidth 1.5 dashtype 3 linecolor rgb "black" \
         title (lanchester_each ? K(i, "Lanchester π√2 V/g") : "Lanchester π√2 V/g" . (ng > 1 ? L_same : ""))
  @measure
}
unset output
