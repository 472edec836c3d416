// The symmetric pencil P(Omega, omega) = K + Omega^2 Ks + 2 Omega omega Gs - omega^2 M of
// one harmonic, kept ready for many factorisations: the four matrices are stored on one
// union pattern, already permuted by a fill-reducing (AMD) ordering and reduced to their
// upper triangle, so that forming P is a linear combination of value arrays and the
// factorisation reads it in place (no copy, no permutation, analysis done once).
#pragma once
#include "io/matfile.hpp"

#include <Eigen/SparseCholesky>
#include <vector>

namespace ew::solve {

struct GyroMatrices;

class QuadraticPencil {
public:
    explicit QuadraticPencil(const GyroMatrices& m);  // uses the symmetric parts (lower triangles)
    // Upper triangle of perm * P * perm^T into `P` (its storage is reused).
    void fill_permuted_upper(double Omega, double omega, io::SparseReal& P) const;
    const Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>& perm() const { return perm_; }

private:
    io::SparseReal pattern_;  // permuted upper union pattern
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> perm_;
    std::vector<double> k_, ks_, gs_, m_;
};

// LDL^T (no pivoting, as in FE Sturm checks) of P(Omega, omega) for inertia counts and
// solves of inverse iteration.
class PencilFactorization {
public:
    // NumericalError if a pivot is exactly zero (omega is an eigenvalue to working precision).
    void factorize(const QuadraticPencil& pencil, double Omega, double omega);
    int negatives() const;
    Eigen::VectorXd solve(const Eigen::VectorXd& b) const;  // in the original ordering

private:
    const QuadraticPencil* pencil_ = nullptr;
    io::SparseReal P_;
    Eigen::SimplicialLDLT<io::SparseReal, Eigen::Upper, Eigen::NaturalOrdering<int>> ldlt_;
    bool analysed_ = false;
};

}  // namespace ew::solve
