#!/usr/bin/env bash
# The rotating-frame Campbell of Model 1 against the fixed-frame (Eulerian) one at one speed
# (issue 20, performance: "in the time of today's Eulerian one or less"), on the same fe3d
# matrices: wall time and peak RSS of each, and the largest per-root discrepancy of the
# rotating roots from the fixed ones shifted by h Omega (the Eulerian model's convective
# discretisation, docs/rotating-frame.md §3).
#
#   bench/rotating_frame.sh [BIN [WORKDIR]]   BIN: the tools (default <repo>/install/bin)
# Environment: SECTORS (132: with the default section the paper's 136,620 DOF), SIZE (the
#   profile2mesh --size, default its own), SPEED (300 km/h), FMAX (5000 Hz), FIRST (fixed:
#   the frame run first; rotating swaps them, to tell the load's drift from the frames).
# Prints a Markdown table on stdout (figures go to bench/RESULTS-fe3d.md with date, machine, load).
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib_timing.sh"  # timed, wall_s, rss_mb, load_at
bin=${1:-$here/../install/bin}
work=${2:-$(mktemp -d)}
SECTORS=${SECTORS:-132} SPEED=${SPEED:-300} FMAX=${FMAX:-5000}
size=()
[ -n "${SIZE:-}" ] && size=(--size "$SIZE")
mkdir -p "$work"
frame_row() { echo "| $2 | $(wall_s "$1") | $(rss_mb "$1") | $(load_at "$1") |"; }

if [ ! -s "$work/wheel.fe3d.mat" ]; then
    "$bin/profile2mesh" "${size[@]}" -o "$work/wheel.mesh.mat" &&
        "$bin/extrude3d" --sectors "$SECTORS" -i "$work/wheel.mesh.mat" -o "$work/wheel.solid.mat" &&
        timed assemble "$bin/assemble" --model fe3d -i "$work/wheel.solid.mat" -o "$work/wheel.fe3d.mat" || exit 1
fi
dofs=$("$bin/matinfo" "$work/wheel.fe3d.mat" | awk '$1 == "M" { split($3, d, "x"); print d[1] }')
for frame in $([ "${FIRST:-fixed}" = rotating ] && echo rotating fixed || echo fixed rotating); do
    timed $frame "$bin/campbell" -i "$work/wheel.fe3d.mat" --speed "$SPEED" --fmax "$FMAX" --tsv -v --frame $frame || exit 1
done
d=$(python3 "$here/../tests/cli/rotating_frame_check.py" shift "$work/fixed.out" "$work/rotating.out" "$FMAX")
echo "$dofs DOF ($SECTORS sectors${SIZE:+, --size $SIZE}), $SPEED km/h, fmax $FMAX Hz, $(nproc) cores; $(date -u +%Y-%m-%d)"
echo
echo "| campbell --speed $SPEED --fmax $FMAX --tsv | wall s | peak RSS MB | load at start |"
echo "|---|---|---|---|"
frame_row fixed "--frame fixed (Eulerian)"
frame_row rotating "--frame rotating"
echo
echo "roots: $(($(grep -c '' "$work/fixed.out") - 1)) fixed, $(($(grep -c '' "$work/rotating.out") - 1)) rotating;" \
    "largest relative |rotating - (fixed - h Omega)| per root: $d"
for f in fixed rotating; do echo "$f: $(grep -v '^$' "$work/$f.err" | tail -n 1)"; done
