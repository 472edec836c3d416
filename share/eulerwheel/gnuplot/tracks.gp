# Tracked Campbell branches of `mactrack --tsv` (track speed_kmh freq_hz h direction mac nc
# family refined), one colour and dash per track, as the paper's Fig. 6.
# usage: gnuplot -e "in='fig6-tracks.tsv'; out='fig6.png'" tracks.gp
#   optional: title; fmin, fmax (frequency axis; default: the tracks' range, 0-Hz roots left
#   out); letters='5:0:axial:c 2:2:radial:d' (h:nc:family:name words: a track whose labels at
#   its first speed are h:nc:family is named so in the key).
if (!exists("title")) title = "Campbell diagram, tracked by MAC"
if (!exists("letters")) letters = ""
if (!exists("in") || !exists("out")) { print "tracks.gp: give in and out"; exit status 1 }
ext = out[strlen(out)-2:strlen(out)]
if (ext eq "svg") { set terminal svg size 1000,700 dynamic font "Sans,12" } else { set terminal pngcairo size 1100,780 font "Sans,11" }
set datafile separator "\t"
stats in using 1 skip 1 nooutput
nt = int(STATS_max)
# The key word of each track (tracks are numbered 1..nt, rows by track): its labels at its
# first row, h/nc/family/direction, after its letter if it has one.
fam(s) = s eq "axial" ? "ax" : s eq "radial" ? "rad" : s eq "circumferential" ? "circ" : s
dir(s) = s eq "forward" ? "fw" : s eq "backward" ? "bw" : "st"
dash(t) = 1 + (t - 1) % 5
ltr(k, i) = i > words(letters) ? "" : (strstrt(word(letters, i), k . ":") == 1 ? word(letters, i)[strlen(k) + 2:] . ":" : ltr(k, i + 1))
lab = ""
prev = -1
seen = 0
fmin0 = 1e300
fmax0 = -1e300
set yrange [-1:1]
set table $discard
plot in skip 1 using (int($1) != prev ? (seen = seen + 1, prev = int($1), \
        lab = lab . " " . ltr(sprintf("%d:%d:%s", $4, $7, strcol(8)), 1) . sprintf("%d/%d/%s/%s", $4, $7, fam(strcol(8)), dir(strcol(5)))) : 0, \
     ($3 > 1 ? (fmin0 = ($3 < fmin0 ? $3 : fmin0), fmax0 = ($3 > fmax0 ? $3 : fmax0)) : 0)):(0) with points
unset table
if (seen != nt) { print sprintf("tracks.gp: %s: %d tracks numbered up to %d: expected rows by track 1..n", in, seen, nt); exit status 1 }
if (fmax0 < fmin0) { print "tracks.gp: ".in.": no root above 1 Hz"; exit status 1 }
if (!exists("fmin")) fmin = fmin0 - 0.03 * (fmax0 - fmin0)
if (!exists("fmax")) fmax = fmax0 + 0.03 * (fmax0 - fmin0)
set output out
set title title
set xlabel "vehicle speed [km/h]"
set ylabel "frequency [Hz]"
set yrange [fmin:fmax]
set xrange [*:*] noextend
set key outside right top title "track: h/nc/family/dir at the first speed" noenhanced
set grid
plot for [t=1:nt] in skip 1 using 2:(int($1) == t ? $3 : 1/0) with lines lw 2 lc t dt dash(t) title sprintf("%d %s", t, word(lab, t))
