#!/bin/bash
# rollnoise to 10 kHz (issue 21): a coarse built-in wheel (Model 3) at rest, 200 km/h, the
# continued EN ISO 3095 limit roughness, the chain run to 11.3 kHz (the 10 kHz band's top is
# 11.22 kHz). Checks: the 21 bands 100 Hz .. 10 kHz; on the UIC60 track the rail and the
# sleepers omitted (nan, with a warning) exactly in the bands above the rail's shear cut-on
# (5116 Hz), the totals energy sums over the bands below (IEC A-weights, bounds, additivity,
# +6.02 dB for twice the roughness); energy (radiated <= put in) in every band to 10 kHz; on a lighter rail whose beam reaches 10 kHz (cut-on 12.6 kHz) nothing omitted and
# twice the decay rate 3.01 dB less from the rail and the sleepers in every band, the 6.3, 8
# and 10 kHz bands included, the wheel unchanged.
. "$(dirname "$0")/lib.sh"
require profile2mesh assemble frf track interaction rollnoise

run_ok "mesh" -- profile2mesh --size 30 -o w.mat
run_ok "matrices" -- assemble --harmonics 0:6 -i w.mat -o axi.mat
run_ok "UIC60 track to 11.3 kHz" -- track --f 10:11300 -o t.mat
run_ok "a lighter rail (I_vertical 5e-6)" -- track --f 10:11300 --I-vertical 5e-6 -o tl.mat
run_ok "frf at rest to 11.3 kHz" -- frf --f 80:11300 --ppd 40 -i axi.mat -o f0.mat
{ echo "wavelength_cm level_db"; grep -v '^#\|^wavelength' "$EW_SRC/share/eulerwheel/roughness/iso3095-limit.rough"
  printf '100 25.1\n80 23.1\n63 21.1\n50 19.1\n0.25 -11.6\n'; } > wide.rough
run_ok "interaction, UIC60" -- interaction --wheel f0.mat --speed 200 --track t.mat --mesh w.mat --roughness wide.rough -o i.mat
run_ok "interaction, lighter rail" -- interaction --wheel f0.mat --speed 200 --track tl.mat --mesh w.mat --roughness wide.rough -o il.mat

# ---- UIC60: 21 bands; the rail and the sleepers nan above 5116 Hz (the last 3), said on stderr
run_ok "bands, UIC60" -- rollnoise -i i.mat --track t.mat --wheel axi.mat --tsv -o b.tsv
grep -q "3 band(s) above 5116 Hz: the vertical rail and the sleepers omitted" run.err && pass ||
    { fail "no warning for the bands beyond the rail's beam"; show run.err; }
awk -F'\t' 'NR > 1 { n++; top = $1; omitted = ($5 == "nan" && $7 == "nan" && $8 == "nan")
    if (omitted != ($1 > 5116)) bad = $1; if ($3 == "nan" || $4 == "nan" || !($3 > 0)) bad = "wheel " $1 }
    END { if (bad != "") print bad; exit !(n == 21 && top == 10000 && bad == "") }' b.tsv && pass ||
    { fail "UIC60: expected 21 bands to 10 kHz, the rail and sleepers nan exactly above 5116 Hz"; show b.tsv 25; }
# Energy: the wheel, rail and sleepers' power below the power input at the contact, every band.
energy() { awk -F'\t' 'function p(x) { return (x == "-" || x == "nan") ? 0 : 10 ^ (x / 10) }
    NR > 1 { w = p($3) + p($4) + p($5) + p($6) + p($7); if (!(w < p($9) / 10)) bad = $1 }
    END { if (bad != "") print "band " bad; exit bad != "" }' "$1"; }
energy b.tsv && pass || { fail "UIC60: radiated power not 10 dB below the input"; show b.tsv 25; }
# The totals, against properties rather than their formula. (a) A_db against the IEC 61672-1
# table (nominal bands, 0.1 dB steps: within 0.05 dB + print). (b) An energy sum lies between
# its largest term and that times the number of terms: for every component and the total, LWA
# and LpA, max_k (L_k + A_k) <= total <= that + 10 log10 n over the n = 18 complete bands; the
# totals are numbers (the 3 nan bands skipped). (c) Incoherent powers add and A-weighting is
# linear in power: LWA_total (LpA_total) is the power sum of the components' totals, each
# computed from its own band column; a component summed over other bands than the total's
# breaks it (the wheel's top 3 bands: LWA_wheel_axial +0.28 dB, the sum 0.14 dB off).
# (d) The model is linear in the roughness: twice its amplitude (+20 log10 2 on every level
# of the .rough file) raises every band level, the power input and every total by 6.0206 dB
# (printed to 1e-3 dB), the decay rates and the A-weights unchanged.
run_ok "totals, UIC60" -- rollnoise -i i.mat --track t.mat --wheel axi.mat --totals -o tot.tsv
awk -F'\t' 'BEGIN { split("-19.1 -16.1 -13.4 -10.9 -8.6 -6.6 -4.8 -3.2 -1.9 -0.8 0 0.6 1.0 1.2 1.3 1.2 1.0 0.5 -0.1 -1.1 -2.5", iec, " ") }
    NR > 1 { d = $2 - iec[NR - 1]; if (d * d > 0.0506 ^ 2) print "A-weighting", $1, $2, "IEC", iec[NR - 1] }
    END { if (NR != 22) print "bands", NR - 1 }' b.tsv > a.bad
[ ! -s a.bad ] && pass || { fail "UIC60: A_db is not IEC 61672-1's"; show a.bad; }
awk -F'\t' 'function x(v) { return 10 ^ (v / 10) }
    NR == FNR { if (FNR > 1) for (i = 3; i <= 15; i++) if ($i != "-" && $i != "nan" && $(i < 10 ? 8 : 15) != "nan") {
                    v = $i + $2; if (!(i in m) || v > m[i]) m[i] = v; n[i]++ }
                next }
    FNR == 2 { for (i = 3; i <= 15; i++) { if (i == 9 || !(i in m)) continue
                   t = $(i < 9 ? i - 1 : i - 2); ub = m[i] + 10 * log(n[i]) / log(10)
                   if (!(t >= m[i] - 0.001 && t <= ub + 0.001)) print "column", i, "total", t, "not in", m[i], ub, "(" n[i] " bands)" }
               if (n[8] != 18 || n[15] != 18) print "complete bands:", n[8], n[15]
               for (j = 0; j <= 6; j += 6) { s = 0; for (i = 2 + j; i <= 6 + j; i++) if ($i != "-") s += x($i)
                   d = $(7 + j) - 10 * log(s) / log(10); if (d * d > 0.002 ^ 2) print "column", 7 + j, $(7 + j), "components", 10 * log(s) / log(10) } }' \
    b.tsv tot.tsv > tot.bad
[ ! -s tot.bad ] && pass || { fail "UIC60: the A-weighted totals are not energy sums of the complete bands"; show tot.bad; show tot.tsv; }
awk 'NR == 1 { print; next } { printf "%s %.9f\n", $1, $2 + 20 * log(2) / log(10) }' wide.rough > wide2.rough
run_ok "interaction, UIC60, twice the roughness" -- interaction --wheel f0.mat --speed 200 --track t.mat --mesh w.mat --roughness wide2.rough -o i2.mat
run_ok "bands, twice the roughness" -- rollnoise -i i2.mat --track t.mat --wheel axi.mat --tsv -o b2.tsv
run_ok "totals, twice the roughness" -- rollnoise -i i2.mat --track t.mat --wheel axi.mat --totals -o tot2.tsv
six() {  # six FILE1 FILE2 FIRST_LEVEL LAST_LEVEL MIN_COUNT: prints what does not move by 6.0206 dB (others: unchanged)
    paste "$1" "$2" | awk -F'\t' -v first="$3" -v last="$4" -v min="$5" 'NR == 1 { n = NF / 2; next }
        { for (i = 1; i <= n; i++) { a = $i; b = $(i + n)
              if (a == "nan" || a == "-" || i < first || i > last) { if (b != a) print "changed", $1, i, a, b; continue }
              d = b - a - 20 * log(2) / log(10); if (d * d > 0.0011 ^ 2) print "not 6.0206 dB", $1, i, a, b; k++ } }
        END { if (k < min) print "levels compared:", k }'; }
six b.tsv b2.tsv 3 15 200 > lin.bad; six tot.tsv tot2.tsv 2 13 10 >> lin.bad
[ ! -s lin.bad ] && pass || { fail "UIC60: twice the roughness does not raise every level by 6.02 dB"; show lin.bad; }

# ---- the lighter rail: nothing omitted; twice the decay rate, 3.01 dB less, every band
run_ok "bands, lighter rail" -- rollnoise -i il.mat --track tl.mat --wheel axi.mat --tsv -o l.tsv
grep -q "omitted" run.err && { fail "lighter rail: a component omitted"; show run.err; } || pass
awk -F'\t' 'NR > 1 { n++; for (i = 3; i <= 9; ++i) if ($i == "nan") bad = $1 } END { exit !(n == 21 && bad == "") }' l.tsv &&
    pass || { fail "lighter rail: expected 21 complete bands"; show l.tsv 25; }
energy l.tsv && pass || { fail "lighter rail: radiated power not 10 dB below the input"; show l.tsv 25; }
run_ok "decay x2, lighter rail" -- rollnoise -i il.mat --track tl.mat --wheel axi.mat --tsv --decay-scale 2 -o l2.tsv
paste l.tsv l2.tsv | awk -F'\t' -v n=17 'NR > 1 { if ($(n + 3) != $3 || $(n + 4) != $4) bad = "wheel " $1
    d = $5 - $(n + 5); s = $7 - $(n + 7); if (d < 3.008 || d > 3.0126 || s < 3.008 || s > 3.0126) bad = "rail/sleeper " $1 " " d " " s
    if ($1 > 6000) high++ }
    END { if (bad != "") print bad; exit !(bad == "" && high == 3) }' && pass ||
    fail "decay x2: not 3.01 dB less rail and sleeper power in every band to 10 kHz"
finish
