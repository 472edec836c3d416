#!/bin/bash
# share/eulerwheel/examples/eulerwheel_load.py, the Python (SciPy) reader users start from:
# what it reads from the containers equals what the tools print themselves, and Model 2's
# K read in Python is diag(omega^2) of the basis modes.
. "$(dirname "$0")/lib.sh"
require profile2mesh extrude3d assemble modes campbell
py=""
for cand in "${EW_PYTHON:-}" python3 /usr/bin/python3; do
    [ -n "$cand" ] || continue
    if "$cand" -c 'import scipy.io, numpy' 2> /dev/null; then py=$cand; break; fi
done
[ -n "$py" ] || { fail "no python3 with scipy found (install python3-scipy)"; finish; }
script="$EW_SRC/share/eulerwheel/examples/eulerwheel_load.py"

profile2mesh --size 35 2> /dev/null | extrude3d --sectors 24 2> /dev/null | assemble --model fe3d -o f.mat 2> /dev/null ||
    { fail "making the coarse fe3d matrices"; finish; }
modes --fmax 6000 -i f.mat -o m.mat 2> /dev/null && modes --fmax 6000 --tsv -i f.mat -o m.tsv 2> /dev/null || fail "modes"
assemble --model modal --basis m.mat -i f.mat -o mm.mat 2> /dev/null || fail "assemble --model modal"
campbell --speed 0:300:100 --fmax 3000 -i mm.mat -o c.mat 2> /dev/null || fail "campbell"
campbell --speed 0:300:100 --fmax 3000 --tsv -i mm.mat -o c.tsv 2> /dev/null || fail "campbell --tsv"

# campbell: every root, as campbell --tsv prints it.
run_ok "python: campbell container" -- "$py" "$script" c.mat && awk 'NR > 2' run.out | sort > py_roots.txt
awk -F'\t' -v OFS='\t' 'NR > 1 { print $1, $3, $4, $5 }' c.tsv | sort > tsv_roots.txt
same_bytes py_roots.txt tsv_roots.txt "roots read by python vs campbell --tsv (speed h direction freq)"

# modes: the table of modes --tsv.
run_ok "python: modes container" -- "$py" "$script" m.mat && awk 'NR > 1' run.out > py_modes.txt
awk -F'\t' -v OFS='\t' '{ print $1, $2, $3, $4, $5 }' m.tsv > tsv_modes.txt
same_bytes py_modes.txt tsv_modes.txt "modes read by python vs modes --tsv"

# Model 2: sqrt(K_ii) / 2 pi computed in Python = the basis modes' frequencies (elastic ones;
# the rigid modes are the exact rigid motions there), and M = I.
run_ok "python: modal-matrices container" -- "$py" "$script" mm.mat && cp run.out py_modal.txt
grep -q '^# |M - I| = 0.0e+00' py_modal.txt && pass || fail "M read by python is not the identity: $(sed -n 2p py_modal.txt)"
awk -F'\t' 'NR == FNR { if (FNR > 1) f[$1] = $2; next }
    FNR > 3 && $5 != "rigid" { n++; d = $2 - f[$1]; if (d < 0) d = -d; if (d > 1e-6 * f[$1] + 1e-6) print "mode " $1 ": " $2 " Hz from K, " f[$1] " in the modes table" }
    END { if (n < 20) print "only " n " elastic modes compared" }' m.tsv py_modal.txt > modal.err
[ ! -s modal.err ] && pass || { fail "Model 2's K read by python:"; show modal.err; }

# The examples built on the reader: modes_table.py, campbell_plot.py, frf_plot.py.

ex="$EW_SRC/share/eulerwheel/examples"
run_ok "python: modes_table.py" -- "$py" "$ex/modes_table.py" m.mat && cp run.out py_table.txt
cut -f 1-6 m.tsv > tsv_table.txt
same_bytes py_table.txt tsv_table.txt "modes_table.py vs modes --tsv (6 columns)"
run_ok "python: modes_table.py --fmax" -- "$py" "$ex/modes_table.py" m.mat --fmax 1000 && cp run.out py_table_1000.txt
awk -F'\t' 'NR == 1 || $2 < 1000' tsv_table.txt > tsv_table_1000.txt
same_bytes py_table_1000.txt tsv_table_1000.txt "modes_table.py --fmax 1000 vs modes --tsv below 1000 Hz"
run_ok "python: campbell_plot.py" -- "$py" "$ex/campbell_plot.py" c.mat && awk 'NR > 1' run.out | sort > py_plot_roots.txt
same_bytes py_plot_roots.txt tsv_roots.txt "campbell_plot.py roots vs campbell --tsv"
run_ok "python: campbell_plot.py --h 2" -- "$py" "$ex/campbell_plot.py" c.mat --h 2 && awk 'NR > 1' run.out | sort > py_h2.txt
awk -F'\t' '$2 == 2' tsv_roots.txt > tsv_h2.txt
[ -s tsv_h2.txt ] && pass || fail "campbell --tsv has no h = 2 root to compare"
same_bytes py_h2.txt tsv_h2.txt "campbell_plot.py --h 2 vs the h = 2 rows of campbell --tsv"
if "$py" -c 'import matplotlib' 2> /dev/null; then
    run_ok "python: campbell_plot.py --png" -- "$py" "$ex/campbell_plot.py" c.mat --png c.png
    [ "$(head -c 4 c.png 2> /dev/null | od -An -tx1 | tr -d ' \n')" = 89504e47 ] && pass || fail "campbell_plot.py wrote no PNG"
else
    # Without matplotlib a plot asked for is an error saying what is missing, not a silent no-op.
    expect_exit '[1-9][0-9]*' 'needs matplotlib' -- "$py" "$ex/campbell_plot.py" c.mat --png c.png
    no_file c.png
fi
if [ -x "$EW_BIN/frf" ]; then
    if frf -i mm.mat -o r.mat 2> frf.err && frf --tsv -i mm.mat -o r.tsv 2>> frf.err; then
        for t in zz tr; do
            run_ok "python: frf_plot.py --term $t" -- "$py" "$ex/frf_plot.py" r.mat --term $t && awk 'NR > 2' run.out > py_frf_$t.txt
            awk -F'\t' -v t=$t -v OFS='\t' 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
                { print $1, $c[t "_mag"], $c[t "_phase_deg"], $c[t "_re"], $c[t "_im"] }' r.tsv > tsv_frf_$t.txt
            same_table "frf_plot.py $t vs frf --tsv" py_frf_$t.txt tsv_frf_$t.txt
        done
        expect_exit '[1-9][0-9]*' "no term 'xy'" -- "$py" "$ex/frf_plot.py" r.mat --term xy
    else
        fail "frf on the modal matrices:"; show frf.err
    fi
else
    note "no frf tool in $EW_BIN: frf_plot.py untested"
fi
expect_exit '[1-9][0-9]*' 'is not a modes container' -- "$py" "$ex/modes_table.py" c.mat

# Unix manners: | head ends quietly.
"$py" "$script" c.mat 2> head.err | head -n 2 > /dev/null
[ ! -s head.err ] && pass || { fail "python example | head wrote to stderr:"; show head.err; }
finish
