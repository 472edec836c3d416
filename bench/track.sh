#!/usr/bin/env bash
# The track tool's speed (issue 19, "Performance"): 2,000 frequencies, continuous support
# (target < 1 s) and discrete support (target < 10 s), both beams, each run three times,
# timed as the whole command (wall and max RSS: GNU time) and by the tool's own count (-v:
# the computation alone, decay rates and pinned-pinned search included).
#
#   bench/track.sh [BIN]   BIN: the tools (default <repo>/install/bin)
# Prints a Markdown table on stdout.
set -uo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/lib_timing.sh"  # tool_bench
tool_bench track.sh track "${1:-}"

echo "| support | beam | run | wall [s] | computation [s] | max RSS [MB] |"
echo "|---|---|---|---|---|---|"
for support in continuous discrete; do
    for beam in timoshenko euler-bernoulli; do
        for k in 1 2 3; do
            /usr/bin/time -f '%e %M' -o "$work/time" track --support "$support" --beam "$beam" --f 10:5000 --points 2000 \
                -v -o "$work/t.mat" 2> "$work/err" || { echo "track.sh: track failed:" >&2; cat "$work/err" >&2; exit 1; }
            read -r wall rss < "$work/time"
            comp=$(sed -n 's/.* frequencies, \([0-9.]*\) s$/\1/p' "$work/err")
            printf '| %s | %s | %d | %s | %s | %.0f |\n' "$support" "$beam" "$k" "$wall" "$comp" "$(echo "$rss / 1024" | bc -l)"
        done
    done
done
echo
echo "uptime at the end: $(uptime)"
