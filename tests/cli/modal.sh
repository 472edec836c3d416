#!/bin/bash
# Model 2 (modal coordinates) as users run it: assemble --model modal on a coarse 3-D wheel,
# campbell on its output against the 3-D model's own (fe3d) campbell, the basis options,
# same bytes whatever the thread count, exit codes and messages on bad input.
. "$(dirname "$0")/lib.sh"
require profile2mesh extrude3d assemble modes campbell matinfo

profile2mesh --size 40 -o mesh.mat 2> make.err || { fail "profile2mesh"; show make.err; finish; }
extrude3d --sectors 24 -i mesh.mat 2> make.err | assemble --model fe3d -o f3.mat 2>> make.err || { fail "fe3d matrices"; show make.err; finish; }
modes --fmax 8000 -i f3.mat -o m8.mat 2> make.err || { fail "modes --fmax 8000"; show make.err; finish; }
modes --fmax 8000 --tsv -i f3.mat > m8.tsv 2> make.err || { fail "modes --tsv"; show make.err; finish; }
nmodes=$(($(grep -c '' m8.tsv) - 1))

# ---- good runs ------------------------------------------------------------------------
run_ok "assemble --model modal" -- assemble --model modal --basis m8.mat -i f3.mat -o mm.mat -v
kind_is mm.mat modal-matrices
grep -q "^assemble: $nmodes basis modes of $nmodes " run.err && pass || fail "-v: expected all $nmodes modes in the basis: $(cat run.err)"
matinfo mm.mat > info.txt 2>&1
for v in M K G B1 B2 Kg Ks c Phi freq_hz h nc family multiplicity pair basis_modes stiffening mesh_nodes; do
    grep -Eq "^ *$v( |:)" info.txt && pass || fail "modal-matrices: no variable $v in matinfo"
done
assemble --model modal --basis m8.mat -i f3.mat --threads 3 -o mm3.mat 2> /dev/null || fail "--threads 3"
same_bytes mm.mat mm3.mat "modal matrices, --threads 1 vs 3"
# stdin works as input too
assemble --model modal --basis m8.mat < f3.mat > mm_stdin.mat 2> /dev/null || fail "fe3d matrices on stdin"
same_bytes mm.mat mm_stdin.mat "modal matrices from -i vs stdin"

run_ok "campbell modal --tsv" -- campbell -v --speed 0:300:300 --fmax 2000 --tsv -i mm.mat && cp run.out cm.tsv
header_is cm.tsv speed_kmh omega_rad_s h direction freq_hz growth_1_s nc family error_hz
grep -q "2 certified by Sturm count" run.err && pass || fail "modal: both speeds certified: $(cat run.err)"
run_ok "campbell fe3d --tsv" -- campbell --speed 0:300:300 --fmax 2000 --tsv -i f3.mat && cp run.out c3.tsv
# Against Model 1: the same elastic roots with the same labels; a basis of 4 x fmax gives
# the frequencies to 0.5 % (the truncation of Model 2 is the only difference). Zero roots
# are left out (their shapes are any mixture of rigid motions, so their h is arbitrary),
# and so are the labels at rest (a degenerate pair's two shapes are any two of the pair).
elastic() { awk -F'\t' -v OFS='\t' 'NR > 1 && $5 > 1 && $1 > 0 { print $1, $3, $4, $8, $7, $5 }' "$1" | sort -k1,1n -k2,2n -k3,3 -k4,4 -k5,5n -k6,6g; }
at_rest() { awk -F'\t' 'NR > 1 && $5 > 1 && $1 == 0 { print $5 }' "$1" | sort -g; }
elastic cm.tsv > em.txt
elastic c3.tsv > e3.txt
[ "$(wc -l < em.txt)" = "$(wc -l < e3.txt)" ] && [ -s em.txt ] && pass || fail "300 km/h: $(wc -l < em.txt) modal elastic roots, $(wc -l < e3.txt) fe3d"
paste em.txt e3.txt > both.tsv
awk_check "modal vs fe3d at 300 km/h: same labels, frequencies within 0.5 %" both.tsv '
    $2 != $8 || $3 != $9 || $4 != $10 || $5 != $11 { print "h dir family nc " $2, $3, $4, $5 " vs " $8, $9, $10, $11; next }
    $6 - $12 > 5e-3 * $12 || $12 - $6 > 5e-3 * $12 { print "h " $2 " " $3 ": " $6 " Hz vs fe3d " $12 }'
at_rest cm.tsv > rm.txt
at_rest c3.tsv > r3.txt
paste rm.txt r3.txt > rest.tsv
[ "$(wc -l < rm.txt)" = "$(wc -l < r3.txt)" ] && [ -s rm.txt ] && pass || fail "at rest: $(wc -l < rm.txt) modal roots, $(wc -l < r3.txt) fe3d"
awk_check "modal vs fe3d at rest: frequencies within 0.5 %" rest.tsv '$1 - $2 > 5e-3 * $2 || $2 - $1 > 5e-3 * $2 { print $1 " Hz vs fe3d " $2 }'
# A smaller basis is worse: modes below 3 kHz (1.5 x fmax) vs below 8 kHz.
run_ok "--basis-fmax 3000" -- assemble --model modal --basis m8.mat --basis-fmax 3000 -i f3.mat -o mm3k.mat
campbell --speed 300 --fmax 2000 --tsv -i mm3k.mat > c3k.tsv 2> /dev/null || fail "campbell on the 3 kHz basis"
elastic c3k.tsv > e3k.txt
paste e3k.txt em.txt e3.txt > three.tsv
awk_check "the 3 kHz basis: same roots, larger error than the 8 kHz basis" three.tsv '
    $2 != $14 || $5 != $17 { print "h " $2 " vs " $14; next }
    { e3 = ($6 - $18) / $18; e8 = ($12 - $18) / $18; if (e3 < 0) e3 = -e3; if (e8 < 0) e8 = -e8
      if (e3 > m3) m3 = e3; if (e8 > m8) m8 = e8 }
    END { if (!(m3 > m8)) print "max error " m3 " (3 kHz) vs " m8 " (8 kHz)"
          printf "max rel. error at 300 km/h below 2 kHz: %.2e (basis to 3 kHz), %.2e (8 kHz)\n", m3, m8 > "errors.txt" }'
[ -s errors.txt ] && note "$(cat errors.txt)"
run_ok "campbell modal container" -- campbell --speed 300 --fmax 2000 -i mm.mat -o cm.mat
kind_is cm.mat campbell
matinfo cm.mat 2>&1 | grep -Eq "model.*modal" && pass || fail "the modal campbell container does not say model 'modal'"
campbell --speed 0:300:150 --fmax 2000 --threads 1 -i mm.mat -o t1.mat 2> /dev/null
campbell --speed 0:300:150 --fmax 2000 --threads 3 -i mm.mat -o t3.mat 2> /dev/null
same_bytes t1.mat t3.mat "modal campbell, --threads 1 vs 3"

# --basis-modes: the first 20 modes, or a list that takes a pair whole.
pair_first=$(awk -F'\t' 'NR > 1 && $6 == 2 && $7 > $1 { print $1; exit }' m8.tsv)
pair_second=$((pair_first + 1))
run_ok "--basis-modes 1:6,$pair_first,$pair_second" -- assemble --model modal --basis m8.mat --basis-modes "1:6,$pair_first,$pair_second" -i f3.mat -o mml.mat -v
grep -q "^assemble: 8 basis modes" run.err && pass || fail "--basis-modes: expected 8 modes: $(cat run.err)"

# ---- bad input -------------------------------------------------------------------------
E='^assemble: error: '
expect_exit 2 "$E--model modal needs --basis" -- assemble --model modal -i f3.mat -o out.mat
no_file out.mat
expect_exit 2 "$E--basis-modes: mode $pair_first .*degenerate pair; add mode $pair_second" -- \
    assemble --model modal --basis m8.mat --basis-modes "1:6,$pair_first" -i f3.mat -o out.mat
no_file out.mat
expect_exit 2 "$E--basis-modes: mode 9999 is not in the basis" -- assemble --model modal --basis m8.mat --basis-modes 1,9999 -i f3.mat -o out.mat
no_file out.mat
expect_exit 2 "$E--basis does not apply to Model 1 \(fe3d-matrices\)" -- assemble --model fe3d --basis m8.mat -i f3.mat -o out.mat
no_file out.mat
expect_exit 2 "${E}give --basis-fmax or --basis-modes, not both" -- assemble --model modal --basis m8.mat --basis-fmax 3000 --basis-modes 1:6 -i f3.mat -o out.mat
no_file out.mat
expect_exit 2 "$E--stiffening does not apply to Model 2 \(modal-matrices\)" -- assemble --model modal --basis m8.mat --stiffening paper -i f3.mat -o out.mat
no_file out.mat
expect_exit 2 "$E--basis-fmax" -- assemble --model modal --basis m8.mat --basis-fmax -5 -i f3.mat -o out.mat
no_file out.mat
# a basis from another mesh (16 sectors)
extrude3d --sectors 16 -i mesh.mat 2> /dev/null | assemble --model fe3d -o f16.mat 2> /dev/null
modes --fmax 3000 -i f16.mat -o m16.mat 2> /dev/null || fail "modes of the 16-sector mesh"
expect_exit 3 "${E}the basis has [0-9]+ DOFs, the fe3d matrices [0-9]+: the modes were computed on another mesh" -- \
    assemble --model modal --basis m16.mat -i f3.mat -o out.mat
no_file out.mat
# an axi modes file as basis
assemble --harmonics 0:2 -i mesh.mat -o axi.mat 2> /dev/null && modes --fmax 3000 -i axi.mat -o maxi.mat 2> /dev/null || fail "axi modes"
expect_exit 3 "${E}the basis on maxi.mat holds modes of model 'axi'" -- assemble --model modal --basis maxi.mat -i f3.mat -o out.mat
no_file out.mat
expect_exit 3 "${E}cannot open m-missing.mat" -- assemble --model modal --basis m-missing.mat -i f3.mat -o out.mat
no_file out.mat
expect_exit 3 "${E}expected an? modes in f3.mat, got kind 'fe3d-matrices'" -- assemble --model modal --basis f3.mat -i f3.mat -o out.mat
no_file out.mat
expect_exit 3 "${E}--model modal reads the fe3d-matrices on m8.mat and the modes from --basis" -- assemble --model modal --basis m8.mat -i m8.mat -o out.mat
no_file out.mat
expect_exit 3 "${E}expected an? fe3d-matrices in mesh.mat, got kind 'section-mesh'" -- assemble --model modal --basis m8.mat -i mesh.mat -o out.mat
no_file out.mat
# campbell on modal matrices: no Table 1 (the rotating frame: tests/cli/rotating_frame.sh)
C='^campbell: error: '
expect_exit 2 "$C--table" -- campbell --speed 300 --table -i mm.mat
expect_exit 2 "$C--basis-factor does not apply to Model 2 \\(modal-matrices\\)" -- campbell --speed 300 --basis-factor 3 --tsv -i mm.mat
# (mactrack on modal Campbell files: tests/cli/mactrack_modal.sh)
finish
