#!/bin/bash
# The paper's whole section-3 study as Makefile.examples makes it with no target, on a coarse
# wheel (the same rules as the paper-size run, smaller by its variables): the figures are PNGs
# and nothing partial is left; results/README.md lists every file with the commands that made
# it, and refuses a file that no rule made; the mode table pairs every mode of Model 1 and of
# Model 3 once; Table 1 from tracks (the script that makes Model 2's) gives campbell --table's
# on Model 3, and Model 2's holds its roots at 300 km/h; the receptance at speed peaks at the
# backward and forward frequencies of Table 1; Fig. 5's branch table pairs every branch of Model 2 with one of Model 3 and holds the
# frequencies that campbell gives at the last speed; the c-d event is a round-off crossing on
# the perfect wheel and a veering on the lobed one, and the zoomed tracks show it by
# themselves (the perfect pair changes order, the lobed pair never does and stays at least
# the event's gap apart); the zoom is centred on the events table's speeds; Fig. 8's orbits
# are those of the two tracks; a failing gnuplot leaves no PNG.
. "$(dirname "$0")/lib.sh"
require profile2mesh extrude3d assemble modes campbell mactrack orbits matinfo couplingmap modeshapes frf interaction track rollnoise
: "${EW_SRC:?EW_SRC must name the source root}"
command -v gnuplot > /dev/null || { echo "FAIL: no gnuplot"; exit 1; }

N=40
# The imperfect-wheel part of the study (nothing of it is checked here but that its rules run
# and the README lists their files) on the windows of tests/cli/imperfect.sh, which checks its
# numbers on them: the defaults' 101 + 51 + 3 x 21 speeds cost a third of this test's CPU.
IMP=(IMP_BASIS_FMAX=12000 IMP_CROSS_SPEEDS=470:500:2 IMP_VEER_SPEEDS=1090:1106:2 IMP_TRACK_SPEEDS=496:510:2 IMP_CONTACT='1e8 2e8')
MK=(make -f "$EW_SRC/Makefile.examples" R=r SHARE="$EW_SRC/share/eulerwheel" SECTION='--size 35' SECTORS=24
    SPEEDS=0:300:50 VEER_SPEEDS=0:1000:25 ZOOM_N=$N WHEELSET_SECTION='--wheelset standard --size 60' WHEELSET_SPEEDS=0:350:175
    "${IMP[@]}")
"${MK[@]}" -j2 > make.out 2>&1 || { fail "make (the whole study)"; tail -n 15 make.out; finish; }

for f in campbell campbell-model2 coupling fig3 fig3-b fig3-c fig3-d fig3-e fig3-f fig5 fig6 fig7 fig8 frf-model3 frf-model3-zoom frf-model2 frf-model2-zoom \
    wheelset-campbell wheelset-frf-contact wheelset-frf-contact2 wheelset-frf-cross interaction-force interaction-velocity interaction-zoom \
    noise-components noise-speed noise-rotation noise-decay track-campbell; do
    [ "$(head -c 4 r/$f.png 2> /dev/null | tail -c 3)" = PNG ] && pass || fail "r/$f.png is not a PNG"
done
[ -s r/modes.vtu ] && grep -q '<VTKFile' r/modes.vtu && pass || fail "r/modes.vtu is not a VTK file"
[ "$(head -c 4 r/modes.glb 2> /dev/null)" = glTF ] && pass || fail "r/modes.glb is not a binary glTF"
left=$(ls r | grep '\.tmp' || true)
[ -z "$left" ] && pass || fail "temporary files left in results: $left"

# ---- the Campbell diagrams: every tracked branch a line, labelled by its own first row ----------
# campbell-tracks.awk (what campbell-tracks.gp draws): the lines hold every row of the tracks
# table, one block per track; one label per elastic track in the band, "h,nc D" of its first row.
for t in tracks fig5-tracks wheelset-tracks; do
    awk -F'\t' -v what=lines -f "$EW_SRC/share/eulerwheel/scripts/campbell-tracks.awk" r/$t.tsv > lines.txt 2> awk.err || { fail "$t: lines"; show awk.err; }
    [ "$(grep -c . lines.txt)" = "$(($(grep -c '' r/$t.tsv) - 1))" ] && [ "$(grep -c '^$' lines.txt)" = "$(tail -n +2 r/$t.tsv | cut -f1 | sort -u | grep -c '')" ] &&
        pass || fail "$t: campbell-tracks.awk lines: not every row once, one block per track"
    awk -F'\t' -v what=labels -v fmin=0 -v fmax=5000 -v rows=57 -v x1=1 -v x2=2 -f "$EW_SRC/share/eulerwheel/scripts/campbell-tracks.awk" \
        r/$t.tsv | cut -f3 | sort > got.txt
    awk -F'\t' 'NR > 1 && !seen[$1]++ { first[$1] = $4 "," $7 " " ($5 == "forward" ? "F" : $5 == "backward" ? "B" : "S") }
        NR > 1 && $8 != "rigid" { el[$1] = 1 } NR > 1 { last[$1] = $3 }
        END { for (k in first) if ((k in el) && last[k] <= 5000) print first[k] }' r/$t.tsv | sort > want.txt
    diff want.txt got.txt > /dev/null && [ -s want.txt ] && pass || { fail "$t: labels are not one per elastic track (h,nc D of its first row)"; diff want.txt got.txt | head -5; }
done
# ---- results/README.md: every file, once, with its commands --------------------------------
[ -s r/README.md ] && pass || fail "no r/README.md"
ls r | grep -vx README.md | sort > files.txt
sed -n 's/^| \[`\([^`]*\)`\](\1) | .* |$/\1/p' r/README.md | sort > listed.txt
diff files.txt listed.txt > /dev/null && pass || { fail "README.md does not list exactly the files of results/:"; diff files.txt listed.txt | head -5; }
[ "$(grep -c '^### `' r/README.md)" = "$(grep -c '' files.txt)" ] && pass || fail "README.md: not one command section per file"
# The commands are those of the rules, as run: Table 1's, the 3-D mesh's pipe.
awk '/^### `table1.tsv`/ { on = 1 } on && /^campbell --table --speed 300 --fmax 5000 -i r\/wheel.axi.mat -o r\/table1.tsv$/ { ok = 1 }
     on && /^### `table1-vs/ { exit } END { exit !ok }' r/README.md && pass || fail "README.md: table1.tsv's command is not the rule's"
grep -qx 'extrude3d --sectors 24 -i r/wheel.mesh.mat | assemble --model fe3d -o r/wheel.fe3d.mat' r/README.md && pass ||
    fail "README.md: wheel.fe3d.mat's command is not the rule's"
grep -q '^The whole study, from an empty directory to this README: \*\*[0-9]* min [0-9]* s\*\* ([0-9]* s), `make -j2`' r/README.md && pass ||
    fail "README.md: no wall time of the study: $(grep -A1 '^## Wall' r/README.md | tail -1)"
grep -qx '    SECTORS=24' r/README.md && pass || fail "README.md: the parameters are not listed"
# A file that no rule made, or a rule that says nothing of its file: the README refuses it.
touch r/stray.txt
expect_exit 1 "^results-readme: r/stray.txt: no record of the rule that made it" -- \
    bash "$EW_SRC/share/eulerwheel/scripts/results-readme.sh" r 1
rm r/stray.txt
cp r/.log/modes.tsv modes.log && awk 'NR == 2 { print ""; next } { print }' modes.log > r/.log/modes.tsv
expect_exit 1 "^results-readme: r/modes.tsv: its rule says nothing about it: add about/modes.tsv" -- \
    bash "$EW_SRC/share/eulerwheel/scripts/results-readme.sh" r 1
cp modes.log r/.log/modes.tsv

# ---- Fig. 3: the mode table, Model 1 beside Model 3 -----------------------------------------
header_is r/modes-3d-vs-axi.tsv fig3 h nc family rank model1_hz model1_modes model1_multiplicity model1_h_fraction \
    model3_hz model3_multiplicity diff_pct
# Each elastic mode below 5 kHz of either model is in one row (a 3-D pair in one), the
# difference is Model 1 - Model 3 in % of Model 3, and the letters are those of fig3-modes.tsv.
awk -F'\t' 'FNR == 1 { file++; next }
    file == 1 && $5 != "rigid" && $2 < 5000 && !($7 > 0 && $7 < $1) { want1[sprintf("%.2f", $2)]++ }
    file == 2 && $5 != "rigid" { want3[sprintf("%.2f", $2)]++ }
    file == 3 { if ($6 != "-") got1[$6]++; if ($10 != "-") got3[$10]++
                if ($6 != "-" && $10 != "-") { d = 100 * ($6 - $10) / $10 - $12; if (d > 0.006 || d < -0.006) print "diff: " $0 }
                if ($1 != "-") letters = letters $1 }
    END { for (f in want1) if (got1[f] != want1[f]) print "Model 1 " f " Hz: " got1[f] + 0 " rows"
          for (f in got1) if (!(f in want1) && f < 5000) print "Model 1 " f " Hz: not a mode"
          for (f in want3) if (got3[f] != want3[f]) print "Model 3 " f " Hz: " got3[f] + 0 " rows"
          if (length(letters) != 5) print "letters: " letters }' \
    r/wheel.fe3d-modes.tsv r/modes.tsv r/modes-3d-vs-axi.tsv > modetable.err
[ ! -s modetable.err ] && pass || { fail "modes-3d-vs-axi.tsv:"; head -5 modetable.err; }
awk -F'\t' 'NR == FNR { l[$2] = l[$2] "," $1; next } FNR > 1 && $1 != "-" && ("," $7) != l[$1] { print $1 ": modes " $7 ", fig3-modes.tsv " l[$1] }' \
    r/fig3-modes.tsv r/modes-3d-vs-axi.tsv > letters.err
[ ! -s letters.err ] && pass || { fail "modes-3d-vs-axi.tsv: Fig. 3 letters"; head -3 letters.err; }

# ---- Table 1 at 300 km/h ----------------------------------------------------------------------
# The script that makes Model 2's table from its tracks, run on Model 3's tracks, gives what
# campbell --table gives (there the pairs come from MAC against the modes at rest).
R0=$(matinfo --dump --var R0 r/campbell.mat | tail -n 1)
if awk -v speed=300 -v R0="$R0" -f "$EW_SRC/share/eulerwheel/scripts/table1-tracks.awk" r/tracks.tsv > t3.tsv 2> t3.err; then
    same_bytes t3.tsv r/table1.tsv "table1-tracks.awk on Model 3's tracks against campbell --table"
else
    fail "table1-tracks.awk on r/tracks.tsv:"; show t3.err
fi
header_is r/table1-model2.tsv omega_n_hz h nc family backward_hz backward_formula_hz backward_diff_pct forward_hz forward_formula_hz forward_diff_pct
header_is r/table1-model2-vs-paper.tsv h rank ours_omega_n_hz ours_backward_hz ours_forward_hz ours_backward_diff_pct ours_forward_diff_pct \
    paper_omega_n_hz paper_backward_hz paper_forward_hz paper_backward_diff_pct paper_forward_diff_pct omega_n_diff_pct \
    backward_diff_pct_vs_paper forward_diff_pct_vs_paper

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
# Model 2's Table 1: its waves are roots of campbell at 300 km/h (of their h and direction), its
# formula omega_n -+ h Omega with campbell's Omega.
awk -F'\t' 'FNR == 1 { file++; next }
    file == 1 && $4 != "standing" { root[$3 " " $4 " " sprintf("%.2f", $5)] = 1; Om = $2 / (2 * atan2(0, -1)) }
    file == 2 { n++
                if ($5 != "-" && !(($2 " backward " $5) in root)) print "backward " $5 " Hz, h " $2 ": not a root"
                if ($8 != "-" && !(($2 " forward " $8) in root)) print "forward " $8 " Hz, h " $2 ": not a root"
                d = $1 - $2 * Om - $6; e = $1 + $2 * Om - $9; if (d * d > 1e-4 || e * e > 1e-4) print "formula: " $0 }
    END { if (n < 10) print n " rows" }' m2.tsv r/table1-model2.tsv > t1m2.err
[ ! -s t1m2.err ] && pass || { fail "table1-model2.tsv against campbell at 300 km/h:"; head -5 t1m2.err; }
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

# ---- the receptance at the contact point ----------------------------------------------------
# At 300 km/h |H_rr| of Model 3 peaks (a local maximum within 1 Hz) at the backward and forward
# frequencies of Table 1's first radial mode of h >= 2, and no more at its frequency at rest.
for f in frf-model3-0kmh frf-model3-300kmh frf-model2-0kmh frf-model2-300kmh; do
    [ "$(head -n 1 r/$f.tsv | cut -f1-5)" = "$(printf 'freq_hz\trr_mag\trr_phase_deg\trr_re\trr_im')" ] && pass || fail "r/$f.tsv: header"
done
read -r fn fb ff < <(awk -F'\t' 'NR > 1 && $2 >= 2 && $4 == "radial" { print $1, $5, $8; exit }' r/table1.tsv)
peaks() { awk -F'\t' 'NR > 1 { if (n >= 2 && pm > ppm && pm > $2) print pf; ppm = pm; pm = $2; pf = $1; n++ }' "$1"; }
peaks r/frf-model3-300kmh.tsv > p300.txt
near() { awk -v f="$1" '{ d = $1 - f; if (d * d <= 1) ok = 1 } END { exit !ok }' "$2"; }
near "$fb" p300.txt && near "$ff" p300.txt && ! near "$fn" p300.txt && pass ||
    fail "frf-model3-300kmh: peaks of |H_rr| near $fb and $ff Hz (not $fn): $(awk -v a="$fb" -v b="$ff" '$1 > a - 50 && $1 < b + 50' p300.txt | paste -sd' ')"
peaks r/frf-model3-0kmh.tsv > p0.txt
near "$fn" p0.txt && pass || fail "frf-model3-0kmh: no peak of |H_rr| near $fn Hz"
# frf.gp refuses a table without the axial term, and leaves no figure.
cut -f1-5 r/frf-model3-0kmh.tsv > rr-only.tsv
gnuplot -e "in0='rr-only.tsv'; in1='r/frf-model3-300kmh.tsv'; out='x.png'" "$EW_SRC/share/eulerwheel/gnuplot/frf.gp" > gp.out 2>&1 &&
    fail "frf.gp drew a table without zz_mag" || pass
grep -q "^frf.gp: rr-only.tsv: no data in column zz_mag" gp.out && [ ! -e x.png ] && pass || { fail "frf.gp on a table without zz_mag:"; show gp.out; }

# ---- failures ------------------------------------------------------------------------------
# A gnuplot that fails leaves neither the figure nor its temporary.
cp -r "$EW_SRC/share/eulerwheel" broken
echo "plot nosuchfunction(x)" >> broken/gnuplot/tracks.gp
rm r/fig6.png
"${MK[@]}" SHARE=broken fig6 > bad.out 2>&1 && fail "make fig6 with a broken tracks.gp succeeded" || pass
[ ! -e r/fig6.png ] && [ -z "$(ls r | grep '\.tmp' || true)" ] && pass || fail "a failed fig6 left $(ls r | grep fig6)"
# A failing campbell-tracks.gp leaves no Campbell diagram.
rm -rf broken2 && cp -r "$EW_SRC/share/eulerwheel" broken2 && echo "plot nosuchfunction(x)" >> broken2/gnuplot/campbell-tracks.gp
rm -f r/campbell.png
"${MK[@]}" SHARE=broken2 r/campbell.png > bad2.out 2>&1 && fail "make campbell.png with a broken campbell-tracks.gp succeeded" || pass
[ ! -e r/campbell.png ] && [ -z "$(ls r | grep '\.tmp' || true)" ] && pass || fail "a failed campbell.png left $(ls r | grep campbell)"
# No veering between c and d on the perfect wheel: the pick says so, naming the table.
expect_exit 1 "^veering-pick: r/fig7-campbell-perfect-events.tsv: no veering event between $c and $d; their events:" -- \
    awk -v a="$c" -v b="$d" -f "$EW_SRC/share/eulerwheel/scripts/veering-pick.awk" r/fig7-campbell-perfect-events.tsv
finish
