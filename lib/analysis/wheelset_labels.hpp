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
//   4. wheel k: the nodes of W_k above r_s,k; everything else is the axle (with any disc
//      on it: a disc is axle-mounted, it turns and bends with the axle).
#pragma once
#include "io/matfile.hpp"
#include "mesh/section_mesh.hpp"

#include <Eigen/Dense>
#include <vector>

namespace ew::analysis {

enum class Wheels { None = 0, Symmetric = 1, Antisymmetric = 2, Mixed = 3 };
const char* to_string(Wheels w);
inline constexpr const char* kWheelsNames = "none,symmetric,antisymmetric,mixed";

struct WheelsetParts {
    std::vector<int> part;    // per node: 0 axle (and discs), 1 wheel 1, 2 wheel 2
    std::vector<int> mirror;  // per node: the node at (2 z_mid - z, r)
    double z_mid = 0;         // mid-plane, halfway between the two contact nodes [m]
    double bottleneck_radius = 0;
    double seat_radius[2] = {0, 0};  // [m]
};

// DataError when the mesh is not a wheelset, not mirror-symmetric about z_mid (node
// numbers named), or a wheel cannot be separated from the axle.
WheelsetParts wheelset_parts(const mesh::SectionMesh& mesh);

// What label_axi_mode needs beyond the family: shares of the (lumped) kinetic energy and
// the wheels' mirror correlation.
struct WheelsetShares {
    double axle = 0;          // axle's share of the whole
    double rigid_wheels = 0;  // share of the wheels' energy in their rigid-body motion of harmonic h
    double correlation = 0;   // <wheel 1, mirror of wheel 2> / (|wheel 1| |wheel 2|), in [-1, 1]
    Wheels wheels = Wheels::Mixed;
};
// `x`: real-form vector of harmonic h (V_r, V_t, V_z per node), `lumped`: nodal masses.
// Rigid motions of a wheel in that form (u_r = V_r cos h theta, u_t = -V_t sin h theta,
// u_z = V_z cos h theta): h = 0 turning (0, r, 0) and axial shift (0, 0, 1); h = 1 the
// lateral shift (1, 1, 0) and the tilt about a diameter (z, z, -r); none for h >= 2.
// Mirror z -> 2 z_mid - z keeps V_r and V_t and flips V_z.
WheelsetShares wheelset_shares(const WheelsetParts& parts, const mesh::SectionMesh& mesh,
                               const Eigen::VectorXd& lumped, const Eigen::VectorXd& x, int h);

// The rules of label_axi_mode for a wheelset's new families (documented there).
inline constexpr double kAxleShare = 0.5, kRigidWheelShare = 0.9, kParityCorrelation = 0.5;

// Eigenvectors of a mirror-symmetric problem whose frequencies coincide (the two wheels'
// h >= 2 modes barely couple through the axle: their split is below round-off) are any mix
// of the symmetric and antisymmetric ones. Rotates each cluster of columns of X whose
// eigenvalues agree within rel_tol into mirror-parity vectors (symmetric first), keeping
// them M-orthonormal; columns with a distinct eigenvalue are untouched.
void split_mirror_clusters(const WheelsetParts& parts, const io::SparseReal& M, const Eigen::VectorXd& lambda,
                           Eigen::MatrixXd& X, double rel_tol = 1e-6);

}  // namespace ew::analysis
