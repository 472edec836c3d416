#include "solve/pencil.hpp"

#include "solve/gyro_qep.hpp"

namespace ew::solve {
namespace {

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
    // Sum of the absolute patterns: no cancellation can drop an entry.
    io::SparseReal absK = m.K->cwiseAbs(), absKs = m.Ks->cwiseAbs(), absGs = m.Gs->cwiseAbs(), absM = m.M->cwiseAbs();
    pattern_ = absK + absKs + absGs + absM;
    pattern_.makeCompressed();
    k_ = aligned(pattern_, *m.K);
    ks_ = aligned(pattern_, *m.Ks);
    gs_ = aligned(pattern_, *m.Gs);
    m_ = aligned(pattern_, *m.M);
}

io::SparseReal QuadraticPencil::at(double Omega, double omega) const {
    io::SparseReal P;
    fill(Omega, omega, P);
    return P;
}

void QuadraticPencil::fill(double Omega, double omega, io::SparseReal& P) const {
    if (P.nonZeros() != pattern_.nonZeros() || P.rows() != pattern_.rows()) P = pattern_;
    double* v = P.valuePtr();
    const double a = Omega * Omega, b = 2.0 * Omega * omega, c = omega * omega;
    for (size_t i = 0; i < k_.size(); ++i) v[i] = k_[i] + a * ks_[i] + b * gs_[i] - c * m_[i];
}

}  // namespace ew::solve
