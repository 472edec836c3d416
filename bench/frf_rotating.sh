#!/usr/bin/env bash
# frf --frame rotating (Hill's method on Model 1 in the rotating frame, docs/rotating-frame.md
# §7) against the Eulerian 3-D frf (direct sparse LU at every frequency) on the same fe3d
# matrices of a perfect wheel at one speed, undamped (the Eulerian 3-D frf has no damping at
# speed): wall and CPU time and peak RSS of each (CPU: the machine is shared), and the
# largest difference of the direct terms relative to the largest term at each frequency.
#
#   bench/frf_rotating.sh [BIN [WORKDIR]]   BIN: the tools (default <repo>/install/bin)
# Environment: SECTORS (48), SIZE (profile2mesh --size, default its own), SPEED (300 km/h),
#   BAND (100:5000 Hz), PPD (10 points per decade), SIDEBANDS (3).
# Prints a Markdown table on stdout (figures go to bench/RESULTS-frf.md with date, machine, load).
set -uo pipefail
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib_timing.sh"  # timed, wall_s, cpu_s, rss_mb, load_at
bin=${1:-$here/../install/bin}
work=${2:-$(mktemp -d)}
SECTORS=${SECTORS:-48} SPEED=${SPEED:-300} BAND=${BAND:-100:5000} PPD=${PPD:-10} SIDEBANDS=${SIDEBANDS:-3}
size=()
[ -n "${SIZE:-}" ] && size=(--size "$SIZE")
mkdir -p "$work"
time_format='%e %M %U %S'
frf_row() { echo "| $2 | $(wall_s "$1") | $(cpu_s "$1") | $(rss_mb "$1") | $(load_at "$1") |"; }

if [ ! -s "$work/wheel.fe3d.mat" ]; then
    "$bin/profile2mesh" "${size[@]}" -o "$work/wheel.mesh.mat" &&
        "$bin/extrude3d" --sectors "$SECTORS" -i "$work/wheel.mesh.mat" -o "$work/wheel.solid.mat" &&
        "$bin/assemble" --model fe3d -i "$work/wheel.solid.mat" -o "$work/wheel.fe3d.mat" || exit 1
fi
dofs=$("$bin/matinfo" "$work/wheel.fe3d.mat" | awk '$1 == "M" { split($3, d, "x"); print d[1] }')
common=(-i "$work/wheel.fe3d.mat" --speed "$SPEED" --damping none --f "$BAND" --ppd "$PPD" --per-bandwidth 0 --tsv -v)
timed eulerian "$bin/frf" "${common[@]}" || exit 1
timed hill "$bin/frf" "${common[@]}" --frame rotating --sidebands "$SIDEBANDS" || exit 1
n=$(($(wc -l < "$work/eulerian.out") - 1))
d=$(python3 "$here/../tests/cli/frf_rotating_check.py" equal "$work/hill.out" "$work/eulerian.out")
s=$(python3 "$here/../tests/cli/frf_rotating_check.py" sidebands "$work/hill.out" $(seq -"$SIDEBANDS" -1) $(seq 1 "$SIDEBANDS"))
echo "$dofs DOF ($SECTORS sectors${SIZE:+, --size $SIZE}), $SPEED km/h, $n frequencies over $BAND Hz, $(nproc) cores; $(date -u +%Y-%m-%d)"
echo
echo "| frf | wall s | CPU s (user + sys) | peak RSS MB | load before |"
echo "|---|---|---|---|---|"
frf_row eulerian "Eulerian, direct sparse LU per frequency"
frf_row hill "--frame rotating (Hill, reduced), --sidebands $SIDEBANDS"
echo
echo "Hill's basis: $(grep -o '[0-9]*-vector Ritz basis' "$work/hill.err") ($(grep -o 'non-rotating modes below [0-9]* Hz' "$work/hill.err"))."
echo "Direct terms, max |H_hill - H_euler| / max |H_euler| over the frequencies: $d; sidebands +-1..$SIDEBANDS: $s of the direct term."
