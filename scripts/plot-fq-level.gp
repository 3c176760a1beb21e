# The short-period level of MIL-F-8785C (the worse of its damping and frequency levels, the column
# sp_level) as a map against the trim speed (x) and altitude (y), from a `phugoid sweep --format csv`
# over condition.speed and condition.altitude of a case with a short period; columns are taken by
# header name. Each point is a cell coloured by its level (1 green, 2 amber, 3 red, below Level 3
# dark red); a row with an empty level (no short period, no trim) is left blank. By hand (the awk
# line puts a blank line where the altitude, the first column, changes: a grid for the CAP line):
#   phugoid sweep configs/boeing-747-approach.yaml --set flying_qualities.category=C \
#     --set flying_qualities.class=III --vary condition.altitude=0:8000:250 \
#     --vary condition.speed=70:140:2.5 --format csv --output fq.csv
#   awk -F, 'NR > 2 && $1 != h { print "" } { print; h = $1 }' fq.csv > fq-grid.csv
#   gnuplot -e "data='fq-grid.csv'; out='fq-level'; cap1=0.16" scripts/plot-fq-level.gp
# Variables: data, out (path without extension), fmt (svg, png, pdf), lang, localedir (as in
# plot-terminal.gp), name (the case, for the title), xcol and ycol (default speed_mps and
# altitude_m), dx and dy (a cell's width and height; default: the smallest step between rows),
# cap1 (optional: the Level-1 minimum CAP [1/(s² g)] of the case's category, 0.16 in Category C,
# drawn as the contour line of cap_per_g_s2 at that value). The line needs the rows as a grid: one
# block per altitude, a blank line between blocks (plots.sh writes the sweep so); a file without
# blank lines is drawn without it.
if (!exists("data") || !exists("out")) { print "usage: gnuplot -e \"data='sweep.csv'; out='prefix'\" plot-fq-level.gp"; exit status 2 }
if (!exists("name")) name = ""
if (!exists("fmt")) fmt = "svg"
if (!exists("xcol")) xcol = "speed_mps"
if (!exists("ycol")) ycol = "altitude_m"
dir = ""
do for [i = strlen(ARG0):1:-1] { if (dir eq "" && ARG0[i:i] eq "/") { dir = ARG0[1:i] } }
W = 900; H = 640
lm = 0.09
load dir . "plot-terminal.gp"

set datafile separator ","
set datafile columnheaders
# A level's number from its text: 1, 2, 3, 4 for "below level 3", NaN when empty (not drawn).
level(s) = s eq "1" ? 1 : s eq "2" ? 2 : s eq "3" ? 3 : s eq "below level 3" ? 4 : NaN
colour(n) = n == 1 ? 0x1a9850 : n == 2 ? 0xf0a202 : n == 3 ? 0xd73027 : 0x67001f
# The cells' size: the smallest step between consecutive rows in x and in y.
fq_px = NaN; fq_py = NaN
fq_step(d, s) = (d > 0 && (s != s || d < s)) ? d : s
if (!exists("dx")) { dx = NaN; stats data using (dx = fq_step(abs(column(xcol) - fq_px), dx), fq_px = column(xcol), 0) nooutput }
if (!exists("dy")) { dy = NaN; stats data using (dy = fq_step(abs(column(ycol) - fq_py), dy), fq_py = column(ycol), 0) nooutput }
if (dx != dx) dx = 1
if (dy != dy) dy = 1
# Whether any point is below Level 3 (its legend entry is shown only then), and whether the rows form
# a grid (blank lines between altitudes) that contours can be drawn on.
stats data using (level(strcol("sp_level")) == 4 ? 1 : 0) nooutput
below3 = STATS_sum > 0
gridded = STATS_blank > 0
# The Level-1 CAP as a contour line, into the datablock $cap (after a line that stands for a header).
set contour base
unset surface
set view map
set print $cap; print "header"; unset print
set table $cap append
if (exists("cap1") && gridded) { set cntrparam levels discrete cap1; splot data using (column(xcol)):(column(ycol)):(column("cap_per_g_s2")) }
unset table
unset contour
# (gnuplot writes the contours' points separated by spaces: W1(i) is the i-th word of a line read whole
# under the comma separator.)
W1(i) = word(strcol(1), i) + 0
ncap = |$cap| > 1 && exists("cap1")

set title (name eq "" ? "" : name . "\n") . tr("short-period level (MIL-F-8785C): the worse of damping and frequency") . \
          (ncap ? "\n" . tr("dashed: the minimum CAP of Level 1") : "")
set xlabel tr("speed Vₑ [m/s]")
set ylabel tr("altitude H [m]")
set xrange [*:*] noextend
set yrange [*:*] noextend
set offsets dx / 2, dx / 2, dy / 2, dy / 2
set tics out
set style fill solid 1.0 noborder
# One plot of every cell (its colour by level; a cell overlaps its neighbours by 6 % of its size, against seams),
# then the legend: the three levels, below Level 3 when a point is, and the CAP line when drawn.
lev1 = tr("Level 1"); lev2 = tr("Level 2"); lev3 = tr("Level 3"); lev4 = tr("below Level 3")
if (ncap) { capline = sprintf("CAP = %s 1/(s² g)", gprintf("%g", cap1)) }
# The key in a right margin as wide as it is: its longest entry (in bytes, as gnuplot counts them)
# and 9 characters for the sample, the box and the space to the frame's tics; the terminal's
# character width from a plot to /dev/null.
keychars = strlen(lev1)
do for [e in "lev2 lev3"] { if (strlen(value(e)) > keychars) { keychars = strlen(value(e)) } }
if (below3 && strlen(lev4) > keychars) { keychars = strlen(lev4) }
if (ncap && strlen(capline) > keychars) { keychars = strlen(capline) }
set output "/dev/null"
plot [0:1] [0:1] x notitle
rm = 1 - (keychars + 9) * GPVAL_TERM_HCHAR / (1.0 * GPVAL_TERM_XSIZE) - 0.015
set rmargin at screen rm
set key at screen 0.985, graph 1 right top vertical box reverse Left width 1
set macros
cmd = "data using (column(xcol)):(level(strcol('sp_level')) > 0 ? column(ycol) : NaN):(0.53 * dx):(0.53 * dy):" . \
      "(colour(level(strcol('sp_level')))) with boxxyerror lc rgb variable notitle"
entry(n) = sprintf(", keyentry with boxes lc rgb %d title lev%d", colour(n), n)
cmd = cmd . entry(1) . entry(2) . entry(3) . (below3 ? entry(4) : "")
if (ncap) { cmd = cmd . ", $cap using (W1(1)):(W1(2)) with lines dt 2 lw 2 lc rgb 'black' title capline" }
set output out . "." . fmt
plot @cmd
unset output
