// Sparse symmetric (possibly indefinite) LDL^T factorisations that keep their symbolic
// analysis: for Sylvester inertia (how many eigenvalues lie below a shift, the Sturm
// check of structural FE codes, so that an eigen-solution can prove it missed none)
// and for the solves of inverse iteration.
#pragma once
#include "io/matfile.hpp"

#include <Eigen/SparseCholesky>

namespace ew::solve {

// Negative entries of the D of an LDL^T (Sylvester: the negative eigenvalues of the
// factorised matrix). NumericalError on an exactly zero pivot: the count is meaningless.
int negative_pivots(const Eigen::VectorXd& d);

class SymmetricFactorization {
public:
    // LDL^T with fill-reducing AMD ordering and no pivoting (as in FE Sturm checks).
    // The analysis of the first matrix is reused while the pattern stays the same.
    // NumericalError if a pivot is exactly zero (A singular to working precision).
    void factorize(const io::SparseReal& A);
    int negatives() const;  // of the last factorised matrix
    Eigen::VectorXd solve(const Eigen::VectorXd& b) const { return ldlt_.solve(b); }

    // factorize(A) then negatives().
    int negatives(const io::SparseReal& A) {
        factorize(A);
        return negatives();
    }

private:
    Eigen::SimplicialLDLT<io::SparseReal, Eigen::Lower, Eigen::AMDOrdering<int>> ldlt_;
    Eigen::Index analysed_nnz_ = -1, analysed_n_ = -1;
    const void* analysed_pattern_ = nullptr;
};

using InertiaCounter = SymmetricFactorization;

}  // namespace ew::solve
