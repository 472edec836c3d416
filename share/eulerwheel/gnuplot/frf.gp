# Point receptances of `frf --tsv` (freq_hz, then per term <term>_mag <term>_phase_deg
# <term>_re <term>_im; terms rr rt rz tr tt tz zr zt zz) at rest and at speed, one figure:
# radial-radial above, axial-axial below, |H| on a log scale. At speed each resonance of h
# nodal diameters splits into a backward and a forward wave, h Omega / 2 pi below and above.
# usage: gnuplot -e "in0='frf-0kmh.tsv'; in1='frf-300kmh.tsv'; out='frf.png'" frf.gp
#   optional: key0, key1 (the two curves' names, default "0 km/h" and "300 km/h"), title,
#   fmin, fmax (frequency axis [Hz]; default the tables' band), logf=1 (log frequency axis:
#   the whole band, though it hides the splitting, a few px at 3 kHz).
if (!exists("in0") || !exists("in1") || !exists("out")) { print "frf.gp: give in0, in1 and out"; exit status 1 }
if (!exists("key0")) key0 = "0 km/h"
if (!exists("key1")) key1 = "300 km/h"
if (!exists("title")) title = "point receptance at the contact point"
if (!exists("logf")) logf = 0
ext = out[strlen(out)-2:strlen(out)]
if (ext eq "svg") { set terminal svg size 1000,900 dynamic font "Sans,12" } else { set terminal pngcairo size 1100,950 font "Sans,11" }
set datafile separator "\t"
set datafile columnheaders
# Each table must have the columns by name, with data (stats only warns otherwise).
need(f, c) = sprintf("frf.gp: %s: no data in column %s (not an frf --tsv table?)", f, c)
do for [i = 1:2] {
    f = i == 1 ? in0 : in1
    do for [c in "rr_mag zz_mag"] {
        STATS_records = 0
        stats f using "freq_hz":c nooutput
        if (!exists("STATS_records") || STATS_records < 1) { print need(f, c); exit status 1 }
    }
}
stats in0 using "freq_hz" nooutput
lo0 = STATS_min
hi0 = STATS_max
stats in1 using "freq_hz" nooutput
lo1 = STATS_min
hi1 = STATS_max
if (!exists("fmin")) fmin = lo0 < lo1 ? lo0 : lo1
if (!exists("fmax")) fmax = hi0 > hi1 ? hi0 : hi1
if (!(fmax > fmin)) { print sprintf("frf.gp: empty frequency range %g .. %g Hz", fmin, fmax); exit status 1 }
set output out
set multiplot layout 2,1 title title
set xrange [fmin:fmax]
if (logf) { set logscale x }
set logscale y
set format y "10^{%L}"
set grid xtics ytics mytics
set key top right
set ylabel "|H_{rr}| [m/N]"
set title "radial force, radial response"
plot in0 using "freq_hz":"rr_mag" with lines lw 1.2 lc rgb "#2060c0" title key0, \
     in1 using "freq_hz":"rr_mag" with lines lw 1.2 lc rgb "#d02020" title key1
set xlabel "frequency [Hz]"
set ylabel "|H_{zz}| [m/N]"
set title "axial force, axial response"
plot in0 using "freq_hz":"zz_mag" with lines lw 1.2 lc rgb "#2060c0" title key0, \
     in1 using "freq_hz":"zz_mag" with lines lw 1.2 lc rgb "#d02020" title key1
unset multiplot
