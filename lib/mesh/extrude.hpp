// Revolving a section mesh into a solid mesh (Model 1's geometry).
#pragma once
#include "mesh/section_mesh.hpp"
#include "mesh/solid_mesh.hpp"

namespace ew::mesh {

// Revolves `section` about z into `sectors` equal sectors: Q4 -> H8, Q8 -> H20 (H20 adds
// a station at mid-angle carrying the section's corner nodes only). Node numbering is
// station by station (theta_k = 2 pi k / sectors), so that sector k is sector 0 turned by
// 2 pi k / sectors node for node. Section (z, r) maps to (x, y, z) = (r cos t, r sin t, z).
// A section that reaches the axis (r <= 1e-12 max r; a wheelset): each section node on the
// axis becomes one node on it, shared by every sector and numbered after all the
// stations' nodes (section order); each section element with an edge on the axis becomes
// a wedge in every sector (Q4 -> W6, Q8 -> W15; solid_mesh.hpp gives the node order).
// A section without nodes on the axis is numbered exactly as it always was.
// DataError naming the section element if one touches the axis at a single corner, at
// two opposite ones, or has a Q8 mid-side on the axis off its axis edge (or off the
// axis on it); DataError if a node has r < 0; UsageError if sectors < 3.
SolidMesh revolve(const SectionMesh& section, int sectors);

}  // namespace ew::mesh
