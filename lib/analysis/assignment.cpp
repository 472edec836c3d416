#include "analysis/assignment.hpp"

#include <limits>

namespace ew::analysis {

std::vector<int> max_assignment(const Eigen::MatrixXd& score) {
    const int R = static_cast<int>(score.rows()), C = static_cast<int>(score.cols());
    if (R == 0) return {};
    // Square cost matrix (minimise), padded with zeros: padded rows/cols mean "unassigned".
    const int n = std::max(R, C);
    double smax = C > 0 ? score.maxCoeff() : 0.0;
    Eigen::MatrixXd cost = Eigen::MatrixXd::Constant(n, n, smax);
    for (int i = 0; i < R; ++i)
        for (int j = 0; j < C; ++j) cost(i, j) = smax - score(i, j);
    const double inf = std::numeric_limits<double>::infinity();
    // 1-based arrays as in the classic potential formulation.
    std::vector<double> u(n + 1, 0), v(n + 1, 0), minv(n + 1);
    std::vector<int> p(n + 1, 0), way(n + 1, 0);
    std::vector<char> used(n + 1);
    for (int i = 1; i <= n; ++i) {
        p[0] = i;
        int j0 = 0;
        std::fill(minv.begin(), minv.end(), inf);
        std::fill(used.begin(), used.end(), 0);
        do {
            used[j0] = 1;
            int i0 = p[j0], j1 = 0;
            double delta = inf;
            for (int j = 1; j <= n; ++j) {
                if (used[j]) continue;
                double cur = cost(i0 - 1, j - 1) - u[i0] - v[j];
                if (cur < minv[j]) {
                    minv[j] = cur;
                    way[j] = j0;
                }
                if (minv[j] < delta) {
                    delta = minv[j];
                    j1 = j;
                }
            }
            for (int j = 0; j <= n; ++j) {
                if (used[j]) {
                    u[p[j]] += delta;
                    v[j] -= delta;
                } else {
                    minv[j] -= delta;
                }
            }
            j0 = j1;
        } while (p[j0] != 0);
        do {
            int j1 = way[j0];
            p[j0] = p[j1];
            j0 = j1;
        } while (j0);
    }
    std::vector<int> row_to_col(R, -1);
    for (int j = 1; j <= n; ++j)
        if (p[j] >= 1 && p[j] <= R && j <= C) row_to_col[p[j] - 1] = j - 1;
    return row_to_col;
}

}  // namespace ew::analysis
