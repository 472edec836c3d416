#!/bin/bash
# The whole Model 3 pipeline: profile2mesh | assemble | modes / campbell | mactrack.
# Pipes, files and mixtures give the same bytes; the history records the chain; a failing
# upstream tool makes the downstream one fail on its (empty) input; a reader that stops early
# (head) ends the pipeline quietly.
. "$(dirname "$0")/lib.sh"
require profile2mesh assemble modes campbell mactrack matinfo matdiff

H='--harmonics 0:3'
MO='--fmax 3000'
CA='--fmax 2000 --speed 0:300:150'

# ---- pipes vs files vs mixtures ------------------------------------------------------------
# shellcheck disable=SC2086
{
    profile2mesh | assemble $H | modes $MO > pipe.modes.mat &&
    profile2mesh | assemble $H | campbell $CA > pipe.campbell.mat &&
    profile2mesh | assemble $H | campbell $CA | mactrack > pipe.tracks.mat
} 2> pipe.err || { fail "the pipes failed:"; show pipe.err; }
[ ! -s pipe.err ] && pass || { fail "the pipeline wrote diagnostics on a normal run:"; show pipe.err; }

# shellcheck disable=SC2086
{
    profile2mesh -o mesh.mat &&
    assemble $H -i mesh.mat -o axi.mat &&
    modes $MO -i axi.mat -o files.modes.mat &&
    campbell $CA -i axi.mat -o files.campbell.mat &&
    mactrack -i files.campbell.mat -o files.tracks.mat
} 2> files.err || { fail "the file chain failed:"; show files.err; }

# Mixtures: -i then stdout, stdin then -o, '-' for stdin/stdout.
# shellcheck disable=SC2086
{
    assemble $H -i mesh.mat | modes $MO -o mixed.modes.mat &&
    profile2mesh | assemble $H -o - | campbell $CA -i - -o mixed.campbell.mat &&
    campbell $CA -i axi.mat | mactrack -o mixed.tracks.mat &&
    mactrack -i - < files.campbell.mat > mixed2.tracks.mat
} 2> mixed.err || { fail "the mixed chains failed:"; show mixed.err; }

for k in modes campbell tracks; do
    same_bytes pipe.$k.mat files.$k.mat "$k: pipe vs -i/-o files"
    same_bytes pipe.$k.mat mixed.$k.mat "$k: pipe vs mixed"
    kind_is pipe.$k.mat $k
    matdiff pipe.$k.mat files.$k.mat > md.out 2>&1 && pass || { fail "matdiff pipe.$k.mat files.$k.mat exited $?:"; show md.out; }
done
same_bytes pipe.tracks.mat mixed2.tracks.mat "tracks: pipe vs -i -"
# ... and matdiff is not blind: another --fmax gives other modes, exit 1.
# shellcheck disable=SC2086
modes --fmax 2500 -i axi.mat -o other.modes.mat 2> /dev/null
matdiff pipe.modes.mat other.modes.mat > md.out 2>&1
rc=$?
[ $rc = 1 ] && pass || { fail "matdiff of modes with --fmax 3000 and 2500 exited $rc, expected 1:"; show md.out; }

# ---- the history -------------------------------------------------------------------------
# Each tool appends its own command (options that change the result; no -i/-o) to the chain.
history_of() { matinfo --dump --var history "$1" | sed -n '3p'; }
want_modes='"profile2mesh\nassemble --harmonics 0:3\nmodes --fmax 3000"'
want_tracks='"profile2mesh\nassemble --harmonics 0:3\ncampbell --fmax 2000 --speed 0:300:150\nmactrack"'
for f in pipe.modes.mat files.modes.mat; do
    got=$(history_of $f | sed 's/^ *//')
    [ "$got" = "$want_modes" ] && pass || { fail "$f: history"; echo "    expected: $want_modes"; echo "    got:      $got"; }
done
for f in pipe.tracks.mat files.tracks.mat mixed.tracks.mat; do
    got=$(history_of $f | sed 's/^ *//')
    [ "$got" = "$want_tracks" ] && pass || { fail "$f: history"; echo "    expected: $want_tracks"; echo "    got:      $got"; }
done
matinfo pipe.tracks.mat | grep -q '^command: mactrack$' && pass || fail "pipe.tracks.mat: command is not 'mactrack': $(matinfo pipe.tracks.mat | grep '^command')"

# ---- a failing upstream tool ---------------------------------------------------------------
# Each tool reports its own failure once; the downstream one says its input is empty (exit 3).
upstream_fails() {  # DESC UPSTREAM_CODE UPSTREAM_PATTERN -- pipeline as a string
    local desc=$1 ucode=$2 upat=$3 cmd=$5
    bash -c 'exec 2> up.err; '"$cmd"'; echo "${PIPESTATUS[*]}" > up.status' > up.out
    local st
    st=$(cat up.status)
    local n=${st##* } first=${st%% *}
    [ "$first" = "$ucode" ] && pass || fail "$desc: upstream exited $first, expected $ucode (statuses: $st)"
    [ "$n" = 3 ] && pass || fail "$desc: the last tool exited $n, expected 3 (statuses: $st)"
    if [ -n "$upat" ]; then
        grep -Eq -- "$upat" up.err && pass || { fail "$desc: no upstream message /$upat/:"; show up.err; }
    fi
    local last=${cmd##*| }
    last=${last%% *}
    grep -Eq "^$last: error: stdin: .*empty" up.err && pass || { fail "$desc: $last does not say its input is empty:"; show up.err; }
    [ ! -s up.out ] && pass || fail "$desc: $(wc -c < up.out) bytes reached stdout"
}
upstream_fails "false | assemble" 1 '' -- 'false | assemble'
upstream_fails "profile2mesh --size abc | assemble" 2 '^profile2mesh: error: .*--size' -- 'profile2mesh --size abc | assemble'
upstream_fails "profile2mesh --size abc | assemble | modes" 2 '^assemble: error: stdin: .*empty' -- 'profile2mesh --size abc | assemble | modes'
upstream_fails "assemble < /dev/null | campbell | mactrack" 3 '^campbell: error: stdin: .*empty' -- 'assemble < /dev/null | campbell | mactrack'
# With -o the downstream tool leaves no file.
profile2mesh --size abc 2> /dev/null | assemble -o never.mat 2> /dev/null
no_file never.mat

# ---- a reader that stops early ----------------------------------------------------------------
# `head` closes the pipe: the writer dies of SIGPIPE (141) or finishes (0), silently. The
# outputs are bigger than a pipe buffer (64 KiB) so that the writer does meet the closed pipe.
quiet_head() {  # DESC -- command producing the data (string), head arguments
    local desc=$1 cmd=$3 hargs=$4
    env --default-signal=PIPE bash -c "set -o pipefail; $cmd | head $hargs > /dev/null" 2> head.err
    local rc=$?
    [ $rc = 0 ] || [ $rc = 141 ] && pass || fail "$desc: pipeline status $rc, expected 0 or 141"
    [ ! -s head.err ] && pass || { fail "$desc: text on stderr:"; show head.err; }
}
BIG='campbell --fmax 3000 --speed 0:300:5 --tsv -i axi.mat'
$BIG > big.tsv 2> /dev/null
size=$(wc -c < big.tsv)
[ "$size" -gt 65536 ] && pass || fail "'$BIG' gave only $size bytes: head -1 cannot test the closed pipe"
quiet_head "campbell --tsv | head -1" -- "$BIG" "-1"
quiet_head "campbell (container) | head -c 100" -- "campbell $CA -i axi.mat" "-c 100"
quiet_head "matinfo --dump | head -1" -- "matinfo --dump axi.mat" "-1"

# ---- -o to a device or a pipe ------------------------------------------------------------------
# The atomic write (temporary + rename) must not replace a FIFO or a device by a regular file.
mkfifo out.fifo
(cat out.fifo > from_fifo.mat) &
reader=$!
profile2mesh -o out.fifo 2> fifo.err && pass || { fail "profile2mesh -o FIFO failed"; show fifo.err; }
wait $reader
[ -p out.fifo ] && pass || fail "-o FIFO replaced the FIFO by a regular file"
kind_is from_fifo.mat section-mesh

finish
