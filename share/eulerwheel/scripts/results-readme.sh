#!/bin/bash
# Writes the README of a results directory of Makefile.examples on stdout: for every file in
# it, what it shows and the commands that made it, both taken from the file's record
# (DIR/.log/FILE, written by recipe-log.sh as the rule ran); and the wall time of the study.
# A file without a record, or whose rule says nothing about it, is an error: the README lists
# every file, from the rules themselves.
# usage: results-readme.sh DIR STAMP
#   STAMP: the stamp of this make run (its start, date +%s.%N). If DIR/.study-start holds the
#   same stamp, this run made DIR from scratch: its wall time (start to now) is the study's,
#   kept in DIR/.study-time for later READMEs. Optional environment: EW_PARAMS (the study's
#   variables, one NAME=VALUE a line), EW_JOBS (make's -j).
set -u -o pipefail
die() { echo "results-readme: $*" >&2; exit 1; }
[ $# = 2 ] || die "usage: results-readme.sh DIR STAMP"
dir=$1 stamp=$2
[ -d "$dir" ] || die "$dir: no such directory"
[[ $stamp =~ ^[0-9]+(\.[0-9]+)?$ ]] || die "stamp '$stamp': expected seconds since the epoch (date +%s.%N)"

# The files, grouped by what one does with them, by name within a group.
group() {
    case $1 in
        *.png | *.svg) echo 1 ;;
        *.tsv | *.txt) echo 2 ;;
        *.vtu | *.glb | *.gltf | *.bin) echo 3 ;;
        *.mat) echo 4 ;;
        *) echo 5 ;;
    esac
}
group_title=("" "Figures" "Tables" "3-D views (ParaView: .vtu; Blender, web viewers: .glb)" "Containers (MAT v5: matinfo FILE, Octave load, scipy.io.loadmat)" "Other files")
files=()
while IFS= read -r -d '' f; do
    f=${f##*/}
    # (README.md itself, and the temporary it is being written to)
    case "$f" in README.md | README.md.tmp) continue ;; esac
    files+=("$(group "$f")/$f")
done < <(find "$dir" -maxdepth 1 -type f ! -name '.*' -print0)
[ ${#files[@]} -gt 0 ] || die "$dir: no files"
mapfile -t files < <(printf '%s\n' "${files[@]}" | LC_ALL=C sort)

bad=0
for gf in "${files[@]}"; do
    f=${gf#*/} rec="$dir/.log/${gf#*/}"
    if [ ! -s "$rec" ]; then
        echo "results-readme: $dir/$f: no record of the rule that made it ($rec); was it made by Makefile.examples?" >&2
        bad=1
    elif [ -z "$(sed -n 2p "$rec")" ]; then
        echo "results-readme: $dir/$f: its rule says nothing about it: add about/$f next to the rule in Makefile.examples" >&2
        bad=1
    fi
done
[ $bad = 0 ] || exit 1

now=$(date +%s.%N)
if [ -f "$dir/.study-start" ] && [ "$(head -n 1 "$dir/.study-start")" = "$stamp" ]; then
    awk -v t0="$stamp" -v t1="$now" -v jobs="${EW_JOBS:-1}" -v cores="$(nproc)" -v load0="$(sed -n 2p "$dir/.study-start")" \
        -v load1="$(uptime)" -v day="$(date -u '+%Y-%m-%d %H:%M UTC')" \
        'BEGIN { s = t1 - t0; printf "%.0f\t%d min %02d s\t%s\t%s\t%s\t%s\t%s\n", s, int(s / 60), s % 60, jobs, cores, day, load0, load1 }' \
        > "$dir/.study-time" || die "cannot write $dir/.study-time"
    fresh=1
else
    fresh=0
fi

echo "# Results of Makefile.examples"
echo
echo "Written by \`share/eulerwheel/scripts/results-readme.sh\` from the records that the rules of"
echo "\`Makefile.examples\` leave as they run (\`.log/\`): do not edit; \`make -f Makefile.examples\`"
echo "writes it again. Every file of this directory is listed with what it shows and the commands"
echo "that made it (run from the directory where make ran; tools from PATH)."
echo
echo "## Wall time"
echo
if [ -s "$dir/.study-time" ]; then
    IFS=$'\t' read -r secs pretty jobs cores day load0 load1 < "$dir/.study-time"
    if [ $fresh = 1 ]; then
        echo "The whole study, from an empty directory to this README: **$pretty** ($secs s), \`make -j$jobs\` on"
    else
        echo "When this directory was made from scratch: **$pretty** ($secs s), \`make -j$jobs\` on"
    fi
    echo "$cores cores, $day (files remade since then are not in that time)."
    echo "Load (\`uptime\`; other work on the machine slows the study):"
    echo
    echo "    at the start: ${load0# }"
    echo "    at the end:   ${load1# }"
else
    echo "Not measured: this directory was not made from scratch by one make run"
    echo "(\`make -f Makefile.examples clean all\` measures it)."
fi
if [ -n "${EW_PARAMS:-}" ]; then
    echo
    echo "## Parameters"
    echo
    echo "$EW_PARAMS" | sed 's/^/    /'
fi
echo
echo "## Files"
last=
for gf in "${files[@]}"; do
    g=${gf%%/*} f=${gf#*/}
    if [ "$g" != "$last" ]; then
        echo
        echo "### ${group_title[$g]}"
        echo
        echo "| file | what it shows |"
        echo "|---|---|"
        last=$g
    fi
    about=$(sed -n 2p "$dir/.log/$f")
    echo "| [\`$f\`]($f) | ${about//|/\\|} |"
done
echo
echo "## How each file was made"
for gf in "${files[@]}"; do
    f=${gf#*/}
    echo
    echo "### \`$f\`"
    echo
    sed -n 2p "$dir/.log/$f"
    echo
    echo '```sh'
    tail -n +3 "$dir/.log/$f"
    echo '```'
done
