#!/usr/bin/env bash
# `modes` against CalculiX on the paper-size 3-D wheel (136,620 DOF), side by side in one run
# (issue 22): ROUNDS rounds, each ccx then modes, so that a drift of the shared machine's load
# falls on both; the ratio of their wall times per round and over all rounds.
#
#   bench/modes_vs_ccx.sh [BIN [WORKDIR]]   BIN: the tools (default <repo>/install/bin)
# Environment: SECTORS (132), FMAX (5000 Hz), ROUNDS (2), CCX_MODES (eigenvalues asked of ccx,
#   default 49: the issue's deck, `extrude3d --export wheel.inp --inp-modes 49`),
#   MODES_THREADS (2: `modes --threads`; ccx has 2 threads, as in fe3d.sh),
#   BASE_BIN (optional: another build's tools, whose `modes` runs third in each round: before/after).
# Prints Markdown on stdout; exit 1 if a stage fails or the two disagree by more than 1e-6.
# Peak memory: /usr/bin/time's is the largest single process; `modes` counts the Sturm count
# in a child process beside the parent (solve/inertia_process.hpp), so the peak of the two
# together is sampled too (every 0.2 s, the sum of their resident sets).
set -uo pipefail
# shellcheck source=fe3d.sh
source "$(dirname "$0")/fe3d.sh"

# tree_rss_kb PID: the resident memory of PID and all its descendants [KiB].
tree_rss_kb() {
    ps -e -o pid=,ppid=,rss= | awk -v root="$1" '
        { parent[$1] = $2; rss[$1] = $3 }
        END { for (p in parent) { q = p; while (q != "" && q != root && q != 0 && q != 1) q = parent[q]
                                  if (q == root) total += rss[p] }
              print total + 0 }'
}

# sampled NAME CMD...: timed (fe3d.sh), and the peak of the tree's summed RSS in NAME.tree [MB].
sampled() {
    local name=$1
    shift
    timed "$name" "$@" &
    local job=$! peak=0 now
    while kill -0 "$job" 2> /dev/null; do
        now=$(tree_rss_kb "$job")
        [ "$now" -gt "$peak" ] && peak=$now
        sleep 0.2
    done
    wait "$job"
    local rc=$?
    echo $((peak / 1024)) > "$work/$name.tree"
    return $rc
}

main_vs() {
    bin=$(cd "${1:-$(dirname "$0")/../install/bin}" && pwd) || { echo "modes_vs_ccx.sh: no bin directory ${1:-}" >&2; exit 2; }
    work=${2:-$(mktemp -d)}
    mkdir -p "$work/ccx" && work=$(cd "$work" && pwd)
    sectors=${SECTORS:-132} fmax=${FMAX:-5000} rounds=${ROUNDS:-2} failed=0
    local nccx=${CCX_MODES:-49} threads=${MODES_THREADS:-2}
    echo "modes_vs_ccx.sh: tools $bin, files in $work" >&2
    local up0
    up0=$(uptime)
    timed profile2mesh "$bin/profile2mesh" -o "$work/wheel.mesh.mat" &&
        timed extrude3d "$bin/extrude3d" --sectors "$sectors" -i "$work/wheel.mesh.mat" -o "$work/wheel.solid.mat" &&
        timed assemble "$bin/assemble" --model fe3d -i "$work/wheel.solid.mat" -o "$work/wheel.fe3d.mat" &&
        timed export "$bin/extrude3d" --sectors "$sectors" --export "$work/ccx/wheel.inp" --inp-modes "$nccx" \
            -i "$work/wheel.mesh.mat" -o /dev/null || exit 1
    local r
    for r in $(seq 1 "$rounds"); do
        rm -f "$work/ccx/wheel.dat"
        sampled "ccx_$r" env -C "$work/ccx" "${ccx_threads[@]}" ccx -i wheel
        ccx_freqs "$work/ccx/wheel.dat" > "$work/ccx_$r.freq"
        sampled "modes_$r" "$bin/modes" --tsv -v --threads "$threads" --fmax "$fmax" -i "$work/wheel.fe3d.mat"
        ours_freqs "$work/modes_$r.out" > "$work/ours_$r.freq"
        [ -n "${BASE_BIN:-}" ] && sampled "base_$r" "$BASE_BIN/modes" --tsv --threads "$threads" --fmax "$fmax" -i "$work/wheel.fe3d.mat"
    done
    local up1
    up1=$(uptime)

    echo "### modes vs CalculiX, side by side ($(date -u '+%Y-%m-%d %H:%M UTC'), $(nproc) cores)"
    echo
    echo "DOF $(rows_of "$work/wheel.fe3d.mat" K); \`uptime\` before: ${up0#*load average: }; after: ${up1#*load average: }"
    echo
    echo "| round | ccx -i wheel [s] | modes --fmax $fmax [s] | ccx / modes | peak RSS ccx / modes (with its count) [MB] | load at ccx / modes start |"
    echo "|---|---|---|---|---|---|"
    local sum_c=0 sum_m=0
    for r in $(seq 1 "$rounds"); do
        if ok "ccx_$r" && ok "modes_$r"; then
            echo "| $r | $(wall_s "ccx_$r") | $(wall_s "modes_$r") | $(echo "$(wall_s "ccx_$r") $(wall_s "modes_$r")" | awk '{ printf "%.2f", $1 / $2 }') | $(cat "$work/ccx_$r.tree") / $(cat "$work/modes_$r.tree") | $(load_at "ccx_$r") / $(load_at "modes_$r") |"
            sum_c=$(echo "$sum_c $(wall_s "ccx_$r")" | awk '{ print $1 + $2 }')
            sum_m=$(echo "$sum_m $(wall_s "modes_$r")" | awk '{ print $1 + $2 }')
        else
            echo "| $r | FAILED | | | | |"
            failed=1
        fi
    done
    [ "$failed" = 0 ] && echo "| all | $sum_c | $sum_m | **$(echo "$sum_c $sum_m" | awk '{ printf "%.2f", $1 / $2 }')** | | |"
    echo
    if [ -n "${BASE_BIN:-}" ]; then
        for r in $(seq 1 "$rounds"); do
            ok "base_$r" && echo "BASE_BIN modes, round $r: $(wall_s "base_$r") s, $(cat "$work/base_$r.tree") MB, load $(load_at "base_$r"): ccx / base modes $(echo "$(wall_s "ccx_$r") $(wall_s "base_$r")" | awk '{ printf "%.2f", $1 / $2 }')$(cmp -s "$work/base_$r.out" "$work/modes_$r.out" && echo ', the same table' || echo ', tables differ (compare them with matdiff on containers)')"
        done
        echo
    fi
    for r in $(seq 1 "$rounds"); do
        ok "modes_$r" && echo "modes round $r (-v): $(grep -o 'times: .*' "$work/modes_$r.err")"
    done
    if [ "$rounds" -ge 2 ] && ok modes_1 && ok modes_2; then
        cmp -s "$work/modes_1.out" "$work/modes_2.out" && echo "The two modes tables are byte-identical." ||
            { echo "FAILED: the modes tables of rounds 1 and 2 differ" >&2; failed=1; }
    fi
    local d
    if [ -s "$work/ours_1.freq" ] && [ -s "$work/ccx_1.freq" ] && d=$(max_rel_diff "$work/ours_1.freq" "$work/ccx_1.freq" 7); then
        echo "Eigenvalues: ours $(grep -c '' "$work/ours_1.freq") below $fmax Hz, ccx $(grep -c '' "$work/ccx_1.freq"); largest relative difference, elastic modes 7..$(grep -c '' "$work/ours_1.freq"): ${d% *} (mode ${d#* })"
        awk -v d="${d% *}" 'BEGIN { exit !(d > 1e-6) }' && { echo "FAILED: above 1e-6" >&2; failed=1; }
    else
        failed=1
    fi
    exit $failed
}

main_vs "$@"
