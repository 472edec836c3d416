#include "solve/pencil.hpp"

#include "core/errors.hpp"
#include "solve/gyro_qep.hpp"
#include "solve/sturm.hpp"

#include <Eigen/OrderingMethods>

namespace ew::solve {
namespace {

// Upper triangle of perm * sym(A) * perm^T, sym(A) taken from A's lower triangle.
io::SparseReal permuted_upper(const io::SparseReal& A,
                              const Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int>& perm) {
    io::SparseReal U(A.rows(), A.cols());
    U.selfadjointView<Eigen::Upper>() = A.selfadjointView<Eigen::Lower>().twistedBy(perm);
    // The permuted assignment leaves inner indices unsorted; a double transpose sorts them.
    io::SparseReal T = U.transpose();
    U = T.transpose();
    U.makeCompressed();
    return U;
}

// The values of A on the pattern of P (which contains A's pattern), zero elsewhere.
std::vector<double> aligned(const io::SparseReal& P, const io::SparseReal& A) {
    std::vector<double> v(static_cast<size_t>(P.nonZeros()), 0.0);
    for (Eigen::Index j = 0; j < P.outerSize(); ++j) {
        io::SparseReal::InnerIterator a(A, j);
        for (int p = P.outerIndexPtr()[j]; p < P.outerIndexPtr()[j + 1]; ++p) {
            while (a && a.index() < P.innerIndexPtr()[p]) ++a;
            if (a && a.index() == P.innerIndexPtr()[p]) v[static_cast<size_t>(p)] = a.value();
        }
    }
    return v;
}

}  // namespace

QuadraticPencil::QuadraticPencil(const GyroMatrices& m) {
    // Sum of absolute values: no cancellation can drop an entry from the union pattern.
    io::SparseReal U = io::SparseReal(m.K->cwiseAbs()) + io::SparseReal(m.Ks->cwiseAbs()) +
                       io::SparseReal(m.Gs->cwiseAbs()) + io::SparseReal(m.M->cwiseAbs());
    U = io::SparseReal(U.transpose()) + U;  // structurally symmetric
    U.makeCompressed();
    Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> pinv;
    Eigen::AMDOrdering<int> amd;
    amd(U, pinv);
    perm_ = pinv.inverse();
    pattern_ = permuted_upper(U, perm_);
    k_ = aligned(pattern_, permuted_upper(*m.K, perm_));
    ks_ = aligned(pattern_, permuted_upper(*m.Ks, perm_));
    gs_ = aligned(pattern_, permuted_upper(*m.Gs, perm_));
    m_ = aligned(pattern_, permuted_upper(*m.M, perm_));
}

void QuadraticPencil::fill_permuted_upper(double Omega, double omega, io::SparseReal& P) const {
    if (P.nonZeros() != pattern_.nonZeros() || P.rows() != pattern_.rows()) P = pattern_;
    double* v = P.valuePtr();
    const double a = Omega * Omega, b = 2.0 * Omega * omega, c = omega * omega;
    for (size_t i = 0; i < k_.size(); ++i) v[i] = k_[i] + a * ks_[i] + b * gs_[i] - c * m_[i];
}

void PencilFactorization::factorize(const QuadraticPencil& pencil, double Omega, double omega) {
    pencil.fill_permuted_upper(Omega, omega, P_);
    if (!analysed_ || pencil_ != &pencil) {
        ldlt_.analyzePattern(P_);
        analysed_ = true;
        pencil_ = &pencil;
    }
    ldlt_.factorize(P_);
    if (ldlt_.info() != Eigen::Success) throw NumericalError("LDL^T factorisation of P(omega) failed (singular)");
}

int PencilFactorization::negatives() const { return negative_pivots(ldlt_.vectorD()); }

Eigen::VectorXd PencilFactorization::solve(const Eigen::VectorXd& b) const {
    const auto& p = pencil_->perm();
    Eigen::VectorXd pb = p * b;
    Eigen::VectorXd z = ldlt_.solve(pb);
    return p.transpose() * z;
}

}  // namespace ew::solve
