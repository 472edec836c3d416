#!/bin/bash
# The bad-input catalogue: every tool, every way its input or its command line can be wrong,
# one line per case in bad_input.tsv (columns: tool, case, recipe, arguments, exit code, the
# extended regex its one stderr line must match after "TOOL: error: ").
#
# Each case runs in an empty directory holding only what its recipe made (in.mat / in.txt),
# stdin from in.mat (or empty), under `timeout`. After it: the exit code, exactly one line on
# stderr matching, nothing on stdout, and NO file left in that directory (no output, no
# temporary of the atomic writer). A crash (exit >= 128) or a hang (124) is never expected.
#
# Recipes (BASE is a real container made at the start: sec solid axi f3 modes f3modes mm camp
# camprot tracks frf track; see make_bases):
#   good:BASE            a valid input (the case is about the options)
#   none                 no in.mat; stdin empty
#   empty                in.mat is empty
#   trunc:BASE           in.mat is BASE cut after N bytes, for many N (one run each)
#   edit:BASE:OP,ARGS    in.mat is BASE damaged by matedit.py OP ARGS (commas for spaces)
#   foreign              in.mat is a MAT-file written by "another program" (no kind)
#   text:NAME            in.txt (and stdin) is the text snippet NAME (see snippet)
#   share:FILE:NAME      a share directory whose FILE (wheels/bad.wheel, ...) is snippet NAME,
#                        named by EULERWHEEL_SHARE for that case
#   tty_out:BASE         stdin BASE, stdout (and stderr) a terminal
#   tty_in               stdin (and stdout, stderr) a terminal
. "$(dirname "$0")/lib.sh"
: "${EW_SRC:?EW_SRC must name the source tree}"
require profile2mesh extrude3d assemble modes campbell mactrack couplingmap orbits frf modeshapes matinfo matdiff track interaction rollnoise

TABLE=${EW_BAD_INPUT_TABLE:-$EW_SRC/tests/cli/bad_input.tsv}
# Two halves, two ctest tests of a few seconds each: bad data (the rows expecting exit 3:
# this script) and bad command lines, terminals and outputs (the others:
# bad_input_options.sh sets BAD_INPUT_PART=options).
PART=${BAD_INPUT_PART:-data}
# The restart with the huge-page tunable (lib/cli/huge_pages) doubles the cost of each of
# these short runs and changes nothing in how input is checked.
export EW_HUGE_PAGES=0
EW_TEST_NAME="bad_input ($PART)"
ONLY=${1:-}  # a regex on "tool/case": run those cases only (for a person debugging)
# The system's python first: a version manager's shim costs a second a call under load.
PY=$(command -v /usr/bin/python3 || command -v python3) || { echo "FAIL: no python3"; exit 1; }
EDIT=("$PY" "$EW_SRC/tests/cli/matedit.py")
LIMIT=20  # seconds a single case may take before it counts as a hang

# ---- the real inputs the recipes start from ----------------------------------------------
make_bases() {
    mkdir -p b && (
        cd b || exit 1
        profile2mesh --size 40 -o sec.mat &&
        extrude3d --sectors 6 -i sec.mat -o solid.mat &&
        assemble --harmonics 0:1 -i sec.mat -o axi.mat &&
        assemble --model fe3d -i solid.mat -o f3.mat &&
        modes --fmax 3000 -i axi.mat -o modes.mat &&
        modes --count 12 -i f3.mat -o f3modes.mat &&
        assemble --model modal --basis f3modes.mat -i f3.mat -o mm.mat &&
        campbell --fmax 2000 --speed 0:300:150 -i axi.mat -o camp.mat &&
        campbell --fmax 600 --speed 300 --frame rotating -i f3.mat -o camprot.mat &&
        mactrack -i camp.mat -o tracks.mat &&
        frf --speed 100 --freq 100:2000:50 -i axi.mat -o frf.mat &&
        "$PY" "$EW_SRC/tests/cli/track_closed_form.py" track.mat &&
        track --support continuous -o rtrack.mat &&
        interaction --wheel frf.mat --track rtrack.mat --tread-radius flat -o inter.mat
    ) 2> bases.err || { echo "FAIL: making the inputs failed:"; show bases.err; exit 1; }
}

# ---- text snippets: malformed profiles, wheels and wheelsets -----------------------------
wheel_with() {  # the paper853 wheel with sed program $1 applied
    sed -e "$1" "$EW_SRC/share/eulerwheel/wheels/paper853.wheel"
}
wheelset_with() {
    sed -e "$1" "$EW_SRC/share/eulerwheel/wheelsets/standard.wheelset"
}
track_with() {  # the default track with sed program $1 applied
    sed -e "$1" "$EW_SRC/share/eulerwheel/tracks/ballasted.track"
}
snippet() {
    case $1 in
        profile_ok) printf '0 100\n20 100\n20 400\n0 400\n' ;;
        profile_word) printf '0 100\n20 abc\n20 400\n0 400\n' ;;
        profile_three_numbers) printf '0 100\n20 100 7\n20 400\n0 400\n' ;;
        profile_one_number) printf '0 100\n20\n20 400\n0 400\n' ;;
        profile_nan) printf '0 100\n20 nan\n20 400\n0 400\n' ;;
        profile_inf) printf '0 100\ninf 100\n20 400\n0 400\n' ;;
        profile_two_points) printf '0 100\n20 400\n' ;;
        profile_sliver) printf '0 100\n30 100\n30 300\n4 300\n4 100.0006\n0 100.0006\n' ;;  # 0.0006 mm thick
        profile_negative_r) printf '0 -100\n20 -100\n20 400\n0 400\n' ;;
        profile_self_crossing) printf '0 100\n20 400\n20 100\n0 400\n' ;;
        profile_empty) printf '# only a comment\n\n' ;;
        profile_binary) printf 'MATLAB 5.0\0\1\2\3\n' ;;
        profile_contact_off) printf '0 100\n20 100\n20 400\n0 400\ncontact 10 300\n' ;;
        profile_contact_axis) printf '0 0\n20 0\n20 400\n0 400\ncontact 10 0\n' ;;
        profile_arc_bad) printf '0 100\n20 100\narc abc 5\n20 400\n0 400\n' ;;
        wheel_missing_key) wheel_with '/^nominal_radius/d' ;;
        wheel_bad_number) wheel_with 's/^nominal_radius .*/nominal_radius = abc/' ;;
        wheel_nan) wheel_with 's/^nominal_radius .*/nominal_radius = nan/' ;;
        wheel_dup_key) wheel_with 's/^\(hub_bore_radius.*\)$/\1\nhub_bore_radius = 96/' ;;
        wheel_unknown_key) wheel_with 's/^\(hub_bore_radius.*\)$/\1\nhub_bore_radiuss = 96/' ;;
        wheel_no_equals) wheel_with 's/^hub_outer_radius .*/hub_outer_radius 150/' ;;
        wheel_empty_value) wheel_with 's/^hub_outer_radius .*/hub_outer_radius =/' ;;
        wheel_inverted) wheel_with 's/^rim_inner_radius .*/rim_inner_radius = 500/' ;;
        wheel_profile) wheel_with 's/^tread_profile .*/tread_profile = s1003/' ;;
        wheelset_bad_wheel) wheelset_with 's/^wheel .*/wheel = nosuch/' ;;
        wheelset_bad_number) wheelset_with 's/^axle_length .*/axle_length = 2.1.8/' ;;
        wheelset_missing_key) wheelset_with '/^back_to_back/d' ;;
        wheelset_discs) wheelset_with 's/^discs .*/discs = -1/' ;;
        track_negative_pad) track_with 's/^pad_stiffness .*/pad_stiffness = -350e6/' ;;
        track_missing_key) track_with '/^ballast_loss/d' ;;
        track_bad_number) track_with 's/^sleeper_mass .*/sleeper_mass = heavy/' ;;
        track_unknown_key) track_with 's/^\(sleeper_mass.*\)$/\1\nsleeper_width = 0.26/' ;;
        track_dup_key) track_with 's/^\(sleeper_mass.*\)$/\1\nsleeper_mass = 150/' ;;
        rough_words) printf '100 Hz 3 dB\n' ;;
        rough_level) printf 'wavelength_cm level_db\n10 abc\n' ;;
        rough_gap) printf 'wavelength_cm level_db\n10 1\n5 2\n' ;;
        *) echo "FAIL: no snippet $1" >&2; return 1 ;;
    esac
}

# Cut offsets for trunc: inside the header, at and just after it, a few spread over the
# file, and the ends of variables (a stream cut between two variables still has to be found
# out), and one byte short of the whole.
# With `inside`, only cuts inside the header or a variable: a file cut exactly between two
# variables (or after the header) is still a valid MAT-file, which is all that matinfo and
# matdiff need (the tools that read a container name the variable that is missing).
cut_offsets() {
    local f=$1 where=${2:-all} size step o
    size=$(wc -c < "$f")
    echo 0 6 127 136
    step=$((size / 3 + 1))
    for ((o = 151; o < size; o += step)); do echo $o; done
    echo $((size - 1))
    [ "$where" = inside ] && return
    # The end of the header, of the provenance variables and of a data one.
    echo 128
    "${EDIT[@]}" "$f" /dev/null boundaries | sed -n '6p;8p'
}

# ---- one case -----------------------------------------------------------------------------
# Runs "$tool" with the case's arguments in w/ and checks everything; $1 describes the case.
RUN_ENV=(EW_BAD_INPUT_CASE=1)
check_run() {
    local desc=$1 code=$2 regex=$3
    shift 3
    local stdin=/dev/null
    [ -f w/in.mat ] && stdin=in.mat
    [ -f w/in.txt ] && stdin=in.txt
    (cd w && export "${RUN_ENV[@]}" && exec timeout -k 5 $LIMIT "$@" < "$stdin" > ../case.out 2> ../case.err)
    local rc=$? ok=1
    if [ $rc = 124 ] || [ $rc = 137 ]; then
        fail "$desc: '$*' hung (killed after $LIMIT s)"
        ok=0
    elif [ $rc != "$code" ]; then
        fail "$desc: '$*' exited $rc, expected $code"
        ok=0
    fi
    local err lines
    mapfile -t err < case.err
    lines=${#err[@]}
    if [ "$lines" != 1 ]; then
        fail "$desc: expected one line on stderr, got $lines"
        ok=0
    elif ! [[ ${err[0]} =~ ^$1:\ error:\ ($regex) ]]; then
        fail "$desc: stderr does not match /^$1: error: ($regex)/"
        ok=0
    fi
    if [ -s case.out ]; then
        fail "$desc: $(wc -c < case.out) bytes on stdout"
        ok=0
    fi
    local left
    left=$(left_behind)
    if [ -n "$left" ]; then
        fail "$desc: left behind: $left"
        ok=0
    fi
    [ $ok = 1 ] && pass || { echo "  stderr was:"; show case.err 3; }
}

check_tty() {  # desc code regex cmd (a shell command run in w/ on a terminal)
    local desc=$1 code=$2 regex=$3 cmd=$4 rc
    if ! have_script; then
        note "no 'script' command: skipped $desc"
        return 0
    fi
    (cd w && timeout -k 5 $LIMIT script -qec "$cmd" /dev/null < /dev/null > ../tty.raw 2>&1)
    rc=$?
    # What the terminal shows: a progress line redrawn with \r and erased (ESC [K) is gone.
    sed -e 's/\r$//' -e 's/.*\r//' -e 's/\x1b\[K//g' tty.raw | grep -v '^$' > tty.txt
    local lines
    lines=$(grep -c '' tty.txt)
    local left
    left=$(left_behind)
    if [ $rc != "$code" ]; then
        fail "$desc: on a terminal '$cmd' exited $rc, expected $code"
        show tty.txt 3
    elif [ "$lines" != 1 ] || ! grep -Eq -- "$regex" tty.txt; then
        fail "$desc: the terminal showed $lines lines, expected one matching /$regex/:"
        show tty.txt 3
    elif [ -n "$left" ]; then
        fail "$desc: left behind: $left"
    else
        pass
    fi
}

fresh() { rm -rf w && mkdir w; }
# Files in w/ that the recipe did not make: an output, or a temporary of the atomic writer.
left_behind() {
    local f out=""
    for f in w/* w/.[!.]*; do
        [ -e "$f" ] || continue
        case ${f#w/} in in.mat | in.txt) ;; *) out+=" ${f#w/}" ;; esac
    done
    echo "${out# }"
}

# The arguments of a table line, split as the shell would (quotes allowed, no expansion
# beyond that: the table is ours).
split_args() { eval "ARGS=($1)"; }

CASES=0
declare -A PER_TOOL
run_case() {
    local tool=$1 name=$2 recipe=$3 args=$4 code=$5 regex=$6
    local desc="$tool/$name"
    local kind=${recipe%%:*} rest=${recipe#*:}
    split_args "$args"
    fresh
    RUN_ENV=(EW_BAD_INPUT_CASE=1)
    CASES=$((CASES + 1))
    PER_TOOL[$tool]=$((${PER_TOOL[$tool]:-0} + 1))
    case $kind in
        good) cp "b/$rest.mat" w/in.mat ;;
        none) ;;
        empty) : > w/in.mat ;;
        foreign | edit)
            local made=e/$(edit_key "$recipe").mat
            [ -f "$made" ] || { fail "$desc: matedit did not make $made (see edits.err)"; return; }
            cp "$made" w/in.mat
            ;;
        text) snippet "$rest" > w/in.txt || { fail "$desc: snippet"; return; } ;;
        share)
            local file=${rest%%:*} snip=${rest#*:}
            rm -rf share && cp -r "$EW_SRC/share/eulerwheel" share
            snippet "$snip" > "share/$file" || { fail "$desc: snippet"; return; }
            RUN_ENV=("EULERWHEEL_SHARE=$PWD/share")
            ;;
        trunc)
            local o n=0 base=b/$rest.mat
            local where=all
            case $tool in matinfo | matdiff) where=inside ;; esac
            for o in $(cut_offsets "$base" $where | sort -nu); do
                fresh
                head -c "$o" "$base" > w/in.mat
                check_run "$desc (cut after $o bytes)" "$code" "$regex" "$tool" "${ARGS[@]}"
                n=$((n + 1))
            done
            PER_TOOL[$tool]=$((${PER_TOOL[$tool]} + n - 1))
            CASES=$((CASES + n - 1))
            return
            ;;
        tty_out)
            cp "b/$rest.mat" w/in.mat
            check_tty "$desc" "$code" "^$tool: error: ($regex)" "$tool $args < in.mat"
            return
            ;;
        tty_in)
            check_tty "$desc" "$code" "^$tool: error: ($regex)" "$tool $args"
            return
            ;;
        *) fail "$desc: unknown recipe '$recipe'"; return ;;
    esac
    check_run "$desc" "$code" "$regex" "$tool" "${ARGS[@]}"
}

# Every damaged file the selected rows need, made by one python run (see matedit.py).
edit_key() { local k=${1//[^A-Za-z0-9_.-]/_}; echo "$k"; }
make_edits() {
    mkdir -p e
    awk -F'\t' -v part="$PART" 'NR > 1 && !/^#/ && ($3 ~ /^(edit|foreign)/) && ((part == "data") == ($5 == 3)) { print $3 }' "$TABLE" |
        sort -u | while read -r recipe; do
            if [ "$recipe" = foreign ]; then
                echo "- e/foreign.mat foreign"
            else
                local rest=${recipe#edit:}
                local base=${rest%%:*} op=${rest#*:}
                echo "b/$base.mat e/$(edit_key "$recipe").mat ${op//,/ }"
            fi
        done > edits.txt
    "${EDIT[@]}" --batch < edits.txt 2> edits.err || { echo "FAIL: matedit.py --batch failed:"; show edits.err; exit 1; }
}

make_bases
make_edits
first=1
while IFS=$'\t' read -r tool name recipe args code regex; do
    if [ $first = 1 ]; then
        first=0
        [ "$tool/$name/$recipe/$args/$code/$regex" = "tool/case/recipe/args/exit/stderr" ] && pass ||
            fail "$TABLE: the header is not tool case recipe args exit stderr"
        continue
    fi
    [ -z "$tool" ] || [ "${tool:0:1}" = "#" ] && continue
    if [ -z "$regex" ]; then
        fail "$TABLE: '$tool $name' has fewer than 6 columns"
        continue
    fi
    [ -n "$ONLY" ] && ! [[ "$tool/$name" =~ $ONLY ]] && continue
    if [ "$code" = 3 ]; then [ $PART = data ] || continue; else [ $PART = options ] || continue; fi
    [ "$args" = "-" ] && args=""
    run_case "$tool" "$name" "$recipe" "$args" "$code" "$regex"
done < "$TABLE"

summary=""
for t in $(printf '%s\n' "${!PER_TOOL[@]}" | sort); do summary+=" $t=${PER_TOOL[$t]}"; done
echo "cases: $CASES ($summary )"
finish
