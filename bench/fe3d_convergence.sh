#!/usr/bin/env bash
# Model 1 against Model 3 on the same section (recorded study of issue 3): the built-in
# wheel's modes below FMAX from the 3-D mesh revolved into N sectors (H8 from Q4, H20 from
# Q8) against the axi model of that very section, mode by mode. With the section fixed,
# the only difference is the circumferential discretisation, so the 3-D result must
# converge to the axi one as the sectors grow, faster with 20-node bricks.
#
#   bench/fe3d_convergence.sh [BIN_DIR]     (default: <repo>/install/bin)
# Environment: CASES ("order:sectors ..."; default "1:66 1:132 1:264 2:33 2:66"), FMAX (5000).
# Prints a Markdown table: DOF, modes matched, worst and median |f3d/faxi - 1|, the worst
# mode, time and peak RSS of `modes`.
set -euo pipefail
export LANG=C LC_ALL=C
here=$(cd "$(dirname "$0")" && pwd)
bin=${1:-$here/../install/bin}
CASES=${CASES:-"1:66 1:132 1:264 2:33 2:66"}
FMAX=${FMAX:-5000}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# join_modes AXI.tsv FE3D.tsv: one line per matched mode: h family nc f_axi f_3d.
# 3-D pairs are listed once (pair 0 or a later partner); modes are matched on (h, family,
# nc, rank within that key), rigid modes left out.
join_modes() {
    awk -F'\t' '
        FNR == 1 { next }
        $5 == "rigid" { next }
        FILENAME == ARGV[2] && $7 != 0 && $7 < $1 { next }
        { k = $3 SUBSEP $5 SUBSEP $4; r = ++n[FILENAME, k]; k = k SUBSEP r }
        FILENAME == ARGV[1] { a[k] = $2; next }
        (k in a) { split(k, p, SUBSEP); print p[1], p[2], p[3], a[k], $2 }' "$1" "$2"
}

echo "| elements | sectors | DOF | modes matched | worst | median | worst mode | modes time | peak RSS |"
echo "|---|---|---|---|---|---|---|---|---|"
for c in $CASES; do
    order=${c%%:*} sectors=${c##*:}
    el=$([ "$order" = 1 ] && echo H8 || echo H20)
    "$bin/profile2mesh" --order "$order" -o "$work/s.mat"
    "$bin/assemble" --harmonics 0:12 -i "$work/s.mat" -o "$work/axi.mat"
    "$bin/modes" --fmax "$FMAX" --tsv -i "$work/axi.mat" > "$work/axi.tsv"
    "$bin/extrude3d" --sectors "$sectors" -i "$work/s.mat" | "$bin/assemble" --model fe3d -o "$work/f.mat"
    dof=$("$bin/matinfo" "$work/f.mat" | awk '$1 == "K" { split($3, d, "x"); print d[1] }')
    /usr/bin/time -f '%e %M' -o "$work/t" "$bin/modes" --fmax "$FMAX" --tsv -i "$work/f.mat" > "$work/f.tsv"
    join_modes "$work/axi.tsv" "$work/f.tsv" | sort -k4 -g > "$work/j"
    # |f3d/faxi - 1| per mode, sorted: worst is the last, median the middle (mawk has no asort).
    awk '{ d = $5 / $4 - 1; if (d < 0) d = -d; printf "%.9f h=%s %s nc=%s\n", d, $1, $2, $3 }' "$work/j" | sort -g > "$work/d"
    stats=$(awk '{ d[NR] = $1; m[NR] = $2 " " $3 " " $4 }
        END { printf "%d | %.3f %% | %.3f %% | %s", NR, 100 * d[NR], 100 * d[int((NR + 1) / 2)], m[NR] }' "$work/d")
    read -r t rss < <(tail -n 1 "$work/t")
    printf "| %s | %s | %s | %s | %.0f s | %.2f GB |\n" "$el" "$sectors" "$dof" "$stats" "$t" "$(awk -v k="$rss" 'BEGIN { print k / 1048576 }')"
    rm -f "$work/f.mat"
done
