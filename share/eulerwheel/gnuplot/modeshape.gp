# One mode shape as a picture (the paper's Fig. 3 style): the wheel's boundary surface
# deformed by the shape and coloured by the displacement magnitude, over the undeformed
# wheel drawn faint. Input: modeshapes -o FILE.tsv (or --surface-tsv), one shape, columns
# x y z u_mag x0 y0 z0 [m], a 2 x 2 grid per face.
# usage: gnuplot -e "in='m7.tsv'; out='m7.png'" modeshape.gp
#   optional: title (default: the shape's own, the file's '# title:' line), rotx, rotz (the
#   view, degrees; default 60, 30), width, height (pixels; default 900, 800), faint=0 (no
#   undeformed wheel). out ending in .svg gives SVG, anything else PNG (pngcairo).
if (!exists("in") || !exists("out")) { print "modeshape.gp: give in='FILE.tsv' and out='FILE.png'"; exit status 2 }
if (!exists("title")) title = system("sed -n 's/^# title: //p' '" . in . "' | head -n 1")
if (!exists("rotx")) rotx = 60
if (!exists("rotz")) rotz = 30
if (!exists("width")) width = 900
if (!exists("height")) height = 800
if (!exists("faint")) faint = 1
ext = out[strlen(out)-2:strlen(out)]
if (ext eq "svg") { set terminal svg size width,height dynamic font "Sans,12" } else { set terminal pngcairo size width,height font "Sans,11" }
set output out
set datafile separator "\t"
set title title
set view rotx, rotz, 1.6
set view equal xyz
unset border
unset tics
set cbtics
set format cb "%.3g"
unset key
set xyplane 0
# Depth-sorted, lit faces; both surfaces in one sort so the deformed one hides the other;
# the undeformed one in a colour with alpha (#AARRGGBB: AA = b0, mostly transparent).
set pm3d depthorder corners2color mean lighting primary 0.45 specular 0.15
set style fill solid 1.0 noborder
set cblabel "|u| [mm]" offset 1.5,0
set cbrange [0:*]
set palette defined (0 "#313695", 1 "#4575b4", 2 "#74add1", 3 "#abd9e9", 4 "#fee090", 5 "#fdae61", 6 "#f46d43", 7 "#a50026")
set colorbox vertical user origin 0.86, 0.2 size 0.03, 0.6
if (faint) {
    splot in using 5:6:7 with pm3d fillcolor rgb "#b0a0a0a0", \
          in using 1:2:3:($4 * 1000) with pm3d
} else {
    splot in using 1:2:3:($4 * 1000) with pm3d
}
