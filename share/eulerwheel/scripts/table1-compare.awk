# Puts the paper's Table 1 beside ours: modes paired by nodal diameters h and their rank
# within h (the built-in wheel is not the paper's wheel: compare trends, not digits); the last
# three columns: ours against the paper's, 100 (ours - paper) / paper, for omega_n and both waves.
# usage: awk -f table1-compare.awk paper/table1.tsv ours.tsv
BEGIN { FS = OFS = "\t" }
FNR == 1 && NR != 1 { file = 2 }
/^#/ { next }
file != 2 { if ($1 == "omega_n_hz") next; n[$2]++; paper[$2, n[$2]] = $0; next }
$1 == "omega_n_hz" {
  print "h", "rank", "ours_omega_n_hz", "ours_backward_hz", "ours_forward_hz", "ours_backward_diff_pct",
        "ours_forward_diff_pct", "paper_omega_n_hz", "paper_backward_hz", "paper_forward_hz",
        "paper_backward_diff_pct", "paper_forward_diff_pct", "omega_n_diff_pct",
        "backward_diff_pct_vs_paper", "forward_diff_pct_vs_paper"
  next
}
{
  m[$2]++; split(paper[$2, m[$2]], p, "\t")
  d = (p[1] != "") ? sprintf("%.2f", 100 * ($1 - p[1]) / p[1]) : "-"
  db = (p[3] != "" && $5 != "-") ? sprintf("%.2f", 100 * ($5 - p[3]) / p[3]) : "-"
  df = (p[6] != "" && $8 != "-") ? sprintf("%.2f", 100 * ($8 - p[6]) / p[6]) : "-"
  print $2, m[$2], $1, $5, $8, $7, $10, (p[1] != "" ? p[1] : "-"), (p[3] != "" ? p[3] : "-"),
        (p[6] != "" ? p[6] : "-"), (p[5] != "" ? p[5] : "-"), (p[8] != "" ? p[8] : "-"), d, db, df
}
