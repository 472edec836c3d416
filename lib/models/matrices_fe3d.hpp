// Model 1 (3-D Eulerian finite elements) matrices, Cartesian nodal components.
//
// DOFs node-major: dof 3a + {0,1,2} = (u_x, u_y, u_z) of node a of the solid mesh; z is
// the axis of rotation. Equation of motion (docs/formulation.md §5; real):
//   M q'' + 2 Omega G q' + (K + Omega^2 Ks) q = Omega^2 c
//
// Container kind "fe3d-matrices", SI units. Variables:
//   M    int rho N^T N dV                                           [kg]
//   K    linear isotropic elastic stiffness                         [N/m]
//   G    int rho N^T d_theta N dV, d_theta = -y d/dx + x d/dy: its    [kg]
//        skew part, exactly skew (the symmetric part vanishes in the continuum and
//        is a quadrature error on curved H20)
//   B1   int rho N^T (x d/dx + y d/dy) N dV (not symmetric)         [kg]
//   B2   int rho (d_theta N)^T (d_theta N) dV                       [kg]
//   Kg   initial-stress stiffness of sigma(u1), at Omega = 1        [kg]
//   Ks   the stiffening chosen: Kg - B2 | B1 - B2 | -B2             [kg]
//   c    centrifugal load at Omega = 1, int rho N^T (x, y, 0) dV     [kg m]
//   u1   K u1 = c, rigid motions removed (mass-orthogonal to them) [m s^2]
//   stiffening 'prestress' | 'paper' | 'none'
//   asymmetry  '' (perfect wheel), or for a perturbed mesh the model its imperfection is
//              meant for (docs/rotating-frame.md): 'rotating' (turns with the wheel: the
//              rotating frame only; the Eulerian G, B2, Ks are written but not used) or
//              'stationary' (the frozen-geometry Eulerian model: an asymmetry that stands
//              still while the material flows through it)
//   E, nu, rho  material
//   mesh_*  the solid mesh (see mesh/solid_mesh.hpp)
// M, G, B1, B2, Kg, Ks act on each component alike (block k_ab I_3 per node pair).
#pragma once
#include "io/matfile.hpp"
#include "mesh/solid_mesh.hpp"
#include "models/matrices_axi.hpp"

namespace ew::models {

struct Fe3dMatrices {
    mesh::SolidMesh mesh;
    Material material;
    Stiffening stiffening = Stiffening::Prestress;
    std::string asymmetry;  // "", "rotating" or "stationary" (see above)
    io::SparseReal M, K, G, B1, B2, Kg, Ks;
    Eigen::VectorXd c, u1;
};

void put_fe3d_matrices(io::MatFile& file, const Fe3dMatrices& m);
// The same, releasing each matrix of `m` once it is in `file` (at the paper's size this
// keeps one copy of the matrices in memory instead of two).
void put_fe3d_matrices(io::MatFile& file, Fe3dMatrices&& m);
Fe3dMatrices get_fe3d_matrices(const io::MatFile& file);  // checks sizes and values: DataError
// The same into `m`: Eigen 3.4's sparse matrices have no move constructor, so a returned
// Fe3dMatrices moved into another object (a models::Matrices) copies all seven matrices.
void read_fe3d_matrices(const io::MatFile& file, Fe3dMatrices& m);

// UsageError unless the matrices may be solved in `frame` ("fixed": the Eulerian model;
// "rotating"): a perturbed wheel's asymmetry turns with it (the rotating frame) or stands
// still (the fixed frame); `what` names the use in the message.
void require_frame(const std::string& asymmetry, const std::string& frame, const std::string& what);
// The checks of get_fe3d_matrices on `asymmetry` against the mesh's perturbation (also
// for the modal matrices, which carry it on); `where` names the file kind.
void check_asymmetry(const std::string& asymmetry, const mesh::SolidMesh& mesh, const std::string& where);

}  // namespace ew::models
