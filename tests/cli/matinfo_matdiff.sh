#!/usr/bin/env bash
# matinfo and matdiff the way scripts use them: exit codes (0 equal, 1 different, 2 usage,
# 3 unreadable input), the difference lines, tolerances, ignored and provenance variables,
# stdin. Fixture files are written by scipy.io (an independent MAT-file writer).
set -euo pipefail
: "${EW_BIN:?EW_BIN must point at the bin directory of the build}"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*" >&2; exit 1; }

py=""
for cand in "${EW_PYTHON:-}" python3 /usr/bin/python3; do
    [ -n "$cand" ] || continue
    if "$cand" -c 'import scipy.io, numpy' 2>/dev/null; then py=$cand; break; fi
done
[ -n "$py" ] || fail "no python3 with scipy found (install python3-scipy)"

"$py" - "$work" <<'EOF' || fail "python could not write the fixtures"
import sys
import numpy as np
import scipy.io as sio
import scipy.sparse as sp
w = sys.argv[1]
base = {"kind": "modes", "units": "SI", "tool": "modes", "version": "0.1.0",
        "command": "modes --n 3", "history": "modes --n 3",
        "f": np.array([[10.0, 200.0, 3000.0]]),
        "K": sp.csc_matrix(np.array([[4.0, -1.0], [-1.0, 4.0]])),
        "idx": np.array([[1, 2, 3]], dtype=np.int64)}
def save(name, **changes):
    d = dict(base)
    d.update(changes)
    d = {k: v for k, v in d.items() if v is not None}
    sio.savemat(w + "/" + name, d)
save("a.mat")
save("same_z.mat")
sio.savemat(w + "/same_z.mat", base, do_compression=True)
save("rel.mat", f=np.array([[10.0, 200.0002, 3000.0]]))          # rel 1e-6 at (1,2)
save("prov.mat", tool="other", version="9.9", command="x", history="y")
save("idx.mat", idx=np.array([[1, 2, 4]], dtype=np.int64))
save("missing.mat", K=None)
save("text.mat", units="mm")
save("shape.mat", f=np.array([[10.0, 200.0]]))
save("many.mat", f=np.arange(20.0).reshape(1, 20), K=None)
save("many2.mat", f=np.arange(20.0).reshape(1, 20) + 0.5, K=None)
EOF

rc() { local r=0; "$@" >"$work/out" 2>"$work/err" || r=$?; echo "$r"; }
expect() {  # expect CODE what cmd...
    local want=$1 what=$2; shift 2
    local got; got=$(rc "$@")
    [ "$got" = "$want" ] || { cat "$work/out" "$work/err" >&2; fail "$what: exit $got, expected $want"; }
}

A=$work/a.mat
expect 0 "file vs itself" "$EW_BIN/matdiff" "$A" "$A"
[ ! -s "$work/out" ] || fail "equal files printed something: $(cat "$work/out")"
expect 0 "compressed vs uncompressed" "$EW_BIN/matdiff" "$A" "$work/same_z.mat"

# Relative difference of 1e-6 at f(1,2).
expect 1 "exact compare sees 1e-6" "$EW_BIN/matdiff" "$A" "$work/rel.mat"
grep -Eq '^f\(1,2\): 200 vs 200\.0002 \(abs 0\.0002, rel 1e-06\)$' "$work/out" || { cat "$work/out"; fail "difference line"; }
[ "$(wc -l <"$work/out")" -eq 1 ] || fail "one difference, several lines: $(cat "$work/out")"
expect 0 "--rtol 1e-6 accepts it" "$EW_BIN/matdiff" "$A" "$work/rel.mat" --rtol 1.01e-6
expect 1 "--rtol 9e-7 does not" "$EW_BIN/matdiff" "$A" "$work/rel.mat" --rtol 9e-7
expect 0 "--atol 3e-4 accepts it" "$EW_BIN/matdiff" "$A" "$work/rel.mat" --atol 3e-4
expect 1 "--atol 1e-4 does not" "$EW_BIN/matdiff" "$A" "$work/rel.mat" --atol 1e-4
expect 0 "--ignore f" "$EW_BIN/matdiff" "$A" "$work/rel.mat" --ignore f
expect 0 "--ignore K,f" "$EW_BIN/matdiff" "$A" "$work/rel.mat" --ignore K,f

# Provenance differs legitimately; --strict compares it.
expect 0 "provenance ignored" "$EW_BIN/matdiff" "$A" "$work/prov.mat"
expect 1 "--strict compares provenance" "$EW_BIN/matdiff" "$A" "$work/prov.mat" --strict
grep -q "^tool: text 'modes' vs 'other'$" "$work/out" || { cat "$work/out"; fail "strict tool line"; }

# Integers and text exactly; names; shapes.
expect 1 "integers are exact" "$EW_BIN/matdiff" "$A" "$work/idx.mat" --atol 10
grep -q '^idx(1,3): 3 vs 4$' "$work/out" || { cat "$work/out"; fail "int line"; }
expect 1 "text differs" "$EW_BIN/matdiff" "$A" "$work/text.mat" --rtol 1
grep -q "^units: text 'SI' vs 'mm'$" "$work/out" || { cat "$work/out"; fail "text line"; }
expect 1 "missing variable" "$EW_BIN/matdiff" "$A" "$work/missing.mat"
grep -q '^K: only in the first file$' "$work/out" || { cat "$work/out"; fail "missing line"; }
expect 1 "missing variable, other way" "$EW_BIN/matdiff" "$work/missing.mat" "$A"
grep -q '^K: only in the second file$' "$work/out" || { cat "$work/out"; fail "missing line (2)"; }
expect 1 "size differs" "$EW_BIN/matdiff" "$A" "$work/shape.mat"
grep -q '^f: double 1x3 vs double 1x2$' "$work/out" || { cat "$work/out"; fail "shape line"; }
expect 1 "20 differences" "$EW_BIN/matdiff" "$work/many.mat" "$work/many2.mat"
[ "$(wc -l <"$work/out")" -eq 10 ] || { cat "$work/out"; fail "at most 10 lines"; }
grep -q '^\.\.\. 11 more differences (20 in total)$' "$work/out" || { cat "$work/out"; fail "count line"; }

# stdin as one of the files.
expect 0 "stdin vs file" sh -c "cat '$A' | '$EW_BIN/matdiff' - '$work/same_z.mat'"
expect 1 "stdin vs different file" sh -c "cat '$A' | '$EW_BIN/matdiff' '$work/rel.mat' -"

# Bad input: exit 3, one line on stderr naming the file.
head -c 300 "$A" >"$work/trunc.mat"
printf 'z r\n0 0.46\n' >"$work/profile.txt"
expect 3 "truncated file" "$EW_BIN/matdiff" "$A" "$work/trunc.mat"
grep -Eq "^matdiff: error: $work/trunc.mat: byte [0-9]+: truncated" "$work/err" || { cat "$work/err"; fail "truncated message"; }
[ "$(wc -l <"$work/err")" -eq 1 ] || fail "error message is not one line"
expect 3 "text file" "$EW_BIN/matdiff" "$work/profile.txt" "$A"
grep -q "not a MAT-file (starts with text 'z r 0 0.46 ')" "$work/err" || { cat "$work/err"; fail "text message"; }
expect 3 "missing file" "$EW_BIN/matdiff" "$A" "$work/nope.mat"
expect 3 "empty stdin" sh -c "'$EW_BIN/matdiff' - '$A' </dev/null"
grep -q "stdin: not a MAT-file (empty input; did the upstream tool fail?)" "$work/err" || { cat "$work/err"; fail "empty message"; }

# Usage errors: exit 2.
expect 2 "unknown option" "$EW_BIN/matdiff" "$A" "$A" --bogus
expect 2 "one file" "$EW_BIN/matdiff" "$A"
expect 2 "both stdin" sh -c "cat '$A' | '$EW_BIN/matdiff' - -"
expect 2 "bad rtol" "$EW_BIN/matdiff" "$A" "$A" --rtol abc
expect 2 "empty ignore name" "$EW_BIN/matdiff" "$A" "$A" --ignore f,,K
expect 0 "help" "$EW_BIN/matdiff" --help

# matinfo.
expect 0 "matinfo summary" "$EW_BIN/matinfo" "$A"
grep -q '^kind: modes$' "$work/out" || fail "matinfo kind line"
grep -Eq '^f +double +1x3$' "$work/out" || { cat "$work/out"; fail "matinfo f line"; }
expect 0 "matinfo --dump --var f" "$EW_BIN/matinfo" --dump --var f -i "$A"
[ "$(cat "$work/out")" = "$(printf '# eulerwheel dump 1\nf double 1x3\n  10 200 3000')" ] || { cat "$work/out"; fail "dump of f"; }
expect 3 "matinfo --var missing" "$EW_BIN/matinfo" --dump --var nope "$A"
grep -q "no variable 'nope'; it has kind, units" "$work/err" || { cat "$work/err"; fail "missing var message"; }
expect 3 "matinfo truncated" "$EW_BIN/matinfo" "$work/trunc.mat"
expect 3 "matinfo empty stdin" sh -c "'$EW_BIN/matinfo' </dev/null"
expect 2 "matinfo unknown option" "$EW_BIN/matinfo" --bogus "$A"
expect 2 "matinfo -i and a file" "$EW_BIN/matinfo" -i "$A" "$A"
expect 2 "matinfo --var without --dump" "$EW_BIN/matinfo" --var f "$A"
# Equal content, equal dumps; different content, different dumps.
"$EW_BIN/matinfo" --dump "$A" >"$work/d1"
"$EW_BIN/matinfo" --dump "$work/same_z.mat" >"$work/d2"
"$EW_BIN/matinfo" --dump "$work/rel.mat" >"$work/d3"
cmp -s "$work/d1" "$work/d2" || fail "dumps of equal files differ"
! cmp -s "$work/d1" "$work/d3" || fail "dumps of different files are equal"
echo "matinfo/matdiff: ok"
