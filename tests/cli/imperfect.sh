#!/bin/bash
# The imperfect-wheel study (Makefile.examples `imperfect`, docs/rotating-frame.md §7) on
# narrow speed windows, its physics asserted from imperfect.tsv:
#  (a) the perfect wheel: the h = 2 / h' = 5 backward waves cross exactly in the fixed frame
#      (mactrack: a symmetric crossing, the gap round-off) and in the rotating frame seen from
#      the ground;
#  (b) the 3-lobed wheel (a turning asymmetry, rotating frame): at that crossing the lines
#      still cross, f_a - f_b shifted at second order (x4 when the lobes double), small beside
#      the first-order gap (x2) where the forward waves' rotating-frame frequencies meet, and
#      the shift is the two-mode closed form g^2 / (2 k Omega) of that gap (§6);
#  (c) the perfect wheel on the track: the crossing veers, the gap linear in the contact
#      stiffness (first order: doubling it doubles the gap).
. "$(dirname "$0")/lib.sh"
require profile2mesh extrude3d assemble modes campbell mactrack
command -v make > /dev/null || { echo "FAIL: no make"; exit 1; }
: "${EW_SRC:?EW_SRC must name the source root}"

make -f "$EW_SRC/Makefile.examples" R=r SHARE="$EW_SRC/share/eulerwheel" IMP_BASIS_FMAX=12000 \
    IMP_CROSS_SPEEDS=470:500:2 IMP_VEER_SPEEDS=1090:1106:2 IMP_TRACK_SPEEDS=496:510:2 IMP_CONTACT='1e8 2e8' r/imperfect.tsv > make.out 2>&1 ||
    { fail "make r/imperfect.tsv"; tail -n 15 make.out; finish; }
cp r/imperfect.tsv . 2> /dev/null
[ "$(head -n 1 imperfect.tsv)" = "$(printf 'case\tquantity\tspeed_kmh\tvalue_hz\tnote')" ] && pass || fail "imperfect.tsv: header"
# val CASE QUANTITY-PREFIX [COLUMN]: one row's value (or another column).
val() { awk -F'\t' -v c="$1" -v q="$2" -v k="${3:-4}" '$1 == c && index($2, q) == 1 { print $k; n++ } END { exit n != 1 }' imperfect.tsv; }
# check NAME AWK-CONDITION on x, y, z...: the values given as -v assignments.
check() {
    local name=$1 cond=$2
    shift 2
    awk "$@" "BEGIN { exit !($cond) }" && pass || fail "$name ($*)"
}

# (a)
gap0=$(val perfect "fixed-frame crossing gap") || fail "no perfect-wheel crossing row"
note=$(val perfect "fixed-frame crossing gap" 5)
[ "$note" = "crossing symmetric" ] && pass || fail "(a) the perfect wheel's event is '$note', not a symmetric crossing"
check "(a) the perfect wheel's fixed-frame gap is round-off" 'g < 1e-4' -v g="$gap0"
V=$(val perfect "crossing seen from the ground" 3) || fail "no rotating-frame crossing of the perfect wheel"
g0=$(val perfect "rotating-frame min gap") || fail "no perfect rotating-frame gap"
check "(a) the perfect wheel's rotating-frame lines cross (beside the lobed gap)" 'g < 1e-3 * h' -v g="$g0" -v h="$(val lobes-0.5e-3 "rotating-frame min gap")"
note "perfect wheel: fixed-frame crossing at $(val perfect 'fixed-frame crossing gap' 3) km/h (Eulerian), $V km/h seen from the ground in the rotating frame"

# (b)
d0=$(val perfect "f_a - f_b") || fail "no perfect f_a - f_b"
s1=$(val lobes-0.5e-3 "f_a - f_b") && s2=$(val lobes-1e-3 "f_a - f_b") || fail "no lobed f_a - f_b"
g1=$(val lobes-0.5e-3 "rotating-frame min gap") && g2=$(val lobes-1e-3 "rotating-frame min gap") || fail "no lobed gaps"
p1=$(val lobes-0.5e-3 "two-mode shift") && p2=$(val lobes-1e-3 "two-mode shift") || fail "no two-mode predictions"
for w in lobes-0.5e-3 lobes-1e-3; do
    grep -q "^$w	f_a - f_b seen from the ground	.*its crossing at [0-9.]* km/h" imperfect.tsv && pass ||
        fail "(b) $w: its fixed-frame lines do not cross"
done
check "(b) first-order gap: doubling the lobes doubles it" 'y / x > 1.95 && y / x < 2.05' -v x="$g1" -v y="$g2"
check "(b) the fixed-frame shift is second order: x4 when the lobes double" \
    '(y - z) / (x - z) > 3.8 && (y - z) / (x - z) < 4.2' -v x="$s1" -v y="$s2" -v z="$d0"
check "(b) the shift at the crossing is small beside the gap where the rotating-frame frequencies meet" \
    '(x - z) ^ 2 < (0.05 * g) ^ 2 && (y - z) ^ 2 < (0.05 * h) ^ 2' -v x="$s1" -v y="$s2" -v z="$d0" -v g="$g1" -v h="$g2"
# The two-mode closed form: the lines repel (the sign of f_a - f_b at the perfect crossing
# is that of f_a - f_b where f_a's rotating frequency is below f_b's) by g^2 / (2 k Omega).
check "(b) the shift is the two-mode g^2 / (2 k Omega) of the gap, to 5 %" \
    '((x - z) + p) ^ 2 < (0.05 * p) ^ 2 || ((x - z) - p) ^ 2 < (0.05 * p) ^ 2' -v x="$s1" -v z="$d0" -v p="$p1"
check "(b) the same at twice the lobes" \
    '((x - z) + p) ^ 2 < (0.05 * p) ^ 2 || ((x - z) - p) ^ 2 < (0.05 * p) ^ 2' -v x="$s2" -v z="$d0" -v p="$p2"
note "lobes 0.5 / 1 mm: f_a - f_b at the crossing shifted by $s1 / $s2 Hz (two-mode: $p1 / $p2), rotating-frame gap $g1 / $g2 Hz"

# (c)
k1=$(val contact-1e8 "min gap on the track") && k2=$(val contact-2e8 "min gap on the track") || fail "no contact rows"
check "(c) the contact opens a gap" 'x > 0.1' -v x="$k1"
check "(c) the gap grows with the contact stiffness, linearly (doubling k doubles it)" 'y / x > 1.9 && y / x < 2.1' -v x="$k1" -v y="$k2"
note "on the track: gap $k1 Hz (1e8 N/m), $k2 Hz (2e8 N/m)"
finish
