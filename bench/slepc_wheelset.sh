#!/usr/bin/env bash
# The largest 3-D wheelset `mpirun -np 2 modes --backend slepc` solves in this machine's memory
# (docs/distributed.md "The largest wheelset"): the quadratic standard wheelset at a number of
# sectors, its DOF count, the modes below FMAX and the Sturm count that certifies them, the wall
# and CPU seconds and the peak resident memory (VmHWM) of each rank. Figures: bench/RESULTS-slepc.md.
#
#   bench/slepc_wheelset.sh [BIN [WORKDIR]]   BIN: the tools (default <repo>/build/bin)
# Environment: SECTORS (space-separated extrude3d --sectors; default 48: 397,923 DOF), FMAX (5000),
#   NP (ranks, default 2). Each size needs about 27 KB per DOF over both ranks and its assembled
#   container on disk (5.7 KB per DOF). Prints `uptime` before and after: the machine is shared.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib_timing.sh"  # mpi_bench, ranks_timed, ranks_wall, per_rank, time_mb, dof_of
bin=${1:-$here/../build/bin}
work=${2:-$(mktemp -d)}
mkdir -p "$work"
fmax=${FMAX:-5000}
np=${NP:-2}
mpi_bench slepc_wheelset "$bin"/{profile2mesh,extrude3d,assemble,modes,matinfo,eulerwheel-slepc}
whole_cpu() { awk '{ printf "%.0f", $3 + $4 }' "$1"; }
echo
echo "| sectors | DOF | modes (Sturm) | assemble: wall s, peak MB | modes $np ranks: wall s (max) | CPU s per rank | peak MB per rank | sum MB | KB per DOF |"
echo "|---|---|---|---|---|---|---|---|---|"
for n in ${SECTORS:-48}; do
    tag=$work/ws$n
    "$bin/profile2mesh" --wheelset standard --order 2 --size 40 | "$bin/extrude3d" --sectors "$n" -o "$tag.mesh.mat"
    /usr/bin/time -f "%e %M" -o "$tag.t.assemble" "$bin/assemble" --model fe3d -i "$tag.mesh.mat" -o "$tag.fe3d.mat"
    rm -f "$tag.mesh.mat"
    dof=$(dof_of "$tag.fe3d.mat")
    ranks_timed "$tag.t" -np "$np" -- "$bin/modes" --backend slepc --fmax "$fmax" -i "$tag.fe3d.mat" -o "$tag.modes.mat"
    sturm=$("$bin/matinfo" --dump --var sturm_count "$tag.modes.mat" | tail -1 | tr -d ' ')
    found=$("$bin/matinfo" "$tag.modes.mat" | awk '$1 == "freq_hz" { split($3, s, "x"); print s[1] * s[2] }')
    [ "$sturm" = "$found" ] || { echo "slepc_wheelset: $found modes found, Sturm count $sturm" >&2; exit 1; }
    asm=$(awk '{ printf "%.1f s, %.0f MB", $1, $2 / 1024 }' "$tag.t.assemble")
    wall=$(awk -v m="$(ranks_wall "$tag.t")" 'BEGIN { printf "%.0f", m }')
    cpu=$(per_rank whole_cpu "$tag.t" "$np" " ")
    mem=$(per_rank time_mb "$tag.t" "$np" " ")
    sum=$(cat "$tag".t.[0-9]* | awk '{ s += $2 } END { printf "%.0f", s / 1024 }')
    per=$(awk -v s="$sum" -v d="$dof" 'BEGIN { printf "%.1f", s * 1024 / d }')
    echo "| $n | $dof | $sturm | $asm | $wall | $cpu | $mem | $sum | $per |"
    rm -f "$tag".*.mat
done
echo
echo "uptime after: $(uptime)"
