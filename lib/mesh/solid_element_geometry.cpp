#include "mesh/solid_element_geometry.hpp"

#include "fe/shape3d.hpp"

#include <algorithm>
#include <cmath>

namespace ew::mesh {
namespace {

double det_of(const SolidMesh& m, int e, const fe::Shape3D& s) {
    double J[3][3] = {};  // J(i, j) = d x_j / d xi_i
    for (int a = 0; a < s.n; ++a) {
        const int node = m.elements(e, a);
        const double d[3] = {s.dxi[a], s.deta[a], s.dzeta[a]};
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j) J[i][j] += d[i] * m.nodes(node, j);
    }
    return J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) - J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) +
           J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
}

int corner_count(SolidType t) { return is_wedge(t) ? 6 : 8; }

}  // namespace

std::array<double, 3> element_centre(SolidType type) {
    if (is_wedge(type)) return {1.0 / 3, 1.0 / 3, 0.0};
    return {0.0, 0.0, 0.0};
}

double element_jacobian_det(const SolidMesh& m, int e, double xi, double eta, double zeta) {
    return det_of(m, e, fe::shape3d_at(m.element_type(e), xi, eta, zeta));
}

double element_min_jacobian_det(const SolidMesh& m, int e) {
    const SolidType t = m.element_type(e);
    double lo = INFINITY;
    for (int a = 0; a < corner_count(t); ++a) {
        const auto p = fe::solid_node_coordinates(t, a);
        lo = std::min(lo, element_jacobian_det(m, e, p[0], p[1], p[2]));
    }
    for (const fe::Shape3D& s : fe::solid_rule_shapes(t)) lo = std::min(lo, det_of(m, e, s));
    return lo;
}

double element_volume(const SolidMesh& m, int e) {
    const SolidType t = m.element_type(e);
    const auto& rule = fe::solid_rule(t);
    const auto& shapes = fe::solid_rule_shapes(t);
    double v = 0;
    for (size_t p = 0; p < rule.size(); ++p) v += rule[p].w * det_of(m, e, shapes[p]);
    return v;
}

}  // namespace ew::mesh
