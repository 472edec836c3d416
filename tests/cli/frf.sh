#!/bin/bash
# frf as users run it: the table's columns and identities (|H|, phase, re, im agree; mobility
# = i w receptance), the container against the table, the contact point by default, the
# peaks of the grid at the Campbell roots of that speed, byte-identical output for 1 and 2
# threads and through a pipe, Models 2 and 3 on the same coarse wheel, and exit codes and
# messages on bad input with nothing left behind.
. "$(dirname "$0")/lib.sh"
require profile2mesh assemble extrude3d modes campbell frf matinfo

profile2mesh --size 35 -o sec.mat 2> make.err || { fail "profile2mesh"; show make.err; finish; }
assemble --harmonics 0:6 -i sec.mat -o axi.mat 2> make.err || { fail "axi matrices"; show make.err; finish; }

COLS=(freq_hz)
for t in rr rt rz tr tt tz zr zt zz; do COLS+=("${t}_mag" "${t}_phase_deg" "${t}_re" "${t}_im"); done

run_ok "frf --tsv at 300 km/h" -- frf --speed 300 --f 100:3000 --ppd 50 --tsv -i axi.mat && cp run.out r300.tsv
header_is r300.tsv "${COLS[@]}"
awk_check "magnitude and phase are those of re + i im; frequencies increase" r300.tsv '
    NR == 1 { next }
    NR > 2 && !($1 > prev) { print "line " NR ": frequency " $1 " after " prev }
    { prev = $1 }
    { for (j = 0; j < 9; j++) { m = $(2 + 4 * j); p = $(3 + 4 * j); re = $(4 + 4 * j); im = $(5 + 4 * j)
        mm = sqrt(re * re + im * im)
        if (m - mm > 1e-8 * m + 1e-30 || mm - m > 1e-8 * m + 1e-30) print "line " NR " term " j ": |H| " m " vs " mm
        if (m > 0) { d = p - atan2(im, re) * 45 / atan2(1, 1); if (d > 180) d -= 360; if (d < -180) d += 360
                     if (d > 1e-4 || d < -1e-4) print "line " NR " term " j ": phase " p } } }'
# The grid: logarithmic, refined on every resonance (more points than 50 per decade give).
n=$(($(grep -c '' r300.tsv) - 1))
[ "$n" -gt 80 ] && pass || fail "the grid was not refined on the resonances ($n points)"

# The resonances in the container are the Campbell roots at that speed (Model 3's own solver).
run_ok "frf container" -- frf --speed 300 --f 100:3000 --ppd 50 -i axi.mat -o r300.mat
kind_is r300.mat frf
matinfo --dump r300.mat > dump.txt 2> /dev/null
campbell --speed 300 --fmax 3200 --tsv -i axi.mat > c300.tsv 2> make.err || { fail "campbell"; show make.err; }
awk -F'\t' 'NR > 1 && $5 > 0 { f = $5 < 0 ? -$5 : $5; if (f > 100 && f < 3000) printf "%.4f\n", f }' c300.tsv | sort -n > roots.txt
frf --speed 300 --f 100:3000 --ppd 50 -i axi.mat -v --tsv 2> v.err > /dev/null
grep -q "resonances in the band" v.err && pass || fail "-v does not report the resonances"
/usr/bin/python3 - r300.mat roots.txt r300.tsv > py.out 2>&1 << 'PY' && pass || { fail "container vs table and Campbell roots"; show py.out; }
import sys, numpy as np, scipy.io as sio
s = sio.loadmat(sys.argv[1])
f = s['freq_hz'].ravel(); H = s['H_re'] + 1j * s['H_im']
t = np.loadtxt(sys.argv[3], skiprows=1)
assert H.shape == (len(f), 9) and t.shape[0] == len(f), "sizes"
assert np.allclose(t[:, 0], f, rtol=1e-9), "frequencies"
for j in range(9):
    re, im = t[:, 3 + 4 * j], t[:, 4 + 4 * j]
    assert np.allclose(re, H[:, j].real, rtol=1e-8, atol=1e-20) and np.allclose(im, H[:, j].imag, rtol=1e-8, atol=1e-20), "term %d" % j
poles = np.sort(s['poles_hz'].ravel()); poles = poles[(poles > 100) & (poles < 3000)]
roots = np.loadtxt(sys.argv[2], ndmin=1)
# every positive Campbell root (forward waves at +f, backward at -f: both are resonances)
roots_all = np.sort(np.abs(roots))
assert len(poles) >= len(roots_all) > 0, "%d poles, %d positive roots" % (len(poles), len(roots_all))
for r in roots_all:
    assert np.min(np.abs(poles - r)) < 1e-4 * r, "root %.4f Hz not a resonance of frf" % r
print("ok", len(poles), "poles")
PY
grep -q "'receptance'\|receptance" dump.txt && pass || fail "the container does not say which quantity"
grep -q "material frame" dump.txt && pass || fail "the container does not say which damping"

# Mobility is i w times the receptance, accelerance -w^2 times.
frf --speed 300 --freq 250,1250 --quantity mobility --tsv -i axi.mat > mob.tsv 2> make.err || fail "mobility"
frf --speed 300 --freq 250,1250 --tsv -i axi.mat > rec.tsv 2> make.err || fail "receptance"
paste rec.tsv mob.tsv > rm.tsv
awk_check "mobility = i w receptance" rm.tsv 'NR == 1 { next } { w = 8 * atan2(1, 1) * $1
    for (j = 0; j < 9; j++) { re = $(4 + 4 * j); im = $(5 + 4 * j); mre = $(41 + 4 * j); mim = $(42 + 4 * j)
      if ((mre + w * im) ^ 2 + (mim - w * re) ^ 2 > 1e-14 * (mre ^ 2 + mim ^ 2) + 1e-60) print "term " j " at " $1 } }'

# Determinism and pipes.
frf --speed 300 --f 100:3000 --ppd 50 --threads 1 -i axi.mat -o t1.mat 2> /dev/null
frf --speed 300 --f 100:3000 --ppd 50 --threads 2 -i axi.mat -o t2.mat 2> /dev/null
same_bytes t1.mat t2.mat "frf with 1 and 2 threads"
assemble --harmonics 0:6 -i sec.mat 2> /dev/null | frf --speed 300 --f 100:3000 --ppd 50 --threads 2 > piped.mat 2> /dev/null
cmp -s <(matinfo --dump piped.mat | grep -v '^command\|history') <(matinfo --dump t2.mat | grep -v '^command\|history') && pass || fail "a pipe and files give different receptances"

# Model 2 against Model 1 (the direct 3-D solve) on the coarse 3-D wheel, at rest, at the
# first 2-diameter resonance: the peak is the mode's, which Model 2 has exactly. (Between
# resonances Model 2 misses the flexibility of the modes above its basis: see docs/formulation.md §11.)
extrude3d --sectors 24 -i sec.mat 2> make.err | assemble --model fe3d -o f3.mat 2>> make.err || fail "fe3d"
modes --fmax 8000 -i f3.mat -o m.mat 2> make.err || fail "modes"
modes --fmax 8000 --tsv -i f3.mat > m.tsv 2> make.err || fail "modes --tsv"
assemble --model modal --basis m.mat -i f3.mat -o mm.mat 2> make.err || fail "modal"
f2=$(awk -F'\t' 'NR > 1 && $3 == 2 { print $2; exit }' m.tsv)
run_ok "frf on Model 2" -- frf --damping hysteretic --eta 2e-3 --freq "$f2" --tsv -i mm.mat && cp run.out m2.tsv
run_ok "frf on Model 1" -- frf --damping hysteretic --eta 2e-3 --freq "$f2" --tsv -i f3.mat && cp run.out m1.tsv
paste m2.tsv m1.tsv > m21.tsv
awk_check "Model 2 vs Model 1 at the 2-diameter resonance ($f2 Hz): axial point receptance" m21.tsv 'NR == 1 { next }
    { d = ($36 - $73) ^ 2 + ($37 - $74) ^ 2; if (d > (1e-3 * $71) ^ 2) print "zz: Model 2 " $34 " Model 1 " $71 }'

# Between resonances the point receptance is mostly the flexibility of the modes above the
# basis: with --residual (the 3-D matrices of the basis) Model 2 = Model 1 within 1 %.
run_ok "frf on Model 2 with --residual" -- frf --speed 300 --damping none --freq 700,900 --residual f3.mat --tsv -i mm.mat && cp run.out m2r.tsv
run_ok "frf on Model 1 at speed" -- frf --speed 300 --damping none --freq 700,900 --tsv -i f3.mat && cp run.out m1s.tsv
paste m2r.tsv m1s.tsv > m21s.tsv
awk_check "Model 2 + residual vs Model 1 between resonances at 300 km/h (rr, zz)" m21s.tsv 'NR == 1 { next }
    { for (j = 0; j < 9; j += 8) { a = 2 + 4 * j; b = a + 37; if ($a - $b > 0.01 * $b || $b - $a > 0.01 * $b) print $1 " Hz term " j ": " $a " vs " $b } }'
expect_exit 2 "--residual does not apply to Model 3 \(axi-matrices\)" -- frf --residual f3.mat -i axi.mat
expect_exit 3 "not the matrices of this basis" -- frf --residual <(assemble --model fe3d -i <(extrude3d --sectors 12 -i sec.mat 2> /dev/null) 2> /dev/null) --freq 500 -i mm.mat

# Bad input.
expect_exit 2 "--f '3000:100'" -- frf --f 3000:100 -i axi.mat
expect_exit 2 "--damping 'foo'" -- frf --damping foo -i axi.mat
expect_exit 2 "needs --eta" -- frf --damping hysteretic -i axi.mat
expect_exit 2 "--eta is the loss factor" -- frf --eta 1e-3 -i axi.mat
expect_exit 2 "unknown family 'bogus'" -- frf --loss bogus:h2=1e-3 -i axi.mat
expect_exit 2 "--freq: frequencies must increase" -- frf --freq 200,100 -i axi.mat
expect_exit 2 "excludes --f" -- frf --freq 200 --f 10:100 -i axi.mat
expect_exit 2 "harmonic 9 is not in" -- frf --harmonics 9 -i axi.mat
expect_exit 2 "modal loss factors need modes" -- frf --method direct -i axi.mat
expect_exit 2 "--point" -- frf --point 0.07,0.4 -i axi.mat
expect_exit 2 "is not on the mesh" -- frf --point 0.07,2.0,0 -i axi.mat
expect_exit 2 "at speed: material damping" -- frf --speed 100 --freq 300 --damping hysteretic --eta 1e-3 -i f3.mat
expect_exit 3 "expected an axi-matrices, fe3d-matrices or modal-matrices|got kind 'section-mesh'" -- frf -i sec.mat
head -c 3000 axi.mat > cut.mat
expect_exit 3 "truncated" -- frf -i cut.mat -o out.mat
no_file out.mat
expect_exit 2 "--method direct: Model 2" -- frf --method direct -i mm.mat -o out.mat
no_file out.mat
finish
