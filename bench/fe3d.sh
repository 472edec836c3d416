#!/usr/bin/env bash
# Model 1 (fe3d) at the paper's size (issue 3, performance): wall time and peak RSS of each
# stage, then CalculiX on the very same mesh as the peer, and the agreement of the two.
#
#   bench/fe3d.sh [BIN [WORKDIR]]     BIN: the tools (default <repo>/install/bin)
#                                     WORKDIR: where the files go (default: a new mktemp -d)
# Environment: SECTORS (132), FMAX (5000 Hz), CCX_SECTORS (the ccx mesh; default SECTORS),
#   CCX_MODES (eigenvalues asked of ccx when `modes` gave none; default 60), NO_CCX=1 (skip ccx),
#   NO_CAMPBELL=1 (skip the rotating 3-D model at 300 km/h and its comparison with the axi model).
# Prints Markdown tables on stdout. A failed stage is reported as FAILED with its error and
# the stages that do not need it still run; the exit status is then 1.
#
# Stages run through files, one process each, because /usr/bin/time sees one process:
# in a pipe the peak RSS of one stage could not be told from another's.
# This file is also sourced by fe3d_scaling.sh for its functions (main runs only when executed).
set -uo pipefail

# ---- measuring: timed, wall_s, rss_mb, load_at, ok, row (bench/lib_timing.sh) ------------
. "$(dirname "${BASH_SOURCE[0]}")/lib_timing.sh"

# ---- reading results ----------------------------------------------------------------------

# nnz_of FILE VAR: the nnz matinfo reports for a sparse variable.
nnz_of() { "$bin/matinfo" "$1" | awk -v v="$2" '$1 == v { print $NF }'; }
# rows_of FILE VAR: the first dimension of a variable.
rows_of() { "$bin/matinfo" "$1" | awk -v v="$2" '$1 == v { split($3, d, "x"); print d[1] }'; }

# ours_freqs TSV: one eigenfrequency a line, ascending. An axi row of `modes --tsv` stands for
# `multiplicity` equal eigenvalues (h >= 1 rows are pairs), so it is repeated to compare with
# ccx, which lists every eigenvalue; a fe3d row (it has the 'pair' column) is one eigenvalue,
# both modes of a pair have their own row.
ours_freqs() {
    awk -F'\t' 'NR == 1 { if ($2 != "freq_hz" || $6 != "multiplicity") { print "bad header: " $0 > "/dev/stderr"; exit 1 }
                          fe3d = ($7 == "pair"); next }
                { for (k = 0; k < (fe3d ? 1 : $6); k++) print $2 }' "$1" | sort -g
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

# The 3-D model against the axi one (same section, harmonics 0..10), rigid modes left out.
# Rows are joined on a key and the rank (by frequency) within that key; prints one line per
# match (key, axi Hz, 3-D Hz, difference %) and on stderr "matched N, worst D% (key)".
# campbell TSV: speed_kmh omega h direction freq_hz growth nc family error_hz; key speed h direction family nc.
join_campbell() {
    join_ranked '$8 != "rigid" { print $1 "/h" $3 "/" $4 "/" $8 "/nc" $7 "\t" $5 }' "$1" "$2"
}
# modes TSV: axi  mode freq_hz h nc family multiplicity;
#            fe3d mode freq_hz h nc family multiplicity pair h_fraction: a pair listed once.
join_modes() {
    join_ranked '$5 != "rigid" && (NF < 8 || $7 == 0 || $7 > $1) { print "h" $3 "/" $5 "/nc" $4 "\t" $2 }' "$1" "$2"
}
join_ranked() {
    local pick=$1 axi=$2 fe=$3
    rank_keys() { awk -F'\t' "NR > 1 && $pick" "$1" | sort -t$'\t' -k2,2g |
                  awk -F'\t' '{ print $1 "/" (++r[$1]) "\t" $2 }' | sort; }
    join -t$'\t' <(rank_keys "$axi") <(rank_keys "$fe") |
        awk -F'\t' '{ d = 100 * ($3 / $2 - 1); a = d < 0 ? -d : d; n++
                      if (a > worst) { worst = a; at = $1 }
                      printf "%s\t%.3f\t%.3f\t%+.3f%%\n", $1, $2, $3, d }
                 END { printf "matched %d, worst %.3f%% (%s)\n", n, worst, at > "/dev/stderr" }'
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

# The rotating 3-D model at 300 km/h, every root below FMAX with its Sturm certificate, and
# the axi model of the same section as the reference for both the rotating and the rest case.
campbell_stages() {
    timed campbell "$bin/campbell" -i "$work/wheel.fe3d.mat" --speed 300 --fmax "$fmax" -v --tsv
    timed axi_assemble "$bin/assemble" --harmonics 0:10 -i "$work/wheel.mesh.mat" -o "$work/wheel.axi.mat" || return
    timed axi_modes "$bin/modes" --tsv --fmax "$fmax" -i "$work/wheel.axi.mat"
    timed axi_campbell "$bin/campbell" --speed 300 --fmax "$fmax" --tsv -i "$work/wheel.axi.mat"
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
    echo "| stage | wall [s] | peak RSS [MB] | load at start | issue's target |"
    echo "|---|---|---|---|---|"
    row profile2mesh "profile2mesh (345-node Q4 section)"
    row extrude3d "extrude3d --sectors $sectors"
    row assemble "assemble --model fe3d"
    if ok extrude3d && ok assemble; then
        local t m
        t=$(echo "$(wall_s extrude3d) $(wall_s assemble)" | awk '{ print $1 + $2 }')
        m=$(echo "$(rss_mb extrude3d) $(rss_mb assemble)" | awk '{ print ($1 > $2) ? $1 : $2 }')
        echo "| **extrude3d + assemble** | **$t** | **$m** | | < 15 s, < 2048 MB |"
    fi
    row modes "modes --fmax $fmax (with inertia check)" "< 60 s, < 4096 MB"
    [ -n "${NO_CAMPBELL:-}" ] || row campbell "campbell --speed 300 --fmax $fmax (with inertia check)" "< 300 s, < 8192 MB"
    [ -n "${NO_CCX:-}" ] && return
    row export "extrude3d --sectors $ccx_sectors --export wheel.inp (not part of the total)"
    row ccx "ccx -i wheel (CalculiX $(ccx -v 2>&1 | awk '/Version/ { print $NF }'), SPOOLES + ARPACK)"
    echo
    ccx_comparison
}

axi_comparison() {
    [ -n "${NO_CAMPBELL:-}" ] && return
    echo
    ok campbell && echo "campbell (3-D, 300 km/h): $(tail -n 1 "$work/campbell.err")"
    local what
    for what in modes campbell; do
        if ok "$what" && ok "axi_$what"; then
            echo "3-D vs axi (harmonics 0:10), \`$what\`, rigid excluded: $(join_$what "$work/axi_$what.out" "$work/$what.out" \
                2>&1 > "$work/cmp_$what.tsv") (all matches in cmp_$what.tsv)"
        else
            echo "3-D vs axi, \`$what\`: not compared (a stage failed)"
        fi
    done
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
    if [ -z "${NO_CAMPBELL:-}" ] && [ -s "$work/wheel.fe3d.mat" ]; then campbell_stages; fi
    if [ -z "${NO_CCX:-}" ] && [ -s "$work/wheel.mesh.mat" ]; then ccx_stages; fi
    # not through a pipe: the comparisons set $failed
    { paper_tables; axi_comparison; } > "$work/tables.md"
    cat "$work/tables.md"
    exit $failed
}

if [ "${BASH_SOURCE[0]}" = "$0" ]; then main "$@"; fi
