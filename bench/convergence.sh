#!/usr/bin/env bash
# Mesh convergence of the built-in wheel's non-rotating modes (Model 3): profile2mesh at
# several element sizes, Q4 and Q8, harmonics 0..6, every mode below 5 kHz, compared with
# the finest Q8 mesh. Prints a markdown table on stdout (progress on stderr).
#
#   bench/convergence.sh [BIN_DIR]      (default: the tools on PATH)
#
# Modes are matched across meshes by (h, family, nc, rank among the modes of harmonic h
# with that family and nc); a mode whose label differs on some mesh shows '-' there.
# Environment: SIZES (mm, coarse to fine; the last is the reference), FMAX (table band,
# Hz), HARMONICS, WHEEL.
set -euo pipefail
export LANG=C LC_ALL=C

bin=${1:-}
tool() { if [[ -n $bin ]]; then echo "$bin/$1"; else command -v "$1" || { echo "convergence.sh: $1 not on PATH (give the bin dir as \$1)" >&2; exit 2; }; fi; }
P2M=$(tool profile2mesh) ASM=$(tool assemble) MODES=$(tool modes)
for t in "$P2M" "$ASM" "$MODES"; do [[ -x $t ]] || { echo "convergence.sh: cannot run $t" >&2; exit 2; }; done

SIZES=${SIZES:-"40 25 18.5 12 8 5"}
FMAX=${FMAX:-5000}
HARMONICS=${HARMONICS:-0:6}
WHEEL=${WHEEL:-paper853}
# Solve a little above the table band so that modes near FMAX on coarse meshes (which are
# stiffer) are not lost at the edge.
SOLVE_FMAX=$(awk -v f="$FMAX" 'BEGIN { printf "%.0f", 1.15 * f }')

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

cols=()
for order in 1 2; do
    for s in $SIZES; do
        name="Q$((order == 1 ? 4 : 8))-$s"
        cols+=("$name")
        echo "convergence.sh: $name ..." >&2
        t0=$(date +%s.%N)
        "$P2M" --wheel "$WHEEL" --size "$s" --order "$order" -v -o "$work/$name.mesh.mat" 2>"$work/$name.log"
        "$ASM" --harmonics "$HARMONICS" -i "$work/$name.mesh.mat" -o "$work/$name.axi.mat"
        "$MODES" --fmax "$SOLVE_FMAX" --tsv -i "$work/$name.axi.mat" >"$work/$name.tsv"
        t1=$(date +%s.%N)
        dof=$(sed -n 's/.* \([0-9][0-9]*\) DOF.*/\1/p' "$work/$name.log" | head -1)
        [[ -n $dof ]] || { echo "convergence.sh: no DOF count in profile2mesh -v output for $name" >&2; exit 1; }
        awk -v t0="$t0" -v t1="$t1" -v dof="$dof" 'BEGIN { printf "%s\t%.2f\n", dof, t1 - t0 }' >"$work/$name.meta"
    done
done
ref=${cols[${#cols[@]} - 1]}
default="Q4-18.5"

# One awk pass over all tables: key -> frequency per mesh.
args=()
for c in "${cols[@]}"; do args+=("$work/$c.tsv"); done
awk -v ref="$ref" -v def="$default" -v fmax="$FMAX" -v names="${cols[*]}" -v work="$work" '
BEGIN {
    FS = "\t"; nm = split(names, mesh, " ")
    for (i = 1; i <= nm; ++i) {
        if ((getline line < (work "/" mesh[i] ".meta")) > 0) { split(line, a, "\t"); dof[i] = a[1]; secs[i] = a[2] }
        if (mesh[i] == ref) iref = i
        if (mesh[i] == def) idef = i
    }
}
FNR == 1 { ++fi; delete seen; next }
$5 == "rigid" { next }
{
    g = $3 SUBSEP $5 SUBSEP $4
    key = $3 "\t" $5 "\t" $4 "\t" (++seen[g])
    f[key, fi] = $2
    if (!(key in known)) { known[key] = 1; order[++nk] = key }
}
END {
    # Rows: the modes of the reference mesh below fmax, by h then frequency.
    n = 0
    for (k = 1; k <= nk; ++k) {
        key = order[k]
        if (((key, iref) in f) && f[key, iref] + 0 < fmax + 0) row[++n] = key
    }
    for (i = 1; i <= n; ++i)
        for (j = i + 1; j <= n; ++j) {
            split(row[i], a, "\t"); split(row[j], b, "\t")
            if (b[1] + 0 < a[1] + 0 || (b[1] == a[1] && f[row[j], iref] + 0 < f[row[i], iref] + 0)) { t = row[i]; row[i] = row[j]; row[j] = t }
        }
    printf "| h | family | nc |"; for (i = 1; i <= nm; ++i) printf " %s |", mesh[i]; printf "\n"
    printf "|---|---|---|"; for (i = 1; i <= nm; ++i) printf "---|"; printf "\n"
    for (r = 1; r <= n; ++r) {
        split(row[r], a, "\t")
        fr = f[row[r], iref]
        printf "| %s | %s | %s |", a[1], a[2], a[3]
        for (i = 1; i <= nm; ++i) {
            if (!((row[r], i) in f)) { printf " - |"; ++missing[i]; continue }
            v = f[row[r], i]
            if (i == iref) { printf " %.1f |", v; continue }
            d = 100 * (v - fr) / fr
            printf " %.1f (%+.2f%%) |", v, d
            if (d < 0) d = -d
            if (d > worst[i]) { worst[i] = d; worstmode[i] = "h=" a[1] " " a[2] " nc=" a[3] }
            if (i == idef && d > 1) over = over sprintf("%sh=%s %s nc=%s %+.2f%%", (over == "" ? "" : "; "), a[1], a[2], a[3], 100 * (v - fr) / fr)
        }
        printf "\n"
    }
    printf "| | | DOF/harmonic |"; for (i = 1; i <= nm; ++i) printf " %s |", dof[i]; printf "\n"
    printf "| | | time [s] |"; for (i = 1; i <= nm; ++i) printf " %s |", secs[i]; printf "\n"
    printf "| | | max abs diff |"
    for (i = 1; i <= nm; ++i) printf " %s |", (i == iref ? "ref" : sprintf("%.2f%%", worst[i]))
    printf "\n"
    printf "\nReference: %s (finest Q8). %d elastic modes below %s Hz (each h >= 1 mode is a pair).\n", ref, n, fmax
    printf "Time: profile2mesh + assemble (harmonics 0..6) + modes, wall clock, one run.\n"
    for (i = 1; i <= nm; ++i) if (missing[i]) printf "%s: %d mode(s) not matched (label differs or above the band).\n", mesh[i], missing[i]
    if (idef) {
        if (over == "") printf "Default mesh %s: every mode within 1%% of %s (largest %.2f%%, %s).\n", def, ref, worst[idef], worstmode[idef]
        else printf "Default mesh %s: modes more than 1%% from %s: %s.\n", def, ref, over
    }
}' "${args[@]}"
