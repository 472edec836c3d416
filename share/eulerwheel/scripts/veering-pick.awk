# Picks one event between two labelled branches from `mactrack --events` tables, as the
# paper's Figs. 7-8 need it: on the first table (the imperfect wheel) the event of the two
# labels, of kind KIND (default veering; kind=any takes any), the strongest (largest
# coupling_hz) if several; on each further table (the perfect wheel, a zoomed run) the event
# of the same two labels with the same directions, nearest in speed to the first one.
# usage: awk -F'\t' -v a=H:NC:FAMILY -v b=H:NC:FAMILY [-v kind=veering] [-v at=KMH] [-v loose=1]
#            [-v names='perturbed perfect'] [-v header=0] -f veering-pick.awk FIRST.tsv [OTHER.tsv ...]
#   at: on the first table, the event nearest to this speed instead of the strongest (a zoomed
#   run of a known event); loose=1: one of the two branches labelled a or b is enough (inside a
#   veering both roots are mixtures of the two shapes: their labels need not be a and b).
# Output (only if every table has its event): a header (unless header=0), then one row per
# table: wheel (its name) and the event.
# A table without such an event is an error (exit 1) naming the table and listing its events
# of those two labels, so that a too small imperfection is reported, not plotted.
BEGIN {
    FS = OFS = "\t"
    if (a == "" || b == "") { print "veering-pick: give -v a=H:NC:FAMILY -v b=H:NC:FAMILY" > "/dev/stderr"; bad = 1; exit 1 }
    if (kind == "") kind = "veering"
    if (kind == "any") kind = ""
    nn = split(names, name, " ")
}
FNR == 1 {
    if (nfile) finish_file()
    nfile++
    file = FILENAME
    if ($1 != "track_a" || $4 != "speed_kmh" || $17 != "zone_kmh") {
        print "veering-pick: " FILENAME ": not a mactrack --events table" > "/dev/stderr"; bad = 1; exit 1
    }
    if (nfile == 1 && header != "0") out = "wheel" OFS $0 "\n"
    best = ""; listed = ""
    next
}
{
    la = $7 ":" $9 ":" $10; lb = $11 ":" $13 ":" $14
    if (la == a && lb == b) { da = $8; db = $12 }
    else if (la == b && lb == a) { da = $12; db = $8 }
    else if (loose && (la == a || la == b || lb == a || lb == b)) { da = db = "" }
    else next
    listed = listed sprintf("%s%s at %s km/h, min gap %s Hz (%s %s / %s %s)", listed == "" ? "" : "; ", $3, $4, $6, la, $8, lb, $12)
    if (nfile == 1) {
        if (kind != "" && $3 != kind) next
        d = $4 - at; if (d < 0) d = -d
        if (best == "" || (at != "" && d < bestd) || (at == "" && $18 + 0 > bestc)) {
            best = $0; bestc = $18 + 0; bestd = d; dir_a = da; dir_b = db; speed = $4 + 0 }
    } else {
        if (da != dir_a || db != dir_b) next
        d = $4 - speed; if (d < 0) d = -d
        if (best == "" || d < bestd) { best = $0; bestd = d }
    }
}
function finish_file() {
    if (best == "") {
        printf "veering-pick: %s: no %sevent between %s%s and %s%s%s\n", file, (nfile == 1 && kind != "") ? kind " " : "", a,
            (nfile == 1 ? "" : " " dir_a), b, (nfile == 1 ? "" : " " dir_b),
            (listed == "" ? " (no event between them at all)" : "; their events: " listed) > "/dev/stderr"
        bad = 1; exit 1
    }
    out = out (nfile <= nn ? name[nfile] : "table" nfile) OFS best "\n"
}
END {
    if (bad) exit 1
    if (nfile == 0) { print "veering-pick: no input" > "/dev/stderr"; exit 1 }
    finish_file()
    printf "%s", out
}
