// The wheelset's own names for its modes (Thompson, Railway Noise and Vibration, ch. 5):
// axle bending (h = 1), axle torsion (h = 0, the wheels turning through the axle) and, for
// every mode, whether the two wheels move mirror-symmetrically about the mid-plane or
// anti-symmetrically.
//
// The section mesh of a wheelset is one merged solid: which node belongs to the axle and
// which to a wheel is derived from its geometry alone (no wheelset file is needed):
//   1. bottleneck radius r_b: the largest r at which the material above r no longer joins
//      the two contact nodes (nodes added by decreasing r, joined along element edges,
//      until the two contacts meet): the axle body radius for a plain axle.
//   2. W_k: the nodes above r_b joined to contact node k: wheel k with the exposed ends of
//      its seat (a hub must lie strictly on its seat, geometry/wheelset.cpp), whose step
//      faces are W_k's axial extremes.
//   3. seat radius r_s,k: the smaller of the largest radii of W_k's nodes on its two
//      extreme faces (the tops of the seat steps, the hub bore radius).
//   4. wheel k: the nodes of W_k above r_s,k;
//   5. a brake disc: each other component of the nodes above r_b (joined to neither contact);
// everything else is the axle.
#pragma once
#include "io/matfile.hpp"
#include "io/mode_table.hpp"
#include "mesh/section_mesh.hpp"
#include "models/matrices_axi.hpp"

#include <Eigen/Dense>
#include <vector>

namespace ew::analysis {

// The wheels' parity is part of every modes container's vocabulary (io/mode_table.hpp).
using io::kWheelsNames;
using io::to_string;
using io::Wheels;

struct WheelsetParts {
    std::vector<int> part;    // per node: 0 axle, 1 wheel 1, 2 wheel 2, 3 a brake disc
    std::vector<int> disc;    // per node: which disc, 0 the nearest wheel 1 (-1 off the discs)
    std::vector<int> mirror;  // per node: the node at (2 z_mid - z, r)
    double z_mid = 0;         // mid-plane, halfway between the two contact nodes [m]
    double bottleneck_radius = 0;
    double seat_radius[2] = {0, 0};  // [m]
};

// DataError when the mesh is not a wheelset, not mirror-symmetric about z_mid (node
// numbers named), or a wheel cannot be separated from the axle.
WheelsetParts wheelset_parts(const mesh::SectionMesh& mesh);

// The lower triangle of the elastic stiffness of harmonic h (real form, the section's 3
// DOFs per node) assembled over each part's elements: owner[e] in 0..parts-1.
std::vector<io::SparseReal> part_stiffness(const mesh::SectionMesh& mesh, const models::Material& material, int h,
                                           const std::vector<int>& owner, int parts);
// x^T K x from the lower triangle of a symmetric K (twice the strain energy).
double strain_energy(const io::SparseReal& lower, const Eigen::VectorXd& x);

// The elastic stiffness of harmonics 0 and 1 split between the axle's elements and the
// wheels' (an element is a wheel's when any of its nodes is: the hub's elements on the
// seat). Kinetic energy cannot tell an axle mode from a wheel mode the axle follows (the
// wheel's (1, 0) axial mode, the rim rocking on the web, moves the light axle a lot); the
// strain energy says which part is being deformed. Only the ratio is used, so E cancels;
// Poisson's ratio does not. Harmonics >= 2 do not move the axle as a beam: none is kept.
struct WheelsetStiffness {
    // [h], real form, the section's 3 DOFs per node; lower triangles (the matrices are
    // symmetric: x^T K x from half the entries).
    io::SparseReal axle[2], discs[2], wheels[2];
};
WheelsetStiffness wheelset_stiffness(const WheelsetParts& parts, const mesh::SectionMesh& mesh,
                                     const models::Material& material);

// What label_axi_mode needs beyond the family: shares of the (lumped) kinetic energy, of
// the strain energy (h <= 1) and the wheels' mirror correlation.
struct WheelsetShares {
    double axle = 0;                     // axle's share of the kinetic energy
    double axle_strain = 0;              // axle's (shaft's) share of the strain energy (h <= 1; 0 otherwise)
    double disc_strain = 0;              // the brake discs' share of it (h <= 1; 0 otherwise)
    double strain = 0;                   // x^T K_h x of the whole (h <= 1; 0 otherwise)
    double rigid_wheels = 0;             // share of the wheels' energy in their rigid-body motion of harmonic h
    double correlation = 0;              // <wheel 1, mirror of wheel 2> / (|wheel 1| |wheel 2|), in [-1, 1]
    double wheel_energy[3] = {0, 0, 0};  // the wheels' kinetic energy per component (r, theta, z)
    double disc_energy[3] = {0, 0, 0};   // the brake discs' (lumped, any scale: for comparisons)
    Wheels wheels = Wheels::Mixed;
};
// `x`: real-form vector of harmonic h (V_r, V_t, V_z per node), `lumped`: nodal masses.
// Rigid motions of a wheel in that form (u_r = V_r cos h theta, u_t = -V_t sin h theta,
// u_z = V_z cos h theta): h = 0 turning (0, r, 0) and axial shift (0, 0, 1); h = 1 the
// lateral shift (1, 1, 0) and the tilt about a diameter (z, z, -r); none for h >= 2.
// Mirror z -> 2 z_mid - z keeps V_r and V_t and flips V_z.
WheelsetShares wheelset_shares(const WheelsetParts& parts, const WheelsetStiffness& stiffness, const mesh::SectionMesh& mesh,
                               const Eigen::VectorXd& lumped, const Eigen::VectorXd& x, int h);

// The rules of label_axi_mode for a wheelset's families (documented there). The strain
// threshold sits in the gap the built-in wheelset's h = 1 modes below 3 kHz leave (axle
// shares up to 0.49 for the wheels' modes, 0.59 and up for the axle's, at 20 and 30 mm).
inline constexpr double kAxleStrainShare = 0.55, kRigidWheelShare = 0.9, kParityCorrelation = 0.5;

// One cluster: the M-orthonormal columns X (any basis of one eigenvalue's space) turned
// into mirror-parity vectors, symmetric first, still M-orthonormal; a cluster already of
// one parity each is only ordered. Real (modes at rest) or complex (roots at speed)
// shapes, Eigen::MatrixXd or Eigen::MatrixXcd; `mirror` as below.
template <class Matrix>
void split_mirror_cluster(const std::vector<int>& mirror, const io::SparseReal& M, Matrix& X);

// Eigenvectors of a mirror-symmetric problem whose frequencies coincide (the two wheels'
// h >= 2 modes barely couple through the axle: their split is below round-off) are any mix
// of the symmetric and antisymmetric ones. Rotates each cluster of columns of X whose
// eigenvalues agree within rel_tol into mirror-parity vectors (symmetric first), keeping
// them M-orthonormal; columns with a distinct eigenvalue are untouched. `mirror`: the
// mirror image of each node, whose DOFs are 3a + {0, 1, 2} with the axial one last (the
// section's V_z, the solid's u_z: the one the mirror flips): WheelsetParts::mirror for a
// section, fe3d_mirror for its 3-D mesh.
void split_mirror_clusters(const std::vector<int>& mirror, const io::SparseReal& M, const Eigen::VectorXd& lambda,
                           Eigen::MatrixXd& X, double rel_tol = 1e-6);

}  // namespace ew::analysis
