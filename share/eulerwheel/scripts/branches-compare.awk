# Model 2 against Model 3 per branch at the last speed (the paper's Fig. 5 in numbers).
# usage: awk -f branches-compare.awk MODEL2-TRACKS.tsv MODEL3-CAMPBELL.tsv
#   MODEL2-TRACKS.tsv: mactrack --tsv of a modal campbell (track speed_kmh freq_hz h direction
#   mac nc family refined); MODEL3-CAMPBELL.tsv: campbell --tsv of axi matrices (speed_kmh
#   omega_rad_s h direction freq_hz growth_1_s nc family error_hz).
# A branch is named by h, direction, nc, family and its rank (1 = lowest) among the roots of
# those labels at that speed; the two models' branches of the same name are paired. Rigid
# roots are left out (0 Hz: no relative difference). Rows by Model 2 frequency; a branch of
# one model only has '-' for the other.
# Output: h direction nc family rank freq_model2_hz freq_model3_hz diff_hz rel_diff
# (diff = Model 2 - Model 3, rel_diff = diff / Model 3).
BEGIN { FS = OFS = "\t" }
FNR == 1 {
    file++
    if (file == 1 && ($1 != "track" || $2 != "speed_kmh" || $3 != "freq_hz")) die("not a mactrack --tsv table")
    if (file == 2 && ($1 != "speed_kmh" || $3 != "h" || $5 != "freq_hz")) die("not a campbell --tsv table")
    next
}
file == 1 && $9 == "no" && $8 != "rigid" { n2++; v2[n2] = $2 + 0; f2[n2] = $3 + 0; k2[n2] = $4 OFS $5 OFS $7 OFS $8; if ($2 + 0 > last2) last2 = $2 + 0 }
file == 2 && $8 != "rigid" { n3++; v3[n3] = $1 + 0; f3[n3] = $5 + 0; k3[n3] = $3 OFS $4 OFS $7 OFS $8; if ($1 + 0 > last3) last3 = $1 + 0 }
function die(msg) { print "branches-compare: " FILENAME ": " msg > "/dev/stderr"; failed = 1; exit 1 }
# name[key, rank] = frequency, for the roots at speed v of one model
function ranks(n, v, f, k, at, out,    i, j, m, idx, t) {
    m = 0
    for (i = 1; i <= n; i++) if (v[i] == at) idx[++m] = i
    for (i = 2; i <= m; i++) { t = idx[i]; for (j = i - 1; j >= 1 && f[idx[j]] > f[t]; j--) idx[j + 1] = idx[j]; idx[j + 1] = t }
    for (i = 1; i <= m; i++) { t = idx[i]; cnt[k[t]]++; out[k[t] OFS cnt[k[t]]] = f[t] }
    for (t in cnt) delete cnt[t]
}
END {
    if (failed) exit 1
    if (file != 2) { print "branches-compare: give the Model 2 tracks and the Model 3 campbell tables" > "/dev/stderr"; exit 1 }
    if (last2 != last3) { print "branches-compare: last speeds differ: " last2 " km/h (Model 2) vs " last3 " km/h (Model 3)" > "/dev/stderr"; exit 1 }
    ranks(n2, v2, f2, k2, last2, a)
    ranks(n3, v3, f3, k3, last3, b)
    for (key in a) { m++; row[m] = key; sf[m] = a[key] }
    for (key in b) if (!(key in a)) { m++; row[m] = key; sf[m] = b[key] }
    for (i = 2; i <= m; i++) {
        t = row[i]; s = sf[i]
        for (j = i - 1; j >= 1 && (sf[j] > s || (sf[j] == s && row[j] > t)); j--) { row[j + 1] = row[j]; sf[j + 1] = sf[j] }
        row[j + 1] = t; sf[j + 1] = s
    }
    print "h", "direction", "nc", "family", "rank", "freq_model2_hz", "freq_model3_hz", "diff_hz", "rel_diff"
    for (i = 1; i <= m; i++) {
        key = row[i]
        x = (key in a) ? sprintf("%.3f", a[key]) : "-"
        y = (key in b) ? sprintf("%.3f", b[key]) : "-"
        if ((key in a) && (key in b)) { d = sprintf("%.3f", a[key] - b[key]); r = sprintf("%.5f", (a[key] - b[key]) / b[key]) } else { d = "-"; r = "-" }
        print key, x, y, d, r
    }
}
