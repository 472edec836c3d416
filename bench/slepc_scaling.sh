#!/usr/bin/env bash
# The SLEPc backend of `modes` (docs/distributed.md) with 1 and 2 MPI ranks beside the serial
# solver, on the 3-D wheel at a few sizes: wall time, parallel efficiency, peak memory (VmHWM)
# of each rank, and the memory per DOF that sizes a cluster run. Figures: bench/RESULTS-slepc.md.
#
#   bench/slepc_scaling.sh [BIN [WORKDIR]]   BIN: the tools (default <repo>/build/bin)
# Environment: SECTORS (space-separated extrude3d --sectors of the built-in H8 wheel; default
#   "36 72": about 37k and 75k DOF; 132 is the paper's 136,620 DOF), FMAX (5000 Hz), REPS (2:
#   serial, 1 rank, 2 ranks alternated that many times, one table row each).
# CAMPBELL_SECTORS (default none): the same for `campbell --speed 300` (one speed, the rotating
#   3-D problem, fixed frame, roots below CAMPBELL_FMAX, default 2000 Hz), serial against
#   `mpirun -np 1|2 campbell --backend slepc`, with the worst relative difference of the roots
#   (of those whose error bounds are below 1e-8 in both); MODES=0 skips the modes table.
# GROUPS_SECTORS (default none): `mpirun -np 2 campbell --backend slepc --speed GROUPS_SPEEDS`
#   (default 75:300:75, four speeds) with --groups 1 (every speed on both ranks) and
#   --groups 2 (two groups of one rank, each building the basis and solving two speeds), with
#   the worst relative difference of the roots between the two.
# Prints `uptime` before and after (the machine is shared) and a Markdown table. Each rank's
# peak memory is GNU time's maximum resident set (VmHWM) of that rank's process; its CPU
# seconds (user + system) are shown beside the wall times, which a loaded machine inflates.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib_timing.sh"  # mpi_bench, ranks_timed, ranks_wall, per_rank, time_mb, time_cpu, built_in_fe3d, dof_of
bin=${1:-$here/../build/bin}
work=${2:-$(mktemp -d)}
mkdir -p "$work"
fmax=${FMAX:-5000}
# OpenMPI's ranks poll while they wait; OMPI_MCA_mpi_yield_when_idle=1 makes them yield the
# core instead (faster under heavy load, slower at low load: RESULTS-slepc.md). Passed through.
mpi_bench slepc_scaling "$bin"/{profile2mesh,extrude3d,assemble,modes,campbell,matinfo,eulerwheel-slepc}
# cells FN PREFIX_SERIAL PREFIX: "serial / 1 rank / 2 ranks (r0, r1)" of FN over the time files
# of a serial run and of PREFIX.1.* and PREFIX.2.* (the runs on 1 and 2 ranks).
cells() { echo "$($1 "$2") / $($1 "$3.1.0") / $(per_rank "$1" "$3.2" 2)"; }
# roots FILE: omega and error bound [Hz] of each root at a frequency, one line each (the
# rigid roots at zero aside: which of the null space's motions is reported is round-off).
roots() {
    paste <("$bin/matinfo" --dump --var root_omega "$1" | tail -n +3) <("$bin/matinfo" --dump --var root_error_hz "$1" | tail -n +3) |
        awk '$1 != 0'
}
root_count() { "$bin/matinfo" --dump --var root_omega "$1" | tail -n +3 | wc -l; }
worst() {
    paste <(roots "$1") <(roots "$2") | awk '{ w = $1 < 0 ? -$1 : $1; if (w == 0) next; e = 6.283185307179586 * ($2 > $4 ? $2 : $4)
        if (e > 1e-8 * w) next; d = ($1 - $3) / w; if (d < 0) d = -d; if (d > m) m = d } END { printf "%.1e", m }'
}
if [ "${MODES:-1}" != 0 ]; then
# Serial, 1 rank and 2 ranks alternate, REPS times, so that each ratio compares runs made under
# the same load; the 2-rank runs log PETSc's stages (-log_view), the last one's printed below.
reps=${REPS:-2}
logs=()
echo
echo "| sectors | DOF | run | modes (Sturm) | load | wall: serial / SLEPc 1 rank / 2 ranks | 2 ranks / serial (wall) | CPU s: serial / 1 rank / 2 ranks (r0, r1) | peak MB: serial / 1 rank / 2 ranks (r0, r1) |"
echo "|---|---|---|---|---|---|---|---|---|"
for n in ${SECTORS:-36 72}; do
    tag=$work/w$n
    built_in_fe3d "$tag.fe3d.mat" "$n"
    dof=$(dof_of "$tag.fe3d.mat")
    sturm() { "$bin/matinfo" --dump --var sturm_count "$1" | tail -1 | tr -d ' '; }
    for rep in $(seq "$reps"); do
        load=$(cut -d' ' -f1 /proc/loadavg)
        /usr/bin/time -f "%e %M %U %S" -o "$tag.t.serial" "$bin/modes" --fmax "$fmax" -i "$tag.fe3d.mat" -o "$tag.serial.mat"
        for np in 1 2; do
            PETSC_OPTIONS="${PETSC_OPTIONS:-} $([ $np = 2 ] && echo "-log_view :$tag.log2.txt")" \
            ranks_timed "$tag.t.$np" -np $np -x PETSC_OPTIONS -- "$bin/modes" --backend slepc --fmax "$fmax" -i "$tag.fe3d.mat" -o "$tag.slepc$np.mat"
        done
        s0=$(sturm "$tag.serial.mat") s1=$(sturm "$tag.slepc1.mat") s2=$(sturm "$tag.slepc2.mat")
        [ "$s0" = "$s1" ] && [ "$s0" = "$s2" ] || { echo "slepc_scaling: Sturm counts differ: $s0 $s1 $s2" >&2; exit 1; }
        ts=$(cut -d' ' -f1 "$tag.t.serial") t1=$(cut -d' ' -f1 "$tag.t.1.0")
        t2=$(ranks_wall "$tag.t.2")
        ratio=$(awk -v a="$t2" -v b="$ts" 'BEGIN { printf "%.2f", a / b }')
        echo "| $n | $dof | $rep | $s0 | $load | ${ts} / ${t1} / ${t2} s | $ratio | $(cells time_cpu "$tag.t.serial" "$tag.t") | $(cells time_mb "$tag.t.serial" "$tag.t") |"
        rm -f "$tag.serial.mat" "$tag.slepc1.mat" "$tag.slepc2.mat"
    done
    rm -f "$tag.fe3d.mat"
    logs+=("$n:$tag.log2.txt")
done
for l in "${logs[@]}"; do
    echo
    echo "2 ranks, ${l%%:*} sectors, the last run's PETSc stages and main events (-log_view: stages averaged over the ranks, events their maximum):"
    echo
    sed -nE '/^Summary of Stages/,/^---/ s/^ *[0-9]+: +(.*): +([0-9.e+-]+) +([0-9.]+%).*/    \1: \2 s (\3)/p' "${l#*:}"
    awk '/^(MatSolve|MatMatSolve|MatCholFctrSym|MatCholFctrNum|MatMult|MatMatMultNum|BVOrthogonalizeV|VecScatterEnd) / && !seen[$1]++ { printf "    %-16s %5d calls %s s\n", $1, $2, $4 }' "${l#*:}"
done
fi
if [ -n "${CAMPBELL_SECTORS:-}" ]; then
cfmax=${CAMPBELL_FMAX:-2000}
echo
echo "campbell --speed 300 --fmax $cfmax (one speed, fixed frame):"
echo
echo "| sectors | DOF | roots | wall: serial / SLEPc 1 rank / 2 ranks | CPU s: serial / 1 rank / 2 ranks (r0, r1) | peak MB: serial / 1 rank / 2 ranks (r0, r1) | worst rel. diff. 1, 2 ranks |"
echo "|---|---|---|---|---|---|---|"
for n in $CAMPBELL_SECTORS; do
    tag=$work/c$n
    built_in_fe3d "$tag.fe3d.mat" "$n"
    dof=$(dof_of "$tag.fe3d.mat")
    /usr/bin/time -f "%e %M %U %S" -o "$tag.t.serial" "$bin/campbell" --speed 300 --fmax "$cfmax" -i "$tag.fe3d.mat" -o "$tag.serial.mat"
    for np in 1 2; do
        ranks_timed "$tag.t.$np" -np $np -- "$bin/campbell" --backend slepc --speed 300 --fmax "$cfmax" -i "$tag.fe3d.mat" -o "$tag.slepc$np.mat"
    done
    nr=$(root_count "$tag.serial.mat")
    ts=$(cut -d' ' -f1 "$tag.t.serial") t1=$(cut -d' ' -f1 "$tag.t.1.0")
    t2=$(ranks_wall "$tag.t.2")
    echo "| $n | $dof | $nr | ${ts} / ${t1} / ${t2} s | $(cells time_cpu "$tag.t.serial" "$tag.t") | $(cells time_mb "$tag.t.serial" "$tag.t") | $(worst "$tag.serial.mat" "$tag.slepc1.mat"), $(worst "$tag.serial.mat" "$tag.slepc2.mat") |"
    rm -f "$tag".*.mat
done
fi
if [ -n "${GROUPS_SECTORS:-}" ]; then
cfmax=${CAMPBELL_FMAX:-2000}
speeds=${GROUPS_SPEEDS:-75:300:75}
echo
echo "mpirun -np 2 campbell --backend slepc --speed $speeds --fmax $cfmax, --groups 1 and 2 (fixed frame):"
echo
echo "| sectors | DOF | roots | groups | wall | CPU s (r0, r1) | peak MB (r0, r1) | worst rel. diff. to 1 group |"
echo "|---|---|---|---|---|---|---|---|"
for n in $GROUPS_SECTORS; do
    tag=$work/g$n
    built_in_fe3d "$tag.fe3d.mat" "$n"
    dof=$(dof_of "$tag.fe3d.mat")
    for g in 1 2; do
        ranks_timed "$tag.t.g$g" -np 2 -- "$bin/campbell" --backend slepc --groups "$g" --speed "$speeds" --fmax "$cfmax" -i "$tag.fe3d.mat" -o "$tag.g$g.mat"
    done
    nr=$(root_count "$tag.g1.mat")
    for g in 1 2; do
        d=$([ $g = 1 ] && echo - || worst "$tag.g1.mat" "$tag.g2.mat")
        echo "| $n | $dof | $nr | $g | $(ranks_wall "$tag.t.g$g") s | $(per_rank time_cpu "$tag.t.g$g" 2) | $(per_rank time_mb "$tag.t.g$g" 2) | $d |"
    done
    rm -f "$tag".*.mat
done
fi
echo
echo "uptime after: $(uptime)"
