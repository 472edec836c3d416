# The 3-D model's modes (Model 1) beside the axisymmetric model's (Model 3), matched by their
# labels: nodal diameters h, family and nodal circles nc, and the rank among the modes of those
# labels (1 = lowest), the way the paper's Fig. 3 names a mode.
# usage: awk -v fmax=5000 -f modes-compare.awk FE3D-MODES.tsv AXI-MODES.tsv [FIG3-MODES.tsv]
#   FE3D-MODES.tsv: mode freq_hz h nc family multiplicity pair h_fraction (one row per 3-D mode;
#   the two modes of a pair name each other and are one row here); AXI-MODES.tsv: `modes --tsv`
#   of axi matrices (mode freq_hz h nc family multiplicity); FIG3-MODES.tsv (optional): 3-D mode
#   number <TAB> the paper's Fig. 3 letter.
# Rows: every elastic mode below fmax in either model (rigid modes, at 0 Hz, are left out),
# by frequency; a mode of one model only has '-' for the other (give the other model's table
# beyond fmax, so that a mode just above it still finds its partner).
# Output: fig3 h nc family rank model1_hz model1_modes model1_multiplicity model1_h_fraction
#   model3_hz model3_multiplicity diff_pct   (diff_pct = 100 (Model 1 - Model 3) / Model 3)
BEGIN { FS = OFS = "\t"; if (fmax == "") fmax = 5000 }
function die(msg) { print "modes-compare: " FILENAME ": " msg > "/dev/stderr"; failed = 1; exit 1 }
FNR == 1 {
    file++
    if (file == 1 && ($1 != "mode" || $2 != "freq_hz" || $7 != "pair" || $8 != "h_fraction")) die("not a 3-D modes table (mode freq_hz h nc family multiplicity pair h_fraction)")
    if (file == 2 && ($1 != "mode" || $2 != "freq_hz" || $3 != "h" || $5 != "family" || NF != 6)) die("not a `modes --tsv` table of axi matrices")
    if (file <= 2) next
}
file == 3 { letter[$1] = $2; next }
# A 3-D pair is one row, at its lower mode number; its frequency is the pair's mean.
file == 1 && $5 != "rigid" {
    if ($7 > 0 && $7 < $1) {
        if (!(($7) in row1)) die("mode " $1 " names mode " $7 " as its pair, which does not name it back")
        i = row1[$7]; modes1[i] = modes1[i] "," $1; f1[i] = (f1[i] + $2) / 2
        if ($8 < hf1[i]) hf1[i] = $8
        next
    }
    n1++; row1[$1] = n1; f1[n1] = $2; key1[n1] = $3 OFS $4 OFS $5; modes1[n1] = $1; mult1[n1] = $6; hf1[n1] = $8
    next
}
file == 2 && $5 != "rigid" { n3++; f3[n3] = $2; key3[n3] = $3 OFS $4 OFS $5; mult3[n3] = $6; next }
# rank[k] of entry k among those of its key, by frequency (ties by order).
function ranks(n, f, key, rank,    i, j, t, idx, cnt) {
    for (i = 1; i <= n; i++) idx[i] = i
    for (i = 2; i <= n; i++) { t = idx[i]; for (j = i - 1; j >= 1 && f[idx[j]] > f[t]; j--) idx[j + 1] = idx[j]; idx[j + 1] = t }
    for (i = 1; i <= n; i++) { t = idx[i]; rank[t] = ++cnt[key[t]] }
}
function fig3(list,    k, m, s, out) {
    k = split(list, m, ",")
    for (s = 1; s <= k; s++) if (m[s] in letter) return letter[m[s]]
    return "-"
}
END {
    if (failed) exit 1
    if (file < 2) { print "modes-compare: give the 3-D and the axi modes tables" > "/dev/stderr"; exit 1 }
    ranks(n1, f1, key1, r1)
    ranks(n3, f3, key3, r3)
    for (i = 1; i <= n3; i++) at3[key3[i] OFS r3[i]] = i
    m = 0
    for (i = 1; i <= n1; i++) {
        k = key1[i] OFS r1[i]; j = (k in at3) ? at3[k] : 0
        if (f1[i] > fmax && (j == 0 || f3[j] > fmax)) continue
        m++; rk[m] = k; a[m] = i; b[m] = j; sf[m] = f1[i]; if (j) used[j] = 1
    }
    for (j = 1; j <= n3; j++) if (!(j in used) && f3[j] <= fmax) { m++; rk[m] = key3[j] OFS r3[j]; a[m] = 0; b[m] = j; sf[m] = f3[j] }
    for (i = 2; i <= m; i++) {
        t1 = rk[i]; t2 = a[i]; t3 = b[i]; s = sf[i]
        for (j = i - 1; j >= 1 && sf[j] > s; j--) { rk[j + 1] = rk[j]; a[j + 1] = a[j]; b[j + 1] = b[j]; sf[j + 1] = sf[j] }
        rk[j + 1] = t1; a[j + 1] = t2; b[j + 1] = t3; sf[j + 1] = s
    }
    print "fig3", "h", "nc", "family", "rank", "model1_hz", "model1_modes", "model1_multiplicity", "model1_h_fraction",
          "model3_hz", "model3_multiplicity", "diff_pct"
    for (r = 1; r <= m; r++) {
        i = a[r]; j = b[r]
        x = i ? sprintf("%.2f" OFS "%s" OFS "%d" OFS "%.4f", f1[i], modes1[i], mult1[i], hf1[i]) : "-" OFS "-" OFS "-" OFS "-"
        y = j ? sprintf("%.2f" OFS "%d", f3[j], mult3[j]) : "-" OFS "-"
        d = (i && j) ? sprintf("%.2f", 100 * (f1[i] - f3[j]) / f3[j]) : "-"
        print (i ? fig3(modes1[i]) : "-"), rk[r], x, y, d
    }
}
