#!/usr/bin/env bash
# Every result the same before and after a change of the code: runs the README's pipelines
# (on a coarse wheel, so that both runs take minutes) and the quick coarse study of
# Makefile.examples with two sets of tools, each into its own directory, then compares every
# container with `matdiff --rtol 1e-9` (the NEW set's matdiff) and every other file byte for
# byte. Prints each difference; exit 0 when there is none, 1 otherwise.
#   bench/compare_outputs.sh BASE_BIN NEW_BIN [WORKDIR]
#     BASE_BIN, NEW_BIN   directories holding the tools (e.g. an install/bin of each commit)
#     WORKDIR             where the two runs go (default: a new directory under /tmp)
#   STUDY=0    skip the Makefile.examples study (the pipelines only)
#   JOBS=N     make -j (default 2)
# The study and its data are this source tree's (Makefile.examples, share/eulerwheel), the
# same for both runs: only the tools differ. Not compared: results/README.md (it holds the
# study's wall time and the uptime), the recipe logs (.log/, .study-start, .study-time), and the figures
# (PNG/SVG: gnuplot's output from the compared tables).
set -uo pipefail
[[ $# -ge 2 ]] || { sed -n '2,16p' "$0" >&2; exit 2; }
base=$(cd "$1" && pwd) || exit 2
new=$(cd "$2" && pwd) || exit 2
src=$(cd "$(dirname "$0")/.." && pwd)
work=${3:-$(mktemp -d /tmp/compare_outputs.XXXXXX)}
mkdir -p "$work"
for t in profile2mesh extrude3d assemble modes campbell mactrack frf orbits modeshapes couplingmap matinfo matdiff track interaction rollnoise; do
    for b in "$base" "$new"; do [[ -x $b/$t ]] || { echo "compare_outputs: no $b/$t" >&2; exit 2; }; done
done

# The README's pipelines, coarse: profile2mesh --size 35 instead of the default section,
# 24 sectors instead of 132, the 3-D and modal Campbell runs on fewer speeds.
pipelines() {
    set -e
    profile2mesh --size 35 -o wheel.mesh.mat
    assemble --harmonics 0:10 -i wheel.mesh.mat | modes --tsv > p-modes.tsv
    assemble -i wheel.mesh.mat | campbell --table --speed 300 > p-table1.tsv
    assemble -i wheel.mesh.mat | campbell --speed 0:300:5 | mactrack --tsv > p-tracks.tsv
    profile2mesh --order 2 --size 20 -o fine.mesh.mat
    assemble --stiffening paper -i wheel.mesh.mat | modes --tsv > p-modes-paper.tsv
    extrude3d --sectors 24 --export wheel.vtu,wheel.inp -i wheel.mesh.mat | assemble --model fe3d -o wheel.fe3d.mat
    modes -i wheel.fe3d.mat --tsv > p-fe3d-modes.tsv
    campbell -i wheel.fe3d.mat --speed 300 --fmax 2000 --tsv > p-fe3d-campbell.tsv
    modes -i wheel.fe3d.mat --fmax 10000 -o wheel.modes.mat
    assemble --model modal --basis wheel.modes.mat -i wheel.fe3d.mat -o wheel.modal.mat
    campbell --speed 0:600:10 -i wheel.modal.mat | mactrack --events > p-events.tsv
    assemble -i wheel.mesh.mat | frf --speed 300 --tsv > frf300.tsv
    frf --speed 300 --residual wheel.fe3d.mat -i wheel.modal.mat -o frf300-model2.mat
    modeshapes -i wheel.modes.mat --modes 7:12 -o modes.vtu
    profile2mesh --wheelset standard --size 60 | assemble | modes --tsv > p-wheelset-modes.tsv
    couplingmap --tsv -i wheel.modal.mat > p-coupling.tsv
    campbell --speed 270:280:0.5 -i wheel.modal.mat | mactrack -o tracks.mat
    orbits --track 1 --tsv -i tracks.mat > p-orbits.tsv
    # docs/rolling-noise.md's chain, the wheel rotating and at rest
    assemble -i wheel.mesh.mat -o noise.axi.mat
    frf -i noise.axi.mat --speed 200 -o f200.mat && frf -i noise.axi.mat -o f0.mat && track -o t.mat
    interaction --wheel f200.mat --wheel-static f0.mat --track t.mat --mesh wheel.mesh.mat -o i200.mat
    rollnoise -i i200.mat --track t.mat --wheel noise.axi.mat -o noise200.mat
    rollnoise -i i200.mat --track t.mat --wheel noise.axi.mat --tsv > p-rollnoise.tsv
    rollnoise -i i200.mat --track t.mat --wheel noise.axi.mat --totals > p-noise-totals.tsv
    campbell --speed 0:300:10 -i wheel.modal.mat | mactrack --tsv > p-modal-tracks.tsv
    assemble -i wheel.mesh.mat | campbell --speed 0:300:10 | mactrack --events > p-events-axi.tsv
}

run() {  # BIN DIR
    local bin=$1 dir=$2
    rm -rf "$dir" && mkdir -p "$dir/pipelines"
    (cd "$dir/pipelines" && PATH="$bin:$PATH" pipelines) > "$dir/pipelines.log" 2>&1 ||
        echo "compare_outputs: a pipeline failed with $bin (see $dir/pipelines.log)"
    if [[ ${STUDY:-1} != 0 ]]; then
        (cd "$dir" && PATH="$bin:$PATH" make -f "$src/Makefile.examples" -j"${JOBS:-2}" R=study SHARE="$src/share/eulerwheel" \
            SECTION='--size 35' SECTORS=24 SPEEDS=0:300:50 VEER_SPEEDS=0:1000:25 ZOOM_N=40 \
            WHEELSET_SECTION='--wheelset standard --size 60' WHEELSET_SPEEDS=0:350:175) > "$dir/study.log" 2>&1 ||
            echo "compare_outputs: the study failed with $bin (see $dir/study.log)"
    fi
}

t0=$(date +%s)
run "$base" "$work/base"
run "$new" "$work/new"
echo "compare_outputs: both runs in $(($(date +%s) - t0)) s ($work)"

differ=0 compared=0
while IFS= read -r f; do
    a=$work/base/$f b=$work/new/$f
    if [[ ! -e $b ]]; then echo "only in base: $f"; differ=$((differ + 1)); continue; fi
    compared=$((compared + 1))
    if [[ $f == *.mat ]]; then
        out=$("$new/matdiff" --rtol 1e-9 "$a" "$b" 2>&1) || { echo "differs: $f"; sed 's/^/    /' <<<"$out" | head -5; differ=$((differ + 1)); }
    elif ! cmp -s "$a" "$b"; then
        echo "differs: $f"; diff "$a" "$b" | head -6 | sed 's/^/    /'; differ=$((differ + 1))
    fi
done < <(cd "$work/base" && find . -type f ! -path '*/.log/*' ! -name '.study-start' ! -name '.study-time' ! -name '*.log' ! -name README.md \
             ! -name '*.png' ! -name '*.svg' | sed 's|^\./||' | LC_ALL=C sort)
while IFS= read -r f; do
    [[ -e $work/base/$f ]] || { echo "only in new: $f"; differ=$((differ + 1)); }
done < <(cd "$work/new" && find . -type f ! -path '*/.log/*' ! -name '.study-start' ! -name '.study-time' ! -name '*.log' ! -name README.md \
             ! -name '*.png' ! -name '*.svg' | sed 's|^\./||' | LC_ALL=C sort)
echo "compare_outputs: $compared files compared, $differ differ"
[[ $differ == 0 ]]
