#include "models/axis_regularity.hpp"

#include "core/errors.hpp"

namespace ew::models {

std::vector<int> axis_nodes(const mesh::SectionMesh& m) {
    std::vector<int> out;
    for (int a = 0; a < m.num_nodes(); ++a)
        if (m.nodes(a, 1) == 0.0) out.push_back(a);
    return out;
}

AxisReduction axis_reduction(const mesh::SectionMesh& m, int h) {
    if (h < 0) throw UsageError("axis_reduction: negative harmonic " + std::to_string(h));
    const int nn = m.num_nodes();
    const Eigen::Index n = 3 * static_cast<Eigen::Index>(nn);
    AxisReduction out;
    std::vector<char> on_axis(static_cast<size_t>(nn), 0);
    for (int a : axis_nodes(m)) on_axis[static_cast<size_t>(a)] = 1, out.trivial = false;
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(static_cast<size_t>(n));
    int col = 0;
    // Columns in DOF order (node-major), so the reduced matrices keep the band structure.
    for (int a = 0; a < nn; ++a) {
        const int d = 3 * a;
        if (!on_axis[static_cast<size_t>(a)]) {
            for (int k = 0; k < 3; ++k) t.emplace_back(d + k, col++, 1.0);
        } else if (h == 0) {
            t.emplace_back(d + 2, col++, 1.0);
        } else if (h == 1) {
            t.emplace_back(d, col, 1.0);
            t.emplace_back(d + 1, col++, 1.0);
        }
    }
    out.T.resize(n, col);
    out.T.setFromTriplets(t.begin(), t.end());
    out.T.makeCompressed();
    return out;
}

io::SparseReal reduce(const AxisReduction& t, const io::SparseReal& A) {
    if (A.rows() != t.T.rows() || A.cols() != t.T.rows())
        throw UsageError("axis reduction: matrix is " + std::to_string(A.rows()) + "x" + std::to_string(A.cols()) +
                         ", basis has " + std::to_string(t.T.rows()) + " rows");
    if (t.trivial) return A;
    io::SparseReal R = io::SparseReal(t.T.transpose()) * A * t.T;
    R.prune(0.0);
    R.makeCompressed();
    return R;
}

}  // namespace ew::models
