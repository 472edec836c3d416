#!/usr/bin/env bash
# The Campbell diagram of the built-in wheel on the track (issue 19, "Performance": Model 3,
# 0-300 km/h in 5 km/h steps, < 5 s): `campbell --contact` (Hertz at 75 kN on a rigid rail),
# the table of roots (--tsv) and the container with the mode shapes, --threads 1 and 2, each
# three times, timed as the whole command (GNU time: wall, CPU, max RSS) and by the tool's
# own count (-v: the sweep alone); the free wheel's sweep beside it.
#
#   bench/track_campbell.sh [BIN]   BIN: the tools (default <repo>/install/bin); RUNS=3 runs of each
# Prints a Markdown table on stdout.
set -uo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/lib_timing.sh"  # tool_bench
tool_bench track_campbell.sh campbell "${1:-}"
profile2mesh | assemble -o "$work/w.axi.mat" || exit 1

echo "| wheel | output | threads | run | wall [s] | CPU [s] | sweep [s] | roots | certified points | max RSS [MB] |"
echo "|---|---|---|---|---|---|---|---|---|---|"
for wheel in free track; do
    for out in tsv container; do
        for threads in 1 2; do
            for k in $(seq 1 "${RUNS:-3}"); do
                args=(--speed 0:300:5 --threads "$threads" -v -i "$work/w.axi.mat")
                [ "$wheel" = track ] && args+=(--contact)
                if [ "$out" = tsv ]; then args+=(--tsv); else args+=(-o "$work/c.mat"); fi
                /usr/bin/time -f '%e %U %S %M' -o "$work/time" campbell "${args[@]}" > "$work/out" 2> "$work/err" ||
                    { echo "track_campbell.sh: campbell failed:" >&2; cat "$work/err" >&2; exit 1; }
                read -r wall user sys rss < "$work/time"
                sweep=$(sed -n 's/.* roots, \([0-9.]*\) s;.*/\1/p' "$work/err")
                roots=$(sed -n 's/.* points (speed x harmonic), \([0-9]*\) roots.*/\1/p' "$work/err")
                cert=$(sed -n 's/.* s; \([0-9]*\) certified.*/\1/p' "$work/err")
                points=$(sed -n 's/.*: \([0-9]*\) points (speed x harmonic).*/\1/p' "$work/err")
                printf '| %s | %s | %d | %d | %s | %.2f | %s | %s | %s/%s | %.0f |\n' "$wheel" "$out" "$threads" "$k" "$wall" \
                    "$(echo "$user + $sys" | bc -l)" "$sweep" "$roots" "$cert" "$points" "$(echo "$rss / 1024" | bc -l)"
            done
        done
    done
done
echo
echo "uptime at the end: $(uptime)"
