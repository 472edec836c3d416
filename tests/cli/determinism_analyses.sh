#!/bin/bash
# Determinism, part 2 (analyses): campbell (Model 3, Model 1, Model 2), mactrack, couplingmap,
# orbits, frf (Models 3, 2, 1) and modeshapes (VTU, glTF, gnuplot table) give the same bytes
# with --threads 1 and --threads 2, run after run (each command 4 times: threads 1, 1, 2, 2).
# Their inputs are made once here as in determinism_models.sh (which proves those stable).
# The roots of the 3-D and modal Campbell diagrams include degenerate pairs at rest and
# their eigenvectors: equal bytes prove that pairs and signs are normalised.
. "$(dirname "$0")/lib.sh"
require profile2mesh extrude3d assemble modes campbell mactrack couplingmap orbits frf modeshapes


# four_runs_stdout DESC CMD...: the same for a command that writes to stdout only.
four_runs_stdout() {
    local desc=$1 n t
    shift
    for n in 1 2 3 4; do
        t=$(((n + 1) / 2))
        "$@" --threads "$t" > "out.$n.txt" 2> run.err || { fail "$desc: '$* --threads $t' failed"; show run.err; return 1; }
    done
    same_bytes out.1.txt out.2.txt "$desc: two runs with --threads 1"
    same_bytes out.1.txt out.3.txt "$desc: --threads 1 vs --threads 2"
    same_bytes out.3.txt out.4.txt "$desc: two runs with --threads 2"
}

make() { "$@" 2> make.err || { fail "making the inputs: '$*'"; show make.err; finish; }; }
make profile2mesh --size 40 -o sec.mat
make extrude3d --sectors 24 -i sec.mat -o solid.mat
make assemble --model fe3d -i solid.mat -o f3.mat
make assemble --harmonics 0:4 -i sec.mat -o axi.mat
make modes --fmax 4000 -i f3.mat -o m.mat
make modes --fmax 3000 -i axi.mat -o ma.mat
make assemble --model modal --basis m.mat -i f3.mat -o mm.mat

four_runs c_axi mat campbell --speed 0:200:50 --fmax 1500 -i axi.mat
four_runs c_axi_tsv tsv campbell --speed 0:200:100 --fmax 1500 --tsv -i axi.mat
four_runs c_f3 mat campbell --speed 0:100:100 --fmax 800 --no-sturm -i f3.mat
four_runs c_modal mat campbell --speed 0:200:20 --fmax 1500 -i mm.mat
four_runs track mat mactrack -i c_modal.mat
four_runs track_axi tsv mactrack --tsv -i c_axi.mat
four_runs coupling tsv couplingmap --tsv -i mm.mat
four_runs orbits_axi tsv orbits --roots 1:8 --tsv -i c_axi.mat
four_runs orbits_f3 tsv orbits --roots 7:8 --point 0.07,0.4265,90 --tsv -i c_f3.mat
four_runs frf_axi mat frf --speed 100 --f 200:2000 --ppd 40 -i axi.mat
four_runs frf_modal tsv frf --speed 100 --f 200:2000 --ppd 40 --tsv -i mm.mat
four_runs frf_fe3d tsv frf --damping hysteretic --eta 2e-3 --freq 300,700,1100 --tsv -i f3.mat
four_runs shapes_f3 vtu modeshapes --modes 7:10 -i m.mat
four_runs shapes_axi glb modeshapes --sectors 24 --modes 1:6 -i ma.mat
four_runs shapes_campbell vtu modeshapes --modes 5:8 -i c_f3.mat
four_runs_stdout shapes_tsv modeshapes --modes 1 --surface-tsv -i ma.mat
finish
