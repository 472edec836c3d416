#include "response/point_loads.hpp"

#include <cmath>

namespace ew::response {

Eigen::MatrixXd fe3d_point_vectors(const mesh::FixedPoint& p, Eigen::Index n) {
    const double c = std::cos(p.theta), s = std::sin(p.theta);
    Eigen::Matrix3d dirs;  // columns r, t, z in Cartesian components
    dirs << c, -s, 0, s, c, 0, 0, 0, 1;
    Eigen::MatrixXd E = Eigen::MatrixXd::Zero(n, 3);
    for (size_t k = 0; k < p.nodes.size(); ++k)
        E.middleRows(3 * static_cast<Eigen::Index>(p.nodes[k]), 3) += p.weights[k] * dirs;
    return E;
}

}  // namespace ew::response
