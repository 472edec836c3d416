// A 3-D mesh of the solid of revolution, made by revolving a section mesh (extrude3d).
//
// Container kind "solid-mesh", SI units (m). Variables (1-based in the file, 0-based in
// memory, as for the section mesh):
//   nodes            N x 3 double, Cartesian x, y, z [m]; z is the axis of revolution
//   elements         E x 8 (H8) or E x 20 (H20) int64, the usual (Abaqus/Gmsh/VTK)
//                    corner order with positive Jacobian; H20: 8 corners, then the 12 edge
//                    nodes in VTK_QUADRATIC_HEXAHEDRON order
//   element_type     'H8' or 'H20'
//   sectors          1x1 int64: number of sectors N_s; sector k is sector 0 turned by
//                    2 pi k / N_s about z, node for node (exactly cyclic)
//   station_nodes    1x1 int64: nodes per angular station (nodes of one section ring;
//                    SolidMesh::section_nodes; not "section_nodes", which is the
//                    section's own node table below). H20: the nodes of sector k are
//                    k*(n + c) + [0, n) at theta_k (the whole section) then
//                    k*(n + c) + n + [0, c) at mid-angle (its c corner nodes, in
//                    section order); node_section/node_theta say which is which
//   node_section     N x 1 int64: the section-mesh node each 3-D node comes from
//   node_theta       N x 1 double: its angle [rad]
//   tread_nodes, flange_back_nodes  int64 columns (all 3-D nodes on those surfaces)
//   contact_nodes    int64 column: the circle of the contact point, by increasing theta
//   R0               1x1 double [m]
//   perturbation     char: '' for a perfect wheel, else the description of the
//                    non-axisymmetric perturbation applied (issue 4)
//   section_*        the section mesh it was revolved from
#pragma once
#include "io/matfile.hpp"
#include "mesh/section_mesh.hpp"

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace ew::mesh {

enum class SolidType { H8, H20 };

inline int nodes_per_element(SolidType t) { return t == SolidType::H8 ? 8 : 20; }
const char* to_string(SolidType t);

struct SolidMesh {
    SolidType type = SolidType::H8;
    Eigen::MatrixX3d nodes;                                       // (x, y, z) [m]
    Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic> elements;  // E x 8|20, 0-based
    int sectors = 0;
    int section_nodes = 0;
    std::vector<int> node_section;
    std::vector<double> node_theta;
    std::vector<int> tread_nodes, flange_back_nodes, contact_nodes;
    double R0 = 0.0;
    std::string perturbation;
    SectionMesh section;

    int num_nodes() const { return static_cast<int>(nodes.rows()); }
    int num_elements() const { return static_cast<int>(elements.rows()); }
};

void put_solid_mesh(io::MatFile& file, const SolidMesh& mesh, const std::string& prefix = "");
// Checks connectivity and sets in range, finite coordinates, positive Jacobians at the
// element centres: DataError saying what and which element otherwise.
SolidMesh get_solid_mesh(const io::MatFile& file, const std::string& prefix = "");

}  // namespace ew::mesh
