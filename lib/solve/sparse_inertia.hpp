// Sylvester inertia of large sparse symmetric indefinite matrices (the Sturm check of the
// 3-D model: how many eigenvalues of K x = lambda M x lie below a bound, from the
// negative pivots of an LDL^T of K - lambda M).
//
// MUMPS (sequential, Debian libmumps-seq) is used because CHOLMOD's fast (supernodal,
// BLAS-3) factorisation is Cholesky only, and its simplicial LDL^T, like Eigen's, is too
// slow at 3-D sizes: at 136,620 DOF CHOLMOD's simplicial LDL^T took 46 s and Eigen's
// simplicial LL^T 162 s, where MUMPS' multifrontal LDL^T with 2x2 pivoting takes 6.5 s
// (bench/RESULTS-fe3d.md).
#pragma once
#include "io/matfile.hpp"

#include <memory>

namespace ew::solve {

class SparseInertia {
public:
    SparseInertia();
    ~SparseInertia();
    SparseInertia(const SparseInertia&) = delete;
    SparseInertia& operator=(const SparseInertia&) = delete;

    // Number of negative eigenvalues of the symmetric A (its lower triangle is read). The
    // ordering is computed once and reused while the sparsity pattern stays the same.
    // NumericalError if A is singular to working precision (a zero eigenvalue: the count
    // would not say on which side it lies) or if the factorisation fails.
    int negatives(const io::SparseReal& A);

    // negatives() in two steps, for a count whose memory another process must check first
    // (solve/inertia_process.hpp): analyze() loads A's lower triangle and analyses its
    // pattern (if new), checks and holds MUMPS' estimate of the factorisation's memory and
    // returns it [bytes]; negatives_of_analysed() factorises what analyze() loaded.
    double analyze(const io::SparseReal& A);
    int negatives_of_analysed();

    // Memory the last factorisation needed [bytes] (MUMPS' own estimate after analysis).
    double factor_bytes() const;

    // What a count of A holds beside MUMPS' own memory: A's lower triangle as MUMPS reads it
    // (two 4-byte indices and a value an entry) [bytes].
    static double input_bytes(const io::SparseReal& A);

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace ew::solve
