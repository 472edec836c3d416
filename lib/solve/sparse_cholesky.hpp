// Sparse Cholesky of large symmetric positive definite matrices (the shift-invert solves
// of the 3-D model): CHOLMOD's supernodal factorisation, which runs on BLAS-3 kernels. With
// a serial optimised BLAS (Debian libopenblas0-serial, installed by scripts/install-deps)
// it factorises the paper-size K - sigma M (136,620 DOF) in 5.6 s, against 28 s with the
// reference BLAS and 162 s for Eigen's SimplicialLLT (bench/RESULTS-fe3d.md). Serial BLAS
// keeps results the same bytes whatever the thread count.
#pragma once
#include "io/matfile.hpp"

#include <Eigen/Dense>
#include <memory>

namespace ew::solve {

class SparseCholesky {
public:
    SparseCholesky();
    ~SparseCholesky();
    SparseCholesky(const SparseCholesky&) = delete;
    SparseCholesky& operator=(const SparseCholesky&) = delete;

    // A = L L^T (lower triangle read). NumericalError if A is not positive definite.
    void factorize(const io::SparseReal& A);
    // The symbolic analysis alone (ordering, factor size checked against the memory budget
    // and held), so that memory is counted before other work starts; factorize() then reuses
    // it for a matrix of the same pattern.
    void analyze(const io::SparseReal& A);
    Eigen::VectorXd solve(const Eigen::VectorXd& b) const;
    void solve_in_place(Eigen::Ref<Eigen::MatrixXd> B) const;  // each column
    // The two halves of solve(), with CHOLMOD's fill-reducing permutation P (P A P^T = L L^T):
    // X <- L^{-1} P X and X <- P^T L^{-T} X, each column. Between them L^{-1} P B P^T L^{-T}
    // is symmetric, the standard form of the shift-invert operator A^{-1} B
    // (solve/sym_modes.cpp). A block of columns reads the factor once.
    void lower_solve(Eigen::Ref<Eigen::MatrixXd> X) const;
    void upper_solve(Eigen::Ref<Eigen::MatrixXd> X) const;
    Eigen::Index rows() const;
    // Size of the factor [bytes], from the symbolic analysis. factorize() checks it against
    // the process's memory budget (core/memory_budget.hpp) before the numeric factorisation.
    double factor_bytes() const;
    // What the numeric factorisation allocates besides the factor, for its duration [bytes]:
    // CHOLMOD's permuted copy of A's lower triangle (12 B an entry) and its supernodal work
    // space (the largest update matrix, L->maxcsize doubles, and a few integers a row).
    // factorize() checks and holds it; known after analyze().
    double work_bytes() const;

private:
    void analyze_locked(const io::SparseReal& A);
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace ew::solve
