#!/bin/bash
# orbits as users run it, on a coarse wheel in Models 1, 2 and 3: what physics guarantees
# (a non-degenerate root at rest is real: its orbit is a line; a travelling wave gives the
# same ellipse at every angle of the contact circle), the same orbits from Model 1 and
# Model 2 (two independent solvers of the same 3-D problem), Model 3 close to them, the
# sampled curves, --track, and exit codes and messages on bad input.
. "$(dirname "$0")/lib.sh"
require profile2mesh extrude3d assemble modes campbell orbits matinfo

profile2mesh --size 35 -o sec.mat 2> make.err || { fail "profile2mesh"; show make.err; finish; }
extrude3d --sectors 24 -i sec.mat 2> make.err | assemble --model fe3d -o f3.mat 2>> make.err || { fail "fe3d matrices"; show make.err; finish; }
modes --fmax 6000 -i f3.mat -o m.mat 2> make.err || { fail "modes"; show make.err; finish; }
assemble --model modal --basis m.mat -i f3.mat -o mm.mat 2> make.err || { fail "modal matrices"; show make.err; finish; }
campbell --speed 0:100:100 --fmax 2000 -i mm.mat -o c.mat 2> make.err || { fail "campbell modal"; show make.err; finish; }
campbell --tsv --speed 0:100:100 --fmax 2000 -i mm.mat > c.tsv 2> make.err || { fail "campbell modal --tsv"; show make.err; finish; }
campbell --speed 100 --fmax 800 --no-sturm -i f3.mat -o c3.mat 2> make.err || { fail "campbell fe3d"; show make.err; finish; }
campbell --tsv --speed 100 --fmax 800 --no-sturm -i f3.mat > c3.tsv 2> make.err || { fail "campbell fe3d --tsv"; show make.err; finish; }
assemble --harmonics 0:3 -i sec.mat 2> make.err | campbell --speed 0:100:100 --fmax 1500 -o ca.mat 2>> make.err || { fail "campbell axi"; show make.err; finish; }
assemble --harmonics 0:3 -i sec.mat 2> make.err | campbell --tsv --speed 0:100:100 --fmax 1500 > ca.tsv 2>> make.err || { fail "campbell axi --tsv"; show make.err; finish; }

# Root numbers (1-based rows of campbell --tsv) of the elastic roots (> 5 Hz) at a speed.
roots_at() { awk -F'\t' -v v="$2" 'NR > 1 && $1 == v && $5 > 5 { printf "%s%d", (n++ ? "," : ""), NR - 1 }' "$1"; }
all_roots() { awk 'NR > 1 { printf "%s%d", (n++ ? "," : ""), NR - 1 }' "$1"; }
COLS=(root track speed_kmh freq_hz h direction semi_major_m semi_minor_m major_r major_t major_z angle_rz_deg normal_r normal_t normal_z sense)

# ---- every root of the three models: columns, unit vectors, sense ---------------------
for f in c ca c3; do
    run_ok "orbits --tsv on $f.mat" -- orbits --roots "$(all_roots $f.tsv)" --tsv -i $f.mat && cp run.out o_$f.tsv
    header_is o_$f.tsv "${COLS[@]}"
    [ "$(($(grep -c '' o_$f.tsv) - 1))" = "$(($(grep -c '' $f.tsv) - 1))" ] && pass || fail "$f: one orbit per root expected"
    awk_check "$f: semi-axes, unit major axis, normal and sense consistent" o_$f.tsv '
        NR == 1 { next }
        { maj = $7; mn = $8; m2 = $9 * $9 + $10 * $10 + $11 * $11; n2 = $13 * $13 + $14 * $14 + $15 * $15 }
        !(maj > 0) || mn < 0 || mn > maj * (1 + 1e-6) { print "root " $1 ": semi-axes " maj ", " mn; next }
        m2 < 1 - 1e-5 || m2 > 1 + 1e-5 { print "root " $1 ": |major| = " sqrt(m2) }
        $16 == 0 && n2 != 0 { print "root " $1 ": a line with a normal" }
        $16 != 0 && (n2 < 1 - 1e-5 || n2 > 1 + 1e-5) { print "root " $1 ": |normal| = " sqrt(n2) }
        $16 != 0 && $16 != 1 && $16 != -1 { print "root " $1 ": sense " $16 }
        $16 == 0 && mn > 1e-9 * maj { print "root " $1 ": sense 0 on an ellipse" }'
done

# ---- at rest, a root of a single mode (h = 0: not in a pair) is a real shape: a line ---
for f in c ca; do
    awk -F'\t' 'NR > 1 && $3 == 0 && $5 == 0 && $4 > 5' o_$f.tsv > rest0.tsv
    [ -s rest0.tsv ] && pass || fail "$f: no elastic h = 0 root at rest"
    awk_check "$f: h = 0 at rest moves along a line" rest0.tsv '$8 > 1e-9 * $7 || $16 != 0 { print "root " $1 ": minor/major " $8 / $7 ", sense " $16 }'
done

# ---- a travelling wave: the same ellipse at 0 and 90 degrees on the contact circle -------
r100=$(roots_at c.tsv 100)
run_ok "orbits at 100 km/h, contact point" -- orbits -v --roots "$r100" --tsv -i c.mat && cp run.out p0.tsv
grep -q "point (z, r, theta) = (70.00 mm, 426.50 mm, 0.000 deg): at node [0-9]*, 0.000 mm off" run.err && pass ||
    fail "-v: expected the contact point at the taping line (z 70 mm, r = R0), on a node: $(cat run.err)"
run_ok "orbits --point 0.07,0.4265,0" -- orbits --roots "$r100" --point 0.07,0.4265,0 --tsv -i c.mat
same_bytes p0.tsv run.out "--point at the contact point vs the default"
run_ok "orbits --point 0.07,0.4265,90" -- orbits -v --roots "$r100" --point 0.07,0.4265,90 --tsv -i c.mat && cp run.out p90.tsv
paste p0.tsv p90.tsv > p.tsv
awk_check "travelling waves (h >= 1) at 100 km/h: the same orbit at 0 and 90 degrees" p.tsv '
    NR == 1 || $5 == 0 { next }
    { d = $7 - $23; e = $8 - $24; if (d < 0) d = -d; if (e < 0) e = -e
      if (d > 1e-6 * $7 || e > 1e-6 * $7 || $16 != $32) print "root " $1 ": " $7 ", " $8 ", " $16 " vs " $23 ", " $24 ", " $32 }'
# Between two stations the point is interpolated; near the node, almost the same orbit.
run_ok "orbits --point between stations" -- orbits -v --roots "$r100" --point 0.06,0.42,91 --tsv -i c.mat
grep -q "at element [0-9]* (8 nodes), 0.000 mm off" run.err && pass || fail "-v: expected an interior point of an H8: $(cat run.err)"

# ---- Model 1 and Model 2 at 100 km/h: the same orbits (basis to 6 kHz, roots below 800 Hz)
pick() { awk -F'\t' -v OFS='\t' 'NR > 1 && $3 == 100 && $4 > 5 && $4 < 800 { print $5, $6, $4, $7, $8, $12, $16 }' "$1" | sort -t$'\t' -k1,1n -k2,2 -k3,3g; }
pick o_c.tsv > e2.txt
pick o_c3.tsv > e1.txt
[ -s e1.txt ] && [ "$(wc -l < e1.txt)" = "$(wc -l < e2.txt)" ] && pass || fail "fe3d vs modal: $(wc -l < e1.txt) vs $(wc -l < e2.txt) roots"
paste e1.txt e2.txt > m12.txt
awk_check "Model 1 vs Model 2: same orbits" m12.txt '
    { d = ($4 - $11) / $11; if (d < 0) d = -d; e = $5 - $12; if (e < 0) e = -e; a = $6 - $13; if (a < 0) a = -a
      if ($1 != $8 || $2 != $9 || d > 1e-3 || e > 1e-2 * $12 + 1e-6 * $11 || a > 0.01 || $7 != $14)
          print "h " $1 " " $2 ": " $4 ", " $5 ", " $6 " deg, sense " $7 " vs " $11 ", " $12 ", " $13 " deg, sense " $14 }'
# Model 3 (axisymmetric, the same section) against Model 2: the same sense and axis, the
# semi-axis within the discretisation difference of the 24-sector 3-D mesh.
pick2() { awk -F'\t' -v OFS='\t' 'NR > 1 && $3 == 100 && $4 > 100 && $4 < 1500 && $5 >= 1 && $5 <= 3 { print $5, $6, $4, $7, $8, $12, $16 }' "$1" | sort -t$'\t' -k1,1n -k2,2 -k3,3g; }
pick2 o_ca.tsv > e3.txt
pick2 o_c.tsv > e2b.txt
[ -s e3.txt ] && [ "$(wc -l < e3.txt)" = "$(wc -l < e2b.txt)" ] && pass || fail "axi vs modal: $(wc -l < e3.txt) vs $(wc -l < e2b.txt) roots"
paste e3.txt e2b.txt > m32.txt
awk_check "Model 3 vs Model 2: same sense and axis, semi-major within 10 %" m32.txt '
    { d = ($4 - $11) / $11; if (d < 0) d = -d; a = $6 - $13; if (a < 0) a = -a
      if ($1 != $8 || $2 != $9 || d > 0.1 || a > 1 || $7 != $14)
          print "h " $1 " " $2 ": " $4 ", " $6 " deg, sense " $7 " vs " $11 ", " $13 " deg, sense " $14 }'

# ---- sampled curves and the container ------------------------------------------------
r2=$(awk -F'\t' 'NR > 1 && $3 == 100 && $5 == 2 && $4 < 800 { printf "%s%d", (n++ ? "," : ""), $1 }' o_c.tsv)
run_ok "orbits --curves" -- orbits --roots "$r2" --curves --samples 73 -i c.mat && cp run.out curves.tsv
header_is curves.tsv root speed_kmh freq_hz k phase_deg u_r u_t u_z
orbits --roots "$r2" --tsv -i c.mat > r2.tsv 2> /dev/null
awk -F'\t' 'NR > 1 { print $1, $7, $8 }' r2.tsv > axes.txt
awk_check "--curves: 73 closed points per orbit, extent = semi-major" curves.tsv '
    BEGIN { while ((getline l < "axes.txt") > 0) { split(l, w, " "); smaj[w[1]] = w[2] } }
    NR == 1 || NF == 0 { next }
    { n[$1]++; r = sqrt($6 * $6 + $7 * $7 + $8 * $8); if (r > mx[$1]) mx[$1] = r
      if ($4 == 0) first[$1] = $6 " " $7 " " $8; if ($4 == 72) last[$1] = $6 " " $7 " " $8 }
    END { for (k in smaj) {
            if (n[k] != 73) print "root " k ": " n[k] " points"
            if (first[k] != last[k]) print "root " k ": not closed"
            if (mx[k] > smaj[k] * (1 + 1e-6) || mx[k] < smaj[k] * cos(3.1416 / 72) * (1 - 1e-6)) print "root " k ": extent " mx[k] " vs " smaj[k] } }'
[ "$(grep -c '^$' curves.tsv)" = "$((2 * ($(echo "$r2" | tr ',' '\n' | grep -c '') - 1)))" ] && pass || fail "--curves: two blank lines between blocks expected"
run_ok "orbits -o" -- orbits --roots "$r2" -i c.mat -o o.mat
kind_is o.mat orbits
matinfo o.mat > info.txt 2>&1
for v in root track speed_kmh freq_hz semi_major semi_minor major normal sense angle_rz_deg x_re x_im orbit_r orbit_t orbit_z point_zrt point_nodes point_weights; do
    grep -Eq "^ *$v( |:)" info.txt && pass || fail "orbits container: no variable $v"
done
orbits --roots "$r2" -o o_stdin.mat < c.mat 2> /dev/null || fail "campbell on stdin"
same_bytes o.mat o_stdin.mat "orbits from -i vs stdin"
orbits --roots "$r2" --threads 2 -i c.mat -o o2.mat 2> /dev/null || fail "--threads 2"
same_bytes o.mat o2.mat "--threads 1 vs 2"
command -v gnuplot > /dev/null && {
    gnuplot -e "in='curves.tsv'; out='orbits.png'; plane='tz'" "$EW_SRC/share/eulerwheel/gnuplot/orbits.gp" 2> gp.err && [ -s orbits.png ] && pass ||
        { fail "orbits.gp"; show gp.err; }
}

# ---- --track ---------------------------------------------------------------------------
expect_exit 3 "^orbits: error: c.mat: not a tracks file .*run mactrack first" -- orbits --track 1 --tsv -i c.mat
if mactrack -i c.mat -o t.mat 2> /dev/null && matinfo t.mat 2> /dev/null | grep -Eq "^ *root_track( |:)"; then
    for n in 1 2 3; do
        run_ok "orbits --track $n" -- orbits --track $n --tsv -i t.mat && cp run.out tr.tsv
        awk_check "track $n: its roots, one per speed" tr.tsv 'NR > 1 { c++; if ($2 != '$n') print "root " $1 " on track " $2; if (s[$3]++) print "two roots at " $3 " km/h" } END { if (!c) print "no roots" }'
    done
    expect_exit 3 "^orbits: error: track 100000 has no roots" -- orbits --track 100000 --tsv -i t.mat
else
    note "mactrack does not write root_track on a modal campbell file yet: --track tested on c.mat only"
fi

# ---- bad input -------------------------------------------------------------------------
expect_exit 2 "^orbits: error: give --track N or --roots LIST" -- orbits --tsv -i c.mat
expect_exit 2 "^orbits: error: give --track N or --roots LIST" -- orbits --roots 1 --track 1 --tsv -i c.mat
expect_exit 2 "^orbits: error: --roots: root 9999 is out of range \(the file has [0-9]+ roots\)" -- orbits --roots 9999 --tsv -i c.mat
expect_exit 2 "^orbits: error: --roots: " -- orbits --roots 3,x --tsv -i c.mat
expect_exit 2 "^orbits: error: --point '0.07,0.4265': expected three numbers" -- orbits --roots 1 --point 0.07,0.4265 --tsv -i c.mat
expect_exit 2 "^orbits: error: --point '0.07,r,0': expected z,r,theta" -- orbits --roots 1 --point 0.07,r,0 --tsv -i c.mat
expect_exit 2 "^orbits: error: point .* is not on the mesh: [0-9.]+ mm from its nearest node" -- orbits --roots 1 --point 0.07,0.9,0 --tsv -i c.mat
expect_exit 2 "^orbits: error: point .* is not on the mesh" -- orbits --roots 1 --point 0.5,0.4,0 --tsv -i ca.mat
expect_exit 2 "^orbits: error: give --tsv or --curves" -- orbits --roots 1 --tsv --curves -i c.mat
campbell --speed 100 --fmax 800 --no-vectors -i mm.mat -o nov.mat 2> /dev/null || fail "campbell --no-vectors"
expect_exit 3 "^orbits: error: the campbell file has no mode shapes" -- orbits --roots 1 --tsv -i nov.mat
bad_container_inputs orbits "campbell or tracks container" f3.mat c.mat --roots 1
finish
