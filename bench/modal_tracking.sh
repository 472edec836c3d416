#!/usr/bin/env bash
# Model 2 at speed (issue 4, "Performance"): from a 200-mode basis of the paper-size wheel,
# campbell for 601 speeds and mactrack on its output with its refinements, each timed as a
# whole command (reading and writing the containers included) and by the tools' own count of
# their computing (-v), with peak memory; mactrack both on the stored vectors and on a
# --no-vectors campbell file (it then solves every speed again and keeps only two speeds'
# vectors).
#
#   bench/modal_tracking.sh [BIN [WORKDIR]]   BIN: the tools (default <repo>/install/bin)
#                                             WORKDIR: default ${TMPDIR:-/tmp}/ew-modal-tracking
# Environment: MODES (a modes file of the paper-size fe3d matrices with >= NBASIS modes, else
#   made here: modes --fmax 15000, ~15 min on 2 busy cores), FE3D (its fe3d matrices, else made
#   here), NBASIS (200), SPEEDS (0:600:1), FMAX (5000).
# Prints Markdown on stdout (also $WORKDIR/tables.md); exit 1 if a stage failed.
set -uo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/lib_timing.sh"  # timed, ok, wall_s, rss_mb, load_at, row

bin=${1:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/install/bin}
work=${2:-${TMPDIR:-/tmp}/ew-modal-tracking}
NBASIS=${NBASIS:-200}
SPEEDS=${SPEEDS:-0:600:1}
FMAX=${FMAX:-5000}
mkdir -p "$work"
export PATH="$bin:$PATH"
failed=0

fe3d=${FE3D:-$work/wheel.fe3d.mat}
modes=${MODES:-$work/wheel.modes.mat}
if [ ! -s "$fe3d" ]; then
    timed mesh bash -c "profile2mesh | extrude3d | assemble --model fe3d -o '$fe3d'" || exit 1
fi
if [ ! -s "$modes" ]; then
    timed modes modes --fmax 15000 -i "$fe3d" -o "$modes" || exit 1
fi
timed basis assemble --model modal --basis "$modes" --basis-modes "1:$NBASIS" -i "$fe3d" -o "$work/modal.mat" -v || exit 1
timed campbell campbell -v --speed "$SPEEDS" --fmax "$FMAX" -i "$work/modal.mat" -o "$work/campbell.mat"
timed campbell_novec campbell -v --no-vectors --speed "$SPEEDS" --fmax "$FMAX" -i "$work/modal.mat" -o "$work/campbell-novec.mat"
timed mactrack mactrack -v --events -i "$work/campbell.mat" -o "$work/events.tsv"
timed mactrack_novec mactrack -v --events -i "$work/campbell-novec.mat" -o "$work/events-novec.tsv"
cmp -s "$work/events.tsv" "$work/events-novec.tsv" && same=yes || same=NO
# The built-in wheel is cyclic: no elastic track (above the solvers' 1 Hz zero band at both
# of two consecutive points) may change h or direction.
mactrack --tsv -i "$work/campbell.mat" -o "$work/tracks.tsv" 2> /dev/null || failed=1
changes=$(awk -F'\t' 'NR > 1 { if ($1 == t && $3 > 1 && f > 1 && ($4 != h || $5 != d)) n++; t = $1; h = $4; d = $5; f = $3 } END { print n + 0 }' "$work/tracks.tsv")

# The tools' own timing lines.
computing() { grep -Eo '[0-9.]+ s( on a basis|$)' "$work/$1.err" | head -n 1 | grep -Eo '^[0-9.]+'; }
{
    echo "### Model 2 at speed: $NBASIS-mode basis, speeds $SPEEDS, fmax $FMAX Hz"
    echo
    echo "$(grep -Eo '[0-9]+ basis modes of [0-9]+ .*Hz\)' "$work/basis.err")"
    echo
    echo "| Stage | Wall [s] | Peak RSS [MB] | Load at start | Computing (-v) [s] |"
    echo "|---|---|---|---|---|"
    for s in campbell campbell_novec mactrack mactrack_novec; do
        echo "$(row "$s" "$s" "$(computing "$s")")"
    done
    echo
    echo "- campbell: $(grep -E '^campbell:' "$work/campbell.err" | tail -n 1 | sed 's/^campbell: //')"
    echo "- mactrack: $(grep -E '^mactrack: [0-9]+ tracks' "$work/mactrack.err" | sed 's/^mactrack: //')"
    echo "- mactrack on the --no-vectors file: $(grep -E '^mactrack: [0-9]+ tracks' "$work/mactrack_novec.err" | sed 's/^mactrack: //')"
    echo "- the two events tables are byte-identical: $same"
    echo "- elastic tracks that change h or direction between consecutive points: $changes"
    echo "- events by kind: $(awk -F'\t' 'NR > 1 { n[$3 ($21 == "yes" ? " (symmetric)" : "")]++ } END { for (k in n) printf "%s %d; ", k, n[k] }' "$work/events.tsv")"
    echo "- largest coupling quoted for a symmetric crossing: $(awk -F'\t' 'NR > 1 && $21 == "yes" { g = $19 > $20 ? $19 : $20; if (g > m) m = g } END { printf "%.2e", m }' "$work/events.tsv") (relative)"
} | tee "$work/tables.md"
[ "$same" = yes ] && [ "$changes" = 0 ] || failed=1
exit $failed
