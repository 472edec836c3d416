#!/usr/bin/env bash
# Model 2 (Eulerian modal coordinates) against Model 1 (the full 3-D model) and Model 3 (axi)
# at the paper's size (issue 4, "Accuracy to show"): the frequency error of Model 2 at SPEED
# as its basis of non-rotating modes grows, whether the default basis (what `assemble --model
# modal` keeps of a `modes --fmax 2 x FMAX` file) is within 0.1 % of Model 1, Model 2 vs
# Model 3 branch by branch, and the cost of a full Campbell sweep on Model 2.
#
#   bench/modal_accuracy.sh [BIN [WORKDIR]]   BIN: the tools (default <repo>/install/bin)
#                                             WORKDIR: default ${TMPDIR:-/tmp}/ew-modal-accuracy
# The expensive results (the 3-D mesh and matrices, its modes to the largest basis, Model 1's
# campbell: ~190 s, 5.7 GB) are kept in WORKDIR and reused by a later run on the same
# WORKDIR; delete a stage's NAME.time there to redo it. Model 2 stages are always redone.
# Environment: BASES (basis cut-offs [Hz], "5500 6000 7500 10000 12500 15000"), FMAX (5000 Hz:
#   the band compared), SPEED (300 km/h), SWEEP (speeds of the timed Model 2 sweep, 0:600:1),
#   NO_SWEEP=1, NO_DEFAULT_CHECK=1 (skip `modes --fmax 2 x FMAX` + assemble without a cut),
#   SIZE / SECTORS (profile2mesh --size, extrude3d --sectors: a small smoke run; default the paper's),
#   TABLES_ONLY=1 (no stage is run: the tables again from the files in WORKDIR).
# Prints Markdown on stdout (also $WORKDIR/tables.md); exit 1 if a stage failed.
#
# Matching (as bench/fe3d.sh, whose functions this sources): campbell TSV rows keyed by
# (speed, h, direction, family, nc, rank by frequency within the key), rigid rows left out.
# Model 1 and Model 3 run with --fmax FMAX, Model 2 with 1.05 x FMAX so that a branch just
# below FMAX in Model 1 that the truncation lifts above it is still matched.
set -uo pipefail
. "$(dirname "${BASH_SOURCE[0]}")/fe3d.sh"  # timed, ok, wall_s, rss_mb, load_at, row

# cached NAME CMD...: as timed, unless a successful run of NAME is already in $work.
cached() {
    if ok "$1"; then
        echo "cached $1 ($(wall_s "$1") s)" >&2
        return 0
    fi
    timed "$@"
}

# ranked TSV: "speed/h/direction/family/nc/rank <TAB> freq_hz" for the elastic roots, sorted by key.
ranked() {
    awk -F'\t' 'NR > 1 && $8 != "rigid" { print $1 "/h" $3 "/" $4 "/" $8 "/nc" $7 "\t" $5 }' "$1" |
        sort -t$'\t' -k2,2g | awk -F'\t' '{ print $1 "/" (++r[$1]) "\t" $2 }' | sort -t$'\t' -k1,1
}

elastic_count() { awk -F'\t' 'NR > 1 && $8 != "rigid"' "$1" | grep -c ''; }

# compare REF TEST: "matched worst% worst_key median%" of |f_test / f_ref - 1| over the
# branches of REF that TEST has.
compare() {
    join -t$'\t' <(ranked "$1") <(ranked "$2") |
        awk -F'\t' '{ d = $3 / $2 - 1; if (d < 0) d = -d; print d "\t" $1 }' | sort -g |
        awk -F'\t' '{ d[++n] = $1; k[n] = $2 }
                    END { if (n == 0) { print "0 - - -"; exit }
                          med = (n % 2) ? d[(n + 1) / 2] : (d[n / 2] + d[n / 2 + 1]) / 2
                          printf "%d %.4f %s %.4f\n", n, 100 * d[n], k[n], 100 * med }'
}

# unmatched REF TEST REFNAME TESTNAME: the branches of REF with no root of the same key in
# TEST, each with TEST's nearest root whatever its labels.
unmatched() {
    local keys
    keys=$(join -t$'\t' -v1 <(ranked "$1") <(ranked "$2"))
    [ -n "$keys" ] || { echo "Every $3 branch has its $4 root."; return; }
    echo "$3 branches without a $4 root of the same labels (nearest $4 root, any label):"
    echo
    printf '%s\n' "$keys" | while IFS=$'\t' read -r k f; do
        awk -F'\t' -v k="$k" -v f="$f" 'NR > 1 { d = $5 - f; if (d < 0) d = -d
                                                if (best == "" || d < best) { best = d; at = "h " $3 " " $4 " " $8 " nc " $7 " at " $5 " Hz" } }
                                       END { printf "- %s at %.3f Hz: %s\n", k, f, at }' "$2"
    done
}

# basis_modes NAME: the basis size `assemble -v` reported.
basis_modes() { sed -n 's/^assemble: \([0-9]*\) basis modes of \([0-9]*\) .*/\1/p' "$work/$1.err"; }

heavy_stages() {
    cached profile2mesh "$bin/profile2mesh" ${SIZE:+--size "$SIZE"} -o "$work/wheel.mesh.mat" || return
    cached extrude3d "$bin/extrude3d" ${SECTORS:+--sectors "$SECTORS"} -i "$work/wheel.mesh.mat" -o "$work/wheel.solid.mat" || return
    cached assemble "$bin/assemble" --model fe3d -i "$work/wheel.solid.mat" -o "$work/wheel.fe3d.mat" || return
    cached modes_max "$bin/modes" -v --fmax "$bmax" -i "$work/wheel.fe3d.mat" -o "$work/wheel.modes.mat" || return
    cached model1 "$bin/campbell" -v --tsv --speed "$speed" --fmax "$fmax" -i "$work/wheel.fe3d.mat"
    cached axi_assemble "$bin/assemble" --harmonics 0:10 -i "$work/wheel.mesh.mat" -o "$work/wheel.axi.mat" &&
        cached model3 "$bin/campbell" --tsv --speed "$speed" --fmax "$fmax" -i "$work/wheel.axi.mat"
    if [ -z "${NO_DEFAULT_CHECK:-}" ]; then
        cached modes_default "$bin/modes" --fmax "$default_fmax" -i "$work/wheel.fe3d.mat" -o "$work/wheel.modes-default.mat"
    fi
}

modal_stages() {
    local f
    for f in $bases; do
        timed "assemble_$f" "$bin/assemble" -v --model modal --basis "$work/wheel.modes.mat" --basis-fmax "$f" \
            -i "$work/wheel.fe3d.mat" -o "$work/wheel.modal-$f.mat" &&
            timed "model2_$f" "$bin/campbell" -v --tsv --speed "$speed" --fmax "$fmax2" -i "$work/wheel.modal-$f.mat"
        # the big ones are not needed afterwards except the largest (the sweep)
        [ "$f" = "$bmax" ] || rm -f "$work/wheel.modal-$f.mat"
    done
    if [ -z "${NO_DEFAULT_CHECK:-}" ] && ok modes_default; then
        timed assemble_default "$bin/assemble" -v --model modal --basis "$work/wheel.modes-default.mat" \
            -i "$work/wheel.fe3d.mat" -o "$work/wheel.modal-default.mat" &&
            timed model2_default "$bin/campbell" -v --tsv --speed "$speed" --fmax "$fmax2" -i "$work/wheel.modal-default.mat"
        rm -f "$work/wheel.modal-default.mat"
    fi
    [ -n "${NO_SWEEP:-}" ] || [ ! -s "$work/wheel.modal-$bmax.mat" ] ||
        timed sweep "$bin/campbell" -v --tsv --speed "$sweep" --fmax "$fmax" -i "$work/wheel.modal-$bmax.mat"
}

# One row of the accuracy table against Model 1.
accuracy_row() {
    local name=$1 what=$2 c n m
    if ! ok "model2_$name"; then
        echo "| $what | | FAILED: $(tail -n 1 "$work/model2_$name.err" "$work/assemble_$name.err" 2> /dev/null | tr '|' '/' | tail -n 1) | | | | |"
        return
    fi
    c=$(compare "$work/model1.out" "$work/model2_$name.out")
    set -- $c
    n=$(elastic_count "$work/model1.out")
    m=$(basis_modes "assemble_$name")
    echo "| $what | $m | $1 of $n | $2 % | $3 | $4 % | $(wall_s "assemble_$name") / $(rss_mb "assemble_$name") | $(wall_s "model2_$name") |"
}

tables() {
    echo "### Model 2 vs Model 1 at $speed km/h, elastic branches below $fmax Hz ($(date -u +%Y-%m-%d), $(nproc) cores)"
    echo
    [ -s "$work/wheel.fe3d.mat" ] && echo "fe3d: $(rows_of "$work/wheel.fe3d.mat" K) DOF (built-in wheel, profile2mesh ${SIZE:+--size $SIZE }| extrude3d ${SECTORS:+--sectors $SECTORS}; H8)."
    echo
    echo "| stage | wall [s] | peak RSS [MB] | load at start | |"
    echo "|---|---|---|---|---|"
    row assemble "assemble --model fe3d"
    row modes_max "modes --fmax $bmax (the largest basis)"
    [ -z "${NO_DEFAULT_CHECK:-}" ] && row modes_default "modes --fmax $default_fmax (the default basis' file)"
    row model1 "Model 1: campbell -i fe3d --speed $speed --fmax $fmax"
    row model3 "Model 3: campbell -i axi (harmonics 0:10) --speed $speed --fmax $fmax"
    [ -n "${NO_SWEEP:-}" ] || row sweep "Model 2, basis to $bmax Hz: campbell --speed $sweep --fmax $fmax"
    echo
    ok model1 && echo "Model 1: $(tail -n 1 "$work/model1.err")"
    ok sweep && echo "Model 2 sweep: $(tail -n 1 "$work/sweep.err"); $(($(grep -c '' "$work/sweep.out") - 1)) rows"
    echo
    if ! ok model1; then
        echo "No accuracy table: Model 1 failed."
        return
    fi
    echo "|f2/f1 - 1| per branch, matched on (h, direction, family, nc, rank):"
    echo
    echo "| basis | basis modes | matched | worst | worst branch | median | assemble wall [s] / RSS [MB] | campbell wall [s] |"
    echo "|---|---|---|---|---|---|---|---|"
    local f
    for f in $bases; do accuracy_row "$f" "--basis-fmax $f"; done
    [ -z "${NO_DEFAULT_CHECK:-}" ] && accuracy_row default "default: all of \`modes --fmax $default_fmax\`"
    echo
    ok "model2_$bmax" && unmatched "$work/model1.out" "$work/model2_$bmax.out" "Model 1" "Model 2 (basis to $bmax Hz)"
    echo
    verdict
    echo
    branch_table
}

# The 0.1 % target for the default basis, and the smallest listed basis that meets it.
verdict() {
    local name=default f w
    [ -z "${NO_DEFAULT_CHECK:-}" ] && ok model2_default || name=$default_fmax
    if ok "model2_$name"; then
        w=$(compare "$work/model1.out" "$work/model2_$name.out" | cut -d' ' -f2)
        if awk -v w="$w" 'BEGIN { exit !(w < 0.1) }'; then
            echo "Default basis ($name): worst $w % below $fmax Hz: **within 0.1 % of Model 1: met**."
        else
            echo "Default basis ($name): worst $w % below $fmax Hz: **not within 0.1 % of Model 1**."
        fi
    fi
    for f in $bases; do
        ok "model2_$f" || continue
        w=$(compare "$work/model1.out" "$work/model2_$f.out" | cut -d' ' -f2)
        if awk -v w="$w" 'BEGIN { exit !(w < 0.1) }'; then
            echo "Smallest listed basis within 0.1 %: --basis-fmax $f ($(basis_modes "assemble_$f") modes, worst $w %)."
            return
        fi
    done
    echo "No listed basis is within 0.1 %."
}

# Per branch: Model 3, Model 1, Model 2 (largest and default basis) and the differences.
branch_table() {
    ok model3 || { echo "No Model 3 comparison: $(tail -n 1 "$work/model3.err" 2> /dev/null)"; return; }
    local dflt=$default_fmax
    [ -z "${NO_DEFAULT_CHECK:-}" ] && ok model2_default && dflt=default
    ok "model2_$bmax" && ok "model2_$dflt" || { echo "No per-branch table: a Model 2 run failed."; return; }
    echo "Per branch at $speed km/h (key speed/h/direction/family/nc/rank; Model 3 = axi, harmonics 0:10, same section):"
    echo
    echo "| branch | Model 3 [Hz] | Model 1 [Hz] | Model 2, $bmax [Hz] | Model 2, default [Hz] | M1/M3 - 1 | M2($bmax)/M3 - 1 | M2(default)/M3 - 1 | M2(default)/M1 - 1 |"
    echo "|---|---|---|---|---|---|---|---|---|"
    join -t$'\t' <(ranked "$work/model3.out") <(ranked "$work/model1.out") |
        join -t$'\t' - <(ranked "$work/model2_$bmax.out") | join -t$'\t' - <(ranked "$work/model2_$dflt.out") |
        sort -t$'\t' -k2,2g |
        awk -F'\t' '{ printf "| %s | %.2f | %.2f | %.2f | %.2f | %+.3f %% | %+.3f %% | %+.3f %% | %+.4f %% |\n",
                      $1, $2, $3, $4, $5, 100 * ($3 / $2 - 1), 100 * ($4 / $2 - 1), 100 * ($5 / $2 - 1), 100 * ($5 / $3 - 1) }'
    echo
    vs_model3 "Model 1" model1
    vs_model3 "Model 2 (basis to $bmax Hz)" "model2_$bmax"
    vs_model3 "Model 2 (default basis)" "model2_$dflt"
}

# vs_model3 LABEL NAME: the summary of one model against Model 3.
vs_model3() {
    local label=$1 r
    r=$(compare "$work/model3.out" "$work/$2.out")
    set -- $r
    echo "- $label vs Model 3: matched $1 of $(elastic_count "$work/model3.out"), worst $2 % ($3), median $4 %"
}

main() {
    bin=$(cd "${1:-$(dirname "$0")/../install/bin}" && pwd) || { echo "modal_accuracy.sh: no bin directory ${1:-}" >&2; exit 2; }
    work=${2:-${TMPDIR:-/tmp}/ew-modal-accuracy}
    mkdir -p "$work" && work=$(cd "$work" && pwd)
    bases=${BASES:-5500 6000 7500 10000 12500 15000} fmax=${FMAX:-5000} speed=${SPEED:-300} sweep=${SWEEP:-0:600:1}
    bmax=$(printf '%s\n' $bases | sort -g | tail -n 1)
    default_fmax=$(awk -v f="$fmax" 'BEGIN { print 2 * f }')
    fmax2=$(awk -v f="$fmax" 'BEGIN { print 1.05 * f }')
    failed=0
    echo "modal_accuracy.sh: tools $bin, files in $work" >&2
    if [ -z "${TABLES_ONLY:-}" ]; then
        heavy_stages
        [ -s "$work/wheel.modes.mat" ] && modal_stages
    fi
    tables > "$work/tables.md"
    cat "$work/tables.md"
    exit $failed
}

main "$@"
