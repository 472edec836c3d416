// Block Lanczos with full re-orthogonalisation and no restart, for the largest eigenvalues of
// a symmetric operator that is cheaper on a block of vectors than on each alone: the
// shift-invert operator of the 3-D model, whose triangular solves read the 0.55 GB supernodal
// factor once per block (memory-bound) instead of once per vector (solve/sym_modes.cpp). The
// block also carries a multiple eigenvalue up to its width (the six rigid motions at once).
// Re-orthogonalisation is two classical Gram-Schmidt passes in BLAS-3.
#pragma once
#include <Eigen/Dense>
#include <functional>

namespace ew::solve {

struct BlockLanczosResult {
    Eigen::VectorXd theta;   // the converged Ritz values above theta_min, descending
    Eigen::MatrixXd Y;       // their orthonormal Ritz vectors
    long applications = 0;   // vectors the operator was applied to
    bool converged = false;  // `wanted` of them converged within max_dim
};

// X <- C X for an n x b block X.
using BlockOperator = std::function<void(Eigen::Ref<Eigen::MatrixXd>)>;

// Grows the Krylov space of a deterministic start block, block by block, until `wanted` Ritz
// values above theta_min have residuals ||C y - theta y|| <= tol * theta, or the space
// reaches max_dim vectors (then converged = false and the result holds those that did).
BlockLanczosResult block_lanczos(const BlockOperator& op, Eigen::Index n, int wanted, double theta_min, int block,
                                 Eigen::Index max_dim, double tol);

}  // namespace ew::solve
