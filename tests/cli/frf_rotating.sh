#!/bin/bash
# frf --frame rotating: the receptance at a point fixed in space of a wheel whose asymmetry
# turns with it, by Hill's method on Model 1 in the rotating frame (docs/rotating-frame.md §8).
#  - At rest, on a perfect mesh, the direct term is the nodal receptance of the fixed frame
#    exactly (the trigonometric interpolation of the ring averages the ring's nodal
#    receptances, all equal by cyclic symmetry): --method direct against the Eulerian frf
#    to round-off, the reduced basis to its truncation; the direct term is reciprocal.
#    On an even ring (24 sectors) half of the Nyquist class is in the sidebands +-24: the
#    sum p = 0, +-24 is the receptance; on an odd one (25) the direct term alone is.
#  - At speed, on a perfect mesh, the direct term is the Eulerian receptance up to the
#    discretisation in theta of the Eulerian convective terms (docs/rotating-frame.md §3:
#    the roots differ by 1.9e-4 at 24 H8 sectors), so the check is a bound that falls with
#    the sectors; the sidebands are zero (round-off) below the ring's Nyquist pair.
#  - A 3-lobed wheel: sidebands only at multiples of 3 Omega (the others round-off), the
#    first one proportional to the lobes' amplitude (A and 2 A: ratio 2).
HERE=$(cd "$(dirname "$0")" && pwd)
. "$HERE/lib.sh"
require profile2mesh extrude3d assemble frf
PY=$(command -v python3) || { echo "FAIL: no python3"; exit 1; }
CHECK="$PY $HERE/frf_rotating_check.py"

# below A B: A is a number and A <= B.
below() { [[ "$1" =~ ^[0-9.e+-]+$ ]] && awk -v a="$1" -v b="$2" 'BEGIN { exit !(a + 0 <= b + 0) }'; }

profile2mesh --size 60 -o s.mesh.mat 2> /dev/null || fail "profile2mesh"
extrude3d -i s.mesh.mat --sectors 24 | assemble --model fe3d -o w24.mat || fail "assemble 24 sectors"
F=150,420,800,1300
DAMP="--damping hysteretic --eta 1e-2"

# ---- at rest: every harmonic at w. The sum over p of H_p is the receptance at the point;
# on the perfect mesh only p = 0 and the ring's Nyquist pair p = +-24 are not zero (the
# harmonic +-12 of a cos(12 (theta - theta_c)) load is shared between them).
run_ok "fixed frame at rest" -- frf -i w24.mat $DAMP --freq $F --tsv && cp run.out e0.tsv
run_ok "Hill direct at rest" -- frf -i w24.mat --frame rotating --method direct $DAMP --freq $F --sidebands 24 --tsv &&
    cp run.out hd0.tsv
run_ok "Hill reduced at rest" -- frf -i w24.mat --frame rotating $DAMP --freq $F --sidebands 3 --tsv && cp run.out hr0.tsv
d=$($CHECK equal hd0.tsv e0.tsv -24 24) || fail "equal check"
note "at rest: Hill direct (p = 0, +-24) against the fixed frame: $d"
below "$d" 1e-8 && pass || fail "at rest the Hill terms differ from the fixed-frame receptance by $d"
d=$($CHECK equal hd0.tsv e0.tsv) || fail "equal check"
note "at rest: the direct term alone against the fixed frame (half the Nyquist class is in p = +-24): $d"
below "$d" 5e-3 && pass || fail "at rest the Hill direct term differs from the fixed-frame receptance by $d"
d=$($CHECK equal hr0.tsv hd0.tsv) || fail "equal check"
note "at rest: Hill reduced against Hill direct: $d"
below "$d" 3e-4 && pass || fail "the reduced basis differs from the direct solve by $d"
for t in hd0 hr0; do
    d=$($CHECK recip $t.tsv) || fail "recip check"
    below "$d" 1e-12 && pass || fail "$t: the direct term at rest is not reciprocal: $d"
done
d=$($CHECK sidebands hd0.tsv -23 -12 -3 -2 -1 1 2 3 12 23) || fail "sideband check"
below "$d" 1e-10 && pass || fail "Hill direct: sidebands of a perfect wheel at rest: $d"
# The reduced basis is cyclic to the accuracy of its Lanczos vectors (1e-7 measured).
d=$($CHECK sidebands hr0.tsv -3 -2 -1 1 2 3) || fail "sideband check"
below "$d" 1e-6 && pass || fail "Hill reduced: sidebands of a perfect wheel at rest: $d"

# ---- an odd ring (25 sectors) has no Nyquist pair: at rest the direct term is the nodal
# receptance and every sideband is zero.
extrude3d -i s.mesh.mat --sectors 25 | assemble --model fe3d -o w25.mat || fail "assemble 25 sectors"
frf -i w25.mat $DAMP --freq $F --tsv > e25r.tsv 2> /dev/null || fail "fixed frame at rest, 25 sectors"
run_ok "Hill direct at rest, 25 sectors" -- frf -i w25.mat --frame rotating --method direct $DAMP --freq $F \
    --sidebands 3 --tsv && cp run.out hd25r.tsv
d=$($CHECK equal hd25r.tsv e25r.tsv) || fail "equal check"
note "at rest, 25 sectors: the Hill direct term against the fixed frame: $d"
below "$d" 1e-10 && pass || fail "25 sectors at rest: the Hill direct term differs from the fixed frame by $d"
d=$($CHECK sidebands hd25r.tsv -3 -2 -1 1 2 3) || fail "sideband check"
below "$d" 1e-10 && pass || fail "25 sectors at rest: sidebands $d"

# ---- at speed, undamped (the Eulerian 3-D frf has no damping at speed). The two models
# differ by the Eulerian convective terms' discretisation (their roots by ~1e-4), which a
# receptance near a resonance amplifies; the speed's own effect is checked to be far larger.
F2=420,1300
run_ok "fixed frame at rest, undamped" -- frf -i w25.mat --damping none --freq $F2 --tsv && cp run.out e0n.tsv
run_ok "fixed frame at 300 km/h" -- frf -i w25.mat --speed 300 --damping none --freq $F2 --tsv && cp run.out e300.tsv
run_ok "Hill direct at 300 km/h" -- frf -i w25.mat --frame rotating --method direct --speed 300 --damping none \
    --freq 1300 --sidebands 3 --tsv && cp run.out hd300.tsv
run_ok "Hill reduced at 300 km/h" -- frf -i w25.mat --frame rotating --speed 300 --damping none --freq $F2 \
    --sidebands 3 --tsv && cp run.out hr300.tsv
dv=$($CHECK equal e0n.tsv e300.tsv) || fail "equal check"
d25=$($CHECK equal hr300.tsv e300.tsv) || fail "equal check"
note "300 km/h, 25 sectors: Hill against the Eulerian frf: $d25 (the speed's effect: $dv)"
below "$d25" 3e-3 && pass || fail "300 km/h: the Hill direct term differs from the Eulerian receptance by $d25"
below "$d25" "$(awk -v a="$dv" 'BEGIN { print a / 100 }')" && pass ||
    fail "300 km/h: the Hill / Eulerian difference $d25 is not small against the speed's effect $dv"
d=$($CHECK equal hd300.tsv hr300.tsv) || fail "equal check"
note "300 km/h: Hill reduced against Hill direct: $d"
below "$d" 3e-4 && pass || fail "300 km/h: the reduced basis differs from the direct solve by $d"
d=$($CHECK sidebands hd300.tsv -3 -2 -1 1 2 3) || fail "sideband check"
below "$d" 1e-10 && pass || fail "300 km/h: sidebands of a perfect wheel (direct): $d"
d=$($CHECK sidebands hr300.tsv -3 -2 -1 1 2 3) || fail "sideband check"
below "$d" 1e-6 && pass || fail "300 km/h: sidebands of a perfect wheel (reduced): $d"

extrude3d -i s.mesh.mat --sectors 49 | assemble --model fe3d -o w49.mat || fail "assemble 49 sectors"
frf -i w49.mat --speed 300 --damping none --freq $F2 --tsv > e49.tsv 2> /dev/null || fail "Eulerian frf, 49 sectors"
frf -i w49.mat --frame rotating --speed 300 --damping none --freq $F2 --tsv > hr49.tsv 2> /dev/null ||
    fail "Hill reduced, 49 sectors"
d49=$($CHECK equal hr49.tsv e49.tsv) || fail "equal check"
note "300 km/h, 49 sectors: Hill reduced against the Eulerian frf: $d49"
below "$d49" "$(awk -v a="$d25" 'BEGIN { print a * 0.85 }')" && pass ||
    fail "the Hill / Eulerian difference does not fall with the sectors: $d25 (25) -> $d49 (49)"

# ---- a 3-lobed wheel turning with the wheel
for a in 1e-4 2e-4; do
    extrude3d -i s.mesh.mat --sectors 24 --perturb rim-radius:3:$a | assemble --model fe3d --asymmetry rotating \
        -o l$a.mat || fail "assemble lobed $a"
    run_ok "Hill reduced, 3 lobes of $a m" -- frf -i l$a.mat --frame rotating --speed 300 $DAMP --freq $F \
        --sidebands 6 --tsv && cp run.out l$a.tsv
done
s3=$($CHECK sidebands l1e-4.tsv -3 3) || fail "sideband check"
so=$($CHECK sidebands l1e-4.tsv -5 -4 -2 -1 1 2 4 5) || fail "sideband check"
note "3 lobes of 0.1 mm: sidebands +-3 Omega up to $s3 of the direct term, the others $so"
below 1e-6 "$s3" && pass || fail "3 lobes: no sideband at 3 Omega ($s3)"
# (at the reduced basis' cyclic accuracy, 1e-7 of the direct term, as on the perfect mesh)
below "$so" "$(awk -v a="$s3" 'BEGIN { print a * 1e-4 }')" && pass ||
    fail "3 lobes: sidebands outside the multiples of 3 Omega: $so (against $s3)"
for p in -3 3; do
    read -r lo hi <<< "$($CHECK ratio l1e-4.tsv l2e-4.tsv $p)" || fail "ratio check"
    note "sideband $p: |H(2A)| / |H(A)| in [$lo, $hi]"
    below 1.94 "$lo" && below "$hi" 2.06 && pass || fail "sideband $p is not proportional to the lobes: [$lo, $hi]"
done
# A stationary asymmetry is not a wheel's that turns: refused.
extrude3d -i s.mesh.mat --sectors 24 --perturb rim-radius:3:1e-4 | assemble --model fe3d --asymmetry stationary \
    -o st.mat || fail "assemble stationary"
expect_exit 2 "^frf: error: frf --frame rotating: the matrices model an asymmetry that stands still" -- \
    frf -i st.mat --frame rotating --speed 300 $DAMP --freq $F --tsv
finish
