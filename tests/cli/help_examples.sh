#!/bin/bash
# The one generic check for every executable, present and future: --help has its sections and
# --version names the project; every example of every --help runs, as printed, in an empty
# directory with the tools on PATH, and succeeds.
. "$(dirname "$0")/lib.sh"

tools=()
for f in "$EW_BIN"/*; do
    [ -f "$f" ] && [ -x "$f" ] && tools+=("$(basename "$f")")
done
[ ${#tools[@]} -ge 1 ] && pass || { fail "no executables in $EW_BIN"; finish; }
echo "tools: ${tools[*]}"

n_examples=0
for t in "${tools[@]}"; do
    # --help: exit 0, on stdout, nothing on stderr, the sections in order.
    "$t" --help > "help.$t" 2> help.err
    rc=$?
    if [ $rc != 0 ]; then fail "$t --help exited $rc, expected 0"; show help.err; continue; fi
    [ ! -s help.err ] && pass || { fail "$t --help wrote on stderr:"; show help.err; }
    sections=$(grep -E '^(SYNOPSIS|OPTIONS|EXAMPLES)$' "help.$t" | tr '\n' ' ')
    [ "$sections" = "SYNOPSIS OPTIONS EXAMPLES " ] && pass ||
        fail "$t --help: sections '$sections', expected 'SYNOPSIS OPTIONS EXAMPLES ' (each alone on a line, in order)"
    head -n 1 "help.$t" | grep -Eq "^$t - ." && pass || fail "$t --help: first line is not '$t - purpose': $(head -n 1 "help.$t")"
    for o in --help --version --output; do
        grep -Eq -- "^ +(-[a-z], )?$o( |$)" "help.$t" && pass || fail "$t --help does not list the common option $o"
    done

    # --version: exit 0, names eulerwheel, one line.
    "$t" --version > version.out 2> version.err
    rc=$?
    [ $rc = 0 ] && pass || { fail "$t --version exited $rc, expected 0"; show version.err; }
    grep -q 'eulerwheel' version.out && [ "$(grep -c '' version.out)" = 1 ] && pass ||
        { fail "$t --version: expected one line naming eulerwheel, got:"; show version.out; }

    # The examples: '  $ command' lines of the EXAMPLES section.
    awk '/^EXAMPLES$/ { on = 1; next } on && /^[^ ]/ { on = 0 } on && /^  \$ / { print substr($0, 5) }' "help.$t" > "examples.$t"
    k=$(grep -c '' "examples.$t")
    [ "$k" -ge 1 ] && pass || { fail "$t --help: no '  \$ ' example lines in EXAMPLES"; continue; }
    i=0
    while IFS= read -r cmd; do
        i=$((i + 1))
        n_examples=$((n_examples + 1))
        dir=$(mktemp -d "$EW_TMP/ex-$t-$i.XXXX")
        t0=$SECONDS
        (cd "$dir" && PATH="$EW_BIN:$PATH" bash -c "set -o pipefail; $cmd" < /dev/null > stdout.txt 2> stderr.txt)
        rc=$?
        if [ $rc = 0 ]; then
            pass
        else
            fail "$t example $i exited $rc: $cmd"
            echo "  its stderr:"
            show "$dir/stderr.txt" 8
        fi
        echo "  $t example $i: rc $rc, $((SECONDS - t0)) s: $cmd"
    done < "examples.$t"
done
echo "$n_examples examples run"
finish
