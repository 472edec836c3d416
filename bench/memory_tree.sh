#!/usr/bin/env bash
# modes' --max-memory estimate against the peak of its process tree (the tool and its Sturm
# count's child process, docs/memory-limits.md "The process tree"), measured from outside by
# tests/cli/tree_peak.py (Pss summed over the tree every 20 ms; Rss summed beside it, which
# counts the pages the child shares copy-on-write twice). Figures: bench/RESULTS-memory.md.
#
#   bench/memory_tree.sh [BIN [WORKDIR]]    BIN: the tools (default <repo>/install/bin)
# Environment: CASES (default "s40x60 s25x48 paper"; also "ws48", the quadratic standard
#   wheelset at 48 sectors, 397,923 DOF, about 8 GB: run it under the heavy-run lock).
# Prints Markdown on stdout, with `uptime` before and after; exit 1 if a run failed.
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
bin=${1:-$here/../install/bin}
work=${2:-${TMPDIR:-/tmp}/ew-memory-tree}
mkdir -p "$work"
export PATH="$bin:$PATH"
py=$(command -v /usr/bin/python3 || command -v python3)
failed=0
mb() { awk -v k="$1" 'BEGIN { printf "%.0f MB", k / 1e3 }'; }
kb() { awk -v s="$1" 'BEGIN { split(s, a, " "); print int(a[1] * (a[2] == "GB" ? 1e6 : a[2] == "MB" ? 1e3 : 1)) }'; }
echo "uptime before: $(uptime)"
echo
echo "| case | DOF | estimated peak | tree peak (Pss) | estimate / tree | tree Rss sum | largest process (VmHWM) | wall s | largest parts of the estimate |"
echo "|---|---|---|---|---|---|---|---|---|"
for c in ${CASES:-s40x60 s25x48 paper}; do
    f=$work/$c.fe3d.mat fmax=3000
    case $c in
        s40x60) [ -s "$f" ] || { profile2mesh --size 40 | extrude3d --sectors 60 | assemble --model fe3d -o "$f"; } ;;
        s25x48) [ -s "$f" ] || { profile2mesh --size 25 | extrude3d --sectors 48 | assemble --model fe3d -o "$f"; } ;;
        paper) fmax=5000; [ -s "$f" ] || { profile2mesh | extrude3d --sectors 132 | assemble --model fe3d -o "$f"; } ;;
        ws48) fmax=5000; [ -s "$f" ] || { profile2mesh --wheelset standard --order 2 --size 40 | extrude3d --sectors 48 | assemble --model fe3d -o "$f"; } ;;
        *) echo "memory_tree: unknown case $c" >&2; exit 2 ;;
    esac
    t0=$(date +%s.%N)
    if ! "$py" "$here/../tests/cli/tree_peak.py" --out "$work/$c.tree" -- modes -v --fmax "$fmax" -i "$f" -o "$work/$c.modes.mat" 2> "$work/$c.err"; then
        echo "FAILED $c: $(tail -n 1 "$work/$c.err")" >&2
        failed=1
        continue
    fi
    wall=$(awk -v a="$t0" -v b="$(date +%s.%N)" 'BEGIN { printf "%.0f", b - a }')
    m=$(sed -n 's/^modes: memory: //p' "$work/$c.err")
    est=$(sed -n 's/^estimated peak \([0-9.]* [kMG]B\).*/\1/p' <<< "$m")
    parts=$(sed -n 's/^estimated peak [0-9.]* [kMG]B (\(.*\)), peak resident.*/\1/p' <<< "$m")
    pss=$(sed -n 's/.*tree_pss_kB=\([0-9]*\).*/\1/p' "$work/$c.tree")
    rss=$(sed -n 's/.*tree_rss_kB=\([0-9]*\).*/\1/p' "$work/$c.tree")
    hwm=$(sed -n 's/.*hwm_max_kB=\([0-9]*\).*/\1/p' "$work/$c.tree")
    dof=$(matinfo "$f" | awk '$1 == "M" { split($3, d, "x"); print d[1] }')
    ratio=$(awk -v e="$(kb "$est")" -v p="$pss" 'BEGIN { printf "%.2f", e / p }')
    echo "| $c | $dof | $est | $(mb "$pss") | $ratio | $(mb "$rss") | $(mb "$hwm") | $wall | $parts |"
    rm -f "$work/$c.modes.mat"
done
echo
echo "uptime after: $(uptime)"
exit $failed
