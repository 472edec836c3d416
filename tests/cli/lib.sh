#!/bin/bash
# Shared helpers of the command-line tests, sourced by tests/cli/<tool>.sh:
#   . "$(dirname "$0")/lib.sh"
# Gives: PATH with $EW_BIN first, a temporary working directory removed on exit, and checks
# that count failures and say what was expected and what came. End a script with `finish`.
#
# ctest also runs this file on its own (every tests/cli/*.sh is a test): then it tests the
# helpers themselves, so that a helper which could never fail would be caught.
set -u -o pipefail

: "${EW_BIN:?EW_BIN must name the directory of the built tools}"
export PATH="$EW_BIN:$PATH"
export LANG=C LC_ALL=C

EW_TEST_NAME=$(basename "${0%.sh}")
EW_TMP=$(mktemp -d "${TMPDIR:-/tmp}/ew-$EW_TEST_NAME.XXXXXX") || { echo "FAIL: mktemp"; exit 1; }
trap 'rm -rf "$EW_TMP"' EXIT
cd "$EW_TMP" || exit 1
EW_FAILS=0
EW_CHECKS=0
EW_T0=$SECONDS

fail() {
    echo "FAIL: $*"
    EW_FAILS=$((EW_FAILS + 1))
}
pass() { EW_CHECKS=$((EW_CHECKS + 1)); }
note() { echo "NOTE: $*"; }

# The first lines of a file, indented, for failure messages.
show() {
    local f=$1 n=${2:-5}
    if [ ! -e "$f" ]; then echo "    (no file $f)"; return; fi
    if [ ! -s "$f" ]; then echo "    (empty)"; return; fi
    if grep -qP '[^\x09\x0a\x0d\x20-\x7e]' "$f" 2> /dev/null; then
        echo "    (binary, $(wc -c < "$f") bytes)"
        return
    fi
    head -n "$n" "$f" | sed 's/^/    | /'
}

# require TOOL...: the tools must exist, else the whole script fails at once.
require() {
    local t
    for t in "$@"; do
        [ -x "$EW_BIN/$t" ] || { echo "FAIL: $EW_BIN/$t is missing"; exit 1; }
    done
}

# run_ok DESC -- cmd...: the command must exit 0; stdout goes to run.out, stderr to run.err.
run_ok() {
    local desc=$1
    shift 2
    "$@" > run.out 2> run.err
    local rc=$?
    if [ $rc != 0 ]; then
        fail "$desc: '$*' exited $rc, expected 0; stderr:"
        show run.err
        return 1
    fi
    pass
}

# expect_exit CODE PATTERN -- cmd...: the command must exit CODE (a number, or an ERE such as
# '[1-9][0-9]*' for "any failure"), print nothing on stdout and
# exactly one line on stderr, matching the extended regex PATTERN. Redirections given to
# expect_exit (e.g. `< file`) reach the command. Leaves stdout in exit.out, stderr in exit.err.
expect_exit() {
    local code=$1 pattern=$2
    shift 3
    "$@" > exit.out 2> exit.err
    local rc=$? ok=1
    local what="'$*'"
    if ! [[ "$rc" =~ ^($code)$ ]]; then
        fail "$what exited $rc, expected $code"
        ok=0
    fi
    local lines
    lines=$(grep -c '' exit.err)
    if [ "$lines" != 1 ]; then
        fail "$what: expected one line on stderr, got $lines"
        ok=0
    elif ! grep -Eq -- "$pattern" exit.err; then
        fail "$what: stderr does not match /$pattern/"
        ok=0
    fi
    if [ "$code" != 0 ] && [ -s exit.out ]; then
        fail "$what failed but wrote $(wc -c < exit.out) bytes on stdout"
        ok=0
    fi
    if [ $ok = 0 ]; then
        echo "  stderr was:"
        show exit.err
        return 1
    fi
    pass
}

# no_file PATH: PATH must not exist, nor a temporary of it (PATH.tmp.*) left by an atomic write.
no_file() {
    local p=$1 left
    if [ -e "$p" ]; then
        fail "$p exists after a failed run ($(wc -c < "$p") bytes)"
        return 1
    fi
    left=$(compgen -G "$p.tmp.*")
    if [ -n "$left" ]; then
        fail "a temporary was left behind: $left"
        return 1
    fi
    pass
}

# same_bytes A B DESC: the two files must be byte-identical. On failure, prints where they
# part: the first differing lines for text, the first differing bytes and the variables that
# differ (matdiff) for containers.
same_bytes() {
    local a=$1 b=$2 desc=$3
    if [ ! -e "$a" ] || [ ! -e "$b" ]; then
        fail "$desc: missing file ($a or $b)"
        return 1
    fi
    if cmp -s "$a" "$b"; then
        pass
        return 0
    fi
    fail "$desc: $a ($(wc -c < "$a") bytes) and $b ($(wc -c < "$b") bytes) differ"
    if grep -qP '[^\x09\x0a\x0d\x20-\x7e]' "$a" "$b" 2> /dev/null; then
        cmp "$a" "$b" 2>&1 | head -1 | sed 's/^/    /'
        if command -v matdiff > /dev/null; then matdiff "$a" "$b" 2>&1 | head -8 | sed 's/^/    matdiff: /'; fi
    else
        diff "$a" "$b" | head -12 | sed 's/^/    /'
    fi
    return 1
}

# header_is FILE COL...: the first line of the TSV FILE must be exactly the columns given.
header_is() {
    local f=$1
    shift
    local want got
    want=$(printf '%s\t' "$@")
    want=${want%$'\t'}
    got=$(head -n 1 "$f")
    if [ "$got" != "$want" ]; then
        fail "$f: header"
        echo "    expected: $want"
        echo "    got:      $got"
        return 1
    fi
    pass
}

# kind_is FILE KIND: matinfo must read FILE and report `kind: KIND`.
kind_is() {
    local f=$1 want=$2 got
    got=$(matinfo "$f" 2> kind.err | sed -n 's/^kind: *//p' | head -1)
    if [ "$got" != "$want" ]; then
        fail "$f: kind '$got', expected '$want'"
        show kind.err
        return 1
    fi
    pass
}

# awk_check DESC FILE PROGRAM: PROGRAM (awk, reading the TSV FILE with -F'\t') must print
# nothing; whatever it prints is the list of violations.
awk_check() {
    local desc=$1 f=$2 prog=$3 out
    out=$(awk -F'\t' "$prog" "$f" 2>&1)
    if [ -n "$out" ]; then
        fail "$desc:"
        echo "$out" | head -8 | sed 's/^/    /'
        return 1
    fi
    pass
}

# on_tty CMD: runs the shell command CMD with stdin and stdout on a pseudo-terminal (script),
# the pty's output (stdout and stderr of CMD) in tty.out; returns CMD's status. Returns 200
# when no `script` is available (the caller skips that check, visibly).
have_script() { command -v script > /dev/null; }
on_tty() {
    have_script || return 200
    script -qec "$1" /dev/null < /dev/null > tty.out 2>&1
}
# expect_tty CODE PATTERN CMD: on_tty, then the status and the message.
expect_tty() {
    local code=$1 pattern=$2 cmd=$3 rc
    if ! have_script; then
        note "no 'script' command: skipped the terminal check '$cmd'"
        return 0
    fi
    on_tty "$cmd"
    rc=$?
    tr -d '\r' < tty.out > tty.txt
    if [ $rc != "$code" ]; then
        fail "on a terminal: '$cmd' exited $rc, expected $code; terminal showed:"
        show tty.txt
        return 1
    fi
    if ! grep -Eq -- "$pattern" tty.txt; then
        fail "on a terminal: '$cmd': no line matching /$pattern/; terminal showed:"
        show tty.txt
        return 1
    fi
    pass
}

# The built-in wheel, made once per script: mesh.mat (section-mesh) and axi.mat
# (axi-matrices, harmonics 0:3). Small enough for every script's time budget.
make_wheel() {
    [ -s mesh.mat ] && [ -s axi.mat ] && return 0
    profile2mesh -o mesh.mat 2> make.err || { echo "FAIL: profile2mesh failed:"; show make.err; exit 1; }
    assemble --harmonics 0:3 -i mesh.mat -o axi.mat 2> make.err || { echo "FAIL: assemble failed:"; show make.err; exit 1; }
}

# bad_container_inputs TOOL KIND WRONG GOOD [ARGS...]: the checks every tool that reads a
# container must pass. KIND is the kind TOOL expects, WRONG a real container of another kind,
# GOOD a valid input; ARGS are options that make a valid run. Every failure must leave no -o
# file.
bad_container_inputs() {
    local tool=$1 kind=$2 wrong=$3 good=$4
    shift 4
    local wrong_kind
    wrong_kind=$(matinfo "$wrong" | sed -n 's/^kind: *//p' | head -1)
    local size
    size=$(wc -c < "$good")
    head -c $((size / 2)) "$good" > truncated.mat
    head -c 100 "$good" > truncated100.mat
    printf 'freq_hz\th\n100\t2\n' > foreign.txt

    expect_exit 3 "^$tool: error: stdin: .*empty" -- "$tool" "$@" -o out.mat < /dev/null
    no_file out.mat
    expect_exit 3 "^$tool: error: stdin: .*truncated" -- "$tool" "$@" -o out.mat < truncated.mat
    no_file out.mat
    expect_exit 3 "^$tool: error: truncated100.mat: .*(truncated|ends)" -- "$tool" "$@" -i truncated100.mat -o out.mat
    no_file out.mat
    expect_exit 3 "^$tool: error: stdin: not a MAT-file" -- "$tool" "$@" -o out.mat < foreign.txt
    no_file out.mat
    expect_exit 3 "^$tool: error: expected an? $kind on stdin, got kind '$wrong_kind'" -- "$tool" "$@" -o out.mat < "$wrong"
    no_file out.mat
    expect_exit 3 "^$tool: error: .*no-such-input.mat" -- "$tool" "$@" -i no-such-input.mat -o out.mat
    no_file out.mat
    # Usage errors are found before any work: exit 2 even with a good input.
    expect_exit 2 "^$tool: error: unknown option '--bogus'" -- "$tool" "$@" --bogus -o out.mat < "$good"
    no_file out.mat
    expect_exit 2 "^$tool: error: option --threads given more than once" -- "$tool" "$@" --threads 1 --threads 2 -o out.mat < "$good"
    no_file out.mat
    expect_exit 2 "^$tool: error: --threads" -- "$tool" "$@" --threads 0 -o out.mat < "$good"
    no_file out.mat
    expect_exit 2 "^$tool: error: unexpected argument 'extra.mat'" -- "$tool" "$@" extra.mat -o out.mat < "$good"
    no_file out.mat
    # An -o that cannot be written: the tool fails (after the work), nothing is left.
    expect_exit '[1-9][0-9]*' "^$tool: error: cannot write no-such-dir/out.mat" -- "$tool" "$@" -o no-such-dir/out.mat < "$good"
    no_file no-such-dir
    expect_exit '[1-9][0-9]*' "^$tool: error: cannot write foreign.txt/out.mat" -- "$tool" "$@" -o foreign.txt/out.mat < "$good"
    [ -f foreign.txt ] && pass || fail "foreign.txt was damaged by a failed -o"
    # Terminals: no binary on a terminal, no input from a terminal.
    expect_tty 2 "^$tool: error: refusing to write a binary container to a terminal" "$tool $* < $good"
    expect_tty 2 "^$tool: error: .*stdin is a terminal" "$tool $* -o tty.mat"
    no_file tty.mat
}

finish() {
    local dt=$((SECONDS - EW_T0))
    if [ $EW_FAILS = 0 ]; then
        echo "$EW_TEST_NAME: all $EW_CHECKS checks passed (${dt} s)"
        exit 0
    fi
    echo "$EW_TEST_NAME: $EW_FAILS checks FAILED, $EW_CHECKS passed (${dt} s)"
    exit 1
}

# ---- run on its own: test the helpers ----------------------------------------------------
if [ "${BASH_SOURCE[0]}" = "$0" ]; then
    # Each helper must accept the right thing and reject the wrong one. A rejection is
    # counted by the helper itself; run those in a subshell and look at its count.
    rejects() {  # rejects DESC -- helper args...: the helper must fail and count a failure
        local desc=$1
        shift 2
        local before=$EW_FAILS n
        n=$( ( EW_FAILS=0; "$@" > /dev/null; echo $EW_FAILS ) )
        [ "$n" -ge 1 ] 2> /dev/null && pass || fail "helper accepted $desc"
        EW_FAILS=$before
    }
    fake() { bash -c "echo \"$2\" >&2; exit $1"; }

    expect_exit 3 '^x: error: .*empty' -- fake 3 'x: error: input is empty'
    rejects "a wrong exit code" -- expect_exit 2 'empty' -- fake 3 'x: error: input is empty'
    rejects "a non-matching message" -- expect_exit 3 'kind' -- fake 3 'x: error: input is empty'
    rejects "two lines on stderr" -- expect_exit 3 'empty' -- bash -c 'echo "a: empty" >&2; echo b >&2; exit 3'
    expect_exit '[1-9][0-9]*' 'e' -- fake 7 'e'
    rejects "a zero exit where a failure is expected" -- expect_exit '[1-9][0-9]*' 'e' -- fake 0 'e'
    rejects "no message" -- expect_exit 3 '.*' -- bash -c 'exit 3'
    rejects "data on stdout from a failing command" -- expect_exit 3 'e' -- bash -c 'echo data; echo e >&2; exit 3'
    echo 'stdin-line' > in.txt
    expect_exit 4 'stdin-line' -- bash -c 'cat >&2; exit 4' < in.txt

    no_file absent.mat
    : > present.mat
    rejects "an existing file" -- no_file present.mat
    : > left.mat.tmp.ABC123
    rejects "a left-over temporary" -- no_file left.mat

    printf 'a\tb\n1\t2\n' > t1.tsv
    cp t1.tsv t2.tsv
    same_bytes t1.tsv t2.tsv "copies"
    printf 'a\tb\n1\t3\n' > t3.tsv
    rejects "different files" -- same_bytes t1.tsv t3.tsv "different"
    header_is t1.tsv a b
    rejects "a wrong header" -- header_is t1.tsv a c
    rejects "a header with a column missing" -- header_is t1.tsv a
    awk_check "no violation" t1.tsv 'NR > 1 && $2 > 5 {print}'
    rejects "a violation" -- awk_check "violation" t1.tsv 'NR > 1 && $2 > 1 {print}'

    if have_script; then
        expect_tty 0 'tty-yes' '[ -t 0 ] && [ -t 1 ] && echo tty-yes'
        expect_tty 5 'five' 'echo five; exit 5'
        rejects "a wrong code on a terminal" -- expect_tty 0 'x' 'echo x; exit 1'
    else
        note "no 'script' command: the terminal helpers are untested"
    fi
    finish
fi

# same_table DESC A B: the tables A (an example's) and B (a tool's TSV) have the same shape
# and text fields; numbers agree to 1e-9 relative, or to half a unit of B's last printed
# digit where B prints fewer digits (frf --tsv: phases to 1e-6 deg).
same_table() {
    local desc=$1 a=$2 b=$3 out
    out=$(awk -F'\t' '
        function abs(x) { return x < 0 ? -x : x }
        function number(x) { return x ~ /^[-+]?([0-9]+[.]?[0-9]*|[.][0-9]+)([eE][-+]?[0-9]+)?$/ }
        function half_ulp(y,   m, e, d) {  # half a unit in the last place printed
            e = 0; m = y
            if (match(y, /[eE]/)) { e = substr(y, RSTART + 1) + 0; m = substr(y, 1, RSTART - 1) }
            d = index(m, ".") ? length(m) - index(m, ".") : 0
            return 0.5 * 10 ^ (e - d) * (1 + 1e-9)
        }
        NR == FNR { n[FNR] = NF; for (i = 1; i <= NF; i++) v[FNR, i] = $i; rows = FNR; next }
        { if (n[FNR] != NF) { print "line " FNR ": " n[FNR] " fields vs " NF; next }
          for (i = 1; i <= NF; i++) {
              x = v[FNR, i]; y = $i
              if (x == y) continue
              if (number(x) && number(y)) {
                  d = abs(x - y); t = 1e-9 * (abs(x) > abs(y) ? abs(x) : abs(y)); h = half_ulp(y)
                  if (d <= t || d <= h) continue
              }
              if (++bad <= 6) print "line " FNR " field " i ": " x " vs " y
          } }
        END { if (FNR != rows) print rows " lines vs " FNR; if (rows < 2) print "only " rows " lines" }' "$a" "$b" 2>&1)
    if [ -n "$out" ]; then fail "$desc:"; echo "$out" | sed 's/^/    /'; else pass; fi
}

# four_runs DESC EXT CMD...: CMD (without -o) run 4 times (threads 1, 1, 2, 2) with
# -o out.<n>.EXT; all must succeed and be equal to the first. Leaves out.1.EXT as $DESC.EXT.
four_runs() {
    local desc=$1 ext=$2
    shift 2
    local n t ok=1
    rm -f out.*."$ext"
    for n in 1 2 3 4; do
        t=$(((n + 1) / 2))
        if ! "$@" --threads "$t" -o "out.$n.$ext" 2> run.err; then
            fail "$desc: '$* --threads $t' failed; stderr:"
            show run.err
            return 1
        fi
    done
    same_bytes out.1."$ext" out.2."$ext" "$desc: two runs with --threads 1" || ok=0
    same_bytes out.1."$ext" out.3."$ext" "$desc: --threads 1 vs --threads 2" || ok=0
    same_bytes out.3."$ext" out.4."$ext" "$desc: two runs with --threads 2" || ok=0
    cp out.1."$ext" "$desc.$ext"
    [ $ok = 1 ]
}
