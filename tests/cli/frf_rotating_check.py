#!/usr/bin/env python3
"""Checks of frf --frame rotating tables (tests/cli/frf_rotating.sh).

A table is either frf's fixed-frame one (freq_hz, then per term mag phase re im) or the
rotating frame's (freq_hz sideband response_hz, then the same). Every measure is relative to
the largest direct term at that frequency, so that a term that vanishes by symmetry (rz on
a perfect wheel at rest, say) is compared at the scale of the receptance.

  equal A B [P...]    max |A_0 - B_0| / max |A_0| over frequencies and terms (direct terms);
                      with P..., A's sidebands P are added to its direct term first (at rest
                      the sum over every p is the receptance at the point)
  sidebands H P...    max |H_p| / max |H_0| over frequencies, terms and the given p
  recip H             max |H_ab - H_ba| / max |H_0| (direct term)
  ratio H1 H2 P       min and max of |H2_p| / |H1_p| over frequencies and terms whose
                      |H1_p| is above 1e-2 of that frequency's largest |H1_p|
"""
import sys

TERMS = ["rr", "rt", "rz", "tr", "tt", "tz", "zr", "zt", "zz"]


def read(path):
    """{(freq, p): [9 complex]}"""
    out = {}
    with open(path) as f:
        head = f.readline().rstrip("\n").split("\t")
        col = {n: i for i, n in enumerate(head)}
        for line in f:
            v = line.rstrip("\n").split("\t")
            p = int(v[col["sideband"]]) if "sideband" in col else 0
            h = [complex(float(v[col[t + "_re"]]), float(v[col[t + "_im"]])) for t in TERMS]
            out[(float(v[0]), p)] = h
    if not out:
        sys.exit("no rows in " + path)
    return out


def scale(t, f):
    return max(abs(x) for x in t[(f, 0)])


def main():
    cmd, args = sys.argv[1], sys.argv[2:]
    if cmd == "equal":
        a, b = read(args[0]), read(args[1])
        extra = [int(x) for x in args[2:]]
        worst = 0.0
        for (f, p), h in a.items():
            if p != 0:
                continue
            for q in extra:
                h = [x + y for x, y in zip(h, a[(f, q)])]
            if (f, 0) not in b:
                sys.exit("frequency %g missing from %s" % (f, args[1]))
            s = scale(a, f)
            worst = max(worst, max(abs(x - y) for x, y in zip(h, b[(f, 0)])) / s)
        print("%.3e" % worst)
    elif cmd == "sidebands":
        h = read(args[0])
        ps = [int(x) for x in args[1:]]
        worst, n = 0.0, 0
        for (f, p), v in h.items():
            if p in ps:
                worst = max(worst, max(abs(x) for x in v) / scale(h, f))
                n += 1
        if n == 0:
            sys.exit("no rows of sidebands %s in %s" % (ps, args[0]))
        print("%.3e" % worst)
    elif cmd == "recip":
        h = read(args[0])
        worst = 0.0
        for (f, p), v in h.items():
            if p != 0:
                continue
            for a in range(3):
                for b in range(a + 1, 3):
                    worst = max(worst, abs(v[3 * a + b] - v[3 * b + a]) / scale(h, f))
        print("%.3e" % worst)
    elif cmd == "ratio":
        h1, h2, p = read(args[0]), read(args[1]), int(args[2])
        lo, hi = float("inf"), 0.0
        for (f, q), v in h1.items():
            if q != p:
                continue
            top = max(abs(x) for x in v)
            for x, y in zip(v, h2[(f, q)]):
                if abs(x) > 1e-2 * top:
                    r = abs(y) / abs(x)
                    lo, hi = min(lo, r), max(hi, r)
        if hi == 0.0:
            sys.exit("no sideband %d in %s" % (p, args[0]))
        print("%.6f %.6f" % (lo, hi))
    else:
        sys.exit("unknown check " + cmd)


main()
