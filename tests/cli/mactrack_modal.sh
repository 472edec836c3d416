#!/bin/bash
# mactrack on Model 2 (modal) Campbell files, as users run it: the tracks are the campbell
# roots, no elastic track of the cyclic wheel changes h or direction, every close approach is
# a crossing of uncoupled harmonics located to --min-step, and the tracks do not depend on
# whether campbell kept its vectors or on the thread count; bad input.
. "$(dirname "$0")/lib.sh"
require profile2mesh extrude3d assemble modes campbell mactrack matinfo

profile2mesh --size 35 2> /dev/null | extrude3d --sectors 24 2> /dev/null | assemble --model fe3d -o f.mat 2> /dev/null ||
    { fail "making the coarse fe3d matrices"; finish; }
modes --fmax 6000 -i f.mat -o m.mat 2> /dev/null || { fail "modes"; finish; }
assemble --model modal --basis m.mat -i f.mat -o mm.mat 2> /dev/null || { fail "assemble --model modal"; finish; }
run_ok "campbell modal" -- campbell --speed 0:500:5 --fmax 3000 -i mm.mat -o c.mat
campbell --speed 0:500:5 --fmax 3000 --tsv -i mm.mat -o c.tsv 2> /dev/null || fail "campbell --tsv"
campbell --speed 0:500:5 --fmax 3000 --no-vectors -i mm.mat -o cn.mat 2> /dev/null || fail "campbell --no-vectors"

# ---- tracks ----------------------------------------------------------------------------
run_ok "mactrack --tsv" -- mactrack --tsv -i c.mat && cp run.out tr.tsv
header_is tr.tsv track speed_kmh freq_hz h direction mac nc family refined
# The sample points of the tracks are the campbell roots, each on exactly one track.
awk -F'\t' -v OFS='\t' 'NR > 1 && $9 == "no" { print $2, $4, $5, $3 }' tr.tsv | sort > tr_points.txt
awk -F'\t' -v OFS='\t' 'NR > 1 { print $1, $3, $4, $5 }' c.tsv | sort > c_roots.txt
same_bytes tr_points.txt c_roots.txt "track points vs campbell roots (speed h direction freq)"
# A track is one branch: speeds increase, and on the cyclic wheel an elastic branch (above the
# solvers' 1 Hz zero band all along) keeps its harmonic and its direction from rest to 500 km/h.
awk_check "tracks: speeds increase, elastic tracks keep h and direction" tr.tsv '
    NR == 1 { next }
    $1 == t && $2 <= sp { print "line " NR ": track " $1 " goes back from " sp " to " $2 " km/h" }
    $1 == t && $3 > 1 && f > 1 && ($4 != h || $5 != d) { print "line " NR ": track " $1 " changes from h " h " " d " to h " $4 " " $5 }
    $1 == t && ($6 < 0.5 || $6 > 1.000001) { print "line " NR ": track " $1 " continues with MAC " $6 }
    { t = $1; sp = $2; h = $4; d = $5; f = $3 }'
awk_check "elastic tracks from rest reach 500 km/h unless they leave the band" tr.tsv '
    NR > 1 && $2 == 0 && $3 > 1 && $3 < 2500 { start[$1] = $3 " Hz h " $4 " " $5 }
    NR > 1 { last[$1] = $2 }
    END { for (t in start) if (last[t] != 500) print "track " t " (" start[t] ") ends at " last[t] " km/h" }'

# ---- events ----------------------------------------------------------------------------
run_ok "mactrack --events" -- mactrack --events -i c.mat && cp run.out ev.tsv
header_is ev.tsv track_a track_b kind speed_kmh width_kmh min_gap_hz h_a direction_a nc_a family_a h_b direction_b nc_b \
    family_b mac_keep mac_exchange zone_kmh coupling_hz coupling_G coupling_Ks symmetric resolved coupled_by
nev=$(($(grep -c '' ev.tsv) - 1))
[ "$nev" -ge 1 ] && pass || fail "no crossing found between 0 and 500 km/h below 3 kHz"
# Different harmonics of a cyclic wheel are not coupled: every event is a crossing that
# symmetry makes exact, with round-off couplings, located to 1e-5 km/h, the shapes kept.
awk_check "events: symmetric crossings of different h, located" ev.tsv '
    NR == 1 { next }
    $3 != "crossing" || $21 != "yes" || $22 != "yes" { print "line " NR ": " $3 " symmetric " $21 " resolved " $22 }
    $7 == $11 { print "line " NR ": a crossing within one harmonic (h " $7 ")" }
    $5 > 1.00001e-5 { print "line " NR ": located within " $5 " km/h" }
    $19 > 1e-8 || $20 > 1e-8 { print "line " NR ": couplings " $19 ", " $20 " between different h" }
    $15 < 0.99 || $16 > 1e-6 { print "line " NR ": shapes not kept (keep " $15 ", exchange " $16 ")" }'
# The located speed is where the two tracks change order: between their samples around it.
awk -F'\t' 'NR == FNR { if (FNR > 1 && $9 == "no") f[$1, $2] = $3; next }
    FNR > 1 {
        lo = int($4 / 5) * 5; hi = lo + 5
        if (!(($1, lo) in f) || !(($2, lo) in f) || !(($1, hi) in f) || !(($2, hi) in f)) { print "event " FNR - 1 ": tracks missing at " lo "/" hi; next }
        if ((f[$1, lo] - f[$2, lo]) * (f[$1, hi] - f[$2, hi]) >= 0) print "event " FNR - 1 ": tracks " $1 ", " $2 " keep their order between " lo " and " hi " km/h"
    }' tr.tsv ev.tsv > order.err
[ ! -s order.err ] && pass || { fail "events not at an order change of their tracks:"; show order.err; }

# ---- the same tracks however they are made ------------------------------------------------
mactrack --tsv -i cn.mat > trn.tsv 2> /dev/null || fail "mactrack on a --no-vectors campbell file"
same_bytes tr.tsv trn.tsv "tracks from a --no-vectors campbell file (re-solved) vs from the stored vectors"
mactrack --events --threads 1 -i c.mat > ev1.tsv 2> /dev/null
mactrack --events --threads 2 < c.mat > ev2.tsv 2> /dev/null
same_bytes ev1.tsv ev2.tsv "events, 1 thread from -i vs 2 threads from stdin"

# ---- the tracks container ----------------------------------------------------------------
run_ok "mactrack container" -- mactrack -i c.mat -o t.mat
kind_is t.mat tracks
nroots=$(($(grep -c '' c.tsv) - 1))
matinfo --dump --var root_track t.mat | awk 'NR > 2' > rt.txt
[ "$(grep -c '' rt.txt)" -eq "$nroots" ] && pass || fail "root_track: $(grep -c '' rt.txt) entries for $nroots roots"
awk '$1 < 1 { bad++ } END { exit bad > 0 }' rt.txt && pass || fail "root_track: a campbell root on no track"
matinfo t.mat 2>&1 | grep -q "Phi" && pass || fail "the tracks container lost the campbell file's variables (Phi)"

# ---- bad input -----------------------------------------------------------------------------
expect_exit 2 "^mactrack: error: --mac-sure" -- mactrack --mac-sure 0.3 --mac-min 0.5 -i c.mat
expect_exit 2 "^mactrack: error: --min-step" -- mactrack --min-step 0 -i c.mat
make_wheel
campbell --fmax 2000 --speed 0:100:50 -i axi.mat -o ca.mat 2> /dev/null
expect_exit 2 "^mactrack: error: --min-step does not apply to Model 3 \(axi-matrices\)" -- mactrack --min-step 1e-4 -i ca.mat -o x.mat
no_file x.mat
campbell --fmax 1500 --speed 100 --no-sturm -i f.mat -o c3.mat 2> /dev/null || fail "campbell fe3d"
expect_exit 3 "^mactrack: error: .*fe3d model; track Model 2 instead" -- mactrack -i c3.mat -o x.mat
no_file x.mat
finish
