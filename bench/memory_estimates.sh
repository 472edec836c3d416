#!/usr/bin/env bash
# The --max-memory estimates of the solver tools against the peak they resided at (issue 6,
# resource limits): each run with -v prints "memory: estimated peak X (parts), peak resident
# Y"; this collects them for modes and campbell on Model 3 and Model 1 at growing sizes.
#
#   bench/memory_estimates.sh [BIN [WORKDIR]]    BIN: the tools (default <repo>/install/bin)
# Environment: BIG=1 adds the 144,288-DOF 3-D wheel (about 2 GB, a few minutes).
# Prints Markdown on stdout (also $WORKDIR/memory.md); exit 1 if a run failed.
set -uo pipefail
bin=${1:-$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)/install/bin}
work=${2:-${TMPDIR:-/tmp}/ew-memory}
mkdir -p "$work"
export PATH="$bin:$PATH"
failed=0

# run NAME CMD...: CMD with -v; its memory line kept in $work/NAME.mem
run() {
    local name=$1
    shift
    if "$@" -v > /dev/null 2> "$work/$name.err"; then
        sed -n 's/^[a-z0-9]*: memory: //p' "$work/$name.err" | tail -1 > "$work/$name.mem"
    else
        echo "FAILED $name: $(tail -n 1 "$work/$name.err")" >&2
        failed=1
        : > "$work/$name.mem"
    fi
}
dofs() { matinfo "$1" | awk '$1 == "M" { split($3, d, "x"); print d[1] }'; }
# row NAME LABEL DOF: estimate, peak resident and their ratio
row() {
    local m est rss
    m=$(cat "$work/$1.mem")
    est=$(sed -n 's/^estimated peak \([0-9.]* [kMG]B\).*/\1/p' <<< "$m")
    rss=$(sed -n 's/.*peak resident \([0-9.]* [kMG]B\)$/\1/p' <<< "$m")
    ratio=$(awk -v e="$est" -v r="$rss" 'function b(s) { split(s, a, " "); return a[1] * (a[2] == "GB" ? 1e9 : a[2] == "MB" ? 1e6 : 1e3) }
                                        BEGIN { if (e != "" && r != "") printf "%.2f", b(e) / b(r) }')
    parts=$(sed -n 's/^estimated peak [0-9.]* [kMG]B (\(.*\)), peak resident.*/\1/p' <<< "$m")
    echo "| $2 | $3 | ${est:-?} | ${rss:-?} | ${ratio:-?} | $parts |"
}

profile2mesh --size 8 -o "$work/wheel.mesh.mat" || exit 1
assemble --harmonics 0:10 -i "$work/wheel.mesh.mat" -o "$work/wheel.axi.mat" || exit 1
profile2mesh --wheelset standard --size 30 -o "$work/ws.mesh.mat" || exit 1
assemble --harmonics 0:10 -i "$work/ws.mesh.mat" -o "$work/ws.axi.mat" || exit 1
run axi_modes modes --fmax 5000 -i "$work/wheel.axi.mat" -o "$work/axi.modes.mat"
run axi_camp campbell --speed 0:300:10 --fmax 5000 -i "$work/wheel.axi.mat" -o "$work/axi.camp.mat"
run ws_camp campbell --speed 0:350:5 --fmax 5000 -i "$work/ws.axi.mat" -o "$work/ws.camp.mat"

sizes="40:24 25:48"
[ "${BIG:-0}" = 1 ] && sizes="$sizes 15:96"
for s in $sizes; do
    size=${s%:*} sectors=${s#*:}
    tag=s${size}n${sectors}
    profile2mesh --size "$size" | extrude3d --sectors "$sectors" | assemble --model fe3d -o "$work/$tag.fe3d.mat" || exit 1
    run "modes_$tag" modes --fmax 3000 -i "$work/$tag.fe3d.mat" -o "$work/$tag.modes.mat"
    [ "$sectors" -le 48 ] && run "camp_$tag" campbell --speed 100 --fmax 800 -i "$work/$tag.fe3d.mat" -o "$work/$tag.camp.mat"
done

{
    echo "| run | DOF | estimated peak | peak resident | estimate / resident | largest parts of the estimate |"
    echo "|---|---|---|---|---|---|"
    row axi_modes "modes --fmax 5000, Model 3 wheel (--size 8, h 0..10)" "$(dofs "$work/wheel.axi.mat")"
    row axi_camp "campbell 0:300:10 --fmax 5000, Model 3 wheel, all shapes" "$(dofs "$work/wheel.axi.mat")"
    row ws_camp "campbell 0:350:5 --fmax 5000, Model 3 wheelset, all shapes" "$(dofs "$work/ws.axi.mat")"
    for s in $sizes; do
        size=${s%:*} sectors=${s#*:}
        tag=s${size}n${sectors}
        row "modes_$tag" "modes --fmax 3000, Model 1 --size $size x $sectors sectors" "$(dofs "$work/$tag.fe3d.mat")"
        [ "$sectors" -le 48 ] && row "camp_$tag" "campbell --speed 100 --fmax 800, Model 1 --size $size x $sectors" "$(dofs "$work/$tag.fe3d.mat")"
    done
} | tee "$work/memory.md"
exit $failed
