# The paper's Table 1 from tracked Campbell branches (Model 2: mactrack --tsv of a modal
# campbell), in the layout of `campbell --table` (Model 3), so that table1-compare.awk reads
# both: each elastic mode of h >= 1 nodal diameters at rest, omega_n, with its backward and
# forward waves at the table's speed and the rigid-rotation estimate omega_n -+ h Omega.
# usage: awk -v speed=300 -v R0=0.4265 -f table1-tracks.awk TRACKS.tsv
#   TRACKS.tsv: track speed_kmh freq_hz h direction mac nc family [refined], the sweep holding the
#   speeds 0 and `speed` (km/h); R0: the rolling radius [m] of Omega = v / R0.
# A track follows one root by MAC from rest to speed, so a mode's two waves are the backward
# and the forward track of its h whose frequencies at rest agree (to 1e-6 relative: a double
# root at rest); labels nc and family are the track's at rest.
# Output: omega_n_hz h nc family backward_hz backward_formula_hz backward_diff_pct forward_hz
#   forward_formula_hz forward_diff_pct   (diff_pct = 100 (f - formula) / f, rows by omega_n)
BEGIN {
    FS = OFS = "\t"
    if (!(speed > 0) || !(R0 > 0)) { print "table1-tracks: give -v speed=KMH (> 0) and -v R0=M (> 0)" > "/dev/stderr"; failed = 1; exit 1 }
    pi = atan2(0, -1)
    OmegaHz = speed / 3.6 / R0 / (2 * pi)
}
function die(msg) { print "table1-tracks: " FILENAME ": " msg > "/dev/stderr"; failed = 1; exit 1 }
FNR == 1 {
    if ($1 != "track" || $2 != "speed_kmh" || $3 != "freq_hz" || $5 != "direction" || $8 != "family" || (NF > 8 && $9 != "refined"))
        die("not a mactrack --tsv table")
    refined = NF > 8
    next
}
(refined && $9 != "no") || $8 == "rigid" || $4 < 1 { next }
$2 == 0 { f0[$1] = $3; h[$1] = $4; nc[$1] = $7; fam[$1] = $8; rest = 1 }
$2 == speed { fv[$1] = $3; dir[$1] = $5; at = 1 }
function absd(a, b) { return a < b ? b - a : a - b }
function close_to(a, b) { return absd(a, b) <= 1e-6 * (a > b ? a : b) }
function cols(t, formula) {
    if (t == 0) return "-" OFS sprintf("%.2f", formula) OFS "-"
    return sprintf("%.2f" OFS "%.2f" OFS "%.2f", fv[t], formula, 100 * (fv[t] - formula) / fv[t])
}
END {
    if (failed) exit 1
    if (!rest || !at) { print "table1-tracks: " FILENAME ": no elastic roots of h >= 1 at " (rest ? speed : 0) " km/h (the sweep must hold 0 and " speed " km/h)" > "/dev/stderr"; exit 1 }
    # each backward track, with the forward track of its mode (nearest rest frequency)
    for (t in f0) if ((t in fv) && dir[t] == "backward") {
        best = 0
        for (u in f0) if ((u in fv) && dir[u] == "forward" && h[u] == h[t] && !(u in taken) && close_to(f0[u], f0[t]) &&
                          (best == 0 || absd(f0[u], f0[t]) < absd(f0[best], f0[t]))) best = u
        if (best) taken[best] = 1
        n++; bw[n] = t; fw[n] = best; fn[n] = f0[t]
    }
    for (u in f0) if ((u in fv) && dir[u] == "forward" && !(u in taken)) { n++; bw[n] = 0; fw[n] = u; fn[n] = f0[u] }
    for (i = 2; i <= n; i++) {
        a = bw[i]; b = fw[i]; s = fn[i]
        for (j = i - 1; j >= 1 && (fn[j] > s || (fn[j] == s && h[bw[j] ? bw[j] : fw[j]] > h[a ? a : b])); j--) { bw[j + 1] = bw[j]; fw[j + 1] = fw[j]; fn[j + 1] = fn[j] }
        bw[j + 1] = a; fw[j + 1] = b; fn[j + 1] = s
    }
    print "omega_n_hz", "h", "nc", "family", "backward_hz", "backward_formula_hz", "backward_diff_pct", "forward_hz", "forward_formula_hz", "forward_diff_pct"
    for (i = 1; i <= n; i++) {
        t = bw[i] ? bw[i] : fw[i]
        print sprintf("%.2f", fn[i]), h[t], nc[t], fam[t], cols(bw[i], fn[i] - h[t] * OmegaHz), cols(fw[i], fn[i] + h[t] * OmegaHz)
    }
}
