// Revolving a section mesh into a solid mesh (Model 1's geometry).
#pragma once
#include "mesh/section_mesh.hpp"
#include "mesh/solid_mesh.hpp"

namespace ew::mesh {

// Revolves `section` about z into `sectors` equal sectors: Q4 -> H8, Q8 -> H20 (H20 adds
// a station at mid-angle carrying the section's corner nodes only). Node numbering is
// station by station (theta_k = 2 pi k / sectors), so that sector k is sector 0 turned by
// 2 pi k / sectors node for node. Section (z, r) maps to (x, y, z) = (r cos t, r sin t, z).
// DataError if the section touches the axis (r = 0: wheelsets are not supported yet);
// UsageError if sectors < 3.
SolidMesh revolve(const SectionMesh& section, int sectors);

}  // namespace ew::mesh
