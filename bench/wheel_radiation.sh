#!/usr/bin/env bash
# The wheel's radiation efficiency laws against the axisymmetric BEM (issue 21; recorded in
# bench/RESULTS-rollnoise.md, "Efficiency laws against the BEM"):
#  1. per mode of the built-in wheel (profile2mesh's default mesh, harmonics 0..10, modes
#     100 Hz - 5 kHz): sigma of the laws and of the BEM at the mode's frequency and at 5 kHz,
#     summarised per mode type (axial by h and nodal circles, radial); the BEM's frequency
#     grid checked by doubling it (2 -> 4 per band);
#  2. rollnoise at 100 km/h with --wheel-radiation efficiency and bem: the wheel's band levels.
#   bench/wheel_radiation.sh [THREADS]        (tools from $BIN, default install/bin)
set -euo pipefail
cd "$(dirname "$0")/.."
. bench/lib_timing.sh  # bench_program
threads=${1:-2}
bench_program wheel_radiation.sh bench_wheel_radiation "Efficiency laws against the BEM"
/usr/bin/time -f "%e s wall, %M kB max RSS" "$exe" axi.mat "$threads" 2 20 > modes.tsv 2> time2.txt
"$exe" axi.mat "$threads" 4 20 > modes4.tsv
head -1 modes.tsv
echo "bench_wheel_radiation, 2 per band: $(tail -1 time2.txt)"
echo
echo "### Per mode (law - BEM in dB at the mode's frequency, at 5 kHz and at half the mode's frequency)"
echo
grep -v '^#' modes.tsv | awk -F'\t' '{ l = "|"; for (i = 1; i <= NF; ++i) l = l " " $i " |"; print l; if (NR == 1) { l = "|"; for (i = 1; i <= NF; ++i) l = l "---:|"; print l } }'
echo
echo "### Summary per mode type (modes with sigma_bem > 1e-4 where compared)"
echo
summary() {  # $1: column of the law-BEM difference, $2: of the BEM's sigma (> 1e-4 counted)
    grep -v '^#' modes.tsv | awk -F'\t' -v c="$1" -v sb="${2:-9}" 'NR > 1 && $sb > 1e-4 && $c != "nan" {
        g = $3 == "radial" ? "radial" : ("axial nc=" ($5 >= 2 ? ">=2" : $5) ", h " ($1 <= 1 ? $1 : ($1 <= 4 ? "2-4" : "5-10")))
        d = $c; n[g]++; s[g] += d; q[g] += d * d; if (d > mx[g] || n[g] == 1) mx[g] = d; if (d < mn[g] || n[g] == 1) mn[g] = d }
        END { for (g in n) printf "| %s | %d | %+.1f | %.1f | %+.1f | %+.1f |\n", g, n[g], s[g] / n[g], sqrt(q[g] / n[g]), mn[g], mx[g] }' | sort
}
echo "At the mode's own frequency:"
echo
echo "| type | modes | mean law-BEM [dB] | rms [dB] | min | max |"
echo "|---|---:|---:|---:|---:|---:|"
summary 10
echo
echo "At 5 kHz (the laws' sigma -> 1 region):"
echo
echo "| type | modes | mean law-BEM [dB] | rms [dB] | min | max |"
echo "|---|---:|---:|---:|---:|---:|"
summary 13
echo
echo "At half the mode's frequency (below resonance, on the laws' slope; modes above 200 Hz):"
echo
echo "| type | modes | mean law-BEM [dB] | rms [dB] | min | max |"
echo "|---|---:|---:|---:|---:|---:|"
summary 16 15
echo
paste <(grep -v '^#' modes.tsv) <(grep -v '^#' modes4.tsv) | awk -F'\t' 'NR > 1 && $9 > 1e-4 { d = 10 * log($9 / $25) / log(10); if (d < 0) d = -d; if (d > m) m = d }
    END { printf "BEM grid: the largest change of a mode'"'"'s sigma_bem (> 1e-4) from 2 to 4 frequencies per band: %.3f dB\n", m }'
echo

echo "### rollnoise at 100 km/h, the wheel's band power: efficiency laws and BEM"
echo
"$bin/track" -o t.mat
"$bin/frf" -i axi.mat --speed 100 -o f.mat
"$bin/interaction" --wheel f.mat --track t.mat --mesh w.mat -o i.mat
/usr/bin/time -f "%e s wall, %M kB max RSS" "$bin/rollnoise" -i i.mat --track t.mat --wheel axi.mat --tsv -o eff.tsv 2> teff.txt
/usr/bin/time -f "%e s wall, %M kB max RSS" "$bin/rollnoise" -i i.mat --track t.mat --wheel axi.mat --tsv --threads "$threads" \
    --wheel-radiation bem -o bem.tsv 2> tbem.txt
echo "rollnoise efficiency: $(tail -1 teff.txt); bem: $(tail -1 tbem.txt)"
echo
echo "| band [Hz] | LW wheel axial eff | bem | LW wheel radial eff | bem | LW wheel eff | bem | eff - bem [dB] | LW input |"
echo "|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
paste eff.tsv bem.tsv | awk -F'\t' -v n=17 'function tot(a, b) { return 10 * log(10^(a / 10) + 10^(b / 10)) / log(10) }
    NR > 1 { e = tot($3, $4); b = tot($(n + 3), $(n + 4))
    printf "| %s | %.1f | %.1f | %.1f | %.1f | %.1f | %.1f | %+.1f | %.1f |\n", $1, $3, $(n + 3), $4, $(n + 4), e, b, e - b, $9 }'
echo
paste eff.tsv bem.tsv | awk -F'\t' -v n=17 'NR > 1 { e += 10^(($3 + $2) / 10) + 10^(($4 + $2) / 10); b += 10^(($(n + 3) + $2) / 10) + 10^(($(n + 4) + $2) / 10)
    t += 10^(($8 + $2) / 10); tb += 10^(($(n + 8) + $2) / 10) }
    END { printf "A-weighted wheel LWA: efficiency %.1f dB, BEM %.1f dB; total (wheel, rail, sleepers) %.1f, %.1f dB\n", 10 * log(e) / log(10), 10 * log(b) / log(10), 10 * log(t) / log(10), 10 * log(tb) / log(10) }'
