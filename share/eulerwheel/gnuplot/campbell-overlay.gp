# Campbell diagram of Model 2 (lines: the tracks of `mactrack --tsv`) over Model 3 (crosses:
# the roots of `campbell --tsv` of axi matrices), as the paper's Fig. 5.
# usage: gnuplot -e "tracks='fig5-tracks.tsv'; axi='campbell.tsv'; out='fig5.png'" campbell-overlay.gp
#   optional: fmax=5000 (top of the frequency axis), title.
if (!exists("fmax")) fmax = 5000
if (!exists("title")) title = "Campbell diagram: Model 2 (lines) and Model 3 (crosses)"
if (!exists("tracks") || !exists("axi") || !exists("out")) { print "campbell-overlay.gp: give tracks, axi and out"; exit status 1 }
ext = out[strlen(out)-2:strlen(out)]
if (ext eq "svg") { set terminal svg size 1000,760 dynamic font "Sans,12" } else { set terminal pngcairo size 1100,850 font "Sans,11" }
set datafile separator "\t"
# Both tables must hold roots (stats fails on a table without rows).
stats tracks using 3 skip 1 nooutput
stats axi using 5 skip 1 nooutput
set output out
# One line per track: a blank line wherever the track number changes.
blocks(f) = "< awk -F'\t' 'NR > 1 { if ($1 != p) print \"\"; p = $1; print }' '" . f . "'"
set title title
set xlabel "vehicle speed [km/h]"
set ylabel "frequency [Hz]"
set yrange [0:fmax]
set xrange [*:*] noextend
set key below
set grid
plot axi using 1:5 skip 1 with points pt 2 ps 0.6 lc rgb "#2060c0" title "Model 3 (axisymmetric)", \
     blocks(tracks) using 2:3 with lines lw 1.2 lc rgb "#d02020" title "Model 2 (modal, tracked)"
