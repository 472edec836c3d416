#!/bin/bash
# modes as users run it: the table and the container, physics of the free-free built-in wheel,
# same bytes whatever the thread count, exit codes and messages on bad input.
. "$(dirname "$0")/lib.sh"
require profile2mesh assemble modes matinfo
make_wheel

# ---- good runs ------------------------------------------------------------------------
run_ok "modes --tsv" -- modes --fmax 3000 --tsv -i axi.mat && cp run.out m.tsv
header_is m.tsv mode freq_hz h nc family multiplicity
rows=$(($(grep -c '' m.tsv) - 1))
[ "$rows" -ge 10 ] && pass || fail "only $rows modes below 3 kHz in harmonics 0..3 (expected >= 10)"

# Column sanity from the documented meaning: mode numbers 1..N, h in the assembled 0..3,
# 0 <= f < fmax, a documented family, multiplicity 1 for h = 0 and 2 (the +-h pair) otherwise.
awk_check "modes table: column values" m.tsv '
    NR == 1 { next }
    NF != 6 { print "line " NR ": " NF " fields"; next }
    $1 != NR - 1 { print "line " NR ": mode number " $1 ", expected " NR - 1 }
    $2 !~ /^[0-9]+\.[0-9]+$/ || $2 >= 3000 { print "line " NR ": frequency " $2 " not in [0, 3000)" }
    $3 !~ /^[0-3]$/ { print "line " NR ": h = " $3 " not in 0..3" }
    $4 !~ /^[0-9]+$/ { print "line " NR ": nc = " $4 }
    $5 !~ /^(axial|radial|circumferential|rigid)$/ { print "line " NR ": family " $5 }
    $6 != ($3 == 0 ? 1 : 2) { print "line " NR ": multiplicity " $6 " for h = " $3 }'

# A free-free body has 6 rigid motions: axial translation and rotation about the axis (h = 0),
# the two lateral translations and the two tilts (h = 1, each a double mode). None in h >= 2.
awk_check "rigid modes (f < 0.01 Hz): 2 in h=0, 2 in h=1, none in h>=2" m.tsv '
    NR > 1 && $2 < 0.01 { n[$3]++ }
    END {
        if (n[0] != 2) print "h=0: " n[0] + 0 " rigid modes, expected 2"
        if (n[1] != 2) print "h=1: " n[1] + 0 " rigid modes, expected 2"
        for (h = 2; h <= 3; h++) if (n[h] > 0) print "h=" h ": " n[h] " rigid modes, expected 0"
    }'
# ... and the elastic ones are well away from zero (a 853 mm steel wheel: above 100 Hz).
awk_check "elastic modes above 100 Hz" m.tsv 'NR > 1 && $2 >= 0.01 && $2 < 100 { print "mode " $1 ": " $2 " Hz" }'

# The Sturm count proves no mode is missed: a larger --fmax (another shift, another Lanczos
# run) finds the same modes below 3 kHz, plus some.
run_ok "modes --fmax 4500" -- modes --fmax 4500 --tsv -i axi.mat && cp run.out m45.tsv
awk -F'\t' -v OFS='\t' 'NR > 1 && $2 >= 0.01 && $2 < 2990 { print $3, $2 }' m.tsv | sort -n -k1,1 -k2,2 > low30.txt
awk -F'\t' -v OFS='\t' 'NR > 1 && $2 >= 0.01 && $2 < 2990 { print $3, $2 }' m45.tsv | sort -n -k1,1 -k2,2 > low45.txt
paste low30.txt low45.txt > low_pair.txt
if [ "$(wc -l < low30.txt)" != "$(wc -l < low45.txt)" ]; then
    fail "below 2990 Hz: $(wc -l < low30.txt) modes with --fmax 3000, $(wc -l < low45.txt) with --fmax 4500"
    diff low30.txt low45.txt | head -6
else
    awk_check "same modes below 2990 Hz for --fmax 3000 and 4500 (1e-7 relative)" low_pair.txt '
        $1 != $3 || ($4 - $2) > 1e-7 * $2 || ($2 - $4) > 1e-7 * $2 { print "h " $1 " " $2 " Hz vs h " $3 " " $4 " Hz" }'
fi
awk_check "--fmax 4500 finds modes between 3 and 4.5 kHz" m45.tsv 'NR > 1 && $2 >= 3000 { n++ } END { if (n == 0) print "none" }'

# Harmonics separate: assembling only h = 2,3 gives the same h = 2,3 frequencies.
assemble --harmonics 2:3 -i mesh.mat -o axi23.mat 2> /dev/null || fail "assemble --harmonics 2:3 failed"
run_ok "modes on h = 2,3" -- modes --fmax 3000 --tsv -i axi23.mat && cp run.out m23.tsv
awk -F'\t' 'NR > 1 && $3 >= 2 { print $2, $3, $4, $5, $6 }' m.tsv > a.txt
awk -F'\t' 'NR > 1 { print $2, $3, $4, $5, $6 }' m23.tsv > b.txt
same_bytes a.txt b.txt "h = 2,3 modes assembled alone vs within 0:3"

# The container.
run_ok "modes container" -- modes --fmax 3000 -i axi.mat -o m.mat
kind_is m.mat modes
[ ! -s run.out ] && pass || fail "modes -o also wrote $(wc -c < run.out) bytes on stdout"
modes --fmax 3000 < axi.mat > m_pipe.mat 2> /dev/null
same_bytes m.mat m_pipe.mat "modes: -i/-o vs stdin/stdout"
# The text on a terminal is fine (only binary is refused).
if have_script; then
    expect_tty 0 '^mode	freq_hz' "modes --fmax 3000 --tsv < axi.mat"
else
    note "no 'script' command: skipped the check that --tsv may go to a terminal"
fi

# ---- determinism -----------------------------------------------------------------------
modes --fmax 3000 --threads 1 < axi.mat > t1.mat 2> /dev/null
modes --fmax 3000 --threads 2 < axi.mat > t2.mat 2> /dev/null
same_bytes t1.mat t2.mat "modes container, --threads 1 vs 2"
modes --fmax 3000 --tsv --threads 1 < axi.mat > t1.tsv 2> /dev/null
modes --fmax 3000 --tsv --threads 2 < axi.mat > t2.tsv 2> /dev/null
same_bytes t1.tsv t2.tsv "modes --tsv, --threads 1 vs 2"

# ---- bad input -------------------------------------------------------------------------
bad_container_inputs modes "axi-matrices or fe3d-matrices container" mesh.mat axi.mat --fmax 3000
expect_exit 2 "^modes: error: --fmax: -5 is out of range" -- modes --fmax -5 -o out.mat < axi.mat
no_file out.mat
expect_exit 2 "^modes: error: --fmax: expected a number, got 'abc'" -- modes --fmax abc -o out.mat < axi.mat
no_file out.mat
expect_exit 2 "^modes: error: option --fmax given more than once" -- modes --fmax 3000 --fmax 2000 -o out.mat < axi.mat
no_file out.mat
expect_exit 2 "^modes: error: option --fmax needs a value" -- modes --fmax < axi.mat
expect_exit 2 "^modes: error: option --tsv takes no value" -- modes --tsv=yes < axi.mat
# A modes file is not matrices.
expect_exit 3 "^modes: error: expected an axi-matrices or fe3d-matrices container in m.mat, got kind 'modes'" -- modes -i m.mat

# --count: the first N of each harmonic are the first N rows of that harmonic in the
# --fmax listing (which holds more), and the two selections cannot be combined.
run_ok "modes -n 3" -- modes -n 3 --tsv -i axi.mat && cp run.out n3.tsv
modes --fmax 6000 --tsv -i axi.mat > f6.tsv 2> /dev/null
awk_check "modes -n 3 = the lowest 3 of every harmonic" n3.tsv '
    NR == 1 { next }
    { c[$3]++; f[$3, c[$3]] = $2 }
    END { while ((getline line < "f6.tsv") > 0) { split(line, p, "\t"); if (p[1] == "mode") continue; k[p[3]]++; g[p[3], k[p[3]]] = p[2] }
          for (h in c) { if (c[h] != 3) print "h " h ": " c[h] " modes"; for (i = 1; i <= 3; i++) { d = f[h, i] - g[h, i]; if (d < 0) d = -d
              if (g[h, i] < 0.01 ? f[h, i] >= 0.01 : d > 1e-8 * g[h, i]) print "h " h " #" i ": " f[h, i] " vs " g[h, i] } } }'
expect_exit 2 "^modes: error: give --fmax or --count, not both" -- modes -n 3 --fmax 3000 -i axi.mat
expect_exit 2 "^modes: error: --count" -- modes -n 0 -i axi.mat

finish
