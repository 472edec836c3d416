#!/usr/bin/env bash
# Growth of Model 1 (fe3d) with the DOF count, 20-node bricks (issue 3, performance): wall
# time and peak RSS of extrude3d, assemble and modes at a few mesh sizes.
#
#   bench/fe3d_scaling.sh [BIN [WORKDIR]]   BIN: the tools (default <repo>/install/bin)
#                                           WORKDIR: where the files go (default: mktemp -d)
# Environment: SIZES, space-separated SIZE_MM:SECTORS pairs (profile2mesh --order 2 --size,
#   extrude3d --sectors). The default gives about 100k, 250k and 500k DOF with elements of
#   about the same length around as across the section. FMAX (5000 Hz). KEEP=1 keeps the
#   matrices of every size (they take GBs; by default each size's are removed after use).
#   MODES_TIMEOUT (900 s) and MODES_MAX_MB (20480): `modes` is stopped (SIGTERM) past either,
#   and its cell says so; the shared 2-core machine must not be held or run out of memory.
# Prints a Markdown table; a failed stage is reported as FAILED, later sizes still run, the
# exit status is then 1.
set -uo pipefail
. "$(dirname "$0")/fe3d.sh"

# One size: section, solid, matrices, modes; each stage timed on its own through files.
size_stages() {
    local s=$1 n=$2 tag=$3
    timed "$tag.profile2mesh" "$bin/profile2mesh" --order 2 --size "$s" -o "$work/$tag.mesh.mat" || return
    timed "$tag.extrude3d" "$bin/extrude3d" --sectors "$n" -i "$work/$tag.mesh.mat" -o "$work/$tag.solid.mat" || return
    timed "$tag.assemble" "$bin/assemble" --model fe3d -i "$work/$tag.solid.mat" -o "$work/$tag.fe3d.mat" || return
    timed "$tag.modes" bash -c "$(declare -f capped); capped \"\$@\"" capped \
        "${MODES_TIMEOUT:-900}" "${MODES_MAX_MB:-20480}" "$bin/modes" --tsv --fmax "$fmax" -i "$work/$tag.fe3d.mat"
}

# capped SECONDS MB CMD...: runs CMD, polls its RSS every second, stops it past either limit
# (a line on stderr says which; exit 124). Run under `time`, whose peak RSS includes CMD's.
capped() {
    local secs=$1 mb=$2 t=0 rss
    shift 2
    "$@" &
    local pid=$!
    while kill -0 "$pid" 2> /dev/null; do
        rss=$(awk '/^VmRSS/ { print int($2 / 1024) }' "/proc/$pid/status" 2> /dev/null)
        if [ "${rss:-0}" -gt "$mb" ] || [ "$t" -ge "$secs" ]; then
            kill "$pid"; wait "$pid" 2> /dev/null
            echo "stopped by the bench after $t s at ${rss:-?} MB RSS (limits $secs s, $mb MB)" >&2
            return 124
        fi
        sleep 1; t=$((t + 1))
    done
    wait "$pid"
}

# cell NAME: "wall s / peak MB", or FAILED, or '-' when the stage did not run.
cell() {
    if ok "$1"; then
        echo "$(wall_s "$1") / $(rss_mb "$1")"
    elif [ -s "$work/$1.err" ]; then
        echo "FAILED: $(tail -n 1 "$work/$1.err" | cut -c1-80 | tr '|' '/')"
    else
        echo "-"
    fi
}

# size_row SIZE SECTORS TAG: the table's row; sizes read from the files while they exist.
size_row() {
    local s=$1 n=$2 tag=$3 dof="-" elems="-" nnz="-" below="-"
    [ -s "$work/$tag.solid.mat" ] && {
        dof=$(rows_of "$work/$tag.solid.mat" nodes | awk '{ print 3 * $1 }')
        elems=$(rows_of "$work/$tag.solid.mat" elements)
    }
    # matinfo reads the whole file: when it cannot, say so rather than leave the cell empty.
    [ -s "$work/$tag.fe3d.mat" ] && { nnz=$(nnz_of "$work/$tag.fe3d.mat" K 2> /dev/null); [ -n "$nnz" ] || nnz="unread by matinfo"; }
    ok "$tag.modes" && below=$(ours_freqs "$work/$tag.modes.out" | grep -c '')
    echo "| $s mm x $n | $dof | $elems | $nnz | $(cell "$tag.extrude3d") | $(cell "$tag.assemble") | $(cell "$tag.modes") | $below |"
}

scaling_main() {
    bin=$(cd "${1:-$(dirname "$0")/../install/bin}" && pwd) || { echo "fe3d_scaling.sh: no bin directory ${1:-}" >&2; exit 2; }
    work=${2:-$(mktemp -d)}
    mkdir -p "$work" && work=$(cd "$work" && pwd)
    fmax=${FMAX:-5000} failed=0
    local sizes=${SIZES:-"30:44 22:75 18.5:126"} rows=() pair
    echo "fe3d_scaling.sh: tools $bin, files in $work" >&2
    for pair in $sizes; do
        local s=${pair%%:*} n=${pair#*:} tag="h20_${pair//[:.]/_}"
        echo "fe3d_scaling.sh: --size $s --sectors $n" >&2
        size_stages "$s" "$n" "$tag"
        rows+=("$(size_row "$s" "$n" "$tag")")
        [ -n "${KEEP:-}" ] || rm -f "$work/$tag.fe3d.mat"
    done
    echo "### fe3d with 20-node bricks: growth with DOF ($(date -u +%Y-%m-%d), $(nproc) cores)"
    echo
    echo "Each cell: wall [s] / peak RSS [MB]; nnz(K) counts both triangles."
    echo
    echo "| section x sectors | DOF | H20 | nnz(K) | extrude3d | assemble --model fe3d | modes --fmax $fmax | eigenvalues < fmax |"
    echo "|---|---|---|---|---|---|---|---|"
    printf '%s\n' "${rows[@]}"
    exit $failed
}

scaling_main "$@"
