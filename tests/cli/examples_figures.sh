#!/bin/bash
# The paper's Figs. 5-8 as Makefile.examples makes them, on a coarse wheel (the same rules as
# the paper-size run, smaller by its variables): the figures are PNGs and nothing partial is
# left; Fig. 5's branch table pairs every branch of Model 2 with one of Model 3 and holds the
# frequencies that campbell gives at the last speed; the c-d event is a round-off crossing on
# the perfect wheel and a veering on the lobed one, and the zoomed tracks show it by
# themselves (the perfect pair changes order, the lobed pair never does and stays at least
# the event's gap apart); the zoom is centred on the events table's speeds; Fig. 8's orbits
# are those of the two tracks; a failing gnuplot leaves no PNG.
. "$(dirname "$0")/lib.sh"
require profile2mesh extrude3d assemble modes campbell mactrack orbits matinfo
: "${EW_SRC:?EW_SRC must name the source root}"
command -v gnuplot > /dev/null || { echo "FAIL: no gnuplot"; exit 1; }

N=40
MK=(make -f "$EW_SRC/Makefile.examples" R=r SHARE="$EW_SRC/share/eulerwheel" SECTION='--size 35' SECTORS=24
    SPEEDS=0:300:50 VEER_SPEEDS=0:1000:25 ZOOM_N=$N)
"${MK[@]}" -j2 fig5 fig6 fig7 fig8 > make.out 2>&1 || { fail "make fig5 fig6 fig7 fig8"; tail -n 15 make.out; finish; }

for f in fig5 fig6 fig7 fig8; do
    [ "$(head -c 4 r/$f.png | tail -c 3)" = PNG ] && pass || fail "r/$f.png is not a PNG"
done
left=$(ls r | grep '\.tmp' || true)
[ -z "$left" ] && pass || fail "temporary files left in results: $left"

# ---- Fig. 5: the branch table ------------------------------------------------------------
header_is r/fig5-branches.tsv h direction nc family rank freq_model2_hz freq_model3_hz diff_hz rel_diff
# (the 24-sector wheel is stiffer: near the top of the band a branch can be above it in Model 2.)
awk_check "fig5-branches: every branch below 4 kHz in both models, diff = Model 2 - Model 3" r/fig5-branches.tsv '
    NR == 1 { next }
    $6 == "-" || $7 == "-" { if ($6 + $7 < 4000) print "unpaired: " $0; next }
    { d = $6 - $7 - $8; if (d > 0.0015 || d < -0.0015) print "diff: " $0 }'
# The frequencies are the roots that campbell gives at 300 km/h, of both models.
campbell --speed 300 --tsv -i r/wheel.modal.mat > m2.tsv 2> /dev/null && campbell --speed 300 --tsv -i r/wheel.axi.mat > m3.tsv 2> /dev/null ||
    fail "campbell at 300 km/h"
roots() { awk -F'\t' -v c="$2" 'NR > 1 && $8 != "rigid" { printf "%.3f\n", $c }' "$1" | sort -g; }
diff <(roots m2.tsv 5) <(awk -F'\t' 'NR > 1 && $6 != "-" { print $6 }' r/fig5-branches.tsv | sort -g) > /dev/null && pass ||
    fail "fig5-branches: Model 2 column differs from campbell at 300 km/h"
diff <(roots m3.tsv 5) <(awk -F'\t' 'NR > 1 && $7 != "-" { print $7 }' r/fig5-branches.tsv | sort -g) > /dev/null && pass ||
    fail "fig5-branches: Model 3 column differs from campbell at 300 km/h"

# ---- Fig. 7: the two events ----------------------------------------------------------------
c=$(awk -F: '$4 == "c" { print $1 ":" $2 ":" $3 }' r/fig3-labels.txt)
d=$(awk -F: '$4 == "d" { print $1 ":" $2 ":" $3 }' r/fig3-labels.txt)
[ -n "$c" ] && [ -n "$d" ] && pass || fail "fig3-labels.txt: no c or d: $(cat r/fig3-labels.txt)"
awk_check "fig7-events: perturbed veering and perfect round-off crossing of c and d, at about the same speed" r/fig7-events.tsv '
    NR == 1 { next }
    { l = $8 ":" $10 ":" $11 " " $12 ":" $14 ":" $15
      if (l != "'"$c $d"'" && l != "'"$d $c"'") print $1 ": labels " l }
    NR == 2 { if ($1 != "perturbed" || $4 != "veering" || !($7 > 0.01)) print "row 2: " $1 " " $4 " gap " $7; s = $5; g = $7 }
    NR == 3 { if ($1 != "perfect" || $4 != "crossing" || $22 != "yes" || !($19 < 1e-8)) print "row 3: " $1 " " $4 " " $22 " coupling " $19
              if ($5 - s > 5 || s - $5 > 5) print "speeds " s " and " $5 " km/h" }
    END { if (NR != 3) print NR " lines" }'

# The zoom: ZOOM_N speeds centred on each wheel's event, in the tracks as in the events.
for w in perfect:perfect perturbed:lobed; do
    name=${w%:*}; file=r/fig7-zoom-${w#*:}-tracks.tsv
    read -r ta tb s < <(awk -F'\t' -v w="$name" '$1 == w { print $2, $3, $5 }' r/fig7-zoom-events.tsv)
    s0=$(awk -F'\t' -v w="$name" '$1 == w { print $5 }' r/fig7-events.tsv)
    awk -F'\t' -v a="$ta" -v b="$tb" '$9 == "no" && $1 == a { fa[$2] = $3 } $9 == "no" && $1 == b { fb[$2] = $3 }
        END { for (v in fa) if (v in fb) print v "\t" fa[v] - fb[v] }' "$file" | sort -g > pair.tsv
    [ "$(grep -c '' pair.tsv)" = $N ] && pass || fail "$name zoom: tracks $ta and $tb share $(grep -c '' pair.tsv) of $N speeds"
    awk_check "$name zoom: centred on the event at $s0 km/h" pair.tsv '
        NR == 1 { lo = $1 } { hi = $1 } END { m = (lo + hi) / 2 - '"$s0"'; if (m > 1e-6 || m < -1e-6) print "window " lo " .. " hi }'
    if [ $name = perfect ]; then
        awk_check "perfect zoom: tracks $ta, $tb change order (a crossing)" pair.tsv \
            '{ if ($2 > 0) p++; if ($2 < 0) q++ } END { if (!p || !q) print p + 0 " above, " q + 0 " below" }'
    else
        gap=$(awk -F'\t' 'NR == 2 { print $7 }' r/fig7-events.tsv)
        awk_check "lobed zoom: tracks $ta, $tb keep their order, at least the gap $gap Hz apart (a veering)" pair.tsv \
            '{ x = $2 < 0 ? -$2 : $2; if ((NR > 1 && ($2 > 0) != sg) || x < 0.999 * '"$gap"') print $1 " km/h: " $2 " Hz"; sg = $2 > 0 }'
        lobed_a=$ta; lobed_b=$tb
    fi
done

# ---- Fig. 8: the orbits of those two tracks, one per zoom speed ---------------------------
# (orbits prints the speed to 6 digits, mactrack to 9: compared to 1e-5 relative.)
for p in a:$lobed_a b:$lobed_b; do
    t=${p#*:}
    awk -F'\t' 'NR > 1 && NF && !seen[$1]++ { print $2 "\t" $3 }' r/fig8-${p%:*}.tsv > orb.tsv
    awk -F'\t' -v t="$t" '$1 == t && $9 == "no" { print $2 "\t" $3 }' r/fig7-zoom-lobed-tracks.tsv > trk.tsv
    paste orb.tsv trk.tsv > ot.tsv
    awk_check "fig8-${p%:*}: the orbits of track $t, at its $N speeds and frequencies" ot.tsv '
        { d = $1 - $3; if (d < 0) d = -d; if (d > 1e-5 * $3 || $2 != $4) print "orbit " $1 " km/h " $2 " Hz, track " $3 " km/h " $4 " Hz" }
        END { if (NR != '"$N"') print NR " orbits" }'
done

# ---- failures ------------------------------------------------------------------------------
# A gnuplot that fails leaves neither the figure nor its temporary.
cp -r "$EW_SRC/share/eulerwheel" broken
echo "plot nosuchfunction(x)" >> broken/gnuplot/tracks.gp
rm r/fig6.png
"${MK[@]}" SHARE=broken fig6 > bad.out 2>&1 && fail "make fig6 with a broken tracks.gp succeeded" || pass
[ ! -e r/fig6.png ] && [ -z "$(ls r | grep '\.tmp' || true)" ] && pass || fail "a failed fig6 left $(ls r | grep fig6)"
# No veering between c and d on the perfect wheel: the pick says so, naming the table.
expect_exit 1 "^veering-pick: r/fig7-campbell-perfect-events.tsv: no veering event between $c and $d; their events:" -- \
    awk -v a="$c" -v b="$d" -f "$EW_SRC/share/eulerwheel/scripts/veering-pick.awk" r/fig7-campbell-perfect-events.tsv
finish
