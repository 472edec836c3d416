#!/usr/bin/env bash
# The benchmarks' measuring functions, sourced by the bench/*.sh scripts: each stage runs as
# one process through files (in a pipe the peak RSS of one stage could not be told from
# another's) with its wall time, peak RSS and the machine's load when it starts; `row` and
# `table_head` make the Markdown tables. The caller sets $work (the files' directory) and
# $failed (set to 1 by a failed stage).

# timed NAME CMD...: runs CMD with stdout to $work/NAME.out, stderr to $work/NAME.err and
# '%e %M' (wall s, peak RSS KiB) to $work/NAME.time. Returns CMD's status.
timed() {
    local name=$1
    shift
    # the load when the stage starts: the machine is shared, times mean little without it
    cut -d' ' -f1 /proc/loadavg > "$work/$name.load"
    /usr/bin/time -f '%e %M' -o "$work/$name.time" "$@" > "$work/$name.out" 2> "$work/$name.err"
    local rc=$?
    [ $rc = 0 ] || { echo "FAILED $name (exit $rc): $(tail -n 1 "$work/$name.err")" >&2; failed=1; }
    return $rc
}

# The last line of a .time file: /usr/bin/time puts 'Command exited with ...' before it.
wall_s() { tail -n 1 "$work/$1.time" | cut -d' ' -f1; }
rss_mb() { tail -n 1 "$work/$1.time" | awk '{ printf "%.0f", $2 / 1024 }'; }

load_at() { cat "$work/$1.load" 2> /dev/null; }

# ok NAME: the stage ran and succeeded (a failure or a signal makes time write 'Command ...').
ok() { [ -s "$work/$1.time" ] && ! grep -q '^Command' "$work/$1.time"; }

# row NAME WHAT [TARGET]: one Markdown row for a stage; a failed stage shows its error.
row() {
    local name=$1 what=$2 target=${3:-}
    if ok "$name"; then
        echo "| $what | $(wall_s "$name") | $(rss_mb "$name") | $(load_at "$name") | $target |"
    else
        echo "| $what | FAILED: $(tail -n 1 "$work/$name.err" 2> /dev/null | tr '|' '/') | | $(load_at "$name") | $target |"
    fi
}

# The header of the tables `row` fills.
table_head() {
    echo "| stage | wall [s] | peak RSS [MB] | load | target |"
    echo "|---|---|---|---|---|"
}

# built_in_wheel_h10: the built-in wheel's mesh and its Model 3 matrices, harmonics 0..10
# ($work/wheel.mesh.mat, $work/wheel.axi.mat; stages mesh and axi10), the start of the
# wheel-rail chains (interaction.sh, rollnoise.sh).
built_in_wheel_h10() {
    timed mesh profile2mesh -o "$work/wheel.mesh.mat" &&
        timed axi10 assemble --harmonics 0:10 -i "$work/wheel.mesh.mat" -o "$work/wheel.axi.mat"
}
