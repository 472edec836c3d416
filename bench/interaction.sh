#!/usr/bin/env bash
# The coupled wheel-rail solution (issue 19, "Performance"): `interaction` at 300 km/h on
# 2000 frequencies from the receptances (the wheel's frf of Model 3 on the built-in wheel,
# h 0..10; the track container), timed as a whole command (reading both containers, the
# Hertz contact, the solution, the bands, writing) and by the tool's own count (-v).
# The track: the track tool's default if it is on PATH, else the closed-form rail of the
# tests (tests/cli/track_closed_form.py).
#
#   bench/interaction.sh [BIN [WORKDIR]]   BIN: the tools (default <repo>/install/bin)
# Prints Markdown on stdout (also $WORKDIR/tables.md); exit 1 if a stage failed.
set -uo pipefail
here=$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)
. "$here/lib_timing.sh"  # timed, row, table_head, built_in_wheel_h10

bin=${1:-$here/../install/bin}
work=${2:-${TMPDIR:-/tmp}/ew-interaction}
mkdir -p "$work"
export PATH="$bin:$PATH"
failed=0

built_in_wheel_h10 || exit 1
timed frf2000 frf --speed 300 --freq 10:5007.5:2.5 -i "$work/wheel.axi.mat" -o "$work/frf300.mat" || exit 1
if command -v track > /dev/null; then
    track_from="the track tool's default track (ballasted, discrete support), 5 Hz - 6 kHz"
    timed track track --f 5:6000 -o "$work/track.mat" || exit 1
else
    track_from="the closed-form rail of tests/cli/track_closed_form.py (no track tool on PATH), 300 frequencies 1 Hz - 6 kHz"
    timed track /usr/bin/python3 "$here/../tests/cli/track_closed_form.py" "$work/track.mat" --fmin 1 --fmax 6000 || exit 1
fi
for k in 1 2 3; do
    timed "int_$k" interaction --wheel "$work/frf300.mat" --track "$work/track.mat" --mesh "$work/wheel.mesh.mat" -v -o "$work/int.mat"
done
timed int_bands interaction --wheel "$work/frf300.mat" --track "$work/track.mat" --mesh "$work/wheel.mesh.mat" --bands -o "$work/bands.tsv"

{
    echo "### interaction, built-in wheel (Model 3, h 0..10), 300 km/h, 2000 frequencies"
    echo
    echo "Track: $track_from. $(uname -m), $(nproc) cores; load (1 min) at each stage's start."
    echo
    table_head
    row frf2000 "frf: the wheel's receptances, 2000 frequencies (for reference)"
    for k in 1 2 3; do row "int_$k" "interaction: container, 2000 frequencies (run $k)" "< 2 s"; done
    row int_bands "interaction --bands" "< 2 s"
    echo
    echo "The tool's own count (-v, the solution and the bands after reading): $(grep -h 'frequencies,' "$work"/int_*.err | sed 's/^interaction: //' | paste -sd';' -)."
    echo
    echo "The contact (-v): $(grep -h 'Hertz' "$work/int_1.err" | head -1 | sed 's/^interaction: //')."
} | tee "$work/tables.md"
exit $failed
