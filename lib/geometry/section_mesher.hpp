// Meshes a validated section profile with quadrilaterals: CGAL constrained Delaunay
// refinement into triangles (min angle ~20.7 deg), each triangle split into three quads
// (edge midpoints + centroid), which keeps the mesh conforming and all-quad.
// A section reaching the axis (r = 0) has a structured strip of rectangles along each run
// on the axis, r_s = min(2 size, half the smallest radius of the other vertices) high, in
// rows no higher than `size`, whose columns are the triangulated part's nodes on r = r_s:
// every element touching the axis does so along a whole edge (so it revolves into wedges).
#pragma once
#include "geometry/profile.hpp"
#include "mesh/section_mesh.hpp"

#include <string>
#include <vector>

namespace ew::geometry {

// Default target quad edge length [mm]: on paper853 it gives 345 Q4 nodes (1035 DOF, 294
// elements), close to the paper's 1026-DOF section (test_section_mesher checks the count).
inline constexpr double kDefaultSizeMm = 18.5;

struct MeshOptions {
    double size = kDefaultSizeMm * 1e-3;  // target quad edge length [m]
    mesh::ElementType type = mesh::ElementType::Q4;
};

struct MeshReport {
    int triangles = 0;
    double min_angle_deg = 0.0, min_scaled_jacobian = 0.0;
    // The polygon actually meshed [m]: the profile with curves re-sampled at the mesh
    // spacing (its vertices lie on the profile). Element areas sum to its area.
    std::vector<Point> boundary;
};

// Deterministic: nodes sorted along the longer side of the bounding box, then the other
// coordinate; elements in CGAL's (single-threaded, deterministic) face order.
// NumericalError naming the element if one is inverted or degenerate. DataError naming the
// vertex when an edge leaves the axis other than at constant z (the strip needs end faces).
mesh::SectionMesh mesh_section(const Profile& p, const MeshOptions& opt, MeshReport* report = nullptr);

}  // namespace ew::geometry
