// Names a mode of the 3-D model (Model 1) the way the axisymmetric ones are named, so
// that the two models can be compared mode by mode: its dominant circumferential
// harmonic h (nodal diameters; signed for a travelling wave), nodal circles and family.
//
// The mesh is exactly cyclic (mesh/solid_mesh.hpp): the nodes of each section node's ring
// sit at theta_k = 2 pi k / N_s. The Cartesian field is turned into cylindrical components
// (u_r, u_t, u_z) and transformed along each ring (discrete Fourier transform over the N_s
// stations); the kinetic energy of each harmonic, weighted by lumped section masses, gives
// the dominant h and how pure the mode is. The section field of that harmonic is then
// labelled by analysis::label_axi_mode, exactly as a Model 3 mode.
// The rings come from node_section/node_theta (the mesh's structure, not its coordinates)
// and use the stations only: the H20 mid-angle nodes carry no section node the stations
// lack. A node on the axis, shared by all sectors, counts at every station (its u_z is
// pure h = 0, its lateral motion pure h = +-1). Lumped masses are HRZ (scaled diagonal),
// positive also for Q8 sections.
#pragma once
#include "analysis/labels_axi.hpp"
#include "io/matfile.hpp"
#include "mesh/solid_mesh.hpp"

#include <Eigen/Dense>
#include <complex>
#include <memory>
#include <vector>

namespace ew::analysis {

struct Fe3dModeLabel {
    // Dominant harmonic. For a complex (travelling) mode q(x) e^{-i omega t} the sign says
    // which way the wave exp(i(h theta - omega t)) travels: h > 0 towards +theta. For a
    // real (standing) mode the +h and -h contents are equal and h >= 0 is reported.
    int h = 0;
    double h_fraction = 0;     // share of the kinetic energy in harmonics +-|h| (purity, 0..1)
    double sign_fraction = 0;  // share of the +-|h| energy in the reported sign (0.5 standing, 1 pure wave;
                               // 1 for h = 0 and h = N_s / 2, where +h and -h are one harmonic)
    ModeLabel label;           // family, nodal circles, component fractions of the section field
};

// The rigid motions of a free body at rest form one cluster of zero frequencies, which the
// solver returns as any mix of h = 0 (axial translation, spin) and h = 1 (lateral
// translations, tilts). Turned into harmonic-pure vectors here, as the mirror split does for
// a wheelset's coincident modes: with S the turn of the field by one sector (node a to the
// node of its section node one sector on, its vector turned back), the symmetric part of
// X^T M S X is cos(h 2 pi / N) on harmonic h, so its eigenvectors are pure (h = 0 first),
// still M-orthonormal. X: the cluster's M-orthonormal columns.
void split_rigid_cluster(const mesh::SolidMesh& mesh, const io::SparseReal& M, Eigen::MatrixXd& X);

class Fe3dModeLabeller {
public:
    // Precomputes the ring index tables and the section's lumped (axisymmetric) mass (and,
    // for a wheelset, its parts' stiffness: `material`). DataError if the mesh is not
    // exactly cyclic.
    Fe3dModeLabeller(const mesh::SolidMesh& mesh, const models::Material& material);
    ~Fe3dModeLabeller();
    Fe3dModeLabeller(Fe3dModeLabeller&&) noexcept;

    // x: Cartesian DOFs 3a + {x, y, z}, real part and imaginary part (xi empty or zero for
    // a real mode). freq_hz decides Rigid (|freq| < rigid_hz) as for the axi labels.
    Fe3dModeLabel label(const Eigen::VectorXd& xr, const Eigen::VectorXd& xi, double freq_hz, double rigid_hz) const;

    // The share of the shape's kinetic energy (the lumped section masses above) in each
    // harmonic row j = h mod N_s of the ring transform (content exp(i h theta)), summing to 1
    // (all zeros for a zero shape). What a fixed observer sees of a rotating-frame root
    // (analysis/harmonic_content.hpp).
    Eigen::VectorXd energy_by_harmonic(const Eigen::VectorXd& xr, const Eigen::VectorXd& xi) const;
    int sectors() const;

    // A wheelset's parts on the section (null for a single wheel), and the mirror image of
    // every 3-D node about the mid-plane: the node of the mirrored section node at the same
    // angle (for split_mirror_clusters; empty for a single wheel).
    const WheelsetParts* wheelset() const;
    const std::vector<int>& mirror() const;

private:
    // The ring transform of a shape (cylindrical components, one FFT per ring; row h mod N)
    // and the lumped kinetic energy of each of its rows.
    Eigen::MatrixXcd ring_transform(const Eigen::VectorXd& xr, const Eigen::VectorXd& xi) const;
    Eigen::VectorXd row_energy(const Eigen::MatrixXcd& F) const;
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace ew::analysis
