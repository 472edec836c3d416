#!/usr/bin/env bash
# The benchmarks' measuring functions, sourced by the bench/*.sh scripts: each stage runs as
# one process through files (in a pipe the peak RSS of one stage could not be told from
# another's) with its wall time, peak RSS and the machine's load when it starts; `row` and
# `table_head` make the Markdown tables. The caller sets $work (the files' directory) and
# $failed (set to 1 by a failed stage). Below them, what several scripts started alike: the
# MPI benches' checks and per-rank times (mpi_bench, ranks_timed), and the start of the
# scripts that drive one bench program (bench_program) or time one tool (tool_bench), which
# set $work themselves.

# timed NAME CMD...: runs CMD with stdout to $work/NAME.out, stderr to $work/NAME.err and
# '%e %M' (wall s, peak RSS KiB) to $work/NAME.time, or $time_format when the caller sets it
# ('%e %M %U %S' adds the user and system s that cpu_s reads). Returns CMD's status.
timed() {
    local name=$1
    shift
    # the load when the stage starts: the machine is shared, times mean little without it
    cut -d' ' -f1 /proc/loadavg > "$work/$name.load"
    /usr/bin/time -f "${time_format:-%e %M}" -o "$work/$name.time" "$@" > "$work/$name.out" 2> "$work/$name.err"
    local rc=$?
    [ $rc = 0 ] || { echo "FAILED $name (exit $rc): $(tail -n 1 "$work/$name.err")" >&2; failed=1; }
    return $rc
}

# The last line of a .time file: /usr/bin/time puts 'Command exited with ...' before it.
wall_s() { tail -n 1 "$work/$1.time" | cut -d' ' -f1; }
rss_mb() { tail -n 1 "$work/$1.time" | awk '{ printf "%.0f", $2 / 1024 }'; }
cpu_s() { tail -n 1 "$work/$1.time" | awk '{ printf "%.1f", $3 + $4 }'; }

load_at() { cat "$work/$1.load" 2> /dev/null; }

# ok NAME: the stage ran and succeeded (a failure or a signal makes time write 'Command ...').
ok() { [ -s "$work/$1.time" ] && ! grep -q '^Command' "$work/$1.time"; }

# row NAME WHAT [TARGET]: one Markdown row for a stage; a failed stage shows its error.
row() {
    local name=$1 what=$2 target=${3:-}
    if ok "$name"; then
        echo "| $what | $(wall_s "$name") | $(rss_mb "$name") | $(load_at "$name") | $target |"
    else
        echo "| $what | FAILED: $(tail -n 1 "$work/$name.err" 2> /dev/null | tr '|' '/') | | $(load_at "$name") | $target |"
    fi
}

# The header of the tables `row` fills.
table_head() {
    echo "| stage | wall [s] | peak RSS [MB] | load | target |"
    echo "|---|---|---|---|---|"
}

# built_in_wheel_h10: the built-in wheel's mesh and its Model 3 matrices, harmonics 0..10
# ($work/wheel.mesh.mat, $work/wheel.axi.mat; stages mesh and axi10), the start of the
# wheel-rail chains (interaction.sh, rollnoise.sh).
built_in_wheel_h10() {
    timed mesh profile2mesh -o "$work/wheel.mesh.mat" &&
        timed axi10 assemble --harmonics 0:10 -i "$work/wheel.mesh.mat" -o "$work/wheel.axi.mat"
}

# ---- the MPI benches (slepc_wheelset.sh, slepc_scaling.sh, pep_vs_reduced.sh) ---------------
# They read the tools from $bin. Each rank is its own process with its own peak (VmHWM): each
# writes its own times, PREFIX.RANK, with ranks_timed.

# mpi_bench SCRIPT TOOL...: OpenMPI allowed to run as root and to put more ranks than free
# cores (the machine is shared), each TOOL (a path) and GNU time present, else exit 1; then
# prints `uptime` (the load the figures were made under).
mpi_bench() {
    local script=$1 t
    shift
    export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_rmaps_base_oversubscribe=1
    for t in "$@"; do
        [ -x "$t" ] || { echo "$script: $t missing (build with EW_SLEPC)" >&2; exit 1; }
    done
    [ -x /usr/bin/time ] || { echo "$script: GNU time (/usr/bin/time) missing" >&2; exit 1; }
    echo "uptime before: $(uptime)"
}

# ranks_timed PREFIX MPIRUN_ARG... -- CMD...: mpirun MPIRUN_ARG... CMD, each rank's
# '%e %M %U %S' (wall s, peak RSS KiB, user s, system s) in PREFIX.RANK.
ranks_timed() {
    local prefix=$1 opts=()
    shift
    while [ $# -gt 0 ] && [ "$1" != -- ]; do
        opts+=("$1")
        shift
    done
    shift
    mpirun "${opts[@]}" sh -c '/usr/bin/time -f "%e %M %U %S" -o "$0.$OMPI_COMM_WORLD_RANK" "$@"' "$prefix" "$@"
}

# time_mb FILE, time_cpu FILE: peak MB and CPU s (user + system) of a '%e %M %U %S' file.
time_mb() { awk '{ printf "%.0f", $2 / 1024 }' "$1"; }
time_cpu() { awk '{ printf "%.1f", $3 + $4 }' "$1"; }
# ranks_wall PREFIX: the slowest rank's wall s (the run's).
ranks_wall() { cat "$1".[0-9]* | awk '{ if ($1 > m) m = $1 } END { print m }'; }
# per_rank FN PREFIX NP [SEP]: FN of each rank's time file, SEP-separated (default ", ").
per_rank() {
    local out="" r sep=${4:-, }
    for r in $(seq 0 $(($3 - 1))); do out="$out${out:+$sep}$($1 "$2.$r")"; done
    echo "$out"
}

# built_in_fe3d FILE SECTORS [SIZE]: Model 1 of the built-in wheel (profile2mesh --size SIZE,
# extrude3d --sectors SECTORS) in FILE.
built_in_fe3d() {
    "$bin/profile2mesh" ${3:+--size "$3"} | "$bin/extrude3d" --sectors "$2" | "$bin/assemble" --model fe3d -o "$1"
}
# dof_of FILE: the DOF count of a container's matrices (the rows of its M).
dof_of() { "$bin/matinfo" "$1" | awk '$1 == "M" { split($3, s, "x"); print s[1] }'; }

# ---- the scripts that drive a program of bench/ (bem_scan.sh, wheel_radiation.sh) ------------
# bench_program SCRIPT TARGET TITLE, from the source root: $exe, the built TARGET ($BUILD,
# default build) by its absolute path, else exit 1; $bin, the tools ($BIN, default
# install/bin); a scratch directory, removed at exit, made the current one; the Markdown title
# with the date, cores and load; the built-in wheel's mesh w.mat and Model 3 matrices axi.mat.
bench_program() {
    exe=${BUILD:-build}/bench/$2
    bin=${BIN:-$PWD/install/bin}
    [[ -x $exe ]] || { echo "$1: $exe not built (cmake --build build --target $2)" >&2; exit 1; }
    exe=$(realpath "$exe")
    work=$(mktemp -d)
    trap 'rm -rf "$work"' EXIT
    cd "$work"
    echo "## $3 ($(date -u +%Y-%m-%d), $(nproc) cores, load: $(uptime | sed 's/.*load average: //'))"
    echo
    "$bin/profile2mesh" -o w.mat
    "$bin/assemble" -i w.mat -o axi.mat
}

# ---- the scripts that time one tool on PATH (track.sh, track_campbell.sh) ----------------------
# tool_bench SCRIPT TOOL [BIN]: the C locale; $bin, the tools (BIN, default <repo>/install/bin)
# put first on PATH, TOOL among them, else exit 2; $work, a scratch directory removed at exit.
tool_bench() {
    export LANG=C LC_ALL=C
    bin=${3:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/install/bin}
    export PATH="$bin:$PATH"
    command -v "$2" > /dev/null || { echo "$1: no $2 in $bin" >&2; exit 2; }
    work=$(mktemp -d)
    trap 'rm -rf "$work"' EXIT
}
