#!/bin/bash
# Sections that reach the axis, as users run them: profile2mesh --wheelset, a solid shaft
# from a text profile, Model 3 with the axis regularity (modes, campbell), extrude3d's
# refusal, and the single wheel unchanged (byte-identical to the last good install when
# there is one).
. "$(dirname "$0")/lib.sh"
require profile2mesh assemble modes campbell matinfo extrude3d
export EW_HUGE_PAGES=0

# A coarse wheelset: kind, both contact points, pipe == file, any thread count.
run_ok "wheelset mesh" -- profile2mesh --wheelset standard --size 60 -o ws.mat
matinfo ws.mat > info.txt
grep -q '^kind: section-mesh' info.txt && pass || fail "kind: $(head -2 info.txt)"
for v in contact_node_2 tread_nodes_2 flange_back_nodes_2; do
    grep -Eq "^$v " info.txt && pass || fail "no $v in the wheelset mesh"
done
profile2mesh --wheelset standard --size 60 --threads 2 | cmp -s - ws.mat && pass || fail "pipe/threads change the bytes"
z1=$(matinfo --dump --var contact_node ws.mat | grep -Eo '[0-9]+' | tail -1)
z2=$(matinfo --dump --var contact_node_2 ws.mat | grep -Eo '[0-9]+' | tail -1)
[ -n "$z1" ] && [ -n "$z2" ] && [ "$z1" != "$z2" ] && pass || fail "contact nodes '$z1' '$z2'"
profile2mesh --wheelset standard_discs --size 60 > /dev/null 2> err.txt && pass || fail "standard_discs: $(cat err.txt)"

# Errors: unknown name (lists the available ones), exclusive sources.
profile2mesh --wheelset nosuch > /dev/null 2> err.txt; rc=$?
[ $rc = 2 ] && grep -q "available: standard" err.txt && pass || fail "unknown wheelset: rc $rc $(cat err.txt)"
profile2mesh --wheelset standard --wheel paper853 > /dev/null 2> err.txt; rc=$?
[ $rc = 2 ] && grep -q "excludes" err.txt && pass || fail "--wheelset --wheel: rc $rc $(cat err.txt)"
printf '0 0\n100 40\n0 80\n' | profile2mesh --profile - > /dev/null 2> err.txt; rc=$?
[ $rc = 3 ] && grep -q "single point" err.txt && pass || fail "cone tip: rc $rc $(cat err.txt)"

# extrude3d refuses a section on the axis, in one line.
extrude3d -i ws.mat > /dev/null 2> err.txt; rc=$?
[ $rc = 3 ] && [ "$(wc -l < err.txt)" = 1 ] && grep -q "on the axis" err.txt && pass || fail "extrude3d: rc $rc $(cat err.txt)"

# Model 3 on the wheelset: 2 rigid modes at h = 0 and at h = 1, none at h = 2.
run_ok "assemble wheelset" -- assemble --harmonics 0:2 -i ws.mat -o wsax.mat
run_ok "modes wheelset" -- modes -i wsax.mat --fmax 1000 --tsv -o modes.tsv
for h in 0 1 2; do
    n=$(awk -v h=$h 'NR > 1 && $3 == h && $5 == "rigid"' modes.tsv | wc -l)
    want=$([ $h -le 1 ] && echo 2 || echo 0)
    [ "$n" = "$want" ] && pass || fail "h=$h: $n rigid modes, expected $want"
done
# At speed the transverse translation stays at 0 Hz: h = 1 keeps roots at 0 at 300 km/h.
run_ok "campbell wheelset" -- campbell -i wsax.mat --speed 0:300:300 --fmax 300 --tsv -o c.tsv
n=$(awk 'NR > 1 && $1 + 0 == 300 && $3 == 1 && ($5 < 0 ? -$5 : $5) < 1e-3' c.tsv | wc -l)
[ "$n" -ge 2 ] && pass || fail "h=1 at 300 km/h: $n roots at 0 Hz, expected the translation (>= 2)"

# A solid shaft from the shipped text profile (2000 x 160 mm): first torsion c_t / (2L),
# c_t = sqrt(G / rho) = 3207.66 m/s: 801.915 Hz (exact for a uniform shaft). Q4 converges
# to it from above as size^2 (measured +0.72 % at 40 mm, +0.23 % at 20, +0.05 % at 10):
# above, within 1 % at 40 mm, and at least 2.5 x closer at 20 mm.
torsion() {
    profile2mesh -i "$EW_SRC/share/eulerwheel/profiles/solid_cylinder.txt" --size "$1" |
        assemble --harmonics 0 | modes --fmax 1000 --tsv |
        awk 'NR > 1 && $5 == "circumferential" { print ($2 - 801.915) / 801.915; exit }'
}
e40=$(torsion 40) e20=$(torsion 20)
awk -v a="$e40" -v b="$e20" 'BEGIN { exit !(a != "" && b != "" && a > 0 && a < 0.01 && b > 0 && a > 2.5 * b) }' && pass ||
    fail "solid cylinder torsion: relative errors '$e40' (40 mm), '$e20' (20 mm)"

# The single wheel is unchanged: same bytes as the last good build's tools, if installed.
INST="$EW_SRC/install/bin"
if [ -x "$INST/profile2mesh" ] && [ -x "$INST/assemble" ]; then
    profile2mesh > w.mat && "$INST/profile2mesh" > wi.mat
    cmp -s w.mat wi.mat && pass || fail "paper853 mesh differs from $INST/profile2mesh"
    assemble --harmonics 0:3 -i w.mat > a.mat && "$INST/assemble" --harmonics 0:3 -i wi.mat > ai.mat
    cmp -s a.mat ai.mat && pass || fail "paper853 axi matrices differ from $INST/assemble"
else
    note "no $INST: single-wheel byte comparison skipped"
fi
finish
