// Model 3's receptance machinery for one harmonic, shared by frf (the response at a point)
// and by consumers that need the whole section's field (rolling noise: the wheel's surface
// velocity). One harmonic h >= 0 on its Ritz basis Psi: the non-rotating modes below the
// basis' top plus the static responses to unit loads at the points (frf.hpp), M-orthonormal
// and K-diagonal. The field of signed harmonic sigma h under a force f (r, t, z) at the
// force point is Psi x with x = reduced_coordinates(...) f, real form (V_r, V_t, V_z per
// node); the physical wave is that field times e^{i sigma h theta}.
#pragma once
#include "io/matfile.hpp"
#include "io/mode_table.hpp"
#include "models/matrices_axi.hpp"
#include "response/damping.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <vector>

namespace ew::response {

struct AxiHarmonic {
    int h = 0;
    Eigen::VectorXd w2;      // Ritz omega_j^2: the reduced K is diag(w2)
    Eigen::VectorXd eta;     // modal loss factor of each Ritz mode (0 rigid)
    Eigen::MatrixXd Kt, G;   // Psi^T (K + Omega^2 Ks) Psi, Psi^T Gs Psi
    Eigen::MatrixXd Bf, Br;  // Psi^T E at the force and the response point (m x 3)
    int modes_in_basis = 0;
    // Direct: the axis-reduced sparse matrices and point vectors.
    io::SparseReal K, Ktot, M, Gs;
    Eigen::MatrixXd Ef, Er;
    // keep_vectors: Psi on the full real-form DOFs (n x m) and each Ritz mode's label.
    Eigen::MatrixXd X;
    std::vector<io::ModeLabel> labels;
};

// The Ritz basis' top when none is given, for a band ending at f_hi: twice the band's top,
// at least 2 kHz above it (frf's default; rollnoise rebuilds the same basis from it).
inline double default_basis_fmax_hz(double f_hi) { return std::max(2.0 * f_hi, f_hi + 2000.0); }

// Ef_full, Er_full: n x 3 unit loads (r, t, z) at the force and response points.
AxiHarmonic build_axi_harmonic(const models::AxiMatrices& m, int h, double Omega, double basis_fmax_hz,
                               const Eigen::MatrixXd& Ef_full, const Eigen::MatrixXd& Er_full, bool same_point,
                               const Damping& damping, bool keep_sparse, bool keep_vectors = false);

// The damping factors g_j at frequency w of the system of sign sigma (material frequency
// w + sigma h Omega).
Eigen::VectorXd axi_damping_factors(const AxiHarmonic& s, int sigma, double w, double Omega, const Damping& d);

// x = D_sigma(w)^{-1} Bf (m x 3): the Ritz coordinates per unit load (r, t, z) in real form
// (the load on V is conj(t) F for sigma = +1, t F for -1, t = (1, i, 1)).
Eigen::MatrixXcd reduced_coordinates(const AxiHarmonic& s, int sigma, double w, double Omega, const Damping& d);

// Unit loads (or response selectors) at a point of the section: columns r, t, z of the
// real-form DOFs 3a + {0, 1, 2}, weighted by the point's shape functions.
Eigen::MatrixXd section_point_vectors(const std::vector<int>& nodes, const std::vector<double>& weights, Eigen::Index n);

}  // namespace ew::response
