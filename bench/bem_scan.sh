#!/usr/bin/env bash
# Is the wheel's sigma peak near 2.6 kHz the exterior field's or the BEM's? (recorded in
# bench/RESULTS-bem.md, "A feature near 2.6 kHz"). The built-in wheel's modes of harmonics
# 0, 1, 2 (1.5-4 kHz) on a scan of 2.3-3.0 kHz, by CHIEF (16 and 64 points), Burton-Miller
# and CHIEF on elements of half the size; prints each mode's peak per variant.
#   bench/bem_scan.sh [THREADS]        (tools from $BIN, default install/bin)
set -euo pipefail
cd "$(dirname "$0")/.."
. bench/lib_timing.sh  # bench_program
threads=${1:-2}
bench_program bem_scan.sh bench_bem_scan "A feature near 2.6 kHz"
for h in 0 1 2; do
    /usr/bin/time -f "%e s" "$exe" axi.mat "$h" 2300 3000 24 1500 4000 "$threads" > "scan$h.tsv" 2> "time$h.txt"
done
echo "| h | mode | family | nc | mode Hz | peak Hz | sigma chief16 | chief64 | Burton-Miller | chief16, h/2 | at 2.3 kHz | at 3.0 kHz |"
echo "|---:|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
for h in 0 1 2; do
    grep -v '^#' "scan$h.tsv" | awk -F'\t' 'NR > 1 { k = $1 " " $2
        if (!(k in first)) { first[k] = $7; order[++n] = k; fam[k] = $3; nc[k] = $4; fm[k] = $5 }
        last[k] = $7; if ($7 > best[k]) { best[k] = $7; at[k] = $6; b64[k] = $8; bm[k] = $9; half[k] = $10 } }
        END { for (i = 1; i <= n; ++i) { k = order[i]; split(k, hj, " ")
            printf "| %s | %s | %s | %s | %s | %s | %.3g | %.3g | %.3g | %.3g | %.3g | %.3g |\n", hj[1], hj[2], fam[k], nc[k], fm[k], at[k], best[k], b64[k], bm[k], half[k], first[k], last[k] } }'
done
echo
echo "times (each: 4 variants x 25 frequencies): h=0 $(cat time0.txt), h=1 $(cat time1.txt), h=2 $(cat time2.txt)"
