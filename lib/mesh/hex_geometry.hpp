// Hexahedral element geometry (H8 trilinear, H20 serendipity) at a reference point: just
// enough to check orientation and measure volumes of solid meshes. The element
// integrators of the 3-D model live in lib/fe/.
//
// Reference cube [-1, 1]^3; node order as in solid_mesh.hpp (VTK/Abaqus: corners 0-3 at
// zeta = -1 counter-clockwise seen from +zeta, 4-7 above them; H20 edge nodes 8-11 on the
// bottom edges 0-1, 1-2, 2-3, 3-0, 12-15 on the top edges, 16-19 on the vertical edges).
// The element functions below hand a mesh's wedges to mesh/solid_element_geometry.hpp,
// which measures every element type the same way; new code should call that directly.
#pragma once
#include "mesh/solid_mesh.hpp"

#include <Eigen/Dense>

namespace ew::mesh {

// Reference coordinates of the nodes of an H8 (first 8 rows) or H20 element.
const Eigen::Matrix<double, 20, 3>& hex_reference_nodes();

// Shape functions N (npe) and their reference derivatives dN (npe x 3) at (xi, eta, zeta).
void hex_shape(SolidType type, double xi, double eta, double zeta, Eigen::VectorXd& N, Eigen::MatrixX3d& dN);

// det(d(x, y, z)/d(xi, eta, zeta)) of element e of `m` at a reference point.
double hex_jacobian_det(const SolidMesh& m, int e, double xi, double eta, double zeta);

// Smallest det J over the element's corners and its Gauss points (2^3 for H8, 3^3 for
// H20): <= 0 for an inverted or degenerate element.
double hex_min_jacobian_det(const SolidMesh& m, int e);

// Volume of element e by Gauss quadrature (2^3 points for H8, 3^3 for H20: exact for
// meshes of revolved straight-sided sections).
double hex_volume(const SolidMesh& m, int e);

}  // namespace ew::mesh
