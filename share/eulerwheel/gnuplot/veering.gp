# Crossing against veering, side by side (the paper's Fig. 7): two zoomed `mactrack --tsv`
# tables (track speed_kmh freq_hz h direction mac nc family refined), each with the two tracks
# of its event drawn as the paper does (a: solid green, b: dashed blue), the other tracks grey.
# usage: gnuplot -e "in='perfect.tsv'; a=12; b=30; s=636.2; in2='lobed.tsv'; a2=12; b2=31; s2=636.1; out='fig7.png'" veering.gp
#   s, s2: the event speeds [km/h]: the abscissa is the speed less it. optional: title, title2.
if (!exists("in") || !exists("in2") || !exists("out") || !exists("a") || !exists("b") || !exists("a2") || !exists("b2") || !exists("s") || !exists("s2")) {
    print "veering.gp: give in, a, b, s, in2, a2, b2, s2 and out"; exit status 1 }
if (!exists("title")) title = "perfect wheel"
if (!exists("title2")) title2 = "imperfect wheel"
ext = out[strlen(out)-2:strlen(out)]
if (ext eq "svg") { set terminal svg size 1400,650 dynamic font "Sans,12" } else { set terminal pngcairo size 1500,700 font "Sans,11" }
set datafile separator "\t"
# The frequency window of a panel: the range of its two tracks, with a margin.
stats in skip 1 using (int($1) == a || int($1) == b ? $3 : 1/0) nooutput
lo1 = STATS_min; hi1 = STATS_max
stats in2 skip 1 using (int($1) == a2 || int($1) == b2 ? $3 : 1/0) nooutput
lo2 = STATS_min; hi2 = STATS_max
m1 = 0.08 * (hi1 - lo1 + 1e-9); m2 = 0.08 * (hi2 - lo2 + 1e-9)
set output out
blocks(f) = "< awk -F'\t' 'NR > 1 { if ($1 != p) print \"\"; p = $1; print }' '" . f . "'"
set ylabel "frequency [Hz]"
set format y "%.2f"
set grid
set key top left opaque
set xrange [*:*] noextend
set multiplot layout 1,2
set title title
set xlabel sprintf("vehicle speed - %.6f [km/h]", s)
set yrange [lo1 - m1:hi1 + m1]
plot blocks(in) using ($2 - s):3 with lines lw 1 lc rgb "#b0b0b0" notitle, \
     in skip 1 using ($2 - s):(int($1) == a ? $3 : 1/0) with lines lw 2.5 lc rgb "#1a9641" title sprintf("track %d", a), \
     in skip 1 using ($2 - s):(int($1) == b ? $3 : 1/0) with lines lw 2.5 dt 2 lc rgb "#2b5cd6" title sprintf("track %d", b)
set title title2
set xlabel sprintf("vehicle speed - %.6f [km/h]", s2)
set yrange [lo2 - m2:hi2 + m2]
plot blocks(in2) using ($2 - s2):3 with lines lw 1 lc rgb "#b0b0b0" notitle, \
     in2 skip 1 using ($2 - s2):(int($1) == a2 ? $3 : 1/0) with lines lw 2.5 lc rgb "#1a9641" title sprintf("track %d (a)", a2), \
     in2 skip 1 using ($2 - s2):(int($1) == b2 ? $3 : 1/0) with lines lw 2.5 dt 2 lc rgb "#2b5cd6" title sprintf("track %d (b)", b2)
unset multiplot
