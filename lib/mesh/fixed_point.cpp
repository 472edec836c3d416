#include "mesh/fixed_point.hpp"

#include "core/errors.hpp"
#include "fe/shape2d.hpp"
#include "fe/shape3d.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>

namespace ew::mesh {
namespace {

constexpr double kInsideTol = 1e-9;  // natural-coordinate slack of "inside"

// The element's map xi -> x and its Jacobian d x_i / d xi_j, in D dimensions; the weights
// at xi are its shape functions.
template <int D>
struct ElementMap {
    using Vec = Eigen::Matrix<double, D, 1>;
    using Mat = Eigen::Matrix<double, D, D>;
    std::vector<Vec> x;  // node positions
    bool wedge = false;  // natural domain: triangle xi, eta >= 0, xi + eta <= 1, times |zeta| <= 1
    // Fills N (size n) and dN (n x D) at xi.
    std::function<void(const Vec&, std::vector<double>&, std::vector<Vec>&)> shape;

    void eval(const Vec& xi, Vec& pos, Mat& J, std::vector<double>& N) const {
        std::vector<Vec> dN;
        shape(xi, N, dN);
        pos.setZero();
        J.setZero();
        for (size_t a = 0; a < x.size(); ++a) {
            pos += N[a] * x[a];
            J += x[a] * dN[a].transpose();
        }
    }
};

// Newton on x(xi) = p from the centre, kept in a box so that a point far outside cannot
// send the iteration away; returns the last xi (inside or not).
template <int D>
Eigen::Matrix<double, D, 1> inverse_map(const ElementMap<D>& e, const Eigen::Matrix<double, D, 1>& p) {
    using Vec = Eigen::Matrix<double, D, 1>;
    Vec xi = Vec::Zero(), pos;
    if (e.wedge) xi(0) = xi(1) = 1.0 / 3.0;
    Eigen::Matrix<double, D, D> J;
    std::vector<double> N;
    for (int it = 0; it < 40; ++it) {
        e.eval(xi, pos, J, N);
        Eigen::FullPivLU<Eigen::Matrix<double, D, D>> lu(J);
        if (!lu.isInvertible()) break;
        Vec step = lu.solve(p - pos);
        xi = (xi + step).cwiseMax(-3.0).cwiseMin(3.0);
        if (step.norm() < 1e-13) break;
    }
    return xi;
}

// Is xi in the element's natural domain (to kInsideTol)?
template <int D>
bool natural_inside(const Eigen::Matrix<double, D, 1>& xi, bool wedge) {
    if (!wedge) return xi.cwiseAbs().maxCoeff() <= 1.0 + kInsideTol;
    return xi(0) >= -kInsideTol && xi(1) >= -kInsideTol && xi(0) + xi(1) <= 1.0 + kInsideTol &&
           std::abs(xi(D - 1)) <= 1.0 + kInsideTol;
}

// The nearest point of the natural domain (in natural coordinates: the off-mesh point is
// only taken near its element, as for the hexahedra's box).
template <int D>
Eigen::Matrix<double, D, 1> natural_clamp(Eigen::Matrix<double, D, 1> xi, bool wedge) {
    if (!wedge) return xi.cwiseMax(-1.0).cwiseMin(1.0);
    xi(D - 1) = std::clamp(xi(D - 1), -1.0, 1.0);
    double a = xi(0), b = xi(1);
    if (a + b > 1) {  // onto the hypotenuse, then its ends
        const double d = 0.5 * (a + b - 1);
        a -= d, b -= d;
    }
    a = std::clamp(a, 0.0, 1.0), b = std::clamp(b, 0.0, 1.0);
    if (a + b > 1) (a > b ? a = 1 - b : b = 1 - a);
    xi(0) = a, xi(1) = b;
    return xi;
}

template <int D>
struct Located {
    int element = -1;
    Eigen::Matrix<double, D, 1> xi;
    bool inside = false;
    double offset = std::numeric_limits<double>::infinity();
};

// The shared search: `map(e)` gives element e's map, `elements` its node lists (the
// first nodes(e) of row e, the first corners(e) its corners).
template <int D, class MapOf, class Nodes, class Corners>
FixedPoint locate(const Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic>& elements,
                  const std::vector<Eigen::Matrix<double, D, 1>>& node_pos, const Eigen::Matrix<double, D, 1>& p,
                  const Nodes& nodes, const Corners& corners, const MapOf& map, FixedPoint out, const std::string& what) {
    using Vec = Eigen::Matrix<double, D, 1>;
    const int nn = static_cast<int>(node_pos.size());
    const int ne = static_cast<int>(elements.rows());
    if (nn == 0 || ne == 0) throw DataError("the mesh is empty");
    out.nearest_distance = std::numeric_limits<double>::infinity();
    for (int a = 0; a < nn; ++a) {
        const double d = (node_pos[a] - p).norm();
        if (d < out.nearest_distance) out.nearest_distance = d, out.nearest_node = a;
    }
    // Element size at the nearest node, and the elements around it.
    std::vector<int> around;
    for (int e = 0; e < ne; ++e) {
        bool has = false;
        for (int k = 0; k < nodes(e); ++k) has = has || elements(e, k) == out.nearest_node;
        if (!has) continue;
        around.push_back(e);
        for (int i = 0, c = corners(e); i < c; ++i)
            for (int j = i + 1; j < c; ++j)
                out.element_size = std::max(out.element_size, (node_pos[elements(e, i)] - node_pos[elements(e, j)]).norm());
    }

    Located<D> best;
    auto try_element = [&](int e, bool clamp) {
        ElementMap<D> em = map(e);
        Vec xi = inverse_map(em, p);
        const bool in = natural_inside<D>(xi, em.wedge);
        if (!in && !clamp) return false;
        if (!in) xi = natural_clamp<D>(xi, em.wedge);
        Vec pos;
        Eigen::Matrix<double, D, D> J;
        std::vector<double> N;
        em.eval(xi, pos, J, N);
        const double d = (pos - p).norm();
        if (in || d < best.offset) best = {e, xi, in, d};
        return in;
    };
    // Inside: the first element (in index order) whose box holds the point and whose
    // inverse map lands in the reference cell.
    const double slack = 1e-9 * std::max(1.0, p.norm());
    for (int e = 0; e < ne && !best.inside; ++e) {
        Vec lo = node_pos[elements(e, 0)], hi = lo;
        for (int k = 1; k < nodes(e); ++k) {
            lo = lo.cwiseMin(node_pos[elements(e, k)]);
            hi = hi.cwiseMax(node_pos[elements(e, k)]);
        }
        if (((p - lo).array() < -slack).any() || ((p - hi).array() > slack).any()) continue;
        try_element(e, false);
    }
    if (!best.inside) {
        if (out.nearest_distance > out.element_size) {
            char buf[200];
            std::snprintf(
                buf, sizeof buf,
                "is not on the mesh: %.1f mm from its nearest node (%d), more than the element size there (%.1f mm)",
                1e3 * out.nearest_distance, out.nearest_node + 1, 1e3 * out.element_size);
            throw UsageError(what + " " + buf);
        }
        for (int e : around) try_element(e, true);
    }
    if (!best.inside && !(best.offset < out.nearest_distance)) {
        out.inside = false;
        out.element = -1;
        out.offset = out.nearest_distance;
        out.nodes = {out.nearest_node};
        out.weights = {1.0};
        return out;
    }
    ElementMap<D> em = map(best.element);
    Vec pos;
    Eigen::Matrix<double, D, D> J;
    std::vector<double> N;
    em.eval(best.xi, pos, J, N);
    out.inside = best.inside;
    out.element = best.element;
    out.offset = best.inside ? 0.0 : best.offset;
    // Weights that are zero to round-off (a node's own point) are dropped, so that a point
    // on a node reads exactly that node.
    for (int k = 0; k < static_cast<int>(em.x.size()); ++k) {
        if (std::abs(N[k]) < 1e-12) continue;
        out.nodes.push_back(elements(best.element, k));
        out.weights.push_back(N[k]);
    }
    return out;
}

std::string point_name(double z, double r, double theta) {
    char buf[160];
    std::snprintf(buf, sizeof buf, "point (z, r, theta) = (%.4g m, %.4g m, %.4g deg)", z, r, theta * 180.0 / M_PI);
    return buf;
}

void check_point(double z, double r, double theta) {
    if (!std::isfinite(z) || !std::isfinite(r) || !std::isfinite(theta) || r < 0)
        throw UsageError(point_name(z, r, theta) + ": coordinates must be finite and r >= 0");
}

}  // namespace

FixedPoint locate_in_solid(const SolidMesh& m, double z, double r, double theta) {
    check_point(z, r, theta);
    using Vec = Eigen::Vector3d;
    std::vector<Vec> pos(m.num_nodes());
    for (int a = 0; a < m.num_nodes(); ++a) pos[a] = m.nodes.row(a).transpose();
    const Vec p(r * std::cos(theta), r * std::sin(theta), z);
    auto map = [&](int e) {
        ElementMap<3> em;
        // The element's own nodes (a wedge's row is padded after its 6 or 15).
        const SolidType type = m.element_type(e);
        for (int a = 0, n = nodes_per_element(type); a < n; ++a) em.x.push_back(pos[m.elements(e, a)]);
        em.wedge = is_wedge(type);
        em.shape = [type](const Vec& xi, std::vector<double>& N, std::vector<Vec>& dN) {
            const fe::Shape3D s = fe::shape3d_at(type, xi(0), xi(1), xi(2));
            N.assign(s.N.begin(), s.N.begin() + s.n);
            dN.resize(s.n);
            for (int a = 0; a < s.n; ++a) dN[a] = Vec(s.dxi[a], s.deta[a], s.dzeta[a]);
        };
        return em;
    };
    FixedPoint fp;
    fp.z = z, fp.r = r, fp.theta = theta;
    auto nodes = [&](int e) { return m.element_node_count(e); };
    auto corners = [&](int e) { return is_wedge(m.element_type(e)) ? 6 : 8; };
    return locate<3>(m.elements, pos, p, nodes, corners, map, fp, point_name(z, r, theta));
}

FixedPoint locate_in_section(const SectionMesh& m, double z, double r, double theta) {
    check_point(z, r, theta);
    using Vec = Eigen::Vector2d;
    std::vector<Vec> pos(m.num_nodes());
    for (int a = 0; a < m.num_nodes(); ++a) pos[a] = m.nodes.row(a).transpose();
    auto map = [&](int e) {
        ElementMap<2> em;
        const fe::ElementGeometry g = mesh::element_geometry(m, e);
        for (int a = 0; a < g.n; ++a) em.x.push_back(Vec(g.z[a], g.r[a]));
        const ElementType type = m.type;
        em.shape = [type](const Vec& xi, std::vector<double>& N, std::vector<Vec>& dN) {
            const fe::Shape s = fe::shape_at(type, xi(0), xi(1));
            N.assign(s.N.begin(), s.N.begin() + s.n);
            dN.resize(s.n);
            for (int a = 0; a < s.n; ++a) dN[a] = Vec(s.dxi[a], s.deta[a]);
        };
        return em;
    };
    FixedPoint fp;
    fp.z = z, fp.r = r, fp.theta = theta;
    const int cols = static_cast<int>(m.elements.cols());
    auto nodes = [cols](int) { return cols; };
    auto corners = [](int) { return 4; };
    return locate<2>(m.elements, pos, Vec(z, r), nodes, corners, map, fp, point_name(z, r, theta));
}

FixedPoint solid_contact_point(const SolidMesh& m) {
    if (m.contact_nodes.empty()) throw DataError("the solid mesh has no contact_nodes");
    const int a = m.contact_nodes.front();
    FixedPoint fp;
    fp.z = m.nodes(a, 2);
    fp.r = std::hypot(m.nodes(a, 0), m.nodes(a, 1));
    fp.theta = m.node_theta.at(a);
    fp.nodes = {a};
    fp.weights = {1.0};
    fp.nearest_node = a;
    return fp;
}

FixedPoint section_contact_point(const SectionMesh& m) {
    if (m.contact_node < 0 || m.contact_node >= m.num_nodes()) throw DataError("the section mesh has no contact_node");
    const int a = m.contact_node;
    FixedPoint fp;
    fp.z = m.nodes(a, 0);
    fp.r = m.nodes(a, 1);
    fp.theta = 0;
    fp.nodes = {a};
    fp.weights = {1.0};
    fp.nearest_node = a;
    return fp;
}

std::string describe(const FixedPoint& p) {
    char buf[320];
    std::string where;
    if (p.element < 0 || p.nodes.size() == 1) {
        std::snprintf(buf, sizeof buf, "node %d", p.nodes.empty() ? 0 : p.nodes.front() + 1);
        where = buf;
    } else {
        std::snprintf(buf, sizeof buf, "element %d (%zu nodes)", p.element + 1, p.nodes.size());
        where = buf;
    }
    std::snprintf(buf, sizeof buf,
                  "point (z, r, theta) = (%.2f mm, %.2f mm, %.3f deg): %s %s, %.3f mm off; nearest node %d at %.3f mm",
                  1e3 * p.z, 1e3 * p.r, p.theta * 180.0 / M_PI, p.inside ? "at" : "off the mesh, taken at", where.c_str(),
                  1e3 * p.offset, p.nearest_node + 1, 1e3 * p.nearest_distance);
    return buf;
}

NodeRing node_ring(const SolidMesh& m, int node, const std::string& who) {
    if (node >= m.num_nodes() - m.axis_nodes || m.node_section.empty())
        throw UsageError(who + " is on the axis (r = 0), where no ring of nodes turns under it");
    NodeRing ring;
    const int sec = m.node_section[static_cast<size_t>(node)];
    for (int a = 0; a < m.num_nodes() - m.axis_nodes; ++a)
        if (m.node_section[static_cast<size_t>(a)] == sec) ring.nodes.push_back(a);
    std::stable_sort(ring.nodes.begin(), ring.nodes.end(), [&](int p, int q) {
        return m.node_theta[static_cast<size_t>(p)] < m.node_theta[static_cast<size_t>(q)];
    });
    const double n = static_cast<double>(ring.nodes.size());
    const double b0 = m.node_theta[static_cast<size_t>(ring.nodes.front())];
    for (size_t a = 0; a < ring.nodes.size(); ++a) {
        const double b = b0 + 2 * M_PI * static_cast<double>(a) / n;
        if (std::abs(m.node_theta[static_cast<size_t>(ring.nodes[a])] - b) > 1e-9)
            throw DataError(who + ": the ring of node " + std::to_string(node + 1) +
                            " is not equally spaced in angle (node " + std::to_string(ring.nodes[a] + 1) +
                            "): not a mesh revolved by extrude3d");
        ring.beta.push_back(b);
    }
    return ring;
}

}  // namespace ew::mesh
