#include "fe/shape3d.hpp"

#include "core/errors.hpp"
#include "fe/quadrature.hpp"

#include <cmath>
#include <sstream>

namespace ew::fe {
namespace {

constexpr double kCorner[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                  {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
constexpr double kEdge[12][3] = {{0, -1, -1}, {1, 0, -1}, {0, 1, -1}, {-1, 0, -1}, {0, -1, 1}, {1, 0, 1},
                                 {0, 1, 1},   {-1, 0, 1}, {-1, -1, 0}, {1, -1, 0}, {1, 1, 0},  {-1, 1, 0}};

std::vector<Point3D> make_rule(int n) {
    const Rule1D& r = gauss_legendre(n);
    std::vector<Point3D> p;
    for (int k = 0; k < n; ++k)
        for (int j = 0; j < n; ++j)
            for (int i = 0; i < n; ++i) p.push_back({r.x[i], r.x[j], r.x[k], r.w[i] * r.w[j] * r.w[k]});
    return p;
}

std::vector<Shape3D> tabulate(mesh::SolidType t) {
    std::vector<Shape3D> s;
    for (const auto& p : solid_rule(t)) s.push_back(shape3d_at(t, p.xi, p.eta, p.zeta));
    return s;
}

}  // namespace

std::array<double, 3> solid_node_coordinates(mesh::SolidType type, int a) {
    const int n = mesh::nodes_per_element(type);
    if (a < 0 || a >= n) throw UsageError("solid_node_coordinates: local node " + std::to_string(a) + " out of range");
    if (a < 8) return {kCorner[a][0], kCorner[a][1], kCorner[a][2]};
    return {kEdge[a - 8][0], kEdge[a - 8][1], kEdge[a - 8][2]};
}

Shape3D shape3d_at(mesh::SolidType type, double xi, double eta, double zeta) {
    Shape3D s;
    if (type == mesh::SolidType::H8) {
        s.n = 8;
        for (int a = 0; a < 8; ++a) {
            const double xa = kCorner[a][0], ea = kCorner[a][1], za = kCorner[a][2];
            const double p = 1 + xa * xi, q = 1 + ea * eta, r = 1 + za * zeta;
            s.N[a] = 0.125 * p * q * r;
            s.dxi[a] = 0.125 * xa * q * r;
            s.deta[a] = 0.125 * ea * p * r;
            s.dzeta[a] = 0.125 * za * p * q;
        }
        return s;
    }
    s.n = 20;
    for (int a = 0; a < 8; ++a) {
        const double xa = kCorner[a][0], ea = kCorner[a][1], za = kCorner[a][2];
        const double p = 1 + xa * xi, q = 1 + ea * eta, r = 1 + za * zeta;
        const double t = xa * xi + ea * eta + za * zeta - 2;
        s.N[a] = 0.125 * p * q * r * t;
        s.dxi[a] = 0.125 * xa * q * r * (t + p);
        s.deta[a] = 0.125 * ea * p * r * (t + q);
        s.dzeta[a] = 0.125 * za * p * q * (t + r);
    }
    for (int m = 0; m < 12; ++m) {
        const int a = 8 + m;
        const double xa = kEdge[m][0], ea = kEdge[m][1], za = kEdge[m][2];
        if (xa == 0) {
            const double q = 1 + ea * eta, r = 1 + za * zeta, b = 1 - xi * xi;
            s.N[a] = 0.25 * b * q * r;
            s.dxi[a] = -0.5 * xi * q * r;
            s.deta[a] = 0.25 * ea * b * r;
            s.dzeta[a] = 0.25 * za * b * q;
        } else if (ea == 0) {
            const double p = 1 + xa * xi, r = 1 + za * zeta, b = 1 - eta * eta;
            s.N[a] = 0.25 * p * b * r;
            s.dxi[a] = 0.25 * xa * b * r;
            s.deta[a] = -0.5 * eta * p * r;
            s.dzeta[a] = 0.25 * za * p * b;
        } else {
            const double p = 1 + xa * xi, q = 1 + ea * eta, b = 1 - zeta * zeta;
            s.N[a] = 0.25 * p * q * b;
            s.dxi[a] = 0.25 * xa * q * b;
            s.deta[a] = 0.25 * ea * p * b;
            s.dzeta[a] = -0.5 * zeta * p * q;
        }
    }
    return s;
}

int solid_gauss_points_per_direction(mesh::SolidType type) { return type == mesh::SolidType::H8 ? 2 : 3; }

const std::vector<Point3D>& solid_rule(mesh::SolidType type) {
    static const std::vector<Point3D> h8 = make_rule(2), h20 = make_rule(3);
    return type == mesh::SolidType::H8 ? h8 : h20;
}

const std::vector<Shape3D>& solid_rule_shapes(mesh::SolidType type) {
    static const std::vector<Shape3D> h8 = tabulate(mesh::SolidType::H8), h20 = tabulate(mesh::SolidType::H20);
    return type == mesh::SolidType::H8 ? h8 : h20;
}

SolidGeometry solid_geometry(const mesh::SolidMesh& m, int element) {
    SolidGeometry g;
    g.type = m.type;
    g.n = mesh::nodes_per_element(m.type);
    if (element < 0 || element >= m.num_elements() || m.elements.cols() != g.n)
        throw UsageError("solid_geometry: element " + std::to_string(element) + " out of range");
    for (int a = 0; a < g.n; ++a) {
        const int node = m.elements(element, a);
        g.x[a] = m.nodes(node, 0);
        g.y[a] = m.nodes(node, 1);
        g.z[a] = m.nodes(node, 2);
    }
    return g;
}

MappedShape3D map_shape3d(const SolidGeometry& g, const Shape3D& s, int element) {
    // J(i, j) = d x_j / d xi_i; gradients solve J (dN/dx) = (dN/dxi).
    double J[3][3] = {};
    MappedShape3D m;
    m.n = g.n;
    for (int a = 0; a < g.n; ++a) {
        const double d[3] = {s.dxi[a], s.deta[a], s.dzeta[a]};
        for (int i = 0; i < 3; ++i) {
            J[i][0] += d[i] * g.x[a];
            J[i][1] += d[i] * g.y[a];
            J[i][2] += d[i] * g.z[a];
        }
        m.N[a] = s.N[a];
        m.x += s.N[a] * g.x[a];
        m.y += s.N[a] * g.y[a];
        m.z += s.N[a] * g.z[a];
    }
    // Inverse by cofactors: C(i, j) is the cofactor of J(i, j); J^{-1} = C^T / det.
    double C[3][3];
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
            const int i1 = (i + 1) % 3, i2 = (i + 2) % 3, j1 = (j + 1) % 3, j2 = (j + 2) % 3;
            C[i][j] = J[i1][j1] * J[i2][j2] - J[i1][j2] * J[i2][j1];
        }
    const double det = J[0][0] * C[0][0] + J[0][1] * C[0][1] + J[0][2] * C[0][2];
    if (!(det > 0)) {
        std::ostringstream msg;
        msg << "solid element";
        if (element >= 0) msg << " " << element + 1;
        msg << " is inverted or degenerate (Jacobian determinant " << det << ")";
        throw DataError(msg.str());
    }
    m.detJ = det;
    const double inv = 1.0 / det;
    for (int a = 0; a < g.n; ++a) {
        const double d[3] = {s.dxi[a], s.deta[a], s.dzeta[a]};
        // dN/dx_j = sum_i (J^{-1})(j, i) d_i = sum_i C(i, j) d_i / det.
        m.dx[a] = (C[0][0] * d[0] + C[1][0] * d[1] + C[2][0] * d[2]) * inv;
        m.dy[a] = (C[0][1] * d[0] + C[1][1] * d[1] + C[2][1] * d[2]) * inv;
        m.dz[a] = (C[0][2] * d[0] + C[1][2] * d[1] + C[2][2] * d[2]) * inv;
    }
    return m;
}

MappedShape3D map_shape3d(const SolidGeometry& g, double xi, double eta, double zeta, int element) {
    return map_shape3d(g, shape3d_at(g.type, xi, eta, zeta), element);
}

}  // namespace ew::fe
