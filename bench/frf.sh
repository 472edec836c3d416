#!/usr/bin/env bash
# Receptances (issue 5, "Performance" and accuracy): Model 3's frf on the built-in wheel at
# 300 km/h, 2000 frequencies x 9 terms, harmonics 0..10, timed as a whole command and by the
# tool's own count (-v); the reduced solve against the direct sparse solve of the damped
# equations on the whole band's resonances; and how the point receptance at the contact
# converges with the number of harmonics summed.
#
#   bench/frf.sh [BIN [WORKDIR]]   BIN: the tools (default <repo>/install/bin)
# Prints Markdown on stdout (also $WORKDIR/tables.md); exit 1 if a stage failed.
set -uo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/lib_timing.sh"  # timed, ok, wall_s, rss_mb, load_at, row

bin=${1:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/install/bin}
work=${2:-${TMPDIR:-/tmp}/ew-frf}
mkdir -p "$work"
export PATH="$bin:$PATH"
failed=0

timed mesh profile2mesh -o "$work/wheel.mesh.mat" || exit 1
timed axi10 assemble --harmonics 0:10 -i "$work/wheel.mesh.mat" -o "$work/wheel.axi.mat" || exit 1
# 2000 frequencies, 2.5 Hz apart up to 5 kHz.
for k in 1 2 3; do timed "frf2000_$k" frf --speed 300 --freq 2.5:5000:2.5 -v -i "$work/wheel.axi.mat" -o "$work/frf2000.mat"; done
timed frfgrid frf --speed 300 --f 10:5000 -v -i "$work/wheel.axi.mat" -o "$work/frfgrid.mat"

# Reduced vs direct at every resonance of 10 Hz - 5 kHz (hysteretic eta = 1e-3, where the
# direct solve is defined) and at 200 frequencies between them.
# (not the free wheel's rigid tilt whirl: no strain, no damping, an infinite peak)
poles=$(/usr/bin/python3 -c "
import scipy.io as s; f = s.loadmat('$work/frfgrid.mat'); p = f['poles_hz'].ravel(); b = f['poles_bandwidth_hz'].ravel()
print(','.join('%.10g' % x for x, w in zip(p, b) if x > 20 and w > 1e-6 * x))")
frf --speed 300 --damping hysteretic --eta 1e-3 --freq "$poles" --tsv -i "$work/wheel.axi.mat" > "$work/red_p.tsv" 2> /dev/null
timed direct_p frf --speed 300 --damping hysteretic --eta 1e-3 --method direct --freq "$poles" --tsv -i "$work/wheel.axi.mat"
cp "$work/direct_p.out" "$work/dir_p.tsv"
frf --speed 300 --damping hysteretic --eta 1e-3 --freq 12.5:5000:25 --tsv -i "$work/wheel.axi.mat" > "$work/red_b.tsv" 2> /dev/null
frf --speed 300 --damping hysteretic --eta 1e-3 --method direct --freq 12.5:5000:25 --tsv -i "$work/wheel.axi.mat" > "$work/dir_b.tsv" 2> /dev/null
# worst over frequencies of max_terms |H_red - H_dir| / max_terms |H_dir|
worst() { paste "$1" "$2" | awk -F'\t' 'NR > 1 { big = 0; d = 0
    for (j = 0; j < 9; j++) { if ($(39 + 4 * j) > big) big = $(39 + 4 * j)
      e = ($(4 + 4 * j) - $(41 + 4 * j)) ^ 2 + ($(5 + 4 * j) - $(42 + 4 * j)) ^ 2; if (e > d) d = e }
    r = sqrt(d) / big; if (r > w) { w = r; f = $1 } } END { printf "%.1e (at %s Hz)", w, f }'; }

# Convergence with the harmonics summed: rr, zz at the contact point, at rest, 500/1500/3000 Hz.
conv=""
for H in 10 20 40 80; do
    assemble --harmonics 0:$H -i "$work/wheel.mesh.mat" -o "$work/h$H.mat" 2> /dev/null
    conv+="| 0..$H | $(frf --freq 500,1500,3000 --tsv -i "$work/h$H.mat" 2> /dev/null | awk -F'\t' 'NR > 1 { printf "%.4e / %.4e | ", $2, $34 }')"$'\n'
done

{
    echo "### frf, Model 3, built-in wheel (1035 DOF per harmonic), 300 km/h, modal damping"
    echo
    echo "| stage | wall [s] | peak RSS [MB] | load | target |"
    echo "|---|---|---|---|---|"
    for k in 1 2 3; do row "frf2000_$k" "2000 frequencies x 9 terms, h 0..10 (run $k)" "< 1 s"; done
    row frfgrid "default grid 10 Hz - 5 kHz, 200/decade + refined on $(grep -o '[0-9]* resonances' "$work/frfgrid.err" | head -1)"
    echo
    echo "The tool's own count (-v): $(grep -h 'frequencies,' "$work"/frf2000_*.err | sed 's/^frf: //' | paste -sd';' -)."
    echo
    echo "Reduced (modes below 10 kHz + static responses, Rayleigh-Ritz) against the direct sparse solve,"
    echo "hysteretic eta = 1e-3, max over terms of |H_red - H_dir| / max |H_dir|:"
    echo "at the $(echo "$poles" | tr ',' '\n' | grep -c .) damped resonances above 20 Hz $(worst "$work/red_p.tsv" "$work/dir_p.tsv");"
    echo "at 200 frequencies 12.5:5000:25 Hz $(worst "$work/red_b.tsv" "$work/dir_b.tsv")."
    echo
    echo "Point receptance at the contact point at rest, |H_rr| / |H_zz| [m/N], against the harmonics summed:"
    echo
    echo "| harmonics | 500 Hz | 1500 Hz | 3000 Hz |"
    echo "|---|---|---|---|"
    printf '%s' "$conv"
} | tee "$work/tables.md"
exit $failed
