// A point fixed in space (the Eulerian frame) located on a mesh of the wheel: which nodes
// and weights give the displacement there, u_P = sum_a w_a u_a.
//
// The 3-D mesh does not turn in the Eulerian models, so a point fixed in space (the
// contact point) is a fixed place of the mesh. Inside an element the weights are the
// element's shape functions at the point (inverse isoparametric map). A point just off the
// mesh (e.g. on the true tread between two angular stations, outside the chord of an H8
// face) is taken at the nearest point of the nearest element, provided it is within one
// element size of a node; farther than that is a UsageError (it is not on this wheel).
#pragma once
#include "mesh/section_mesh.hpp"
#include "mesh/solid_mesh.hpp"

#include <string>
#include <vector>

namespace ew::mesh {

struct FixedPoint {
    double z = 0, r = 0, theta = 0;  // the point asked for [m, m, rad]
    std::vector<int> nodes;          // nodes carrying it (0-based)
    std::vector<double> weights;     // u_P = sum weights[k] u(nodes[k]); they sum to 1
    int element = -1;                // the element used, -1 when the point is a node
    bool inside = true;              // false: off the mesh, taken at the nearest point found
    double offset = 0;               // distance from the point asked for to the point used [m]
    int nearest_node = -1;
    double nearest_distance = 0;  // [m]
    double element_size = 0;      // largest corner distance of the elements at nearest_node [m]
};

// (z, r, theta) in the 3-D mesh (Cartesian x = r cos theta, y = r sin theta).
FixedPoint locate_in_solid(const SolidMesh& m, double z, double r, double theta);
// (z, r) in the section; theta is only carried (Model 3 puts it in exp(i h theta)).
FixedPoint locate_in_section(const SectionMesh& m, double z, double r, double theta);

// The nominal contact point: the first node of contact_nodes (the taping line at the
// smallest angle of the contact circle, theta = 0 for an extruded mesh); DataError if the
// mesh has no contact nodes.
FixedPoint solid_contact_point(const SolidMesh& m);
FixedPoint section_contact_point(const SectionMesh& m);

// One line for -v: the point, the element or node used, the nearest node and its distance.
std::string describe(const FixedPoint& p);

// The ring of 3-D nodes that node `node` lies on (the nodes of its section node), by angle,
// equally spaced: beta_a = beta_0 + 2 pi a / Nr. What turns under a point fixed in space as the
// wheel rotates (frf --frame rotating, orbits of rotating-frame roots). `who` starts the
// messages: UsageError on the axis (no ring), DataError for a ring not equally spaced.
struct NodeRing {
    std::vector<int> nodes;
    std::vector<double> beta;
};
NodeRing node_ring(const SolidMesh& m, int node, const std::string& who);

}  // namespace ew::mesh
