// What the three models' receptance solvers share: a Rayleigh-Ritz basis, the poles of a
// reduced gyroscopic system with their damping bandwidths, and output checks.
#pragma once
#include "io/matfile.hpp"
#include "mesh/solid_mesh.hpp"
#include "response/frf.hpp"
#include "response/frequency_grid.hpp"
#include "response/receptance.hpp"

#include <Eigen/Dense>
#include <functional>
#include <vector>

namespace ew::response {

// An M-orthonormal basis of span(Q) diagonalising K: X^T M X = I, X^T K X = diag(w2),
// w2 ascending. Directions of Q dependent to 1e-10 (in M) are dropped.
struct Psi {
    Eigen::MatrixXd X;
    Eigen::VectorXd w2;
};
Psi rayleigh_ritz(const io::SparseReal& K, const io::SparseReal& M, const Eigen::MatrixXd& Q);

// The undamped poles at positive frequency of P(w) = A0 + w A1 - w^2 I (A0, A1 Hermitian;
// the reduced dynamic stiffness of one block, e^{i w t}), and their half-power bandwidths
// from first-order perturbation by the damping i diag(g(w) .* w2) evaluated at each pole.
struct Pole {
    double w = 0;          // [rad/s] > 0
    double bandwidth = 0;  // half-power bandwidth [rad/s] (twice the pole's damping shift)
    Eigen::VectorXcd x;    // the block's coordinates of the mode, x^H x = 1
};
std::vector<Pole> positive_poles(const Eigen::MatrixXcd& A0, const Eigen::MatrixXcd& A1, const Eigen::VectorXd& w2,
                                 const std::function<Eigen::VectorXd(double)>& g);

// Model 3's form: A0 = Kt, A1 = -2 sigma Omega G (real); the resonances of signed harmonic
// sigma * h, direction from the wave e^{i(sigma h theta + w t)} (sigma = -1 forward).
std::vector<Resonance> gyroscopic_resonances(const Eigen::MatrixXd& Kt, const Eigen::MatrixXd& G, const Eigen::VectorXd& w2,
                                             int sigma, int h, double Omega,
                                             const std::function<Eigen::VectorXd(double)>& g);

void sort_resonances(std::vector<Resonance>& r);

// A result carrying the spec's speed, quantity and damping, for model `model`.
FrfResult begin_result(const char* model, const FrfSpec& spec);
// The response and force points of `spec` on a 3-D mesh (default: the nominal contact point;
// the force point defaults to the response point).
void locate_fe3d_points(FrfResult& r, const mesh::SolidMesh& m, const FrfSpec& spec);

// NumericalError naming the first frequency and term that is not finite (an undamped
// resonance hit exactly, a singular system).
void check_finite(const FrfResult& r);

// Checks against the process's budget (--max-memory) what the frequencies cost before they
// are computed: per frequency 9 complex terms for each of `shares` parts summed (harmonics,
// blocks) and for H, its converted quantity and the container's or table's copy, and the
// table's text (about 520 characters a row).
void require_frequency_memory(std::size_t frequencies, std::size_t shares);

}  // namespace ew::response
