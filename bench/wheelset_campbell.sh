#!/usr/bin/env bash
# The wheelset's Campbell diagram in Model 3 (issue 7, "Performance": a section of about
# 3000 DOF, 0-350 km/h in 71 speeds, H = 0..10, below 5 kHz, target under 3 s): the whole
# command three times with the container (all mode shapes), once with --tsv, once on one
# thread; the tool's own count (-v: points, certified, full-solver fall-backs, refined roots).
#
#   bench/wheelset_campbell.sh [BIN [WORKDIR]]   BIN: the tools (default <repo>/install/bin)
# Prints Markdown on stdout (also $WORKDIR/tables.md); exit 1 if a stage failed.
set -uo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/lib_timing.sh"  # timed, ok, wall_s, rss_mb, load_at, row

bin=${1:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/install/bin}
work=${2:-${TMPDIR:-/tmp}/ew-wheelset-campbell}
mkdir -p "$work"
export PATH="$bin:$PATH"
failed=0

timed mesh profile2mesh --wheelset standard --size 30 -o "$work/ws.mesh.mat" || exit 1
timed axi10 assemble --harmonics 0:10 -i "$work/ws.mesh.mat" -o "$work/ws.axi.mat" || exit 1
for k in 1 2 3; do
    timed "camp_$k" campbell --speed 0:350:5 --fmax 5000 -v -i "$work/ws.axi.mat" -o "$work/ws.camp.mat" || failed=1
done
timed camp_tsv campbell --speed 0:350:5 --fmax 5000 --tsv -i "$work/ws.axi.mat" || failed=1
timed camp_t1 campbell --threads 1 --speed 0:350:5 --fmax 5000 -v -i "$work/ws.axi.mat" -o "$work/ws.camp1.mat" || failed=1
dofs=$(matinfo "$work/ws.axi.mat" | awk '$1 == "M" { split($3, d, "x"); print d[1] }')

{
    echo "Wheelset (\`--wheelset standard --size 30\`, $dofs DOF), Campbell 0-350 km/h in 71 speeds, h 0..10, below 5 kHz:"
    echo
    echo "| stage | wall [s] | peak RSS [MB] | load | target |"
    echo "|---|---|---|---|---|"
    row axi10 "assemble --harmonics 0:10"
    for k in 1 2 3; do row "camp_$k" "campbell, container with mode shapes (run $k)" "< 3 s"; done
    row camp_tsv "campbell --tsv" "< 3 s"
    row camp_t1 "campbell --threads 1"
    echo
    echo "The tool's own count (-v): $(sed -n 's/^campbell: //p' "$work/camp_1.err" | head -1)."
} | tee "$work/tables.md"
exit $failed
