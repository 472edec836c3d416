# Modal orbits (paper Fig. 8) from `orbits --curves` (columns: root speed_kmh freq_hz k
# phase_deg u_r u_t u_z; one block per root), coloured by vehicle speed.
# usage: gnuplot -e "in='a.tsv'; out='orbits.png'" orbits.gp
#   optional: in2='b.tsv' (a second panel, as Fig. 8 a/b), plane='zr'|'tz'|'tr' (abscissa, ordinate:
#   z axial, r radial, t tangential; default 'zr', the tread point's lateral-vertical plane),
#   title, title2, equal=1 (same scale on both axes; thin orbits then look like lines).
if (!exists("plane")) plane = "zr"
if (!exists("title")) title = "modal orbits at the fixed point"
if (!exists("title2")) title2 = "modal orbits at the fixed point"
col(c) = (c eq "r") ? 6 : (c eq "t") ? 7 : (c eq "z") ? 8 : NaN
name(c) = (c eq "r") ? "radial" : (c eq "t") ? "tangential" : "axial"
ix = col(plane[1:1])
iy = col(plane[2:2])
if (strlen(plane) != 2 || ix != ix || iy != iy || ix == iy) { print "orbits.gp: plane must be two of r, t, z, e.g. 'zr'"; exit status 1 }
ext = out[strlen(out)-2:strlen(out)]
wide = exists("in2")
if (ext eq "svg") { set terminal svg size (wide ? 1400 : 800),700 dynamic font "Sans,12" } else { set terminal pngcairo size (wide ? 1500 : 850),760 font "Sans,11" }
set output out
set datafile separator "\t"
set xlabel sprintf("%s displacement [m kg^{-1/2}]", name(plane[1:1]))
set ylabel sprintf("%s displacement [m kg^{-1/2}]", name(plane[2:2]))
if (exists("equal") && equal) { set size ratio -1 }
set grid
set key off
set cblabel "vehicle speed [km/h]"
set palette defined (0 "#2c7bb6", 1 "#abd9e9", 2 "#ffffbf", 3 "#fdae61", 4 "#d7191c")
set format cb "%.6g"
if (wide) { set multiplot layout 1,2 }
set title title
plot in using (column(ix)):(column(iy)):2 skip 1 with lines lw 1.5 lc palette, \
     in using (column(ix)):(column(iy)):2 skip 1 every ::0::0 with points pt 7 ps 0.8 lc palette
if (wide) {
    set title title2
    plot in2 using (column(ix)):(column(iy)):2 skip 1 with lines lw 1.5 lc palette, \
         in2 using (column(ix)):(column(iy)):2 skip 1 every ::0::0 with points pt 7 ps 0.8 lc palette
    unset multiplot
}
