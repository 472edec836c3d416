// The centrifugal prestress of Model 1: static solution K u1 = c at Omega = 1 of the
// free-free solid, and its stresses at the Gauss points (for the geometric stiffness Kg).
#pragma once
#include "fe/solid_integrators.hpp"
#include "io/matfile.hpp"
#include "mesh/solid_mesh.hpp"
#include "models/axi_matrices.hpp"

#include <Eigen/Dense>
#include <vector>

namespace ew::models {

// The six rigid motions of the nodes, columns: translations x, y, z, then rotations
// about x, y, z (about the origin), u = w x X.
Eigen::MatrixXd rigid_motions(const Eigen::MatrixX3d& nodes);

// Solves K u1 = c for the free-free solid. K has exactly the six rigid motions as null
// space and c is self-equilibrated (orthogonal to them: the resultant force and moment
// of the centrifugal load of a closed ring vanish), so fixing a minimal set of six DOFs
// (chosen on extreme nodes so that they remove exactly the rigid motions, well
// conditioned) gives a solution; its rigid part is then removed mass-orthogonally
// (R^T M u1 = 0), so the result does not depend on that choice. Supernodal Cholesky
// (CHOLMOD). NumericalError if K is singular beyond the rigid motions (a disconnected
// mesh), c is not self-equilibrated, or the residual is not small.
Eigen::VectorXd solve_centrifugal_3d(const io::SparseReal& K, const Eigen::VectorXd& c, const io::SparseReal& M,
                                     const Eigen::MatrixX3d& nodes);

// The 3n DOFs of element e gathered from the global vector u.
fe::SolidDofVector solid_element_dofs(const mesh::SolidMesh& mesh, int e, const Eigen::VectorXd& u);

// sigma(u1) at the points of fe::solid_rule() of every element.
std::vector<fe::GaussStresses> prestress3d_at_gauss_points(const mesh::SolidMesh& mesh, const Material& mat,
                                                           const Eigen::VectorXd& u1);

}  // namespace ew::models
