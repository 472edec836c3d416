#!/bin/bash
# modeshapes as users run it, on a coarse wheel: the VTU read back by meshio with every field
# equal to the container's shapes (Model 1 modes and roots, Model 2 roots Phi z, Model 3 modes
# revolved, recomputed here from the real form, a wheelset's with wedges at the axis), the glTF's morph targets, the gnuplot table
# and its PNG, --track, and one-line errors that leave nothing behind.
. "$(dirname "$0")/lib.sh"
require profile2mesh extrude3d assemble modes campbell mactrack modeshapes matinfo
PY=/usr/bin/python3
$PY -c 'import meshio, scipy.io' 2> /dev/null || { fail "$PY has no meshio/scipy"; finish; }

profile2mesh --size 35 -o sec.mat 2> make.err || { fail "profile2mesh"; show make.err; finish; }
extrude3d --sectors 24 -i sec.mat -o solid.mat 2> make.err || { fail "extrude3d"; show make.err; finish; }
assemble --model fe3d -i solid.mat -o f3.mat 2> make.err || { fail "fe3d matrices"; show make.err; finish; }
modes --fmax 3000 -i f3.mat -o m.mat 2> make.err || { fail "modes fe3d"; show make.err; finish; }
assemble --harmonics 0:3 -i sec.mat -o axi.mat 2> make.err || { fail "axi matrices"; show make.err; finish; }
modes --fmax 3000 -i axi.mat -o ma.mat 2> make.err || { fail "modes axi"; show make.err; finish; }
campbell --speed 100 --fmax 800 --no-sturm -i f3.mat -o c1.mat 2> make.err || { fail "campbell fe3d"; show make.err; finish; }
assemble --model modal --basis m.mat -i f3.mat -o mm.mat 2> make.err || { fail "modal matrices"; show make.err; finish; }
campbell --speed 0:100:50 --fmax 1500 -i mm.mat -o c2.mat 2> make.err || { fail "campbell modal"; show make.err; finish; }
mactrack -i c2.mat -o t2.mat 2> make.err || { fail "mactrack"; show make.err; finish; }
campbell --speed 100 --fmax 1500 -i axi.mat -o c3.mat 2> make.err || { fail "campbell axi"; show make.err; finish; }

# check.py TASKS: each line 'DESC|VTU|MAT|MODEL|NUMBERS[|SCALE]' (NUMBERS 3,7,9, or track:N for
# the roots of track N): every shape field of the VTU against the container, recomputed here
# (Model 3 revolved by hand from the real form); prints 'DESC: problem' lines. One Python
# for all the checks: its start-up is most of this script's time.
cat > check.py << 'PYEOF'
import sys, re
import numpy as np, meshio, scipy.io
from scipy.spatial import cKDTree

def check(vtu, mat, model, numbers, scale=None):
    m = meshio.read(vtu)
    f = scipy.io.loadmat(mat)
    if numbers.startswith('track:'):
        t = f['root_track'].ravel()
        numbers = [k + 1 for k in range(len(t)) if t[k] == int(numbers[6:])]
        if not numbers: return ['the track has no roots']
    else:
        numbers = [int(x) for x in numbers.split(',')]
    R = np.hypot(m.points[:, 0], m.points[:, 1]).max()
    scale = float(scale) if scale else 0.05 * R
    bad = []
    X = f['X']
    Xi = f['Xi'] if 'Xi' in f else np.zeros_like(X)
    if model == 'modal':
        X, Xi = f['Phi'] @ X, f['Phi'] @ Xi
    campbell = 'root_omega' in f
    if model == 'axi':
        # Each 3-D node is the section node at its (z, r) (the axis nodes of a wheelset
        # too, shared by every sector), at angle node_theta.
        th = np.ravel(m.point_data['node_theta'])
        P = m.points
        d, a = cKDTree(f['mesh_nodes']).query(np.stack([P[:, 2], np.hypot(P[:, 0], P[:, 1])], 1))
        if d.max() > 1e-9: bad.append('a 3-D node is %.3g m from every section node' % d.max())
        h = (f['root_h'] if campbell else f['h']).ravel()
        def shape(k):
            V = X[:, k].reshape(-1, 3)[a]
            e = np.exp(1j * h[k] * th)
            W = np.stack([V[:, 0] * e, 1j * V[:, 1] * e, V[:, 2] * e], 1)
            if campbell:
                if f['root_omega'].ravel()[k] < 0: W = W.conj()
            elif h[k] == 0:
                W = V.astype(complex)
            else:
                W = W.real.astype(complex)
            c, s = np.cos(th), np.sin(th)
            return np.stack([c * W[:, 0] - s * W[:, 1], s * W[:, 0] + c * W[:, 1], W[:, 2]], 1)
    else:
        def shape(k): return (X[:, k] + 1j * Xi[:, k]).reshape(-1, 3)
    names = [k for k in m.point_data if k not in ('tread_nodes', 'flange_back_nodes', 'contact_nodes', 'node_theta')]
    want = len(numbers) * (3 if campbell else 2)
    if len(names) != want: bad.append('%d shape fields, expected %d: %s' % (len(names), want, names[:6]))
    prefix = 'root' if campbell else 'mode'
    pat = r'root_\d+_[0-9.]+kmh_[0-9.]+Hz_h-?\d+_(forward|backward|standing)_(axial|radial|circumferential|rigid)$' if campbell \
        else r'mode_\d+_[0-9.]+Hz_h\d+_(axial|radial|circumferential|rigid|axle-[a-z]+)$'
    for k in numbers:
        base = [nm for nm in names if re.match(r'%s_0*%d_' % (prefix, k), nm) and nm.endswith('_mag')]
        if len(base) != 1: bad.append('no single %s %d _mag field in %s' % (prefix, k, names[:6])); continue
        name = base[0][:-4]
        if not re.match(pat, name): bad.append('name ' + name)
        x = shape(k - 1)
        if campbell:
            u = m.point_data[name + '_re'] + 1j * m.point_data[name + '_im']
        else:
            u = m.point_data[name].astype(complex)
            x = x.real.astype(complex)
        # One positive real factor maps the container's shape onto the field.
        c = np.vdot(x.ravel(), u.ravel()) / np.vdot(x.ravel(), x.ravel())
        if abs(c.imag) > 1e-9 * abs(c) or c.real <= 0: bad.append('%s: factor %s is not positive real' % (name, c))
        err = np.abs(u - c.real * x).max()
        if err > 1e-9 * scale: bad.append('%s: differs from the container by %.3g m' % (name, err))
        mag = np.ravel(m.point_data[name + '_mag'])
        if campbell:  # the orbit's semi-major axis at every node
            P = (u.real ** 2).sum(1); Q = (u.imag ** 2).sum(1); S = (u.real * u.imag).sum(1)
            smaj = np.sqrt(0.5 * (P + Q) + np.hypot(0.5 * (P - Q), S))
        else:
            smaj = np.linalg.norm(u.real, axis=1)
        if np.abs(mag - smaj).max() > 1e-9 * scale: bad.append('%s: _mag is not the peak displacement' % name)
        if abs(mag.max() - scale) > 1e-9 * scale: bad.append('%s: largest displacement %.6g, expected %.6g' % (name, mag.max(), scale))
    return bad

def extra():
    bad = []
    # Revolved on 24 sectors, Model 3's mesh is extrude3d's, node for node.
    a, b = meshio.read('ma.vtu'), meshio.read('m.vtu')
    if a.points.shape != b.points.shape or np.abs(a.points - b.points).max() > 1e-12:
        bad.append("axi modes revolved on 24 sectors: not extrude3d's mesh")
    n = scipy.io.loadmat('ma.mat')['X'].shape[1]
    got = sum(k.endswith('_mag') for k in meshio.read('all.vtu').point_data)
    if got != n: bad.append('default selection: %d shapes, the file has %d modes' % (got, n))
    # The wheelset revolved: wedges at the axis, its nodes there once, no degenerate cell.
    w = meshio.read('ws.vtu')
    types = sorted(set(c.type for c in w.cells))
    if types != ['hexahedron', 'wedge']: bad.append('wheelset cells %s, expected hexahedron and wedge' % types)
    for c in w.cells:
        if any(len(set(row)) != row.size for row in c.data): bad.append('wheelset: a %s with a repeated node' % c.type)
    on_axis = np.hypot(w.points[:, 0], w.points[:, 1]) < 1e-12
    if not on_axis.any() or len(np.unique(w.points[on_axis, 2])) != on_axis.sum():
        bad.append('wheelset: %d axis nodes, not one per axial position' % on_axis.sum())
    return bad

out = []
for line in open(sys.argv[1]):
    if not line.strip(): continue
    desc, *args = line.strip().split('|')
    try:
        out += [desc + ': ' + b for b in (extra() if desc == 'extra' else check(*args))]
    except Exception as e:
        out.append(desc + ': ' + repr(e))
print('\n'.join(out))
PYEOF

# ---- VTU, every model (checked together below) ----------------------------------------
: > tasks.txt
vtu_check() { local IFS='|'; echo "$*" >> tasks.txt; }  # DESC VTU MAT MODEL NUMBERS [SCALE]
run_ok "fe3d modes to vtu" -- modeshapes --modes 7:10 -i m.mat -o m.vtu
vtu_check "fe3d modes 7:10" m.vtu m.mat fe3d 7,8,9,10
run_ok "fe3d modes, --scale" -- modeshapes --modes 12,3 --scale 0.001 -i m.mat -o ms.vtu
vtu_check "fe3d modes 12,3 at 1 mm" ms.vtu m.mat fe3d 12,3 0.001
run_ok "fe3d campbell to vtu" -- modeshapes --modes 5:8 -i c1.mat -o c1.vtu
vtu_check "fe3d roots 5:8" c1.vtu c1.mat fe3d 5,6,7,8
run_ok "modal campbell to vtu" -- modeshapes --modes 10,20,30 -i c2.mat -o c2.vtu
vtu_check "modal roots (Phi z)" c2.vtu c2.mat modal 10,20,30
run_ok "axi modes to vtu" -- modeshapes --sectors 24 --modes 1:12 -i ma.mat -o ma.vtu
vtu_check "axi modes revolved" ma.vtu ma.mat axi 1,2,3,4,5,6,7,8,9,10,11,12
run_ok "axi campbell to vtu" -- modeshapes --sectors 24 --modes 8:13 -i c3.mat -o c3.vtu
vtu_check "axi roots revolved" c3.vtu c3.mat axi 8,9,10,11,12,13
run_ok "default: all modes" -- modeshapes -i ma.mat -o all.vtu
# A wheelset (its section reaches the axis) revolved: wedges and shared axis nodes.
if profile2mesh --wheelset standard --size 60 2> make.err | assemble --harmonics 0:2 2>> make.err |
    modes --fmax 400 -o ws.mat 2>> make.err; then
    run_ok "wheelset axi modes to vtu" -- modeshapes --sectors 24 -i ws.mat -o ws.vtu
    vtu_check "wheelset axi modes revolved" ws.vtu ws.mat axi $(seq -s, 1 "$(matinfo ws.mat | awk '$1 == "freq_hz" { split($3, d, "x"); print d[1] }')")
    run_ok "wheelset tsv" -- modeshapes --sectors 24 --modes 3 -i ws.mat -o ws.tsv
    run_ok "wheelset glb" -- modeshapes --sectors 24 -i ws.mat -o ws.glb
else
    fail "wheelset modes:"; show make.err
fi
run_ok "tracks --track 3" -- modeshapes --track 3 -i t2.mat -o tr.vtu
vtu_check "track 3's roots" tr.vtu t2.mat modal track:3
echo extra >> tasks.txt
out=$($PY check.py tasks.txt 2>&1)
[ -z "$out" ] && pass || { fail "VTU fields against the containers:"; echo "$out" | head -12 | sed 's/^/    /'; }
run_ok "threads 1" -- modeshapes --threads 1 --modes 1:3 -i c2.mat -o t1.vtu
run_ok "threads 2" -- modeshapes --threads 2 --modes 1:3 -i c2.mat -o t2.vtu
same_bytes t1.vtu t2.vtu "--threads 1 vs 2"

# ---- glTF: morph targets, one per shape ----------------------------------------------
run_ok "gltf" -- modeshapes --modes 7:9 -i m.mat -o w.gltf
[ -s w.bin ] && pass || fail "w.gltf without its w.bin"
$PY -c "
import json, sys
g = json.load(open('w.gltf'))
p = g['meshes'][0]['primitives'][0]
t = p.get('targets', [])
names = g['meshes'][0].get('extras', {}).get('targetNames', [])
ok = len(t) == 3 and all('POSITION' in x for x in t) and g['buffers'][0]['uri'] == 'w.bin' and len(names) == 3 and names[0].startswith('mode_07_')
if not ok: print('targets %d, names %s, buffer %s' % (len(t), names, g['buffers'][0].get('uri')))" > gl.out 2>&1
[ -s gl.out ] && { fail "w.gltf: $(cat gl.out)"; } || pass
run_ok "glb" -- modeshapes --modes 7:9 --phase 90 -i c1.mat -o w.glb
head -c 4 w.glb | grep -q glTF && pass || fail "w.glb is not a binary glTF"

# ---- gnuplot picture ---------------------------------------------------------------
run_ok "tsv" -- modeshapes --modes 7 -i m.mat -o m7.tsv
run_ok "--surface-tsv" -- modeshapes --modes 7 --surface-tsv -i m.mat
same_bytes m7.tsv run.out "--surface-tsv vs -o .tsv"
grep -q '^# title: mode 7: [0-9.]* Hz, h = [0-9]*, ' m7.tsv && pass || fail "m7.tsv: no title line"
R=$($PY -c "import meshio, numpy as np; p = meshio.read('m.vtu').points; print(np.hypot(p[:,0], p[:,1]).max())")
awk_check "tsv: 7 columns, u_mag = |deformed - undeformed| <= scale" m7.tsv "BEGIN { R = $R }"'
    /^#/ || NF == 0 { next }
    NF != 7 { print "line " NR ": " NF " fields"; next }
    { d = sqrt(($1 - $5)^2 + ($2 - $6)^2 + ($3 - $7)^2); if (d - $4 > 1e-12 || $4 - d > 1e-12) print "line " NR ": u_mag " $4 " vs " d
      if ($4 > 0.05 * R * (1 + 1e-9)) print "line " NR ": |u| " $4 " above the scale" }'
if gnuplot -e "in='m7.tsv'; out='m7.png'" "$EW_SRC/share/eulerwheel/gnuplot/modeshape.gp" 2> gp.err; then
    [ "$(head -c 8 m7.png | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ] && pass || fail "m7.png is not a PNG"
else
    fail "gnuplot modeshape.gp failed:"; show gp.err
fi

# ---- errors: one line, the right code, nothing left behind ---------------------------
campbell --speed 100 --fmax 800 --no-sturm --no-vectors -i f3.mat -o nov.mat 2> /dev/null
expect_exit 2 "^modeshapes: error: give -o FILE.vtu, .gltf, .glb or .tsv" -- modeshapes -i m.mat
expect_exit 2 "^modeshapes: error: -o out.xyz: unknown format '.xyz'; supported: .vtu .gltf .glb .tsv" -- modeshapes -i m.mat -o out.xyz
no_file out.xyz
expect_exit 2 "^modeshapes: error: --modes: mode 999 is out of range \(the file has [0-9]+ modes\)" -- modeshapes --modes 999 -i m.mat -o out.vtu
no_file out.vtu
expect_exit 2 "^modeshapes: error: a .tsv surface holds one shape; 2 selected" -- modeshapes --modes 1,2 -i m.mat -o out.tsv
no_file out.tsv
expect_exit 2 "^modeshapes: error: --sectors does not apply to Model [12] " -- modeshapes --sectors 12 -i m.mat -o out.vtu
expect_exit 2 "^modeshapes: error: --scale: 0 is out of range \(0, 1000\]" -- modeshapes --scale 0 -i m.mat -o out.vtu
expect_exit 3 "^modeshapes: error: the campbell file has no mode shapes" -- modeshapes -i nov.mat -o out.gltf
no_file out.gltf
no_file out.bin
expect_exit 3 "^modeshapes: error: expected a (modes|campbell|tracks).* on stdin, got kind 'section-mesh'" -- modeshapes -o out.vtu < sec.mat
expect_exit 3 "^modeshapes: error: m.mat: not a tracks file" -- modeshapes --track 1 -i m.mat -o out.vtu
expect_exit 3 "^modeshapes: error: track 100000 has no roots" -- modeshapes --track 100000 -i t2.mat -o out.vtu
expect_exit '[1-9][0-9]*' "^modeshapes: error: cannot write no-such-dir/w.gltf" -- modeshapes --modes 1 -i m.mat -o no-such-dir/w.gltf
no_file no-such-dir
finish
