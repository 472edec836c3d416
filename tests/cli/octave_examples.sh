#!/bin/bash
# share/eulerwheel/examples/*.m, the Octave/MATLAB examples users start from, run by a
# real Octave on containers the tools made: what they print equals the tools' own TSV
# (numbers to 1e-9 relative), their checks of the matrices hold (symmetries, rigid modes,
# the mass from M equal to the closed form of the mesh), and a PNG is written on request.
# Octave missing is a failure (CI installs it: scripts/install-deps); EW_NO_OCTAVE=1 skips.
. "$(dirname "$0")/lib.sh"
require profile2mesh extrude3d assemble modes campbell
ex="$EW_SRC/share/eulerwheel/examples"
oct=""
for cand in octave-cli octave; do
    if command -v "$cand" > /dev/null; then oct=$cand; break; fi
done
if [ -z "$oct" ]; then
    if [ "${EW_NO_OCTAVE:-}" = 1 ]; then
        note "EW_NO_OCTAVE=1 and no Octave: the .m examples are untested"
        finish
    fi
    fail "no octave-cli or octave on PATH (scripts/install-deps installs Debian's octave; EW_NO_OCTAVE=1 to skip)"
    finish
fi
# Octave starts slowly: every example runs in one Octave process, each call's output
# captured (evalc) into NAME.out, its error message into NAME.err (then NAME.out is absent).
# jobs: lines "NAME<TAB>EXPR", read by Octave itself.
octave_batch() {
    rm -f ./*.out ./*.err
    "$oct" --no-gui --norc -q --eval "
        warning('off', 'all');  % gnuplot and Ghostscript notices would land in the captured text
        addpath('$ex');
        jobs = strsplit(fileread('jobs.txt'), '\n');
        for k = 1:numel(jobs)
          if isempty(jobs{k}), continue; end
          nx = strsplit(jobs{k}, '\t');
          try
            text = evalc(nx{2});
            fid = fopen([nx{1} '.out'], 'w'); fputs(fid, text); fclose(fid);
          catch err
            fid = fopen([nx{1} '.err'], 'w'); fputs(fid, [err.message char(10)]); fclose(fid);
          end
        end" > octave.log 2>&1 < /dev/null
}
# ran NAME: the job ran without error.
ran() {
    if [ -f "$1.out" ] && [ ! -f "$1.err" ]; then pass; return 0; fi
    fail "octave: $(grep -P "^$1\t" jobs.txt | cut -f 2) failed:"
    if [ -f "$1.err" ]; then show "$1.err"; else show octave.log; fi
    return 1
}

profile2mesh --size 35 2> /dev/null | extrude3d --sectors 24 2> /dev/null | assemble --model fe3d -o f.mat 2> /dev/null ||
    { fail "making the coarse fe3d matrices"; finish; }
modes --fmax 3000 -i f.mat -o m.mat 2> /dev/null && modes --fmax 3000 --tsv -i f.mat -o m.tsv 2> /dev/null || fail "modes"
assemble --model modal --basis m.mat -i f.mat -o mm.mat 2> /dev/null || fail "assemble --model modal"
campbell --speed 0:300:100 --fmax 3000 -i mm.mat -o c.mat 2> /dev/null || fail "campbell"
campbell --speed 0:300:100 --fmax 3000 --tsv -i mm.mat -o c.tsv 2> /dev/null || fail "campbell --tsv"
profile2mesh --size 30 2> /dev/null | assemble --harmonics 0:3 -o axi.mat 2> /dev/null || fail "assemble (axi)"
have_frf=0
if [ -x "$EW_BIN/frf" ]; then
    if frf -i mm.mat -o r.mat 2> frf.err && frf --tsv -i mm.mat -o r.tsv 2>> frf.err; then have_frf=1; else
        fail "frf on the modal matrices:"; show frf.err; fi
else
    note "no frf tool in $EW_BIN: frf_plot.m untested"
fi
{
    printf 'modes\tmodes_table(%s)\n' "'m.mat'"
    printf 'campbell\tcampbell_plot(%s, %s)\n' "'c.mat'" "'campbell.png'"
    printf 'fe3d\tmatrices_check(%s)\n' "'f.mat'"
    printf 'axi\tmatrices_check(%s)\n' "'axi.mat'"
    printf 'modal\tmatrices_check(%s)\n' "'mm.mat'"
    printf 'wrong\tmodes_table(%s)\n' "'c.mat'"
    if [ $have_frf = 1 ]; then
        printf 'frf_zz\tfrf_plot(%s, %s, %s)\n' "'r.mat'" "'zz'" "'frf_zz.png'"
        printf 'frf_none\tfrf_plot(%s, %s)\n' "'r.mat'" "'xy'"
    fi
} > jobs.txt
t0=$SECONDS
octave_batch
dt=$((SECONDS - t0))

# modes_table: the columns of modes --tsv, mode by mode.
if ran modes; then
    cut -f 1-6 m.tsv > tsv_modes.txt
    same_table "modes_table.m vs modes --tsv" modes.out tsv_modes.txt
fi

# campbell_plot: every root as campbell --tsv prints it (speed, h, direction, freq), and the PNG.
is_png() { [ "$(head -c 8 "$1" 2> /dev/null | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ]; }
if ran campbell; then
    awk -F'\t' -v OFS='\t' 'NR > 1 { print $1, $3, $4, $5 }' c.tsv | sort > tsv_roots.txt
    awk 'NR > 1' campbell.out | sort > oct_roots.txt
    [ -s tsv_roots.txt ] && pass || fail "campbell --tsv printed no roots"
    same_table "campbell_plot.m roots vs campbell --tsv" oct_roots.txt tsv_roots.txt
    is_png campbell.png && pass || { fail "campbell_plot.m wrote no PNG:"; show octave.log; }
fi

# matrices_check: the identities each model must satisfy, checked by Octave on the files.
# value NAME FILE: the value of a "name<TAB>value" line.
value() { awk -F'\t' -v k="$1" '$1 == k { print $2; f = 1 } END { if (!f) print "missing" }' "$2"; }
# below FILE NAME BOUND: NAME's value is a number <= BOUND.
below() {
    local v
    v=$(value "$2" "$1")
    awk -v v="$v" -v b="$3" 'BEGIN { exit !(v ~ /^[-0-9.eE+]+$/ && v + 0 <= b + 0) }' && pass ||
        fail "matrices_check.m $1: $2 = $v, expected <= $3"
}
# equal FILE A B: the values of A and B agree to 1e-9 relative.
equal() {
    local x y
    x=$(value "$2" "$1"); y=$(value "$3" "$1")
    awk -v x="$x" -v y="$y" 'BEGIN { d = x - y; if (d < 0) d = -d; s = (x < 0 ? -x : x)
        exit !(x ~ /^[-0-9.eE+]+$/ && y ~ /^[-0-9.eE+]+$/ && d <= 1e-9 * s) }' && pass ||
        fail "matrices_check.m $1: $2 = $x and $3 = $y differ"
}
if ran fe3d; then
    for k in M_symmetry K_symmetry G_skewness; do below fe3d.out $k 1e-14; done
    below fe3d.out K_rigid_residual 1e-12
    below fe3d.out mass_xyz_spread 1e-12
    equal fe3d.out mass_from_M_kg mass_closed_form_kg
fi
if ran axi; then
    for k in M_symmetry K_0_symmetry K_3_symmetry Gs_1_symmetry Gs_3_symmetry; do below axi.out $k 1e-14; done
    below axi.out K_0_rigid_residual 1e-12
    below axi.out K_1_rigid_residual 1e-12
    equal axi.out mass_from_M_kg mass_closed_form_kg
fi
if ran modal; then
    below modal.out M_minus_identity 0
    below modal.out G_skewness 1e-14
    equal modal.out trace_M basis_modes
    # the basis is every mode of m.mat; its rigid ones are those modes --tsv calls rigid
    rigid=$(awk -F'\t' 'NR > 1 && $5 == "rigid"' m.tsv | wc -l)
    [ "$(value rigid_modes modal.out)" = "$rigid" ] && pass ||
        fail "matrices_check.m: $(value rigid_modes modal.out) rigid modes in Model 2, modes --tsv has $rigid"
fi

# frf_plot: the term's columns of frf --tsv, and the PNG; an unknown term is an error.
if [ $have_frf = 1 ]; then
    if ran frf_zz; then
        awk 'NR > 2' frf_zz.out > oct_frf.txt
        awk -F'\t' -v OFS='\t' 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
            { print $1, $c["zz_mag"], $c["zz_phase_deg"], $c["zz_re"], $c["zz_im"] }' r.tsv > tsv_frf.txt
        same_table "frf_plot.m zz vs frf --tsv" oct_frf.txt tsv_frf.txt
        is_png frf_zz.png && pass || { fail "frf_plot.m wrote no PNG"; show octave.log; }
    fi
    grep -q "no term 'xy' in r.mat" frf_none.err 2> /dev/null && pass || { fail "frf_plot.m with an unknown term:"; show frf_none.err; }
fi

# A container of the wrong kind: an error naming the file, not a wrong table.
grep -q "c.mat is not a modes container" wrong.err 2> /dev/null && pass || { fail "modes_table.m on a campbell file:"; show wrong.err; }
note "Octave ($oct) ran the examples in $dt s"
finish
