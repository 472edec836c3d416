#!/bin/bash
# Pipelines that behave, for every tool:
#  - a reader that stops early (`| head -c 100`, `| head -1`) ends the writer quietly: status
#    0 or 141 (SIGPIPE), nothing on stderr;
#  - an upstream failure in `a | b` (a writes nothing, or a partial stream, cut inside a
#    variable or between two) makes b fail on ITS input with a message that says so;
#  - an interrupted run (SIGINT / SIGTERM while computing, SIGTERM while writing -o FILE, a
#    file-size limit hit mid-write) leaves neither the file nor a temporary.
. "$(dirname "$0")/lib.sh"
require profile2mesh extrude3d assemble modes campbell mactrack couplingmap orbits frf modeshapes matinfo matdiff

{
    profile2mesh --size 40 -o sec.mat &&
    extrude3d --sectors 6 -i sec.mat -o solid.mat &&
    assemble --harmonics 0:3 -i sec.mat -o axi.mat &&
    assemble --model fe3d -i solid.mat -o f3.mat &&
    modes --count 12 -i f3.mat -o f3modes.mat &&
    assemble --model modal --basis f3modes.mat -i f3.mat -o mm.mat &&
    modes --fmax 3000 -i axi.mat -o modes.mat &&
    campbell --fmax 3000 --speed 0:300:5 -i axi.mat -o camp.mat &&
    mactrack -i camp.mat -o tracks.mat
} 2> setup.err || { echo "FAIL: making the inputs failed:"; show setup.err; exit 1; }

# ---- readers that stop early ----------------------------------------------------------------
# The parent may ignore SIGPIPE (ctest, some CI shells): the tools must then end quietly on
# EPIPE themselves, so run each case both ways.
quiet_head() {  # DESC CMD HEAD_ARGS
    local desc=$1 cmd=$2 hargs=$3 rc mode
    for mode in default ignore; do
        if [ $mode = default ]; then
            env --default-signal=PIPE bash -c "set -o pipefail; $cmd | head $hargs > /dev/null" 2> head.err
        else
            env --ignore-signal=PIPE bash -c "set -o pipefail; $cmd | head $hargs > /dev/null" 2> head.err
        fi
        rc=$?
        [ $rc = 0 ] || [ $rc = 141 ] && pass || fail "$desc (SIGPIPE $mode): status $rc, expected 0 or 141"
        [ ! -s head.err ] && pass || { fail "$desc (SIGPIPE $mode): text on stderr:"; show head.err 3; }
    done
}
# Containers, cut after 100 bytes (all of these are bigger than a pipe's 64 KiB buffer, so the
# writer does meet the closed pipe).
quiet_head "profile2mesh --wheelset standard | head -c 100" "profile2mesh --wheelset standard" "-c 100"
quiet_head "extrude3d | head -c 100" "extrude3d --sectors 12 -i sec.mat" "-c 100"
quiet_head "assemble | head -c 100" "assemble --harmonics 0:3 -i sec.mat" "-c 100"
quiet_head "modes | head -c 100" "modes --count 12 -i f3.mat" "-c 100"
quiet_head "campbell | head -c 100" "campbell --fmax 3000 --speed 0:300:50 -i axi.mat" "-c 100"
quiet_head "mactrack | head -c 100" "mactrack -i camp.mat" "-c 100"
quiet_head "couplingmap | head -c 100" "couplingmap -i mm.mat" "-c 100"
quiet_head "orbits | head -c 100" "orbits --roots 1:40 -i camp.mat" "-c 100"
quiet_head "frf | head -c 100" "frf --freq 100:5000:1 -i axi.mat" "-c 100"
# Text, cut after one line.
quiet_head "campbell --tsv | head -1" "campbell --fmax 3000 --speed 0:300:5 --tsv -i axi.mat" "-1"
quiet_head "modes --tsv | head -1" "modes --count 40 --tsv -i f3.mat" "-1"
quiet_head "mactrack --tsv | head -1" "mactrack --tsv -i camp.mat" "-1"
quiet_head "couplingmap --tsv | head -1" "couplingmap --tsv -i mm.mat" "-1"
quiet_head "orbits --curves | head -1" "orbits --curves --samples 2000 --roots 1:40 -i camp.mat" "-1"
quiet_head "frf --tsv | head -1" "frf --tsv --freq 100:5000:1 -i axi.mat" "-1"
quiet_head "modeshapes --surface-tsv | head -1" "modeshapes --modes 1 --sectors 360 --surface-tsv -i modes.mat" "-1"
quiet_head "matinfo --dump | head -1" "matinfo --dump axi.mat" "-1"
# The text outputs above must really exceed a pipe's buffer, or the checks prove nothing.
for cmd in "campbell --fmax 3000 --speed 0:300:5 --tsv -i axi.mat" "orbits --curves --samples 2000 --roots 1:40 -i camp.mat" \
    "frf --tsv --freq 100:5000:1 -i axi.mat" "modeshapes --modes 1 --sectors 360 --surface-tsv -i modes.mat" "matinfo --dump axi.mat"; do
    n=$($cmd 2> /dev/null | wc -c)
    [ "$n" -gt 65536 ] && pass || fail "'$cmd' writes only $n bytes: its | head check cannot meet a closed pipe"
done

# ---- an upstream tool that fails --------------------------------------------------------------
# DESC UPSTREAM (a shell command) DOWNSTREAM... : the downstream tool must exit 3 with one
# line about its own input matching PATTERN, and write nothing (to stdout or -o).
downstream_says() {
    local desc=$1 up=$2 pattern=$3
    shift 3
    local out=${DOWN_OUT:-down.mat}  # the downstream tool's output file (modeshapes: a shape format)
    bash -c "$up" 2> /dev/null | "$@" -o "$out" > down.out 2> down.err
    local rc=${PIPESTATUS[1]} tool=$1
    [ "$rc" = 3 ] && pass || fail "$desc: $tool exited $rc, expected 3"
    [ "$(grep -c '' down.err)" = 1 ] && grep -Eq -- "^$tool: error: $pattern" down.err && pass ||
        { fail "$desc: expected one line /^$tool: error: $pattern/:"; show down.err 3; }
    [ ! -s down.out ] && pass || fail "$desc: $tool wrote on stdout"
    no_file "$out"
}
EMPTY='stdin: not a MAT-file \(empty input; did the upstream tool fail\?\)'
downstream_says "false | extrude3d" "false" "$EMPTY" extrude3d
downstream_says "profile2mesh --size nan | extrude3d" "profile2mesh --size nan" "$EMPTY" extrude3d
downstream_says "extrude3d < /dev/null | assemble --model fe3d" "extrude3d < /dev/null" "$EMPTY" assemble --model fe3d
downstream_says "assemble --nu 0.7 | modes" "assemble --nu 0.7 -i sec.mat" "$EMPTY" modes
downstream_says "false | campbell" "false" "$EMPTY" campbell --speed 0
downstream_says "campbell --fmax 0 | mactrack" "campbell --fmax 0 -i axi.mat" "$EMPTY" mactrack
downstream_says "false | couplingmap" "false" "$EMPTY" couplingmap
downstream_says "mactrack --gap 2 | orbits" "mactrack --gap 2 -i camp.mat" "$EMPTY" orbits --track 1
downstream_says "false | frf" "false" "$EMPTY" frf --freq 100
DOWN_OUT=down.vtu downstream_says "modes --fmax x | modeshapes" "modes --fmax x -i axi.mat" "$EMPTY" modeshapes --modes 1
downstream_says "false | matinfo" "false" "$EMPTY" matinfo
# A partial stream: the upstream tool died while writing (here: the first bytes of a real
# container, then a failure status). Cut inside a variable, or exactly between two.
cut_inside=$(( $(wc -c < axi.mat) / 2 + 3 ))
cut_between=$(python3 "$EW_SRC/tests/cli/matedit.py" axi.mat /dev/null boundaries 2> /dev/null | sed -n 10p)
[ -n "$cut_between" ] && pass || fail "matedit.py boundaries gave nothing"
TRUNC='stdin: byte [0-9]+: truncated: .* input ends after [0-9]+'
BETWEEN="stdin: missing variable '[A-Za-z_0-9]+' \\(the input ends after $cut_between bytes, at variable '[A-Za-z_0-9]+': truncated\\?\\)"
downstream_says "half a container | modes" "head -c $cut_inside axi.mat; exit 1" "$TRUNC" modes
downstream_says "half a container | campbell" "head -c $cut_inside axi.mat; exit 1" "$TRUNC" campbell --speed 0
downstream_says "half a container | frf" "head -c $cut_inside axi.mat; exit 1" "$TRUNC" frf --freq 100
downstream_says "a container cut between variables | modes" "head -c $cut_between axi.mat; exit 1" "$BETWEEN" modes
downstream_says "a container cut between variables | frf" "head -c $cut_between axi.mat; exit 1" "$BETWEEN" frf --freq 100
downstream_says "a container cut after its header | modes" "head -c 128 axi.mat; exit 1" \
    "stdin: not an eulerwheel container \\(no 'kind' variable\\); the input ends after the 128-byte MAT-file header \\(truncated\\?\\)" modes
# A real tool killed mid-stream: campbell's container stopped by a reader that takes only the
# first 2000 bytes and passes them on.
downstream_says "campbell | head -c 2000 | mactrack" "campbell --fmax 3000 --speed 0:300:50 -i axi.mat | head -c 2000" \
    "stdin: (byte [0-9]+: truncated|missing variable)" mactrack

# ---- interrupted runs ---------------------------------------------------------------------
# A long run: Model 1 Campbell diagram of a 24-sector wheel at many speeds (several seconds).
extrude3d --sectors 24 -i sec.mat 2> /dev/null | assemble --model fe3d -o big.mat 2> /dev/null || fail "big fe3d matrices"
LONG=(campbell --fmax 3000 --speed 0:300:2 -i big.mat)

# While computing: SIGINT and SIGTERM end the run at once, with the signal's status.
for sig in INT TERM; do
    # A background job of a script ignores SIGINT unless told otherwise.
    env --default-signal=INT,TERM "${LONG[@]}" -o int.mat 2> int.err &
    pid=$!
    sleep 1
    if kill -0 $pid 2> /dev/null; then
        kill -$sig $pid
        wait $pid
        rc=$?
        want=$((128 + $(kill -l $sig)))
        [ $rc = $want ] && pass || fail "SIG$sig while computing: status $rc, expected $want"
        no_file int.mat
    else
        wait $pid
        fail "'${LONG[*]}' ended within a second: no run to interrupt"
    fi
done

# While writing -o FILE: wait for the temporary to appear, then SIGTERM. A run of Model 3
# that computes for a second or two and writes a large container (its mode shapes), polled
# every 5 ms (a busy loop would take the CPU from the run it waits for).
env --default-signal=INT,TERM campbell --fmax 3000 --speed 0:300:5 -i axi.mat -o w.mat 2> w.err &
pid=$!
caught=0
while kill -0 $pid 2> /dev/null; do
    if compgen -G "w.mat.tmp.*" > /dev/null; then
        kill -TERM $pid
        caught=1
        break
    fi
    sleep 0.005
done
wait $pid
rc=$?
if [ $caught = 1 ]; then
    # The signal may land just after the rename: then the run is complete and the file whole.
    if [ $rc = 143 ]; then no_file w.mat; else [ $rc = 0 ] && kind_is w.mat campbell || fail "SIGTERM while writing: status $rc"; fi
    compgen -G "w.mat.tmp.*" > /dev/null && fail "SIGTERM while writing left a temporary: $(compgen -G 'w.mat.tmp.*')" || pass
else
    note "the write of w.mat was too quick to be interrupted (status $rc)"
fi

# A file-size limit reached mid-write (ulimit -f, in 1 KiB blocks): a clean failure, no
# signal death, nothing left.
(ulimit -f 32; campbell --fmax 3000 --speed 0:300:5 -i axi.mat -o capped.mat) > cap.out 2> cap.err
rc=$?
[ $rc = 1 ] && pass || fail "a file-size limit hit while writing: status $rc, expected 1"
[ "$(grep -c '' cap.err)" = 1 ] && grep -Eq '^campbell: error: cannot write capped\.mat: File too large' cap.err && pass ||
    { fail "file-size limit: expected one line 'cannot write capped.mat: File too large':"; show cap.err 3; }
no_file capped.mat

finish
