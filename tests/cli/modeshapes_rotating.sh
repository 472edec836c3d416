#!/bin/bash
# modeshapes of rotating-frame roots (docs/rotating-frame.md §5): the shape is in the frame
# turning with the wheel, the file says so (names, the VTU's note, the .tsv header), and each
# root carries what a fixed observer sees of it: its share per signed harmonic and the
# frequency |omega_rot + h Omega| that share is seen at (VTU field data).
#  - A perfect wheel (Model 1, 25 sectors): one share a root, weight 1, seen at the frequency
#    of the Eulerian root of the same harmonic and direction (campbell in the fixed frame,
#    another model of the same wheel: the §3 gap, measured 6.2e-5; bound 5e-4). Model 2 (the
#    fixed-frame modes below 4 kHz as basis) gives the same shares.
#  - Model 3: a root of one harmonic, seen at the fixed-frame root's frequency (the identity;
#    the two frames of Model 3 agree to the solver's precision).
#  - A 3-lobed wheel (27 sectors, turning with it): only h0 + 3 j in a root, and the shares
#    those of a DFT of the exported shapes computed here (not the library's ring transform).
#  - A fixed-frame container: no shares, no 'rotating' in the names.
. "$(dirname "$0")/lib.sh"
require profile2mesh extrude3d assemble modes campbell modeshapes
PY=/usr/bin/python3
$PY -c 'import meshio' 2> /dev/null || { fail "$PY has no meshio"; finish; }

# The shares of a VTU's field data as rows: name harmonic weight fixed_freq_hz fixed_direction
# (meshio: what a reader of the file gets), largest first as written.
cat > shares.py << 'PYEOF'
import sys, meshio
m = meshio.read(sys.argv[1])
names = sorted({k[:-len('_harmonic')] for k in m.field_data if k.endswith('_harmonic')})
print('name\tharmonic\tweight\tfixed_freq_hz\tfixed_direction')
for n in names:
    d = m.field_data
    for h, w, f, s in zip(d[n + '_harmonic'], d[n + '_weight'], d[n + '_fixed_freq_hz'], d[n + '_fixed_direction']):
        print('%s\t%d\t%.9e\t%.6f\t%d' % (n, h, w, f, s))
PYEOF
shares() { $PY shares.py "$1" > "$2" 2> py.err || { fail "reading the field data of $1"; show py.err; }; }

profile2mesh --size 60 -o s.mat 2> make.err || { fail "profile2mesh"; show make.err; finish; }
extrude3d -i s.mat --sectors 25 2> make.err | assemble --model fe3d -o w.mat 2>> make.err ||
    { fail "fe3d matrices"; show make.err; finish; }
campbell -i w.mat --speed 300 --fmax 800 --frame rotating -o rot.mat 2> make.err ||
    { fail "campbell rotating"; show make.err; finish; }
# Wider in the fixed frame: a forward root is seen above its rotating-frame frequency.
campbell -i w.mat --speed 300 --fmax 900 --tsv > fix.tsv 2> make.err || { fail "campbell fixed"; show make.err; finish; }

run_ok "modeshapes, rotating frame" -- modeshapes -i rot.mat -o rot.vtu
shares rot.vtu rot.shares
# Every root's fields are named for the frame, and each has shares.
awk_check "names of the rotating frame" rot.shares 'NR > 1 && $1 !~ /^root_[0-9]+_300kmh_rotating_[0-9.]+Hz_h[0-9]+_/ { print }'
[ "$(awk -F'\t' 'NR > 1 { n[$1] } END { print length(n) }' rot.shares)" = 9 ] && pass ||
    fail "expected shares for the 9 roots: $(head -3 rot.shares)"
grep -q "^modeshapes, frame rotating: each root's shape is in the frame turning with the wheel" rot.vtu && pass ||
    fail "the VTU does not say its shapes are in the rotating frame"
# (1) One share a root, weight 1.
awk_check "perfect wheel: one share of weight 1 a root" rot.shares \
    'NR > 1 { n[$1]++; if ($3 < 1 - 1e-9) print "weight", $0 } END { for (r in n) if (n[r] != 1) print r, n[r], "shares" }'
# Each share (away from 0 Hz) against the fixed-frame root nearest its frequency: the same
# harmonic |h| and direction, the frequency within the gap between the two models.
compare_fixed() {  # compare_fixed SHARES FIXED_TSV: prints the largest relative gap, or a problem
    awk -F'\t' 'FNR == 1 { next }
        NR == FNR { if ($5 > 1) { m++; f[m] = $5; h[m] = $3; d[m] = $4 } next }
        $4 > 1 {
            best = 0; for (i = 1; i <= m; i++) if (!best || (f[i] - $4) ^ 2 < (f[best] - $4) ^ 2) best = i
            e = (f[best] - $4) / $4; e = e < 0 ? -e : e; if (e > g) g = e
            dir = $5 > 0 ? "forward" : $5 < 0 ? "backward" : "standing"
            if (h[best] != ($2 < 0 ? -$2 : $2) || d[best] != dir) { print "label", $0, h[best], d[best]; exit }
            n++
        }
        END { if (n < 4) print "few"; else printf "%.2e\n", g }' "$2" "$1"
}
gap=$(compare_fixed rot.shares fix.tsv)
note "perfect wheel: fixed-frame frequency of the share against the Eulerian root: $gap (relative)"
awk -v a="$gap" 'BEGIN { exit !(a ~ /^[0-9.e+-]+$/ && a + 0 <= 5e-4) }' && pass ||
    fail "perfect wheel: the shares are not seen at the Eulerian roots ($gap)"

# The .tsv surface of one root carries the same share in its header; the glTF names the frame.
run_ok "modeshapes .tsv, rotating frame" -- modeshapes -i rot.mat --modes 9 -o r9.tsv
grep -q "^# title: root 9: 300 km/h, rotating frame [0-9.]* Hz" r9.tsv && pass || fail "the .tsv title does not name the frame"
grep -q "^# frame: rotating: each root's shape is in the frame turning with the wheel" r9.tsv && pass ||
    fail "the .tsv header does not say the shape is in the rotating frame"
[ "$(sed -n 's/^# share: \(-\{0,1\}[0-9]\)\t\([^\t]*\)\t\([^\t]*\)\t.*/\1 \2 \3/p' r9.tsv)" = \
  "$(awk -F'\t' '$1 ~ /^root_09_/ { print $2, $3, $4 }' rot.shares)" ] && pass ||
    fail "the .tsv share differs from the VTU's: $(grep '^# share' r9.tsv | tail -1)"
run_ok "modeshapes .gltf, rotating frame" -- modeshapes -i rot.mat --modes 8:9 -o r.gltf
grep -q '"targetNames": \["root_08_300kmh_rotating_[0-9.]*Hz_h2_backward_[a-z]*", "root_09_300kmh_rotating_' r.gltf && pass ||
    fail "the glTF morph targets do not name the frame: $(grep -o '"targetNames": [^]]*' r.gltf)"
# ... and notes each target's share, as the VTU's field data.
note9=$(awk -F'\t' '$1 ~ /^root_09_/ { printf "h %d, weight %.6g, at %s Hz %s", $2, $3, $4, ($5 > 0 ? "forward" : $5 < 0 ? "backward" : "standing") }' rot.shares)
grep -qF "\"rotating frame; seen from the ground: $note9\"]" r.gltf && pass ||
    fail "the glTF's note of root 9 is not '$note9': $(grep -o '"targetNotes": [^]]*' r.gltf)"

# Model 2 on the fixed-frame modes below 4 kHz, rotating frame: the same shares.
modes -i w.mat --fmax 4000 -o m.mat 2> make.err && assemble --model modal --basis m.mat -i w.mat -o mm.mat 2>> make.err &&
    campbell -i mm.mat --speed 300 --fmax 800 --frame rotating -o mrot.mat 2>> make.err ||
    { fail "Model 2 rotating"; show make.err; finish; }
run_ok "modeshapes, Model 2 rotating" -- modeshapes -i mrot.mat -o mrot.vtu
shares mrot.vtu mrot.shares
g2=$(awk -F'\t' 'FNR == 1 { next } NR == FNR { k[FNR] = $2; w[FNR] = $3; f[FNR] = $4; n1++; next }
    { if (k[FNR] != $2 || (w[FNR] - $3) ^ 2 > 1e-18) { print "share", $0; exit }
      if ($4 > 1) { e = (f[FNR] - $4) / $4; e = e < 0 ? -e : e; if (e > g) g = e } n2++ }
    END { if (n1 != n2 || n2 < 9) print "rows", n1, n2; else printf "%.2e\n", g }' rot.shares mrot.shares)
note "Model 2 against Model 1, fixed-frame frequencies of the shares: $g2"
awk -v a="$g2" 'BEGIN { exit !(a ~ /^[0-9.e+-]+$/ && a + 0 <= 1e-4) }' && pass || fail "Model 2's shares differ from Model 1's ($g2)"

# (2) Model 3: one harmonic a root, seen where the fixed-frame root is.
assemble -i s.mat --harmonics 0:3 -o a.mat 2> make.err &&
    campbell -i a.mat --speed 300 --fmax 1500 --frame rotating -o arot.mat 2>> make.err &&
    campbell -i a.mat --speed 300 --fmax 1800 --tsv > afix.tsv 2>> make.err || { fail "Model 3 campbell"; show make.err; finish; }
run_ok "modeshapes, Model 3 rotating" -- modeshapes -i arot.mat --sectors 24 -o arot.vtu
shares arot.vtu arot.shares
awk_check "Model 3: one share of weight 1 a root" arot.shares \
    'NR > 1 { n[$1]++; if ($3 != 1) print "weight", $0 } END { if (length(n) < 10) print "roots", length(n); for (r in n) if (n[r] != 1) print r }'
g3=$(compare_fixed arot.shares afix.tsv)
note "Model 3: fixed-frame frequency of the share against the fixed-frame root: $g3"
awk -v a="$g3" 'BEGIN { exit !(a ~ /^[0-9.e+-]+$/ && a + 0 <= 1e-8) }' && pass || fail "Model 3: the shares are not at the fixed-frame roots ($g3)"

# (3) A 3-lobed wheel turning with its asymmetry: its shares against their own DFT.
extrude3d -i s.mat --sectors 27 --perturb rim-radius:3:1e-3 2> make.err |
    assemble --model fe3d --asymmetry rotating -o p.mat 2>> make.err || { fail "lobed matrices"; show make.err; finish; }
campbell -i p.mat --speed 300 --fmax 800 --frame rotating -o prot.mat 2> make.err &&
    campbell -i p.mat --speed 300 --fmax 800 --frame rotating --harmonic-content > hc.tsv 2>> make.err ||
    { fail "campbell lobed"; show make.err; finish; }
run_ok "modeshapes, lobed wheel" -- modeshapes -i prot.mat -o p.vtu
shares p.vtu p.shares
# Shares of a root come largest first: h0 is its first row's harmonic.
awk_check "lobed wheel: only h0 + 3 j, the weights summing to 1, and coupling" p.shares \
    'NR > 1 { if (!($1 in h0)) h0[$1] = $2; if (($2 - h0[$1]) % 3 != 0) print "class", $0; w[$1] += $3; if (n[$1]++) sec++ }
     END { for (r in w) if ((w[r] - 1) ^ 2 > 1e-16) print r, "sum", w[r]; if (sec < 4) print "secondary shares:", sec }'
# The shares against a computation of their own from what the VTU holds (not the ring
# transform of lib/analysis): the points' angles give the stations, the hexahedra's edges
# between stations the rings, the rings' mean (r, z) the section (the lobes average out on
# 27 stations) and its HRZ-lumped masses int N_a N_b r dA (2 x 2 Gauss, docs/rotating-frame.md
# §5: "lumped section masses"); each root's _re + i _im turned into (u_r, u_t, u_z) and its
# DFT over the stations taken directly, content exp(i h theta) with h signed in (-N/2, N/2].
# Both are double-precision sums of the same energies: they agree to 1e-6 of a share + 1e-15
# (measured 7e-11). A sign of h, a component, a ring or a weight wrong moves the lobed
# wheel's +-3 shares (9.97e-6 and 9.93e-6 in root 3) apart by 4e-3 or more.
cat > shares_dft.py << 'PYEOF'
import sys, math, meshio, numpy as np
m = meshio.read(sys.argv[1]); N = int(sys.argv[2])
P = m.points
# Stations from the coordinates: the rim-radius lobes move nodes radially only.
th = np.arctan2(P[:, 1], P[:, 0])
k = np.rint(th * N / (2 * math.pi)).astype(int) % N
off = np.angle(np.exp(1j * (th - 2 * math.pi * k / N)))
assert np.abs(off).max() < 1e-9, 'a node off the stations: %g rad' % np.abs(off).max()
r = np.hypot(P[:, 0], P[:, 1]); z = P[:, 2]
# Rings: a hexahedron's edges between its two stations join the same section node's nodes
# (union-find over them); each ring must hold one node per station.
hexes = m.cells_dict['hexahedron']
up = list(range(len(P)))
def root(a):
    while up[a] != a: up[a] = up[up[a]]; a = up[a]
    return a
for c in hexes:
    for i in range(4):
        a, b = c[i], c[i + 4]
        assert (k[b] - k[a]) % N in (1, N - 1), 'hexahedron edge within a station'
        up[root(a)] = root(b)
roots = sorted({root(a) for a in range(len(P))}); S = len(roots)
ring = np.array([roots.index(root(a)) for a in range(len(P))])
assert len(P) == N * S and all(sorted(k[ring == j]) == list(range(N)) for j in range(S)), 'rings not one node a station'
idx = np.zeros((N, S), dtype=int); idx[k, ring] = np.arange(len(P))
# The section: mean (r, z) over each ring (the cos(3 theta) lobes average out on 27 stations),
# its Q4s the station-0 faces of the first sector's hexahedra.
rs = r[idx].mean(axis=0); zs = z[idx].mean(axis=0)
w = np.zeros(S)
g = 1 / math.sqrt(3)
for c in hexes:
    if set(k[c]) != {0, 1}: continue
    q = [ring[a] for a in c if k[a] == 0]
    if len(q) != 4: continue
    # HRZ: the diagonal of the section's consistent mass int N_a N_b r dA (2 x 2 Gauss),
    # scaled to the element's mass.
    mm = np.zeros((4, 4))
    for xi in (-g, g):
        for eta in (-g, g):
            Nn = 0.25 * np.array([(1 - xi) * (1 - eta), (1 + xi) * (1 - eta), (1 + xi) * (1 + eta), (1 - xi) * (1 + eta)])
            dxi = 0.25 * np.array([-(1 - eta), 1 - eta, 1 + eta, -(1 + eta)])
            deta = 0.25 * np.array([-(1 - xi), -(1 + xi), 1 + xi, 1 - xi])
            J = abs(dxi @ rs[q] * (deta @ zs[q]) - deta @ rs[q] * (dxi @ zs[q]))
            mm += np.outer(Nn, Nn) * (Nn @ rs[q]) * J
    w[q] += np.diag(mm) * mm.sum() / np.trace(mm)
assert (w > 0).all(), 'a section node without mass'
t = 2 * math.pi * np.arange(N) / N
h = np.array([j if 2 * j <= N else j - N for j in range(N)])
E = np.exp(-1j * np.outer(h, t))   # row h: content exp(i h theta)
d = m.field_data
names = sorted({n[:-len('_harmonic')] for n in d if n.endswith('_harmonic')})
worst, count, bad = 0.0, 0, []
for n in names:
    u = m.point_data[n + '_re'] + 1j * m.point_data[n + '_im']
    ux, uy, uz = u[idx, 0], u[idx, 1], u[idx, 2]
    c, s = np.cos(t)[:, None], np.sin(t)[:, None]
    e = np.zeros(N)
    for comp in (c * ux + s * uy, -s * ux + c * uy, uz):
        e += (np.abs(E @ comp) ** 2) @ w
    e /= e.sum()
    mine = {int(hh): ee for hh, ee in zip(h, e)}
    listed = dict(zip((int(x) for x in d[n + '_harmonic']), d[n + '_weight']))
    for hh, ee in mine.items():
        if hh in listed:
            err = abs(listed[hh] - ee) / ee; worst = max(worst, err); count += 1
            if abs(listed[hh] - ee) > 1e-6 * ee + 1e-15: bad.append('%s h %d: %.9e listed, %.9e by the DFT' % (n, hh, listed[hh], ee))
        elif ee >= 1.01e-10: bad.append('%s h %d: %.3e by the DFT, not listed' % (n, hh, ee))
    bad += ['%s h %d listed, not a harmonic of the ring' % (n, hh) for hh in listed if hh not in mine]
print('\n'.join(bad[:5]) if bad else '%d %.2e' % (count, worst))
PYEOF
dft=$($PY shares_dft.py p.vtu 27 2> py.err) || { fail "the DFT of the lobed wheel's shapes"; show py.err; }
note "lobed wheel: the shares against the DFT of the exported shapes: $dft (shares compared, largest relative gap)"
awk -v a="$dft" 'BEGIN { exit !(split(a, f, " ") == 2 && f[1] >= 20 && f[2] ~ /^[0-9.e+-]+$/) }' && pass ||
    fail "lobed wheel: the field data's shares are not the DFT of the shapes: $dft"
# Each share's frequency |f_rot + h Omega / 2 pi| and direction (exp(i (h theta - 2 pi f t))
# travels towards +theta when f / h > 0) from its root's frequency and the speed
# (campbell --harmonic-content: the root's columns, not its shares).
awk_check "lobed wheel: each share's fixed-frame frequency and direction from its root's" p.shares \
    'BEGIN { while ((getline l < "hc.tsv") > 0) if (m++) { split(l, a, "\t"); f_rot[a[3]] = a[6]; Om = a[2] } }
     NR > 1 { split($1, r, "_"); k = r[2] + 0; if (!(k in f_rot)) { print "no root", $0; next }
              f = f_rot[k] + $2 * Om / (2 * 3.141592653589793); d = ($2 == 0 || f == 0) ? 0 : f / $2 > 0 ? 1 : -1
              f = f < 0 ? -f : f; if ((f - $4) ^ 2 > 1e-10 || d != $5) print "share", $0, "expected", f, d; n++ }
     END { if (n < 20) print "rows:", n }'
note "lobed wheel: $(awk -F'\t' 'NR > 1 && $3 < 0.5' p.shares | wc -l) secondary shares in 9 roots"

# (4) The fixed frame: no shares, names without the frame.
campbell -i w.mat --speed 300 --fmax 800 -o fix.mat 2> make.err || { fail "campbell fixed container"; show make.err; finish; }
run_ok "modeshapes, fixed frame" -- modeshapes -i fix.mat -o fix.vtu
! grep -q "FieldData\|rotating" fix.vtu && pass || fail "a fixed-frame VTU carries shares or names the rotating frame"
finish
