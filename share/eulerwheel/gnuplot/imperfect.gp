# The imperfect-wheel study (Makefile.examples `imperfect`, docs/rotating-frame.md §7), four
# panels from the pair tables of share/eulerwheel/scripts/imperfect.awk (speed_kmh omega_rad_s
# f_a f_b lo hi) in dir:
#   (a) imperfect-pair-fixed.tsv: the perfect wheel's two waves in the fixed frame (a crossing);
#   (b) imperfect-pair-W-cross.tsv: f_a - f_b seen from the ground for each wheel W (they all
#       change sign: the lines cross; the lobed ones shifted at second order);
#   (b') imperfect-pair-W-veer.tsv: the two roots in the rotating frame (the perfect wheel's
#       cross, the lobed wheels' veer by a first-order gap);
#   (c) imperfect-pair-track-K.tsv: the two roots on the track, each K (a veering).
# usage: gnuplot -e "dir='results'; wheels='perfect lobes-0.5e-3'; contacts='1e8 2e8'; pair='2:0:circumferential 5:0:radial'; vcross=478.3; out='imperfect.png'" imperfect.gp
if (!exists("dir") || !exists("wheels") || !exists("contacts") || !exists("pair") || !exists("vcross") || !exists("out")) {
    print "imperfect.gp: give dir, wheels, contacts, pair, vcross and out"; exit status 1 }
set terminal pngcairo size 1500,1100 font "Sans,11"
set datafile separator "\t"
set output out
set grid
set key top left opaque
f(k) = sprintf("%s/imperfect-pair-%s.tsv", dir, k)
ca = word(pair, 1); cb = word(pair, 2)
set multiplot layout 2,2
set title sprintf("(a) perfect wheel, fixed frame: %s and %s cross", ca, cb)
set xlabel "vehicle speed [km/h]"; set ylabel "frequency [Hz]"
plot f("fixed") skip 1 using 1:3 with linespoints pt 7 ps 0.4 lw 2 lc rgb "#1a9641" title ca, \
     "" skip 1 using 1:4 with linespoints pt 7 ps 0.4 lw 2 dt 2 lc rgb "#2b5cd6" title cb
set title "(b) seen from the ground, rotating frame: f_a - f_b at the crossing"
set ylabel "f_a - f_b [Hz]"
set xrange [vcross - 12:vcross + 12]
plot 0 with lines lc rgb "black" notitle, \
     for [w in wheels] f(w . "-cross") skip 1 using 1:($3 - $4) with linespoints pt 7 ps 0.5 lw 2 title w
set xrange [*:*]
set title "(b') rotating frame, where the rotating-frame frequencies meet"
set ylabel "frequency [Hz]"
plot for [i = 1:words(wheels)] f(word(wheels, i) . "-veer") skip 1 using 1:5 with lines lw 2 lc i title word(wheels, i), \
     for [i = 1:words(wheels)] f(word(wheels, i) . "-veer") skip 1 using 1:6 with lines lw 2 lc i notitle
set title "(c) perfect wheel on the track (rigid rail): the crossing veers"
stats f("track-" . word(contacts, 1)) skip 1 using 1 nooutput
set xrange [STATS_min:STATS_max]
plot f("fixed") skip 1 using 1:3 with lines lw 1 dt 2 lc rgb "#808080" title "free", \
     "" skip 1 using 1:4 with lines lw 1 dt 2 lc rgb "#808080" notitle, \
     for [i = 1:words(contacts)] f("track-" . word(contacts, i)) skip 1 using 1:5 with lines lw 2 lc i title word(contacts, i) . " N/m", \
     for [i = 1:words(contacts)] f("track-" . word(contacts, i)) skip 1 using 1:6 with lines lw 2 lc i notitle
unset multiplot
