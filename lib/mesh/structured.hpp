// A structured mesh of the rectangle z0..z1 x r0..r1 of the section: the test bench of
// every model (annuli, disks, rings), and a quick section for users without a profile.
#pragma once
#include "mesh/section_mesh.hpp"

namespace ew::mesh {

struct Rectangle {
    double z0 = 0, z1 = 0, r0 = 0, r1 = 0;  // [m]
};

// nz x nr elements, equally spaced. Nodes are numbered row by row (z fastest, then r).
// Tags: tread_nodes = nodes on r = r1 ordered by decreasing z (field side, large z,
// first); flange_back_nodes = nodes on z = z0 by increasing r; contact_node = the node on
// r = r1 nearest the middle z (the smaller z on a tie); R0 = r1; profile = the rectangle,
// counter-clockwise in (z, r). UsageError on an empty or inverted rectangle, r0 < 0,
// nz or nr < 1.
SectionMesh structured_rectangle(const Rectangle& rect, int nz, int nr, ElementType type);

}  // namespace ew::mesh
