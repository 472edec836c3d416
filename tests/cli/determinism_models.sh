#!/bin/bash
# Determinism, part 1 (meshes, matrices, modes, file tools): every run of the same input
# gives the same bytes, whatever --threads, and run after run. Each command is run with
# --threads 1 twice and --threads 2 twice and all four outputs must be byte-identical (cmp):
# containers carry their provenance (tool, version, the command without -i/-o/--threads/-v/-q/
# --max-memory, the history) and no time stamp, so nothing in them may depend on the run.
# The modes prove that degenerate pairs and eigenvector signs are normalised: the 3-D
# wheel's pairs are exactly degenerate (cyclic mesh), any basis of a pair would do.
# Part 2 (analyses on these outputs) is determinism_analyses.sh.
. "$(dirname "$0")/lib.sh"
require profile2mesh extrude3d assemble modes matinfo matdiff


four_runs sec mat profile2mesh --size 40
four_runs sec8 mat profile2mesh --size 40 --order 2
four_runs solid mat extrude3d --sectors 24 -i sec.mat
four_runs axi mat assemble --harmonics 0:4 -i sec.mat
four_runs f3 mat assemble --model fe3d -i solid.mat
four_runs modes_axi mat modes --fmax 3000 -i axi.mat
four_runs modes_axi_tsv tsv modes -n 3 --tsv -i axi.mat
four_runs modes_f3 mat modes --fmax 2500 -i f3.mat
four_runs modal mat assemble --model modal --basis modes_f3.mat -i f3.mat
four_runs info txt matinfo -i modes_f3.mat
four_runs dump txt matinfo --dump --var freq_hz -i modes_f3.mat

# The 3-D wheel has exactly degenerate pairs: the test above is only as strong as that.
pairs=$(modes --fmax 2500 --tsv -i f3.mat 2> /dev/null | awk -F'\t' 'NR > 1 && $6 == 2' | wc -l)
if [ "$pairs" -ge 4 ]; then pass; else fail "expected degenerate pairs among the 3-D modes, got $pairs paired rows"; fi

# matdiff: the report and its status are the same whatever the threads (equal and unequal files).
profile2mesh --size 38 -o other.mat 2> /dev/null || fail "profile2mesh --size 38"
for t in 1 2; do
    for n in a b; do
        matdiff --threads $t sec.mat sec.mat > "eq.$t$n.txt" 2>&1
        echo "status $?" >> "eq.$t$n.txt"
        matdiff --threads $t sec.mat other.mat > "ne.$t$n.txt" 2>&1
        echo "status $?" >> "ne.$t$n.txt"
        same_bytes eq.1a.txt "eq.$t$n.txt" "matdiff of equal files, --threads $t"
        same_bytes ne.1a.txt "ne.$t$n.txt" "matdiff of different files, --threads $t"
    done
done
grep -q 'status 0' eq.1a.txt && pass || fail "matdiff of a file with itself: status is not 0"
grep -q 'status 1' ne.1a.txt && pass || fail "matdiff of two meshes: status is not 1"

# The provenance holds the command as given, nothing of the run: no time stamp, no thread count.
run_ok "matinfo --dump command" -- matinfo --dump --var command -i modes_f3.mat
grep -q 'modes --fmax 2500' run.out && pass || { fail "command not recorded as 'modes --fmax 2500'"; show run.out; }
if grep -Eq 'threads|20[0-9][0-9]-[01][0-9]-' run.out; then fail "the recorded command holds the threads or a date"; show run.out; else pass; fi
finish
