#!/usr/bin/env bash
# The container against a real MAT-file implementation (scipy.io):
#  1. scipy.io.loadmat reads what we write (every value type), values checked exactly;
#  2. we read what scipy.io.savemat writes, compressed and not, through files and pipes:
#     `matinfo --dump` must equal a dump that Python formats itself from the same data.
# SciPy is a declared dependency (python3-scipy): if it is missing this test fails.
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

# ---- 1. scipy reads our files
gtest="$EW_BIN/../tests/test_matfile"
[ -x "$gtest" ] || fail "missing $gtest (build the test_matfile target)"
EW_INTEROP_OUT="$work/ours.mat" "$gtest" --gtest_filter='MatFileInterop.*' >"$work/gtest.log" 2>&1 \
    || { cat "$work/gtest.log"; fail "fixture writer failed"; }
[ -s "$work/ours.mat" ] || fail "fixture writer wrote nothing (was the test skipped?)"

"$py" - "$work/ours.mat" <<'EOF' || fail "scipy.io.loadmat disagrees with what we wrote"
import math, sys
import numpy as np
import scipy.io as sio
import scipy.sparse as sp

d = sio.loadmat(sys.argv[1])
bad = []
def check(cond, what):
    if not cond:
        bad.append(what)

def same(a, b):
    a = np.asarray(a); b = np.asarray(b)
    return a.shape == b.shape and a.dtype == b.dtype and \
        a.tobytes() == b.tobytes()

dense = np.array([[1.0, -0.0, 3.5e-300], [math.inf, math.nan, 0.1]])
check(same(d["dense"], dense), "dense: %r" % d["dense"])
check(d["empty"].shape == (0, 0) and d["empty"].dtype == np.float64, "empty")
check(d["empty_cols"].shape == (0, 3), "empty_cols")
check(same(d["one"], np.array([[2.0 / 3.0]])), "one")
z = np.array([[1 + 2j, -3 + 0.5j], [complex(0, -0.0), complex(1e10, -1e-10)]])
check(same(d["z"], z), "z: %r" % d["z"])

S = d["S"]
check(sp.issparse(S) and S.shape == (4, 5), "S type/shape")
Sref = np.zeros((4, 5)); Sref[1, 1] = 2.5; Sref[3, 1] = -1.0; Sref[2, 4] = 7.0
check(np.array_equal(S.toarray(), Sref), "S values %r" % S.toarray())
check(S.nnz == 4, "S keeps its explicit zero (nnz %d)" % S.nnz)
check(sp.issparse(d["S_empty"]) and d["S_empty"].shape == (3, 2) and d["S_empty"].nnz == 0, "S_empty")
Sc = d["Sc"].toarray()
check(Sc.dtype == np.complex128 and Sc[0, 0] == 1 - 1j and Sc[2, 2] == 4j and np.count_nonzero(Sc) == 2, "Sc %r" % Sc)

ints = d["ints"]
check(ints.dtype == np.int64 and ints.shape == (2, 2), "ints dtype %s" % ints.dtype)
check(ints[0, 0] == 1 and ints[1, 0] == -2**63 and ints[0, 1] == 2**63 - 1 and ints[1, 1] == -7, "ints %r" % ints)
check(same(d["col"], np.array([[5], [6], [7]], dtype=np.int64)), "col")

check(str(d["txt"][0]) == "section-mesh", "txt %r" % d["txt"])
check(d["txt_empty"].size == 0, "txt_empty")
check(str(d["txt_1"][0]) == "Q", "txt_1")
check(str(d["unicode"][0]) == "r\u00e9sum\u00e9 \u20ac\nline 2", "unicode %r" % d["unicode"])
check(d["__header__"].startswith(b"MATLAB 5.0 MAT-file, written by eulerwheel"), "header")

names = [k for k in d if not k.startswith("__")]
check(names == ["dense", "empty", "empty_cols", "one", "z", "S", "S_empty", "Sc", "ints", "col",
                "txt", "txt_empty", "txt_1", "unicode"], "names/order %r" % names)
if bad:
    print("\n".join(bad))
    sys.exit(1)
EOF

# ---- 2. we read scipy's files
"$py" - "$work" <<'EOF' || fail "python could not write the scipy fixtures"
import sys
import numpy as np
import scipy.io as sio
import scipy.sparse as sp

out = sys.argv[1]
A = sp.csc_matrix(np.array([[0, 0, 1.5, 0], [2.25, 0, 0, 0], [0, 0, -3.0, 0]]))
A.sort_indices()
C = sp.csc_matrix(np.array([[1 + 1j, 0], [0, -2.5j]]))
C.sort_indices()
data = {
    "kind": "section-mesh",
    "nodes": np.array([[0.0, 0.46], [0.01, 0.4600000000000001], [1 / 3, np.inf]]),
    "zc": np.array([[1.5 - 2j, 1e-300 + 0j]]),
    "K": A,
    "G": C,
    "elements": np.array([[1, 2, 3, 4], [3, 4, 5, 6]], dtype=np.int64),
    "i32": np.array([[-7], [2**31 - 1]], dtype=np.int32),
    "u8": np.array([[0, 255]], dtype=np.uint8),
    "flag": np.array([[True, False]]),
    "f32": np.array([[0.1, -2.5]], dtype=np.float32),
    "empty": np.zeros((0, 0)),
    "label": "r\u00e9sum\u00e9 \"q\" \\ \u20ac",
    "rows": np.array(["abc", "def"]),
}

def f17(x):
    return "%.17g" % x

def text_units(s):
    return len(s.encode("utf-16-le")) // 2

def quote(s):
    q = ""
    for ch in s:
        q += {"\"": "\\\"", "\\": "\\\\", "\n": "\\n", "\t": "\\t", "\r": "\\r"}.get(ch, ch)
    return "\"" + q + "\""

lines = ["# eulerwheel dump 1"]
for name, v in data.items():
    if isinstance(v, str) or (isinstance(v, np.ndarray) and v.dtype.kind == "U"):
        s = v if isinstance(v, str) else "\n".join(v.tolist())
        n = text_units(s)
        lines.append("%s char %dx%d" % (name, 1 if n else 0, n))
        lines.append("  " + quote(s))
    elif sp.issparse(v):
        cplx = np.iscomplexobj(v)
        lines.append("%s %s %dx%d nnz %d" % (name, "sparse-complex" if cplx else "sparse", v.shape[0], v.shape[1], v.nnz))
        for j in range(v.shape[1]):
            for k in range(v.indptr[j], v.indptr[j + 1]):
                x = v.data[k]
                val = "%.17g%+.17gi" % (x.real, x.imag) if cplx else f17(x)
                lines.append("  %d %d %s" % (v.indices[k] + 1, j + 1, val))
    else:
        m = np.atleast_2d(v)
        if m.dtype.kind in "iub":
            cls, fmt = "int64", lambda x: str(int(x))
        elif m.dtype.kind == "c":
            cls, fmt = "complex", lambda x: "%.17g%+.17gi" % (x.real, x.imag)
        else:
            cls, fmt = "double", lambda x: f17(float(x))
        lines.append("%s %s %dx%d" % (name, cls, m.shape[0], m.shape[1]))
        for row in m:
            lines.append("  " + " ".join(fmt(x) for x in row))
with open(out + "/expected.dump", "w", encoding="utf-8") as f:
    f.write("\n".join(lines) + "\n")
sio.savemat(out + "/scipy.mat", data, do_compression=False)
sio.savemat(out + "/scipy_z.mat", data, do_compression=True)
EOF

for f in scipy.mat scipy_z.mat; do
    "$EW_BIN/matinfo" --dump "$work/$f" >"$work/$f.dump" || fail "matinfo --dump $f failed"
    diff -u "$work/expected.dump" "$work/$f.dump" >&2 || fail "dump of $f differs from what python expects"
    # Through a pipe (no seeking) and with -i: the same text.
    cat "$work/$f" | "$EW_BIN/matinfo" --dump >"$work/$f.pipe" || fail "matinfo --dump from a pipe ($f)"
    cmp -s "$work/$f.dump" "$work/$f.pipe" || fail "pipe and file dumps of $f differ"
    "$EW_BIN/matinfo" --dump -i "$work/$f" >"$work/$f.i" || fail "matinfo -i $f"
    cmp -s "$work/$f.dump" "$work/$f.i" || fail "-i and positional dumps of $f differ"
done
"$EW_BIN/matdiff" "$work/scipy.mat" "$work/scipy_z.mat" || fail "compressed and uncompressed scipy files differ"
cat "$work/scipy_z.mat" | "$EW_BIN/matdiff" - "$work/scipy.mat" || fail "matdiff through stdin"

# The summary names each variable with class and size.
"$EW_BIN/matinfo" "$work/scipy_z.mat" >"$work/summary" || fail "matinfo summary"
grep -q '^kind: section-mesh$' "$work/summary" || { cat "$work/summary"; fail "summary lacks the kind line"; }
grep -Eq '^K +sparse +3x4  nnz 3$' "$work/summary" || { cat "$work/summary"; fail "summary line of K"; }
grep -Eq '^G +sparse complex +2x2  nnz 2$' "$work/summary" || { cat "$work/summary"; fail "summary line of G"; }
grep -Eq '^elements +int64 +2x4$' "$work/summary" || { cat "$work/summary"; fail "summary line of elements"; }
grep -Eq '^rows +char +1x7 +"abc" \(\+1 line\)$' "$work/summary" || { cat "$work/summary"; fail "summary line of rows"; }
echo "container interop: ok"
