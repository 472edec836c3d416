# Several PNG figures side by side in one, as the paper's Fig. 3 puts its mode shapes.
# usage: gnuplot -e "files='b.png c.png d.png'; out='fig3.png'" montage.gp
#   optional: cols (pictures per row, default all in one row), width, height (of one cell, px,
#   default 600 x 450), title. Each picture keeps its aspect ratio inside its cell.
if (!exists("files") || !exists("out")) { print "montage.gp: give files and out"; exit status 1 }
n = words(files)
if (n < 1) { print "montage.gp: files is empty"; exit status 1 }
if (!exists("cols")) cols = n
if (!exists("width")) width = 600
if (!exists("height")) height = 450
rows = int((n + cols - 1) / cols)
set terminal pngcairo size cols * width, rows * height + (exists("title") ? 40 : 0) font "Sans,12"
set output out
unset border
unset tics
unset key
set size ratio -1
set lmargin 0
set rmargin 0
set tmargin 0
set bmargin 0
if (exists("title")) { set multiplot layout rows, cols title title } else { set multiplot layout rows, cols }
do for [i = 1:n] {
    plot word(files, i) binary filetype=png with rgbimage
}
unset multiplot
