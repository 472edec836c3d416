#!/usr/bin/env bash
# SLEPc's PEP (bench/bench_pep: TOAR, shift-and-invert, MUMPS LU) against the project's
# reduced-basis method (`campbell --backend slepc`, docs/distributed.md) on the rotating 3-D
# problem at one speed, fixed frame, roots below FMAX. Figures: bench/RESULTS-slepc.md.
#
#   bench/pep_vs_reduced.sh [BUILD [WORKDIR]]   BUILD: the build tree (default <repo>/build)
# Environment: CASES (space-separated SECTORS[:SIZE], extrude3d --sectors and profile2mesh
#   --size of the built-in wheel; default "24:40 48": 8,424 and 49,680 DOF; 132 is the paper's
#   136,620), SPEED (300 km/h), FMAX (2000 Hz), NP ("1 2": the rank counts timed), REPS (2:
#   the two methods at each rank count alternated that many times, one table row each; 0: the
#   accuracy table only), TIMED (the --speed arguments timed, space-separated; default SPEED:
#   e.g. "300 75:300:75" times a sweep of four speeds too, where the reduced method builds its
#   basis once and PEP solves each speed from scratch), ACCURACY (1; 0: the timing only).
# For each case: the roots of bench_pep on one rank against the serial `campbell` (full
# precision, from its container): each nonzero root's relative difference beside the serial
# error bound, and the number PEP found in the band against the certificate. Then the timing
# table: wall (the slowest rank), CPU s (user + system) and peak resident MB (GNU time's
# maximum RSS, VmHWM) of each rank, the load average at the start of the run; for PEP its
# phases and number of solves. Prints `uptime` before and after (the machine is shared).
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
. "$here/lib_timing.sh"  # mpi_bench, ranks_timed, ranks_wall, per_rank, time_mb, time_cpu, built_in_fe3d, dof_of
build=${1:-$here/../build}
work=${2:-$(mktemp -d)}
mkdir -p "$work"
bin=$build/bin
pep=$build/bench/bench_pep
speed=${SPEED:-300}
fmax=${FMAX:-2000}
mpi_bench pep_vs_reduced "$bin"/{profile2mesh,extrude3d,assemble,campbell,matinfo,eulerwheel-slepc} "$pep"
for c in ${CASES:-24:40 48}; do
    sectors=${c%%:*}
    size=$([ "$c" != "$sectors" ] && echo "${c#*:}" || true)
    tag=$work/s$sectors
    built_in_fe3d "$tag.fe3d.mat" "$sectors" "$size"
    dof=$(dof_of "$tag.fe3d.mat")
    echo
    echo "## $sectors sectors${size:+, --size $size}: $dof DOF, $speed km/h, roots below $fmax Hz"
    if [ "${ACCURACY:-1}" != 0 ]; then
    # Accuracy: serial campbell (its container: full precision) against bench_pep on one rank.
    "$bin/campbell" --speed "$speed" --fmax "$fmax" -i "$tag.fe3d.mat" -o "$tag.serial.mat" 2>/dev/null
    mpirun -np 1 "$pep" -i "$tag.fe3d.mat" --speed "$speed" --fmax "$fmax" > "$tag.pep.txt"
    echo
    grep '^#' "$tag.pep.txt" | sed 's/^# /    /'
    echo
    echo "| serial campbell [Hz] | its error bound [Hz] | PEP [Hz] | PEP backward error | relative difference |"
    echo "|---|---|---|---|---|"
    paste <("$bin/matinfo" --dump --var root_omega "$tag.serial.mat" | tail -n +3) \
          <("$bin/matinfo" --dump --var root_error_hz "$tag.serial.mat" | tail -n +3) |
        awk '$1 != 0 { printf "%.9f %s\n", ($1 < 0 ? -$1 : $1) / 6.283185307179586, $2 }' | sort -g > "$tag.serial.txt"
    # Each serial root against the nearest PEP root (the rigid roots at zero aside: which of
    # the null space's motions is found is round-off, and PEP's near-zero ones are below 1 Hz).
    awk 'NR == FNR { if ($1 !~ /^#|^speed/ && $2 > 1) { f[++n] = $2; b[n] = $4 }; next }
         { best = 0; for (i = 1; i <= n; ++i) if (!best || (f[i] - $1)^2 < (f[best] - $1)^2) best = i
           d = (f[best] - $1) / $1; if (d < 0) d = -d; if (d > worst) worst = d
           printf "| %.6f | %.1e | %.6f | %s | %.1e |\n", $1, $2, f[best], b[best], d }
         END { printf "\nworst relative difference %.1e over %d roots; PEP roots above 1 Hz: %d\n", worst, FNR, n }' \
        "$tag.pep.txt" "$tag.serial.txt"
    fi
    reps=${REPS:-2}
    [ "$reps" -gt 0 ] || { rm -f "$tag".*.mat; continue; }
    echo
    echo "| run | speeds km/h | method | ranks | load | wall s | CPU s per rank | peak MB per rank | PEP phases s (certificate, LU, solve; per speed) | solves |"
    echo "|---|---|---|---|---|---|---|---|---|---|"
    for rep in $(seq "$reps"); do
        for spd in ${TIMED:-$speed}; do
        for np in ${NP:-1 2}; do
            load=$(cut -d' ' -f1 /proc/loadavg)
            ranks_timed "$tag.t.red$np" -np "$np" -- "$bin/campbell" --backend slepc --speed "$spd" --fmax "$fmax" -i "$tag.fe3d.mat" -o "$tag.red$np.mat"
            echo "| $rep | $spd | reduced | $np | $load | $(ranks_wall "$tag.t.red$np") | $(per_rank time_cpu "$tag.t.red$np" "$np") | $(per_rank time_mb "$tag.t.red$np" "$np") | - | - |"
            load=$(cut -d' ' -f1 /proc/loadavg)
            ranks_timed "$tag.t.pep$np" -np "$np" -- "$pep" -i "$tag.fe3d.mat" --speed "$spd" --fmax "$fmax" > "$tag.pep$np.txt"
            phases=$(sed -nE 's/^# wall s: certificate ([0-9.]+), PEP setup \(P\(sigma\) LU\) ([0-9.]+), PEP solve ([0-9.]+),.*/\1, \2, \3/p' "$tag.pep$np.txt" | paste -sd';' | sed 's/;/; /g')
            solves=$(sed -nE 's/^# PEP: .*solves ([0-9]+).*/\1/p' "$tag.pep$np.txt" | paste -sd+ | bc)
            found=$(sed -nE 's/^# found ([0-9]+) roots in the band \(certificate ([0-9]+)\).*/\1 of \2/p' "$tag.pep$np.txt" | paste -sd',' | sed 's/,/, /g')
            echo "| $rep | $spd | PEP ($found) | $np | $load | $(ranks_wall "$tag.t.pep$np") | $(per_rank time_cpu "$tag.t.pep$np" "$np") | $(per_rank time_mb "$tag.t.pep$np" "$np") | $phases | $solves |"
        done
        done
    done
    rm -f "$tag".*.mat
done
echo
echo "uptime after: $(uptime)"
