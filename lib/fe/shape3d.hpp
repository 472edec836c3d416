// Three-dimensional isoparametric hexahedra of the solid mesh (Model 1): H8 trilinear and
// H20 serendipity. Natural coordinates (xi, eta, zeta) in [-1, 1]^3; node order as in
// mesh/solid_mesh.hpp (VTK/Abaqus: corners of the face zeta = -1 counter-clockwise from
// (-1,-1,-1), then those of zeta = +1; H20 then the mid-edge nodes of the edges 0-1, 1-2,
// 2-3, 3-0, 4-5, 5-6, 6-7, 7-4, 0-4, 1-5, 2-6, 3-7).
#pragma once
#include "mesh/solid_mesh.hpp"

#include <array>
#include <vector>

namespace ew::fe {

constexpr int kMaxSolidNodes = 20;

struct Shape3D {
    int n = 0;
    std::array<double, kMaxSolidNodes> N{}, dxi{}, deta{}, dzeta{};
};

// Values and natural derivatives at (xi, eta, zeta).
Shape3D shape3d_at(mesh::SolidType type, double xi, double eta, double zeta);

// Natural coordinates of local node a.
std::array<double, 3> solid_node_coordinates(mesh::SolidType type, int a);

struct Point3D {
    double xi, eta, zeta, w;
};

// Full Gauss rule of the element type: 2x2x2 for H8, 3x3x3 for H20 (exact for the mass
// of an undistorted element); xi fastest, then eta, then zeta. Built once.
int solid_gauss_points_per_direction(mesh::SolidType type);
const std::vector<Point3D>& solid_rule(mesh::SolidType type);
// shape3d_at() at every point of solid_rule(type), in the same order (tabulated once).
const std::vector<Shape3D>& solid_rule_shapes(mesh::SolidType type);

// The element's node coordinates.
struct SolidGeometry {
    mesh::SolidType type = mesh::SolidType::H8;
    int n = 0;
    std::array<double, kMaxSolidNodes> x{}, y{}, z{};
};

SolidGeometry solid_geometry(const mesh::SolidMesh& m, int element);

// Shape functions mapped to the element at one point: Cartesian gradients, the point
// and the Jacobian determinant of (xi, eta, zeta) -> (x, y, z).
struct MappedShape3D {
    int n = 0;
    std::array<double, kMaxSolidNodes> N{}, dx{}, dy{}, dz{};
    double x = 0, y = 0, z = 0, detJ = 0;
};

// DataError if detJ <= 0 there (inverted or degenerate element); `element` only names it.
MappedShape3D map_shape3d(const SolidGeometry& g, const Shape3D& s, int element = -1);
MappedShape3D map_shape3d(const SolidGeometry& g, double xi, double eta, double zeta, int element = -1);

}  // namespace ew::fe
