#!/bin/bash
# orbits on rotating-frame roots of Model 1, seen at a point fixed in space
# (docs/rotating-frame.md §5): one ellipse per signed harmonic of the root's field on the
# point's ring, at the fixed-frame frequency |omega + h Omega|.
#  - A perfect wheel (25 sectors: an odd ring, no Nyquist pair): each root has one
#    harmonic, and its frequency and ellipse are those of the fixed-frame (Eulerian) root
#    at the same point, within the discretisation gap between the two models (§3;
#    measured here 6.2e-5 on the frequencies, 1.0e-5 on the ellipses, bound 5e-4).
#  - Model 2 (fixed-frame modes as basis) gives the same rows as Model 1.
#  - A 3-lobed wheel (27 sectors, turning with it): only h0 + 3 j appears in a root, the
#    weights (shares of the point's mean square) and ellipses are those of a DFT of the
#    exported shapes on the contact circle computed here, and the lobes do couple
#    (secondary harmonics listed).
#  - A point off the nodes is refused (the ring carries the harmonics).
. "$(dirname "$0")/lib.sh"
require profile2mesh extrude3d assemble campbell orbits modeshapes
PY=/usr/bin/python3

profile2mesh --size 60 -o s.mat 2> make.err || { fail "profile2mesh"; show make.err; finish; }
extrude3d -i s.mat --sectors 25 2> make.err | assemble --model fe3d -o w.mat 2>> make.err ||
    { fail "fe3d matrices"; show make.err; finish; }
campbell -i w.mat --speed 300 --fmax 800 --frame rotating -o rot.mat 2> make.err ||
    { fail "campbell rotating"; show make.err; finish; }
# Wider in the fixed frame: a forward root is seen above its rotating-frame frequency.
campbell -i w.mat --speed 300 --fmax 900 -o fix.mat 2> make.err || { fail "campbell fixed"; show make.err; finish; }
run_ok "orbits, rotating frame" -- orbits -i rot.mat --roots 1:9 --tsv && cp run.out rot.tsv
run_ok "orbits, fixed frame" -- orbits -i fix.mat --roots 1:9 --tsv && cp run.out fix.tsv
header_is rot.tsv "root	track	speed_kmh	freq_hz	h	direction	harmonic	weight	fixed_freq_hz	fixed_direction	semi_major_m	semi_minor_m	major_r	major_t	major_z	angle_rz_deg	normal_r	normal_t	normal_z	sense"

# (1) One harmonic a root, weight 1.
awk -F'\t' 'NR > 1 { n[$1]++; if ($8 < 1 - 1e-9) bad = 1 } END { for (r in n) if (n[r] != 1) bad = 1; exit bad }' rot.tsv &&
    pass || fail "perfect wheel: a root with more than one harmonic, or a weight below 1"
# Each rotating root (away from 0 Hz: the rigid null space has no defined shape) against the
# fixed-frame root nearest its fixed-frame frequency: frequency, semi-axes, major axis, sense.
gap=$(awk -F'\t' 'FNR == 1 { next }
    NR == FNR { if ($4 > 1) { m++; f[m] = $4; a[m] = $7; b[m] = $8; r[m] = $9; t[m] = $10; z[m] = $11; s[m] = $16 } next }
    $9 > 1 {
        best = 0; for (i = 1; i <= m; i++) if (!best || (f[i] - $9) ^ 2 < (f[best] - $9) ^ 2) best = i
        e = (f[best] - $9) / $9; e = e < 0 ? -e : e; if (e > ef) ef = e
        for (k = 0; k < 5; k++) {
            d = k == 0 ? a[best] - $11 : k == 1 ? b[best] - $12 : k == 2 ? r[best] - $13 : k == 3 ? t[best] - $14 : z[best] - $15
            d = (d < 0 ? -d : d) / (k < 2 ? $11 : 1); if (d > eo) eo = d
        }
        if (s[best] != $20) { print "sense"; exit }
        n++
    }
    END { if (n < 4) print "few"; else printf "%.2e %.2e\n", ef, eo }' fix.tsv rot.tsv)
read -r gf go <<< "$gap"
note "perfect wheel, rotating vs fixed frame at the contact point: frequency $gf, ellipse $go (relative)"
awk -v a="$gf" -v b="$go" 'BEGIN { exit !(a ~ /^[0-9.e+-]+$/ && b ~ /^[0-9.e+-]+$/ && a + 0 <= 5e-4 && b + 0 <= 5e-4) }' &&
    pass || fail "perfect wheel: rotating-frame orbits differ from the fixed frame's ($gap)"

# Model 2 on the fixed-frame modes below 4 kHz, rotating frame: the same rows (another
# solver of the same problem; measured 1.2e-6 on the frequencies, 8.3e-5 on the ellipses).
modes -i w.mat --fmax 4000 -o m.mat 2> make.err && assemble --model modal --basis m.mat -i w.mat -o mm.mat 2>> make.err &&
    campbell -i mm.mat --speed 300 --fmax 800 --frame rotating -o mrot.mat 2>> make.err ||
    { fail "Model 2 rotating"; show make.err; finish; }
run_ok "orbits, Model 2 rotating" -- orbits -i mrot.mat --roots 1:9 --tsv && cp run.out mrot.tsv
g2=$(awk -F'\t' 'FNR == 1 { next }
    NR == FNR { if ($9 > 1) { m++; f[m] = $9; a[m] = $11; b[m] = $12; h[m] = $7; s[m] = $20 } next }
    $9 > 1 {
        best = 0; for (i = 1; i <= m; i++) if (!best || (f[i] - $9) ^ 2 < (f[best] - $9) ^ 2) best = i
        e = (f[best] - $9) / $9; e = e < 0 ? -e : e; if (e > ef) ef = e
        d = a[best] - $11; d = (d < 0 ? -d : d) / $11; if (d > eo) eo = d
        d = b[best] - $12; d = (d < 0 ? -d : d) / $11; if (d > eo) eo = d
        if (h[best] != $7 || s[best] != $20) { print "label"; exit }
        n++
    }
    END { if (n < 4) print "few"; else printf "%.2e %.2e\n", ef, eo }' rot.tsv mrot.tsv)
read -r mf mo <<< "$g2"
note "Model 2 against Model 1, rotating frame, at the contact point: frequency $mf, ellipse $mo"
awk -v a="$mf" -v b="$mo" 'BEGIN { exit !(a ~ /^[0-9.e+-]+$/ && b ~ /^[0-9.e+-]+$/ && a + 0 <= 1e-4 && b + 0 <= 1e-3) }' &&
    pass || fail "Model 2 rotating-frame orbits differ from Model 1's ($g2)"

# (2) A 3-lobed wheel turning with its asymmetry.
extrude3d -i s.mat --sectors 27 --perturb rim-radius:3:1e-3 2> make.err |
    assemble --model fe3d --asymmetry rotating -o p.mat 2>> make.err || { fail "lobed matrices"; show make.err; finish; }
campbell -i p.mat --speed 300 --fmax 800 --frame rotating -o prot.mat 2> make.err ||
    { fail "campbell lobed"; show make.err; finish; }
run_ok "orbits, lobed wheel" -- orbits -i prot.mat --roots 1:9 --tsv && cp run.out lobed.tsv
# Rows of a root come largest weight first: h0 is its first row's harmonic.
awk -F'\t' 'NR > 1 { if (!($1 in h0)) h0[$1] = $7; d = $7 - h0[$1]; if (d % 3 != 0) bad = 1; if (n[$1]++) sec++ }
    END { exit bad || sec < 4 }' lobed.tsv &&
    pass || fail "lobed wheel: a harmonic outside its root's class mod 3, or no coupling"
# The weights and ellipses against a computation of their own from the shapes as modeshapes
# exports them (the nodes' displacements, not lib/analysis/orbit's ring interpolation): on
# the contact circle (the VTU's contact_nodes, 27 nodes, P the one at theta = 0) the
# cylindrical components' DFT C_h = (1 / Nr) sum_a e^{-i h beta_a} c_a; the weight of h is
# |C_h|^2 / sum |C_h|^2 and its ellipse the singular values of [Re C_h, Im C_h] (scale-free:
# the axis ratio, and the semi-major axis relative to the root's first row, since the two
# files scale the root differently). Double-precision sums of the same field: the weights
# agree to 1e-6 (measured 2.2e-10), the ellipses to 1e-5 (the .tsv's 7 digits; measured
# 2.8e-7); a harmonic the DFT finds at 1.01e-6 or more must be listed. The lobes' +-3 terms
# (1.129e-5 and 1.118e-5 in root 3) tell a sign of h or of theta apart by 1 %.
$PY -c 'import meshio' 2> /dev/null || fail "$PY has no meshio"
cat > orbit_dft.py << 'PYEOF'
import sys, math, meshio, numpy as np
m = meshio.read(sys.argv[1]); rows = [l.rstrip('\n').split('\t') for l in open(sys.argv[2])][1:]
ring = np.flatnonzero(m.point_data['contact_nodes'] > 0)
P = m.points[ring]; beta = np.arctan2(P[:, 1], P[:, 0]); Nr = len(ring)
assert Nr % 2 == 1 and np.abs(beta).min() < 1e-12, 'an odd ring through theta = 0 expected'
h = np.arange(-(Nr // 2), Nr // 2 + 1)
E = np.exp(-1j * np.outer(h, beta)) / Nr
c, s = np.cos(beta), np.sin(beta)
worst, count, bad = [0.0, 0.0], 0, []
for num in sorted({int(r[0]) for r in rows}):
    name = [n[:-3] for n in m.point_data if n.startswith('root_%02d_' % num) and n.endswith('_re')]
    assert len(name) == 1, 'root %d: %s' % (num, name)
    u = m.point_data[name[0] + '_re'][ring] + 1j * m.point_data[name[0] + '_im'][ring]
    C = E @ np.column_stack([c * u[:, 0] + s * u[:, 1], -s * u[:, 0] + c * u[:, 1], u[:, 2]])  # C_h (r, t, z)
    e = (np.abs(C) ** 2).sum(axis=1); wts = e / e.sum()
    # The ellipse of term h: the singular values of [Re C_h, Im C_h] (theta_P = 0).
    ax = [np.linalg.svd(np.column_stack([v.real, v.imag]), compute_uv=False) for v in C]
    mine = dict(zip(h.tolist(), zip(wts, ax)))
    mine_rows = [r for r in rows if int(r[0]) == num]
    a0 = mine[int(mine_rows[0][6])][1][0]; r0 = float(mine_rows[0][10])
    for r in mine_rows:
        hh, w, a, b = int(r[6]), float(r[7]), float(r[10]), float(r[11])
        if hh not in mine: bad.append('root %d h %d not a harmonic of the ring' % (num, hh)); continue
        mw, (ma, mb) = mine[hh]
        ew = abs(w - mw) / mw; eo = max(abs(a / r0 - ma / a0) / (ma / a0), abs(b / a - mb / ma))
        worst = [max(worst[0], ew), max(worst[1], eo)]; count += 1
        if ew > 1e-6 or eo > 1e-5: bad.append('root %d h %d: weight %g semi-axes %g %g, by the DFT %g, %g %g' % (num, hh, w, a / r0, b / a, mw, ma / a0, mb / ma))
    listed = {int(r[6]) for r in mine_rows}
    bad += ['root %d h %d: weight %.3e by the DFT, not listed' % (num, hh, mine[hh][0]) for hh in mine if hh not in listed and mine[hh][0] >= 1.01e-6]
print('\n'.join(bad[:5]) if bad else '%d %.2e %.2e' % (count, worst[0], worst[1]))
PYEOF
run_ok "modeshapes, lobed wheel" -- modeshapes -i prot.mat --modes 1:9 -o p.vtu
dft=$($PY orbit_dft.py p.vtu lobed.tsv 2> py.err) || { fail "the DFT of the lobed wheel's shapes on the contact circle"; show py.err; }
note "lobed wheel: rows against the DFT on the contact circle: $dft (rows, largest gap on the weights, on the ellipses)"
awk -v a="$dft" 'BEGIN { exit !(split(a, f, " ") == 3 && f[1] >= 15 && f[2] ~ /^[0-9.e+-]+$/ && f[3] ~ /^[0-9.e+-]+$/) }' && pass ||
    fail "lobed wheel: the orbits' weights or ellipses are not those of the DFT on the contact circle: $dft"
note "lobed wheel: $(awk -F'\t' 'NR > 1 && $8 < 0.5' lobed.tsv | wc -l) secondary harmonics in 9 roots"

# The container carries the same rows.
run_ok "orbits container" -- orbits -i prot.mat --roots 1:9 -o o.mat && pass
run_ok "matinfo" -- matinfo o.mat
for v in harmonic weight fixed_freq_hz fixed_direction; do
    grep -q "^$v " run.out && pass || fail "orbits container: no variable $v"
done

# Off the nodes: the ring interpolation needs P on a ring of nodes.
expect_exit 2 "^orbits: error: --point is not a node of the mesh; .*ring of nodes" -- \
    orbits -i rot.mat --roots 1 --point 0.07,0.4265,7 --tsv
finish
