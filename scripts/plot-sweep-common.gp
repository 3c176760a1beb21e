# Defaults and helpers shared by plot-sweep-*.gp (see plot-sweep-s1.gp for the variables; W is set).
if (!exists("fmt")) fmt = "svg"
if (!exists("xcol")) xcol = "speed_mps"
if (!exists("xlabel")) xlabel = xcol
if (!exists("xwhat")) xwhat = "against " . xcol
if (!exists("xcat")) xcat = 0
if (!exists("ng")) ng = 1
if (!exists("titles")) titles = ""
if (!exists("name")) name = ""
if (!exists("note")) note = ""
if (!exists("counts")) counts = ""
# The n-th "|"-separated field of s.
field(s, n) = (p = strstrt(s, "|"), n <= 1 ? (p > 0 ? s[1:p - 1] : s) : (p > 0 ? field(s[p + 1:], n - 1) : ""))
# A curve's legend entry: notitle when it has none (a single curve).
T(i) = field(titles, i)
# x: the column's value, or for text values (engines, atmospheres) the row's place in its block.
X(dummy) = xcat ? column(0) : column(xcol)
xt = xcat ? ":xtic(strcol(xcol))" : ""
set macros
set datafile separator comma
set datafile columnheaders
# A curve with few points (12 or fewer) has them marked: straight segments alone would pass for the
# curve. counts: each curve's points, "|"-separated (plots.sh counts the rows with a trim); without
# it, each block's rows.
if (counts eq "") { do for [i = 1:ng] { stats data index (i - 1) using (1) nooutput; counts = counts . (i > 1 ? "|" : "") . STATS_records } }
M(i) = xcat || (field(counts, i) ne "" && field(counts, i) + 0 <= 12)
few = 0
do for [i = 1:ng] { if (M(i)) { few = 1 } }
style = xcat ? "points pointtype 7 pointsize 1.2" : (few ? "linespoints pointtype (M(i) ? 7 : -1) pointsize 0.8" : "lines")
set grid lc rgb "#dddddd"
set autoscale xfix
set autoscale yfix
set offsets (xcat ? 0.5 : 0), (xcat ? 0.5 : 0), graph 0.06, graph 0.06
# A key outside on the right, in a margin as wide as the key: its longest entry (keychars, in bytes
# as gnuplot counts them) and 8 characters for the sample and the box, a character from the edge
# and 1.5 from the plot's frame. A key that would take more than half the width goes below.
if (!exists("keychars")) { keychars = 0; do for [i = 1:ng] { if (strlen(T(i)) > keychars) { keychars = strlen(T(i)) } } }
keyout = titles ne ""
if (keyout) { set key outside right top box width 1 } else { unset key }
# Each figure is drawn twice (do for [pass = 1:2] { @begin; plot ...; @measure; ... }): first to
# /dev/null, to learn the terminal's character size and the widest label of the y tics gnuplot
# chose (its "% h" format at its step of 1, 2 or 5 x 10^k for the range, as quantize_normal_tics
# finds it); then for real, with a left margin that holds those tics and the y label, and a right
# margin that holds the key.
ytic_chars = 0
measure = "if (pass == 1) { y_range = GPVAL_Y_MAX - GPVAL_Y_MIN; if (y_range > 0) { \
  y_power = 10.0 ** floor(log10(y_range)); y_per = 20 / (y_range / y_power); \
  y_step = y_power * (y_per > 40 ? 0.05 : y_per > 20 ? 0.1 : y_per > 10 ? 0.2 : y_per > 4 ? 0.5 : \
                      y_per > 2 ? 1 : y_per > 0.5 ? 2 : ceil(y_range / y_power)); \
  do for [k = int(ceil(GPVAL_Y_MIN / y_step - 1e-6)):int(floor(GPVAL_Y_MAX / y_step + 1e-6))] { \
    y_chars = strlen(gprintf('% h', k * y_step)); if (y_chars > ytic_chars) { ytic_chars = y_chars } } } }"
begin = "if (pass == 1) { set output '/dev/null' } else { \
  hc = 1.0 * GPVAL_TERM_HCHAR / GPVAL_TERM_XSIZE; vc = 1.0 * GPVAL_TERM_VCHAR / GPVAL_TERM_XSIZE; \
  lm = (ytic_chars + 2.4) * hc + 0.8 * vc; if (lm < 0.09) { lm = 0.09 }; \
  if (keyout) { if ((keychars + 10.5) * hc > 0.5) { set key outside below center horizontal box width 1; rm = 0.97 } \
                else { rm = 1 - (keychars + 10.5) * hc } }; \
  set lmargin at screen lm; set rmargin at screen rm; set output out . '.' . fmt }"
# The figure's title: the case (name), what is plotted against what (xwhat, "against the speed"), and
# the note on a second line.
figtitle(what) = (name eq "" ? "" : name . ": ") . what . " " . xwhat . (note eq "" ? "" : "\n(" . note . ")")
