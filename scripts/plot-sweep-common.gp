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
# The n-th "|"-separated field of s.
field(s, n) = (p = strstrt(s, "|"), n <= 1 ? (p > 0 ? s[1:p - 1] : s) : (p > 0 ? field(s[p + 1:], n - 1) : ""))
# A curve's legend entry: notitle when it has none (a single curve).
T(i) = field(titles, i)
# x: the column's value, or for text values (engines, atmospheres) the row's place in its block.
X(dummy) = xcat ? column(0) : column(xcol)
xt = xcat ? ":xtic(strcol(xcol))" : ""
style = xcat ? "points pointtype 7 pointsize 1.2" : "lines"
set macros
set datafile separator comma
set datafile columnheaders
set grid lc rgb "#dddddd"
set autoscale xfix
set autoscale yfix
set offsets (xcat ? 0.5 : 0), (xcat ? 0.5 : 0), graph 0.06, graph 0.06
# A key outside on the right, as wide as its longest entry (keychars characters, about 7 px each).
if (!exists("keychars")) keychars = 16
if (titles ne "") { set key outside right top box width 1; rm = 1 - (keychars * 7.2 + 70) / W } else { unset key }
# The figure's title: the case (name), what is plotted against what (xwhat, "against the speed"), and
# the note on a second line.
figtitle(what) = (name eq "" ? "" : name . ": ") . what . " " . xwhat . (note eq "" ? "" : "\n(" . note . ")")
