#!/bin/bash
# The shell of Makefile.examples for the files of results/: runs one recipe line and, if it
# succeeds, appends it to the record of the target, from which results-readme.sh writes
# results/README.md. So the README cannot drift from the rules: it quotes the commands that
# actually made each file, and what the rule says the file shows (EW_ABOUT, from about/FILE
# next to the rule).
# usage (make): SHELL = /bin/bash, .SHELLFLAGS = recipe-log.sh RECORD STAMP, then make runs
#   /bin/bash recipe-log.sh RECORD STAMP 'recipe line'
# RECORD: line 1 the stamp of the make run, line 2 EW_ABOUT, then the recipe lines as run.
# A record with another stamp is from an earlier run of the target: it is started afresh.
record=$1 stamp=$2 line=$3
[ $# = 3 ] || { echo "recipe-log.sh: expected RECORD STAMP LINE, got $# arguments" >&2; exit 2; }
bash -c "$line" || exit
mkdir -p "${record%/*}" || exit
if [ ! -f "$record" ] || [ "$(head -n 1 "$record")" != "$stamp" ]; then
    printf '%s\n%s\n' "$stamp" "${EW_ABOUT-}" > "$record" || exit
fi
printf '%s\n' "$line" >> "$record"
