#!/bin/bash
# REGRESSION test (not a correctness test): fixed small inputs of the single built-in wheel
# must give the numbers they gave on 2026-12-14 (computed ONCE with that day's main, by the
# commands below, and written here). A change of these numbers beyond 1e-9 relative means
# the results moved: if that is intended (a better model, a fixed bug), say so in the commit
# and recompute the values; if not, it is a regression. Correctness is tested elsewhere
# (closed forms, identities, other methods); this only pins the results of a study.
. "$(dirname "$0")/lib.sh"
require profile2mesh extrude3d assemble modes campbell matinfo

# dump FILE VAR: the values of a numeric variable, one a line, full precision.
dump() { matinfo --dump --var "$2" -i "$1" | tail -n +3 | tr -d ' '; }

# close DESC GOT_FILE EXPECTED...: every value within 1e-9 relative of the expected one
# (values below 1 Hz, the rigid modes' round-off, are compared absolutely to 1e-2).
close() {
    local desc=$1 got=$2
    shift 2
    printf '%s\n' "$@" > want.txt
    local out
    out=$(paste "$got" want.txt | awk -F'\t' -v d="$desc" '
        { n++; g = $1 + 0; w = $2 + 0; a = w < 0 ? -w : w; e = g - w; if (e < 0) e = -e
          if ($1 == "" || $2 == "") { print d ": row " n ": " ($1 == "" ? "missing" : "extra") " value"; next }
          if (a >= 1 ? e > 1e-9 * a : e > 1e-2) printf "%s: row %d: %.17g, expected %.17g\n", d, n, g, w }')
    if [ -n "$out" ]; then fail "$desc changed:"; echo "$out" | head -8 | sed 's/^/    /'; else pass; fi
}

profile2mesh --size 40 -o sec.mat 2> make.err || { fail "profile2mesh"; show make.err; finish; }
assemble --harmonics 0:4 -i sec.mat -o axi.mat 2> make.err || { fail "assemble"; show make.err; finish; }

# Model 3, harmonics 0..4: modes below 3 kHz, in the container's order (h ascending).
modes --fmax 3000 -i axi.mat -o ma.mat 2> make.err || { fail "modes axi"; show make.err; finish; }
dump ma.mat freq_hz > got.txt
close "axi modes below 3 kHz (freq_hz)" got.txt \
    0.0002099223273527858 0.00021067951407921368 692.44966298255156 2340.4056338814062 \
    0 0.00016330725542313578 1079.4777412881826 2649.9901335432969 2759.3304043870453 \
    472.47825220596269 1825.54256049947 2365.5136224608964 1199.256489940464 2922.5692745606216 \
    2126.2044631240883
dump ma.mat h > got.txt
close "axi modes below 3 kHz (h)" got.txt 0 0 0 0 1 1 1 1 1 2 2 2 3 3 4

# Model 3 at 200 km/h, fixed frame: the roots omega [rad/s] (signed by direction).
campbell --speed 200 --fmax 1500 -i axi.mat -o c.mat 2> make.err || { fail "campbell axi"; show make.err; finish; }
dump c.mat root_omega > got.txt
close "axi Campbell roots at 200 km/h (root_omega)" got.txt \
    0 0 4355.904699571146 -6679.5077717546956 0 0 0 253.33089009412288 6898.2461151371963 \
    -2724.9505040283275 3226.9316471813909 -7165.2846906065488 7915.7265557639075

# Model 1 (H8, 24 sectors): the 3-D modes below 2.5 kHz, six rigid ones then the elastic
# ones in exactly degenerate pairs.
extrude3d --sectors 24 -i sec.mat -o solid.mat 2> make.err || { fail "extrude3d"; show make.err; finish; }
assemble --model fe3d -i solid.mat -o f3.mat 2> make.err || { fail "assemble fe3d"; show make.err; finish; }
modes --fmax 2500 -i f3.mat -o m3.mat 2> make.err || { fail "modes fe3d"; show make.err; finish; }
dump m3.mat freq_hz > got.txt
close "3-D modes below 2.5 kHz (freq_hz)" got.txt \
    0.00024282688415791601 0.00038184051056702371 0.00042802475740006746 0.00047283066765311615 \
    0.00049177212115733386 0.00051744968564732734 509.27556932119319 509.27556932141346 \
    755.12156452006593 1150.4484062296603 1150.4484062296729 1358.5033534998861 1358.5033534999502 \
    1877.8099096795029 1877.8099096795352 2458.0512005730402
finish
