#!/bin/bash
# Progress of long runs (lib/core/progress.hpp): shown on stderr when stderr is a terminal,
# absent in a pipe or a file and with -q on a terminal; data bytes the same in every case.
. "$(dirname "$0")/lib.sh"
require profile2mesh extrude3d assemble modes campbell mactrack
have_script || { fail "no 'script' command (util-linux) to run the tools on a pseudo-terminal"; finish; }

profile2mesh --size 35 -o sec.mat 2> /dev/null && extrude3d --sectors 24 -i sec.mat -o solid.mat 2> /dev/null ||
    { fail "making the coarse mesh"; finish; }
assemble --harmonics 0:3 -i sec.mat -o axi.mat 2> /dev/null || fail "assemble (axi)"

# tty_run NAME CMD: CMD with stderr on a pseudo-terminal (its output in NAME.tty, '\r' kept);
# stdout must be redirected by CMD itself, so that data never reaches the terminal.
tty_run() {
    script -qec "$2" /dev/null < /dev/null > "$1.tty" 2>&1 || fail "on a terminal: '$2' failed: $(tr '\r' '\n' < "$1.tty" | tail -2)"
}
# shows NAME LABEL: the terminal showed the progress line LABEL, redrawn in place.
shows() {
    if grep -q $'\r'"$2" "$1.tty"; then pass; else fail "$1 on a terminal: no progress '$2'"; show "$1.tty"; fi
}
# silent FILE: no progress text in FILE (no carriage return, no erase-line escape).
silent() {
    if grep -q $'\r\|\x1b\[K' "$1"; then fail "$1: progress text where there must be none:"; show "$1"; else pass; fi
}

# Model 1 assembly (elements, the prestate factorisation), its modes (solver stage, labelling).
tty_run asm "assemble --model fe3d -i solid.mat -o f_tty.mat"
shows asm "assemble: elements: "
shows asm "assemble: centrifugal prestate"
shows asm "assemble: elements (initial stress): "
grep -q "assemble: elements: 2736/2736 (100%)" asm.tty && pass || fail "assemble on a terminal: the count never reached 2736/2736"
assemble --model fe3d -i solid.mat -o f.mat 2> asm.err || fail "assemble --model fe3d"
silent asm.err
same_bytes f.mat f_tty.mat "fe3d matrices made on a terminal vs not"
tty_run asmq "assemble -q --model fe3d -i solid.mat -o f_q.mat"
[ ! -s asmq.tty ] && pass || { fail "assemble -q on a terminal wrote to stderr:"; show asmq.tty; }
same_bytes f.mat f_q.mat "fe3d matrices made with -q"

tty_run modes "modes --fmax 6000 --tsv -i f.mat > m_tty.tsv"
shows modes "modes: Sturm count, factorisation, Lanczos (10872 DOF)"
shows modes "modes: labelling: "
modes --fmax 6000 --tsv -i f.mat > m.tsv 2> modes.err || fail "modes"
silent modes.err
same_bytes m.tsv m_tty.tsv "modes --tsv on stdout, stderr on a terminal vs not"
modes --fmax 6000 -i f.mat -o m.mat 2> /dev/null || fail "modes -o"

# Model 3 modes: harmonics. Model 2 Campbell sweep: speeds; tracking: speed steps.
tty_run axi "modes --fmax 3000 --tsv -i axi.mat > am_tty.tsv"
shows axi "modes: harmonics: "
modes --fmax 3000 --tsv -i axi.mat > am.tsv 2> /dev/null
same_bytes am.tsv am_tty.tsv "axi modes on a terminal vs not"
assemble --model modal --basis m.mat -i f.mat -o mm.mat 2> /dev/null || fail "assemble --model modal"
tty_run camp "campbell --speed 0:300:10 --fmax 3000 --tsv -i mm.mat > c_tty.tsv"
shows camp "campbell: speeds: "
grep -q "campbell: speeds: 31/31 (100%)" camp.tty && pass || fail "campbell on a terminal: the count never reached 31/31"
campbell --speed 0:300:10 --fmax 3000 --tsv -i mm.mat > c.tsv 2> camp.err || fail "campbell"
silent camp.err
same_bytes c.tsv c_tty.tsv "campbell --tsv on a terminal vs not"
tty_run campq "campbell -q --speed 0:300:10 --fmax 3000 --tsv -i mm.mat > c_q.tsv"
silent campq.tty
same_bytes c.tsv c_q.tsv "campbell -q --tsv"
campbell --speed 0:300:10 --fmax 3000 -i mm.mat -o c.mat 2> /dev/null || fail "campbell -o"
tty_run track "mactrack -i c.mat --tsv > t_tty.tsv"
shows track "mactrack: speed steps: "
mactrack -i c.mat --tsv > t.tsv 2> track.err || fail "mactrack"
silent track.err
same_bytes t.tsv t_tty.tsv "mactrack --tsv on a terminal vs not"

# Threads change neither the data nor the count shown.
tty_run asm1 "assemble --threads 1 --model fe3d -i solid.mat -o f_1.mat"
grep -q "assemble: elements: 2736/2736 (100%)" asm1.tty && pass || fail "assemble --threads 1: count"
same_bytes f.mat f_1.mat "fe3d matrices, 1 thread on a terminal vs default"

# The line is cleared at the end: what follows on the terminal starts on a clean line.
tail -c 4 camp.tty | od -An -c | grep -q '\\r *033 *\[ *K' && pass || { fail "campbell on a terminal: the progress line is not cleared at the end"; tail -c 40 camp.tty | od -c | head -3; }
finish
