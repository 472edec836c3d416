# Campbell diagram from `campbell --tsv` (columns: speed_kmh omega_rad_s h direction freq_hz ...).
# usage: gnuplot -e "in='campbell.tsv'; out='campbell.png'; fmax=5000" campbell.gp
if (!exists("fmax")) fmax = 5000
if (!exists("title")) title = "Campbell diagram (Model 3, fixed frame)"
ext = out[strlen(out)-2:strlen(out)]
if (ext eq "svg") { set terminal svg size 900,700 dynamic font "Sans,12" } else { set terminal pngcairo size 1000,780 font "Sans,11" }
set output out
set datafile separator "\t"
set title title
set xlabel "vehicle speed [km/h]"
set ylabel "frequency [Hz]"
set yrange [0:fmax]
set key outside right top
set grid
plot in using 1:(strcol(4) eq "forward" ? $5 : NaN) skip 1 with points pt 7 ps 0.5 lc rgb "#c0392b" title "forward", \
     in using 1:(strcol(4) eq "backward" ? $5 : NaN) skip 1 with points pt 7 ps 0.5 lc rgb "#2471a3" title "backward", \
     in using 1:(strcol(4) eq "standing" ? $5 : NaN) skip 1 with points pt 6 ps 0.5 lc rgb "#555555" title "standing (h = 0)"
