// Unit loads at a point fixed in space of a 3-D mesh, in cylindrical directions there:
// the Cartesian nodal vectors (DOFs 3a + {x, y, z}) of a unit force along r, t and z.
#pragma once
#include "mesh/fixed_point.hpp"

#include <Eigen/Dense>

namespace ew::response {

// n x 3: columns radial (cos, sin, 0), tangential (-sin, cos, 0), axial (0, 0, 1) at the
// point's theta, weighted by its shape functions.
Eigen::MatrixXd fe3d_point_vectors(const mesh::FixedPoint& p, Eigen::Index n);

}  // namespace ew::response
