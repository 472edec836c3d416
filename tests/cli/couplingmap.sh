#!/bin/bash
# couplingmap as users run it: Model 2 of a coarse cyclic 3-D wheel, the container and the
# table (they agree, the labels are those of the modes), the physics the maps must show
# (|G| symmetric with a nil diagonal, modes of different h decoupled to round-off), the
# gnuplot figure, exit codes and messages on bad input.
. "$(dirname "$0")/lib.sh"
require profile2mesh extrude3d assemble modes couplingmap matinfo

profile2mesh --size 35 -o mesh.mat 2> make.err || { fail "profile2mesh"; show make.err; finish; }
extrude3d --sectors 24 -i mesh.mat 2> make.err | assemble --model fe3d -o f3.mat 2>> make.err || { fail "fe3d matrices"; show make.err; finish; }
modes --fmax 4000 -i f3.mat -o m.mat 2> make.err || { fail "modes"; show make.err; finish; }
modes --fmax 4000 --tsv -i f3.mat -o m.tsv 2> make.err || { fail "modes --tsv"; show make.err; finish; }
assemble --model modal --basis m.mat -i f3.mat -o mm.mat 2> make.err || { fail "assemble --model modal"; show make.err; finish; }
n=$(($(grep -c '' m.tsv) - 1))

# ---- the container ---------------------------------------------------------------------
run_ok "couplingmap -v" -- couplingmap -v -i mm.mat -o cm.mat
kind_is cm.mat coupling-map
matinfo cm.mat > info.txt 2>&1
for v in G_map Ks_map G_max Ks_max stiffening basis_modes freq_hz h nc family multiplicity pair h_fraction inter_h_G inter_h_Ks; do
    grep -Eq "^ *$v( |:)" info.txt && pass || fail "coupling-map: no variable $v in matinfo"
done
grep -Eq "^ *G_map +double +${n}x${n}" info.txt && pass || fail "G_map is not $n x $n: $(grep G_map info.txt)"
# -v: the largest coupling between modes of different h, round-off on this cyclic mesh.
for mat in G Ks; do
    v=$(sed -n "s/^couplingmap: largest coupling between modes of different h (relative): $mat \([^ ]*\) between .*/\1/p" run.err)
    if [ -z "$v" ]; then fail "-v: no inter-h line for $mat:"; show run.err; continue; fi
    awk -v v="$v" 'BEGIN { exit !(v + 0 < 1e-8) }' && pass || fail "$mat between different h: $v, expected round-off (< 1e-8)"
    note "coarse cyclic wheel ($n modes): inter-h coupling $mat $v"
done
# Without -v: nothing on stderr.
couplingmap -i mm.mat -o cm2.mat 2> quiet.err && [ ! -s quiet.err ] && pass || { fail "couplingmap without -v wrote:"; show quiet.err; }
same_bytes cm.mat cm2.mat "container, with and without -v"
couplingmap --threads 3 < mm.mat > cm3.mat 2> /dev/null || fail "--threads 3 from stdin"
same_bytes cm.mat cm3.mat "container, --threads 1 -i vs --threads 3 stdin"

# ---- the table -------------------------------------------------------------------------
run_ok "couplingmap --tsv" -- couplingmap --tsv -i mm.mat -o cm.tsv
header_is cm.tsv i j freq_i h_i nc_i family_i freq_j h_j nc_j family_j g ks
[ "$(($(grep -c '' cm.tsv) - 1))" = $((n * n)) ] && pass || fail "--tsv: $(($(grep -c '' cm.tsv) - 1)) rows, expected $n x $n"
# Labels: those of the modes table (the basis is every mode of m.mat, in its order), but for
# the six rigid modes, which assemble replaces by the rigid motions by harmonic (0 Hz;
# h 0: axial translation, turning; h 1: the others).
awk -F'\t' 'NR == FNR { if (FNR > 1) lab[$1] = $2 FS $3 FS $4 FS $5; next }
            FNR > 1 && $2 == 1 && $6 != "rigid" { if ($3 FS $4 FS $5 FS $6 != lab[$1]) print "row " $1 ": " $3, $4, $5, $6 " vs modes " lab[$1] }
            FNR > 1 && $1 == 1 && $10 != "rigid" { if ($7 FS $8 FS $9 FS $10 != lab[$2]) print "column " $2 ": " $7, $8, $9, $10 " vs modes " lab[$2] }
            FNR > 1 && $1 == 1 && $10 == "rigid" { if ($7 != 0 || ($8 != 0 && $8 != 1) || lab[$2] !~ /rigid$/) print "column " $2 ": rigid mode " $7, $8 " vs modes " lab[$2]; nr++ }
            END { if (nr != 6) print nr " rigid modes in the basis, expected 6" }' \
    m.tsv cm.tsv > labels.txt
[ ! -s labels.txt ] && pass || { fail "--tsv labels differ from the modes table:"; show labels.txt; }
# The table holds the container's maps (dump: one matrix row per line).
for var in G_map:11 Ks_map:12; do
    matinfo --dump --var "${var%:*}" cm.mat | tail -n +3 > dump.txt
    awk -F'\t' -v col="${var#*:}" -v name="${var%:*}" '
        NR == FNR { split($0, a, " "); for (j = 1; j in a; j++) d[FNR, j] = a[j]; next }
        FNR > 1 { x = $col; y = d[$1, $2]; e = x - y; if (e < 0) e = -e
                  if (e > 1e-6 * (y < 0 ? -y : y) + 1e-300) print name "(" $1 "," $2 "): table " x ", container " y }' \
        dump.txt cm.tsv > agree.txt
    [ ! -s agree.txt ] && pass || { fail "--tsv vs container, ${var%:*}:"; show agree.txt; }
done
# Physics: |G| symmetric (G skew), nil diagonal; largest entries 1; within [0, 1];
# modes of different h (rigid modes aside: their h is arbitrary) decoupled to round-off.
awk_check "G map symmetric, diagonal nil, values in [0, 1]" cm.tsv '
    NR == 1 { next }
    { g[$1, $2] = $11; if ($11 < 0 || $11 > 1 || $12 < 0 || $12 > 1) print "(" $1 "," $2 ") outside [0, 1]"
      if ($1 == $2 && $11 > 1e-10) print "G diagonal " $1 ": " $11 }
    END { for (k in g) { split(k, ij, SUBSEP); e = g[k] - g[ij[2], ij[1]]; if (e > 1e-10 || e < -1e-10) print "G map not symmetric at " ij[1] "," ij[2] } }'
awk_check "largest entries are 1" cm.tsv 'NR > 1 { if ($11 > mg) mg = $11; if ($12 > mk) mk = $12 } END { if (mg != 1 || mk != 1) print "max g " mg ", max ks " mk }'
awk_check "different h: round-off" cm.tsv 'NR > 1 && $4 != $8 && $6 != "rigid" && $10 != "rigid" && ($11 > 1e-8 || $12 > 1e-8) { print $1 "," $2 ": h " $4 " vs " $8 ": g " $11 " ks " $12 }'
# A degenerate pair (h >= 1) is strongly coupled by G: that is what splits it.
awk -F'\t' 'NR > 1 && $6 == 2 && $7 > $1 { print $1 "\t" $7 }' m.tsv > pairs.txt
awk -F'\t' 'NR == FNR { p[$1, $2] = 1; np++; next } FNR > 1 && (($1, $2) in p) { seen++; if ($11 < 0.1) print "pair " $1 "," $2 ": g " $11 }
            END { if (seen != np || np < 10) print seen " of " np " pairs found" }' pairs.txt cm.tsv > pairs.out
[ ! -s pairs.out ] && pass || { fail "G between the members of a pair:"; show pairs.out; }

# ---- the figure --------------------------------------------------------------------------
if command -v gnuplot > /dev/null && [ -n "${EW_SRC:-}" ]; then
    gp="$EW_SRC/share/eulerwheel/gnuplot/coupling.gp"
    gnuplot -e "in='cm.tsv'; out='cm.png'" "$gp" > gp.out 2> gp.err && [ -s cm.png ] && pass || { fail "coupling.gp:"; show gp.err; }
    [ "$(head -c 4 cm.png | tail -c 3)" = "PNG" ] && pass || fail "coupling.gp did not write a PNG"
    grep -qi "error" gp.err && { fail "coupling.gp reported:"; show gp.err; } || pass
    head -n 1 cm.tsv > empty.tsv
    gnuplot -e "in='empty.tsv'; out='e.png'" "$gp" > /dev/null 2>&1 && fail "coupling.gp accepted a table without rows" || pass
else
    note "no gnuplot or EW_SRC: the figure is not checked"
fi

# ---- bad input ---------------------------------------------------------------------------
bad_container_inputs couplingmap modal-matrices f3.mat mm.mat
expect_exit 3 "^couplingmap: error: expected an? modal-matrices on stdin, got kind 'modes'" -- couplingmap --tsv -o out.tsv < m.mat
no_file out.tsv
expect_exit 3 "^couplingmap: error: stdin: .*empty" -- couplingmap --tsv -o out.tsv < /dev/null
no_file out.tsv
expect_exit 3 "^couplingmap: error: expected an? modal-matrices in cm.mat, got kind 'coupling-map'" -- couplingmap --tsv -i cm.mat -o out.tsv
no_file out.tsv
finish
