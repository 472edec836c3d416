#!/usr/bin/env bash
# Model 1 (fe3d) at the paper's size (issue 3, performance): wall time and peak RSS of each
# stage, then CalculiX on the very same mesh as the peer, and the agreement of the two.
#
#   bench/fe3d.sh [BIN [WORKDIR]]     BIN: the tools (default <repo>/install/bin)
#                                     WORKDIR: where the files go (default: a new mktemp -d)
# Environment: SECTORS (132), FMAX (5000 Hz), CCX_SECTORS (the ccx mesh; default SECTORS),
#   CCX_MODES (eigenvalues asked of ccx when `modes` gave none; default 60), NO_CCX=1 (skip ccx).
# Prints Markdown tables on stdout. A failed stage is reported as FAILED with its error and
# the stages that do not need it still run; the exit status is then 1.
#
# Stages run through files, one process each, because /usr/bin/time sees one process:
# in a pipe the peak RSS of one stage could not be told from another's.
# This file is also sourced by fe3d_scaling.sh for its functions (main runs only when executed).
set -uo pipefail

# ---- measuring ----------------------------------------------------------------------------

# timed NAME CMD...: runs CMD with stdout to $work/NAME.out, stderr to $work/NAME.err and
# '%e %M' (wall s, peak RSS KiB) to $work/NAME.time. Returns CMD's status.
timed() {
    local name=$1
    shift
    /usr/bin/time -f '%e %M' -o "$work/$name.time" "$@" > "$work/$name.out" 2> "$work/$name.err"
    local rc=$?
    [ $rc = 0 ] || { echo "FAILED $name (exit $rc): $(tail -n 1 "$work/$name.err")" >&2; failed=1; }
    return $rc
}

# The last line of a .time file: /usr/bin/time puts 'Command exited with ...' before it.
wall_s() { tail -n 1 "$work/$1.time" | cut -d' ' -f1; }
rss_mb() { tail -n 1 "$work/$1.time" | awk '{ printf "%.0f", $2 / 1024 }'; }

# ok NAME: the stage ran and succeeded (a failure or a signal makes time write 'Command ...').
ok() { [ -s "$work/$1.time" ] && ! grep -q '^Command' "$work/$1.time"; }

# row NAME WHAT [TARGET]: one Markdown row for a stage; a failed stage shows its error.
row() {
    local name=$1 what=$2 target=${3:-}
    if ok "$name"; then
        echo "| $what | $(wall_s "$name") | $(rss_mb "$name") | $target |"
    else
        echo "| $what | FAILED: $(tail -n 1 "$work/$name.err" 2> /dev/null | tr '|' '/') | | $target |"
    fi
}

# ---- reading results ----------------------------------------------------------------------

# nnz_of FILE VAR: the nnz matinfo reports for a sparse variable.
nnz_of() { "$bin/matinfo" "$1" | awk -v v="$2" '$1 == v { print $NF }'; }
# rows_of FILE VAR: the first dimension of a variable.
rows_of() { "$bin/matinfo" "$1" | awk -v v="$2" '$1 == v { split($3, d, "x"); print d[1] }'; }

# ours_freqs TSV: one eigenfrequency a line, ascending. A row of `modes --tsv` stands for
# `multiplicity` equal eigenvalues (the axi convention: h >= 1 rows are pairs), so it is
# repeated to compare with ccx, which lists every eigenvalue.
ours_freqs() {
    awk -F'\t' 'NR == 1 { if ($2 != "freq_hz" || $6 != "multiplicity") { print "bad header: " $0 > "/dev/stderr"; exit 1 }; next }
                { for (k = 0; k < $6; k++) print $2 }' "$1" | sort -g
}

# ccx_freqs DAT: the cycles/time column of ccx's eigenvalue table, in mode order.
ccx_freqs() {
    awk '/E I G E N V A L U E   O U T P U T/ { on = 1; next }
         on && /[A-Z] [A-Z] [A-Z]/ { on = 0 }
         on && $1 ~ /^[0-9]+$/ && NF == 5 { print $4 }' "$1"
}

# max_rel_diff OURS CCX FIRST: largest |ccx - ours| / ours over modes FIRST..(all of ours),
# by order; fails if ccx has fewer. Prints "diff mode".
max_rel_diff() {
    paste "$1" "$2" | awk -F'\t' -v first="$3" -v n="$(grep -c '' "$1")" '
        NR >= first && NR <= n { if ($2 == "") { short = 1; exit }
                                 d = ($2 - $1) / $1; if (d < 0) d = -d; if (d >= best) { best = d; at = NR } }
        END { if (short || NR < n) { print "ccx gave fewer modes than ours" > "/dev/stderr"; exit 1 }
              printf "%.3g %d\n", best, at }'
}

# ---- the stages ---------------------------------------------------------------------------

# 2 cores for CalculiX: its element loops read OMP_NUM_THREADS / CCX_NPROC_*, SPOOLES
# CCX_NPROC_EQUATION_SOLVER (when built multithreaded), OpenBLAS its own.
ccx_threads=(OMP_NUM_THREADS=2 CCX_NPROC_EQUATION_SOLVER=2 CCX_NPROC_STIFFNESS=2 CCX_NPROC_RESULTS=2 OPENBLAS_NUM_THREADS=2)

paper_stages() {
    timed profile2mesh "$bin/profile2mesh" -o "$work/wheel.mesh.mat" || return
    timed extrude3d "$bin/extrude3d" --sectors "$sectors" -i "$work/wheel.mesh.mat" -o "$work/wheel.solid.mat" || return
    timed assemble "$bin/assemble" --model fe3d -i "$work/wheel.solid.mat" -o "$work/wheel.fe3d.mat" || return
    # The issue's check: every mode below FMAX, with the inertia (Sturm) count.
    timed modes "$bin/modes" --tsv --fmax "$fmax" -i "$work/wheel.fe3d.mat" || return
    ours_freqs "$work/modes.out" > "$work/ours.freq"
}

# The ccx run: the deck asks for as many eigenvalues as ours found (plus 6, so the last pair
# is not cut), or CCX_MODES when `modes` gave none.
ccx_stages() {
    local n=${CCX_MODES:-60}
    [ -s "$work/ours.freq" ] && n=$(($(grep -c '' "$work/ours.freq") + 6))
    mkdir -p "$work/ccx"
    timed export "$bin/extrude3d" --sectors "$ccx_sectors" --export "$work/ccx/wheel.inp" --inp-modes "$n" \
        -i "$work/wheel.mesh.mat" -o /dev/null || return
    timed ccx env -C "$work/ccx" "${ccx_threads[@]}" ccx -i wheel || return
    ccx_freqs "$work/ccx/wheel.dat" > "$work/ccx.freq"
    [ "$(grep -c '' "$work/ccx.freq")" = "$n" ] ||
        { echo "FAILED ccx: $n eigenvalues asked, $(grep -c '' "$work/ccx.freq") in wheel.dat" >&2; failed=1; }
}

paper_tables() {
    local paper=""
    [ "$sectors" = 132 ] && paper=" (the paper's size)"
    echo "### fe3d, H8: 345-node Q4 section x $sectors sectors$paper ($(date -u +%Y-%m-%d), $(nproc) cores)"
    echo
    if [ -s "$work/wheel.fe3d.mat" ]; then
        echo "DOF $(rows_of "$work/wheel.fe3d.mat" K), nnz(K) $(nnz_of "$work/wheel.fe3d.mat" K) (both triangles)"
        echo
    fi
    echo "| stage | wall [s] | peak RSS [MB] | issue's target |"
    echo "|---|---|---|---|"
    row profile2mesh "profile2mesh (345-node Q4 section)"
    row extrude3d "extrude3d --sectors $sectors"
    row assemble "assemble --model fe3d"
    if ok extrude3d && ok assemble; then
        local t m
        t=$(echo "$(wall_s extrude3d) $(wall_s assemble)" | awk '{ print $1 + $2 }')
        m=$(echo "$(rss_mb extrude3d) $(rss_mb assemble)" | awk '{ print ($1 > $2) ? $1 : $2 }')
        echo "| **extrude3d + assemble** | **$t** | **$m** | < 15 s, < 2048 MB |"
    fi
    row modes "modes --fmax $fmax (with inertia check)" "< 60 s, < 4096 MB"
    [ -n "${NO_CCX:-}" ] && return
    row export "extrude3d --sectors $ccx_sectors --export wheel.inp (not part of the total)"
    row ccx "ccx -i wheel (CalculiX $(ccx -v 2>&1 | awk '/Version/ { print $NF }'), SPOOLES + ARPACK)"
    echo
    ccx_comparison
}

ccx_comparison() {
    echo "ccx environment: ${ccx_threads[*]}"
    [ -s "$work/ccx.freq" ] && echo "ccx: $(grep -c '' "$work/ccx.freq") eigenvalues, mode 7 at $(sed -n 7p "$work/ccx.freq" | xargs printf %.7g) Hz"
    if [ ! -s "$work/ours.freq" ]; then
        echo "No comparison: \`modes\` gave no frequencies on the fe3d matrices (see FAILED above)."
        return
    fi
    if [ "$ccx_sectors" != "$sectors" ]; then
        echo "No comparison: ccx ran on $ccx_sectors sectors, ours on $sectors."
        return
    fi
    [ -s "$work/ccx.freq" ] || return
    local ratio d
    ratio=$(echo "$(wall_s ccx) $(wall_s modes) $(rss_mb ccx) $(rss_mb modes)" |
        awk '{ printf "time ccx/modes %.1f, peak RSS ccx/modes %.1f", $1 / $2, $3 / $4 }')
    echo "Ours: $(grep -c '' "$work/ours.freq") eigenvalues below $fmax Hz (6 rigid); $ratio"
    if d=$(max_rel_diff "$work/ours.freq" "$work/ccx.freq" 7); then
        echo "Largest relative frequency difference, elastic modes 7..$(grep -c '' "$work/ours.freq") by order: ${d% *} (mode ${d#* })"
        awk -v d="${d% *}" 'BEGIN { exit !(d > 1e-6) }' && { echo "FAILED: above 1e-6" >&2; failed=1; }
    else
        failed=1
    fi
}

main() {
    bin=$(cd "${1:-$(dirname "$0")/../install/bin}" && pwd) || { echo "fe3d.sh: no bin directory ${1:-}" >&2; exit 2; }
    work=${2:-$(mktemp -d)}
    mkdir -p "$work" && work=$(cd "$work" && pwd)
    sectors=${SECTORS:-132} fmax=${FMAX:-5000} ccx_sectors=${CCX_SECTORS:-${SECTORS:-132}} failed=0
    echo "fe3d.sh: tools $bin, files in $work" >&2
    paper_stages
    if [ -z "${NO_CCX:-}" ] && [ -s "$work/wheel.mesh.mat" ]; then ccx_stages; fi
    paper_tables
    exit $failed
}

if [ "${BASH_SOURCE[0]}" = "$0" ]; then main "$@"; fi
