# Coupling maps of Model 2 (the paper's Fig. 4) from `couplingmap --tsv`
# (columns: i j freq_i h_i nc_i family_i freq_j h_j nc_j family_j g ks, i slowest):
# (a) |G_ij| / max|G|, (b) |Ks_ij| / max|Ks|, log10 greyscale, row i downwards, column j across.
# usage: gnuplot -e "in='coupling.tsv'; out='coupling.png'" coupling.gp
#   optional: letters='b b c c d d e f f' (one word per basis mode, in basis order) puts those
#   names in front of the h/nc/family labels; floor=1e-16 the smallest value shown.
if (!exists("floor")) floor = 1e-16
if (!exists("letters")) letters = ""
if (!exists("title")) title = "Model 2 coupling maps (log10 of |entry| / largest)"
ext = out[strlen(out)-2:strlen(out)]
if (ext eq "svg") { set terminal svg size 1200,600 dynamic font "Sans,11" } else { set terminal pngcairo size 1300,640 font "Sans,10" }
set output out
set datafile separator "\t"

# Tic labels from the first row block (i = 1): one per column j.
fam(s) = s eq "axial" ? "ax" : s eq "radial" ? "rad" : s eq "circumferential" ? "circ" : s
name(j, h, nc, f) = (words(letters) >= j ? word(letters, j) . " " : "") . sprintf("%d/%d %s", h, nc, fam(f))
tics = ""
m = 0
set yrange [-1:1]
set table $discard
plot in skip 1 using ($1 == 1 ? (tics = tics . sprintf("\"%s\" %d,", name(int($2), int($8), int($9), strcol(10)), $2), m = $2) : 0):(0) with points
unset table
if (m < 1) { print "coupling.gp: no rows in ".in; exit status 1 }
tics = tics[1:strlen(tics)-1]
eval("set xtics (" . tics . ") rotate by 60 right")
eval("set ytics (" . tics . ")")
set xrange [0.5:m + 0.5]
set yrange [m + 0.5:0.5]
set size ratio -1
set palette gray negative
set cbrange [log10(floor):0]
set cblabel "log10 (|entry| / largest)"
lg(v) = v > floor ? log10(v) : log10(floor)
set xlabel "mode j (h / nc / family)"
set ylabel "mode i"

set multiplot layout 1,2 title title
set title "(a) gyroscopic G"
plot in skip 1 using 2:1:(lg($11)) with image notitle
set title "(b) total stiffening Ks"
plot in skip 1 using 2:1:(lg($12)) with image notitle
unset multiplot
