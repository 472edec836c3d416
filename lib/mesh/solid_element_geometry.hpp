// Geometry of the elements of a solid mesh, whatever their type (H8, H20, W6, W15): the
// Jacobian determinant of the isoparametric map, its minimum over the corners and the
// Gauss points, the volume. Used to validate meshes (inverted or degenerate elements) and
// to measure them; the shape functions and rules are those of fe/shape3d.hpp, so what is
// checked here is what the integrators use.
#pragma once
#include "mesh/solid_mesh.hpp"

#include <array>

namespace ew::mesh {

// The element's centre in natural coordinates: (0, 0, 0) for hexahedra, the centroid
// (1/3, 1/3, 0) of the wedges' triangle.
std::array<double, 3> element_centre(SolidType type);

// det(d(x, y, z)/d(xi, eta, zeta)) of element e at a natural point.
double element_jacobian_det(const SolidMesh& m, int e, double xi, double eta, double zeta);

// Smallest det J over the element's corners and the points of its Gauss rule: <= 0 for an
// inverted or degenerate element.
double element_min_jacobian_det(const SolidMesh& m, int e);

// Volume of element e by its Gauss rule (exact for revolved straight-sided sections).
double element_volume(const SolidMesh& m, int e);

}  // namespace ew::mesh
