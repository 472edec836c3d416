#!/bin/bash
# --max-memory bounds the process tree: on Model 1 (above 20,000 DOF) modes makes its Sturm
# count in a child process (MUMPS' LDL^T) while it factorises the shift (CHOLMOD), so the
# limit must hold for the two processes together (docs/memory-limits.md, "The process tree").
# The estimate -v prints must be at least the tree's peak measured from outside
# (tree_peak.py: the Pss of every process of the tree summed, every 10 ms; a page the child
# shares copy-on-write counts once) and at most twice it. A limit between the parent's parts
# alone (what the estimate was before it counted the child) and that peak is refused, exit 2
# with one line, before either factorisation: the refused run's tree stays below the limit.
. "$(dirname "$0")/lib.sh"
require profile2mesh extrude3d assemble modes
py=$(command -v /usr/bin/python3 || command -v python3) || { fail "no python3"; finish; }
TREE="$py ${EW_SRC:?EW_SRC must name the source tree}/tests/cli/tree_peak.py --interval 0.01"

make() { "$@" 2> make.err || { fail "making the inputs: '$*'"; show make.err; finish; }; }
make profile2mesh --size 40 -o sec.mat
make extrude3d --sectors 60 -i sec.mat -o solid.mat
make assemble --model fe3d -i solid.mat -o f3.mat

# kB of "12.5 MB"
kb() { awk -v s="$1" 'BEGIN { split(s, a, " "); print int(a[1] * (a[2] == "GB" ? 1e6 : a[2] == "MB" ? 1e3 : 1)) }'; }
$TREE --out tree.txt -- modes -v --fmax 3000 -i f3.mat -o modes.mat 2> tree.err ||
    { fail "modes under tree_peak.py failed"; show tree.err; finish; }
mem=$(sed -n 's/^modes: memory: //p' tree.err)
est_kb=$(kb "$(sed -n 's/^estimated peak \([0-9.]* [kMG]B\).*/\1/p' <<< "$mem")")
child_kb=$(kb "$(sed -n "s/.*MUMPS LDL^T in the Sturm count's process ~ \([0-9.]* [kMG]B\).*/\1/p" <<< "$mem")")
tree_kb=$(sed -n 's/.*tree_pss_kB=\([0-9]*\).*/\1/p' tree.txt)
procs=$(sed -n 's/.*processes=\([0-9]*\).*/\1/p' tree.txt)
if [ "${procs:-0}" -ge 2 ] && [ "${child_kb:-0}" -gt 0 ] && [ "${tree_kb:-0}" -gt 0 ]; then pass; else
    fail "modes at 21,060 DOF: no Sturm-count process seen (${procs:-0} processes) or no part for it in -v: $mem"
    finish
fi
if [ "$est_kb" -ge "$tree_kb" ] && [ "$est_kb" -le $((2 * tree_kb)) ]; then pass; else
    fail "modes: estimated peak $est_kb kB does not bound the process tree's measured peak $tree_kb kB within 2x ($mem)"
fi

old_kb=$((est_kb - child_kb))
if [ "$old_kb" -lt "$tree_kb" ]; then
    limit_kb=$(((old_kb + tree_kb) / 2))
    rm -f out.*
    $TREE --out refused.txt -- modes --fmax 3000 --max-memory "${limit_kb}k" -i f3.mat -o out.mat > exit.out 2> exit.err
    rc=$?
    refused_kb=$(sed -n 's/.*tree_pss_kB=\([0-9]*\).*/\1/p' refused.txt)
    if [ $rc = 2 ] && [ "$(grep -c '' exit.err)" = 1 ] &&
        grep -Eq "^modes: error: needs about [0-9.]+ MB \(.*MUMPS LDL\^T [^~]*~ [0-9.]+ MB.*\), more than --max-memory [0-9.]+ MB; " exit.err; then
        pass
    else
        fail "--max-memory ${limit_kb}k (between the parent's $old_kb kB and the tree's $tree_kb kB): exit $rc, expected 2 with one line"
        show exit.err
    fi
    no_file out.mat
    if [ "${refused_kb:-999999999}" -le "$limit_kb" ]; then pass; else
        fail "the refused run's tree reached ${refused_kb:-?} kB, over its --max-memory ${limit_kb}k: it allocated before refusing"
    fi
    [ -n "${EW_VERBOSE_TIMES:-}" ] && note "estimate $est_kb kB (child $child_kb kB), tree peak $tree_kb kB; refused at $limit_kb kB, tree then $refused_kb kB"
else
    fail "modes: the parent's parts alone ($old_kb kB) bound the tree's peak ($tree_kb kB): the case does not test the child"
fi
# The same input without --max-memory limits: the same bytes (the exchange with the child
# changes no result).
run_ok "modes --threads 1" -- modes --threads 1 --fmax 3000 -i f3.mat -o inline.mat
same_bytes modes.mat inline.mat "modes with the count beside (default) and inline (--threads 1)"
finish
