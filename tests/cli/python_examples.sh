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

# Unix manners: | head ends quietly.
"$py" "$script" c.mat 2> head.err | head -n 2 > /dev/null
[ ! -s head.err ] && pass || { fail "python example | head wrote to stderr:"; show head.err; }
finish
