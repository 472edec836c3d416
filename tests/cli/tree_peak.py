#!/usr/bin/env python3
"""The peak memory of a command's whole process tree, measured from outside it.

    tree_peak.py [--interval S] [--out FILE] [--trace FILE] -- CMD ARGS...

Runs CMD and samples, every S seconds (default 0.02), CMD and all its descendants (found
by their parent ids in /proc/*/stat): the sum of their proportional set sizes (Pss, from
/proc/PID/smaps_rollup: a page shared by two processes, such as the copy-on-write matrices a
forked child reads, counts once in the sum) and the sum of their resident sets (Rss: a
shared page counts in each). Also the largest process count seen and each process's own
peak (VmHWM, exact, read while it lives). Writes one line to FILE (default stderr):

    tree_pss_kB=N tree_rss_kB=N processes=N hwm_max_kB=N samples=N

and exits with CMD's exit status. --trace writes every sample: seconds, then pid:Pss_kB for
each process of the tree (to see which stage makes the peak). For the --max-memory tests and bench/memory_tree.sh; no
cgroup needed (works as root or not, in a container).
"""
import os
import subprocess
import sys
import time


def field_kb(path, name):
    try:
        with open(path, "rb") as f:
            for line in f:
                if line.startswith(name):
                    return int(line.split()[1])
    except OSError:
        pass
    return None


def descendants(root):
    parent = {}
    for d in os.listdir("/proc"):
        if not d.isdigit():
            continue
        try:
            with open("/proc/%s/stat" % d, "rb") as f:
                s = f.read()
        except OSError:
            continue
        # the command name is in parentheses and may hold spaces: the fields after the last ')'
        rest = s[s.rfind(b")") + 2:].split()
        parent[int(d)] = int(rest[1])
    tree, todo = [root], [root]
    while todo:
        p = todo.pop()
        kids = [c for c, pp in parent.items() if pp == p]
        tree += kids
        todo += kids
    return tree


def main(argv):
    interval, out, trace = 0.02, None, None
    i = 1
    while i < len(argv) and argv[i] != "--":
        if argv[i] == "--interval":
            interval = float(argv[i + 1])
            i += 2
        elif argv[i] == "--trace":
            trace = open(argv[i + 1], "w")
            i += 2
        elif argv[i] == "--out":
            out = argv[i + 1]
            i += 2
        else:
            sys.stderr.write("tree_peak.py: unknown option %s\n" % argv[i])
            return 2
    cmd = argv[i + 1:]
    if not cmd:
        sys.stderr.write("usage: tree_peak.py [--interval S] [--out FILE] [--trace FILE] -- CMD ARGS...\n")
        return 2
    t0 = time.monotonic()
    child = subprocess.Popen(cmd)
    pss_peak = rss_peak = nproc = hwm = samples = 0
    while child.poll() is None:
        pss = rss = 0
        tree = descendants(child.pid)
        row = ["%.3f" % (time.monotonic() - t0)]
        for p in tree:
            v = field_kb("/proc/%d/smaps_rollup" % p, b"Pss:")
            row.append("%d:%d" % (p, v or 0))
            r = field_kb("/proc/%d/status" % p, b"VmRSS:")
            h = field_kb("/proc/%d/status" % p, b"VmHWM:")
            pss += v or 0
            rss += r or 0
            hwm = max(hwm, h or 0)
        if trace:
            trace.write(" ".join(row) + "\n")
        pss_peak = max(pss_peak, pss)
        rss_peak = max(rss_peak, rss)
        nproc = max(nproc, len(tree))
        samples += 1
        time.sleep(interval)
    line = "tree_pss_kB=%d tree_rss_kB=%d processes=%d hwm_max_kB=%d samples=%d\n" % (
        pss_peak, rss_peak, nproc, hwm, samples)
    if out:
        with open(out, "w") as f:
            f.write(line)
    else:
        sys.stderr.write(line)
    return child.returncode if child.returncode >= 0 else 128 - child.returncode


if __name__ == "__main__":
    sys.exit(main(sys.argv))
