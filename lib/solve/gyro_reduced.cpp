// Rayleigh-Ritz gyroscopic solver with full-model verification (see gyro_qep.hpp).
#include "core/errors.hpp"
#include "solve/gyro_common.hpp"
#include "solve/sym_modes.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

namespace ew::solve {

using LLT = Eigen::SimplicialLLT<io::SparseReal, Eigen::Lower, Eigen::AMDOrdering<int>>;

struct GyroscopicSolver::Impl {
    GyroMatrices m;
    GyroOptions opt;
    bool symmetric = false;
    Eigen::MatrixXd V;           // M-orthonormal basis
    Eigen::MatrixXd k, ks, gs;   // projections
    Eigen::MatrixXd KV, KsV, GsV, MV;  // full-model products with the basis (residuals)
    LLT Mllt;
    std::unique_ptr<QuadraticPencil> pencil;

    void build_basis();
    std::vector<GyroRoot> reduced_roots(double Omega) const;
    double real_root_in_full_model(const Eigen::VectorXcd& z, double Omega, double w, GyroRoot& r) const;
    bool is_zero_root(const Eigen::VectorXcd& z, double Omega, GyroRoot& r) const;
    void refine(GyroRoot& r, double Omega, PencilFactorization& f) const;
};

namespace {

// Modified Gram-Schmidt in the M inner product, twice for stability; columns that are
// (numerically) in the span of the previous ones are dropped.
Eigen::MatrixXd m_orthonormalise(const Eigen::MatrixXd& A, const io::SparseReal& M) {
    Eigen::MatrixXd Q(A.rows(), A.cols());
    Eigen::Index q = 0;
    for (Eigen::Index j = 0; j < A.cols(); ++j) {
        Eigen::VectorXd v = A.col(j);
        double n0 = std::sqrt(v.dot(M * v));
        if (n0 == 0) continue;
        for (int pass = 0; pass < 2; ++pass) {
            Eigen::VectorXd Mv = M * v;
            for (Eigen::Index i = 0; i < q; ++i) v -= Q.col(i).dot(Mv) * Q.col(i);
        }
        double n1 = std::sqrt(v.dot(M * v));
        if (n1 < 1e-10 * n0) continue;
        Q.col(q++) = v / n1;
    }
    return Q.leftCols(q);
}

}  // namespace

void GyroscopicSolver::Impl::build_basis() {
    const io::SparseReal& K = *m.K;
    const io::SparseReal& M = *m.M;
    const double wb = opt.basis_factor * opt.omega_max;
    SymModes modes = lowest_modes(K, M, wb * wb);
    // Modal-truncation augmentation: the static response of the modes in (and just above)
    // the band to the speed-dependent terms carries what the truncated modes would add.
    const double sigma = -1e-2 * opt.omega_max * opt.omega_max;
    io::SparseReal Ksh = K - sigma * M;
    LLT llt(Ksh);
    if (llt.info() != Eigen::Success) throw NumericalError("K - sigma M not positive definite while building the basis");
    std::vector<Eigen::VectorXd> aug;
    const double wa2 = std::pow(1.25 * opt.omega_max, 2);
    for (Eigen::Index j = 0; j < modes.lambda.size(); ++j) {
        if (modes.lambda[j] > wa2) break;
        aug.push_back(llt.solve(*m.Gs * modes.X.col(j)));
        aug.push_back(llt.solve(*m.Ks * modes.X.col(j)));
    }
    Eigen::MatrixXd A(K.rows(), modes.X.cols() + static_cast<Eigen::Index>(aug.size()));
    A.leftCols(modes.X.cols()) = modes.X;
    for (size_t j = 0; j < aug.size(); ++j) A.col(modes.X.cols() + static_cast<Eigen::Index>(j)) = aug[j];
    V = m_orthonormalise(A, M);
    KV = K * V;
    KsV = *m.Ks * V;
    GsV = *m.Gs * V;
    MV = M * V;
    k = V.transpose() * KV;
    ks = V.transpose() * KsV;
    gs = V.transpose() * GsV;
    k = 0.5 * (k + k.transpose()).eval();
    gs = 0.5 * (gs + gs.transpose()).eval();
    if (symmetric) ks = 0.5 * (ks + ks.transpose()).eval();
}

// Rigid-body roots are exactly zero, but often multiple (translations: a Jordan block),
// so the reduced solver returns them as +-sqrt(rounding), possibly as a tiny complex
// pair. A root near zero whose mode the stiffness annihilates to rounding,
// ||K0 x||_{M^-1} <= 1e-8 omega_max^2, is reported as the zero root it is, with the
// distance it was moved as its error estimate. (A genuine low root, e.g. a backward wave
// near a critical speed, has ||K0 x|| = |omega| ||(G - omega M) x||, far above that.)
bool GyroscopicSolver::Impl::is_zero_root(const Eigen::VectorXcd& z, double Omega, GyroRoot& r) const {
    Eigen::Index imax = 0;
    z.cwiseAbs().maxCoeff(&imax);
    Eigen::VectorXd y = (z * (std::conj(z[imax]) / std::abs(z[imax]))).real();
    y.normalize();
    Eigen::VectorXd res = KV * y + (Omega * Omega) * (KsV * y);
    double rn = std::sqrt(std::max(0.0, res.dot(Mllt.solve(res))));
    if (rn > 1e-8 * opt.omega_max * opt.omega_max) return false;
    r.error_estimate = std::abs(r.omega);
    r.omega = 0.0;
    r.x = V * y;
    solve::normalise_sign(r.x);
    return true;
}

// A real root of the reduced model, taken to the full model: the mode x = V y (real,
// M-normalised, sign-normalised), the root of its Rayleigh functional a + b w - w^2 = 0
// nearest the reduced value (stationary, so second order in the error of x, where the
// dense value would carry the rounding of the reduced solve), and the first-order error
// estimate ||P x||_{M^-1} / |x^T P' x| from the full-model residual (returned in r).
double GyroscopicSolver::Impl::real_root_in_full_model(const Eigen::VectorXcd& z, double Omega, double w,
                                                       GyroRoot& r) const {
    Eigen::Index imax = 0;
    z.cwiseAbs().maxCoeff(&imax);
    Eigen::VectorXd y = (z * (std::conj(z[imax]) / std::abs(z[imax]))).real();
    y.normalize();  // V is M-orthonormal: ||x||_M = ||y||
    Eigen::VectorXd ky = (k + Omega * Omega * ks) * y, gy = gs * y;
    double a = y.dot(ky), b = 2.0 * Omega * y.dot(gy);
    double disc = b * b + 4 * a;
    if (disc >= 0) {
        double w1 = 0.5 * (b + std::sqrt(disc)), w2 = 0.5 * (b - std::sqrt(disc));
        w = std::abs(w1 - w) < std::abs(w2 - w) ? w1 : w2;
    }
    Eigen::VectorXd res = KV * y + (Omega * Omega) * (KsV * y) + (2.0 * Omega * w) * (GsV * y) - (w * w) * (MV * y);
    double slope = std::abs(b - 2.0 * w);
    double rn = std::sqrt(std::max(0.0, res.dot(Mllt.solve(res))));
    r.error_estimate = slope > 0 ? rn / slope : std::numeric_limits<double>::infinity();
    r.x = V * y;
    solve::normalise_sign(r.x);
    return w;
}

namespace {

// The second-order bounds of the real roots, by clusters. `real` lists (position in
// `roots`, index of its reduced eigenvalue in `ev`) of the real roots, whose
// error_estimate holds e1 on entry. Consecutive roots (in frequency) closer than the larger
// of their first-order bounds are not resolved from each other and are bounded together
// (see GyroRoot::error_estimate); an isolated root gets e1^2 / gap as before.
void second_order_bounds(std::vector<GyroRoot>& roots, std::vector<std::pair<size_t, Eigen::Index>> real,
                         const Eigen::VectorXcd& ev, double zero_band) {
    std::sort(real.begin(), real.end(), [&](const auto& a, const auto& b) { return ev[a.second].real() < ev[b.second].real(); });
    size_t start = 0;
    while (start < real.size()) {
        size_t end = start + 1;
        while (end < real.size() && std::abs(ev[real[end].second] - ev[real[end - 1].second]) <=
                                        std::max(roots[real[end].first].error_estimate, roots[real[end - 1].first].error_estimate))
            ++end;
        double e2 = 0;
        for (size_t k = start; k < end; ++k) e2 += std::pow(roots[real[k].first].error_estimate, 2);
        // The distance from the cluster to every other reduced root, in band or not.
        double gap = std::numeric_limits<double>::infinity();
        for (Eigen::Index j = 0; j < ev.size(); ++j) {
            bool member = false;
            for (size_t k = start; k < end && !member; ++k) member = real[k].second == j;
            if (member) continue;
            for (size_t k = start; k < end; ++k) gap = std::min(gap, std::abs(ev[j] - ev[real[k].second]));
        }
        for (size_t k = start; k < end; ++k) {
            GyroRoot& r = roots[real[k].first];
            const double floor = 1e-13 * std::max(std::abs(ev[real[k].second]), zero_band);
            r.gap = gap;
            r.error_estimate = std::max(floor, std::min(r.error_estimate, e2 / gap));
        }
        start = end;
    }
}

}  // namespace

std::vector<GyroRoot> GyroscopicSolver::Impl::reduced_roots(double Omega) const {
    const Eigen::Index q = V.cols();
    // No mode of this harmonic up to basis_factor x omega_max: nothing in the band (the
    // Sturm count confirms it), and an empty dense problem must not reach the eigen-solver.
    if (q == 0) return {};
    // nu z = [[0, I], [K0 / s^2, G / s]] z with omega = s nu, z = (x, nu x),
    // K0 = k + Omega^2 ks, G = 2 Omega gs (the reduced mass is the identity). Scaling by
    // s = omega_max balances the blocks, which the dense eigen-solver needs for accuracy.
    const double sc = opt.omega_max;
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(2 * q, 2 * q);
    C.topRightCorner(q, q).setIdentity();
    C.bottomLeftCorner(q, q) = (k + Omega * Omega * ks) / (sc * sc);
    C.bottomRightCorner(q, q) = (2.0 * Omega / sc) * gs;
    Eigen::EigenSolver<Eigen::MatrixXd> es(C, true);
    if (es.info() != Eigen::Success) throw NumericalError("dense eigen-solution of the reduced gyroscopic problem failed");
    const Eigen::VectorXcd ev = es.eigenvalues() * sc;
    Eigen::MatrixXcd Z = es.eigenvectors();
    std::vector<GyroRoot> roots;
    std::vector<std::pair<size_t, Eigen::Index>> real;  // the real roots: (position in roots, reduced eigenvalue)
    for (Eigen::Index i = 0; i < ev.size(); ++i) {
        if (std::abs(ev[i].real()) > opt.omega_max * (1 + 1e-6)) continue;
        GyroRoot r;
        r.omega = ev[i];
        // Every reduced root, in band or not, bounds the gap of the Ritz estimate.
        double gap = std::numeric_limits<double>::infinity();
        for (Eigen::Index j = 0; j < ev.size(); ++j)
            if (j != i) gap = std::min(gap, std::abs(ev[j] - ev[i]));
        r.gap = gap;
        const double floor = 1e-13 * std::max(std::abs(ev[i]), opt.zero_band);
        if (std::abs(ev[i]) < opt.zero_band && is_zero_root(Z.col(i).head(q), Omega, r)) {
            roots.push_back(std::move(r));
            continue;
        }
        bool real_root = std::abs(ev[i].imag()) <= 1e-9 * std::max(std::abs(ev[i].real()), opt.zero_band);
        if (real_root) {
            r.omega = real_root_in_full_model(Z.col(i).head(q), Omega, ev[i].real(), r);  // r.error_estimate = e1
            real.emplace_back(roots.size(), i);
        } else {
            Eigen::VectorXcd x = V.cast<std::complex<double>>() * Eigen::VectorXcd(Z.col(i).head(q));
            detail::normalise_mode(x, *m.M);
            r.error_estimate = std::max(floor, detail::error_estimate(m, Omega, r.omega, x, Mllt));
            r.x = x.real();
        }
        roots.push_back(std::move(r));
    }
    second_order_bounds(roots, std::move(real), ev, opt.zero_band);
    return roots;
}

// Rayleigh-quotient (Newton) iteration on the full P(omega) for a real root.
void GyroscopicSolver::Impl::refine(GyroRoot& r, double Omega, PencilFactorization& f) const {
    double w = r.omega.real();
    Eigen::VectorXd x = r.x;
    const double g = 2.0 * Omega;
    for (int it = 0; it < 6; ++it) {
        try {
            f.factorize(*pencil, Omega, w);
        } catch (const NumericalError&) {
            break;  // w is an eigenvalue to working precision
        }
        Eigen::VectorXd rhs = g * (*m.Gs * x) - 2.0 * w * (*m.M * x);
        Eigen::VectorXd z = f.solve(rhs);
        double zn = std::sqrt(z.dot(*m.M * z));
        if (!(zn > 0) || !std::isfinite(zn)) break;
        x = z / zn;
        // Root of the Rayleigh functional a + b w - c w^2 = 0 nearest the current w.
        double a = x.dot(*m.K * x) + Omega * Omega * x.dot(*m.Ks * x);
        double b = g * x.dot(*m.Gs * x);
        double c = 1.0;
        double disc = b * b + 4 * a * c;
        if (disc < 0) break;
        double w1 = (b + std::sqrt(disc)) / (2 * c), w2 = (b - std::sqrt(disc)) / (2 * c);
        double wn = std::abs(w1 - w) < std::abs(w2 - w) ? w1 : w2;
        double dw = std::abs(wn - w);
        w = wn;
        if (dw <= 1e-3 * opt.rel_tol * std::max(std::abs(w), opt.zero_band)) break;
    }
    Eigen::VectorXcd xc = x.cast<std::complex<double>>();
    detail::normalise_mode(xc, *m.M);
    double e1 = detail::error_estimate(m, Omega, w, xc, Mllt);
    double est = std::min(e1, e1 * e1 / r.gap);
    if (est < r.error_estimate) {
        r.omega = w;
        r.x = xc.real();
        r.error_estimate = est;
    }
}

GyroscopicSolver::GyroscopicSolver(const GyroMatrices& m, const GyroOptions& opt) : impl_(std::make_unique<Impl>()) {
    impl_->m = m;
    impl_->opt = opt;
    impl_->symmetric = is_symmetric(*m.Ks) && is_symmetric(*m.K) && is_symmetric(*m.Gs);
    impl_->Mllt.compute(*m.M);
    impl_->pencil = std::make_unique<QuadraticPencil>(m);
    if (impl_->Mllt.info() != Eigen::Success) throw NumericalError("mass matrix is not positive definite");
    impl_->build_basis();
}

GyroscopicSolver::~GyroscopicSolver() = default;

Eigen::Index GyroscopicSolver::basis_size() const { return impl_->V.cols(); }

GyroSolution GyroscopicSolver::solve(double Omega, GyroWorkspace& ws) const {
    const Impl& I = *impl_;
    GyroSolution sol;
    sol.roots = I.reduced_roots(Omega);
    for (auto& r : sol.roots) {
        // Zero roots (rigid modes) are exact; Newton iteration from a singular P(0) would
        // wander off to another root.
        bool real_root = r.omega.imag() == 0.0 && r.omega.real() != 0.0;
        double tol = I.opt.rel_tol * std::max(std::abs(r.omega.real()), I.opt.zero_band);
        if (real_root && I.symmetric && r.error_estimate > tol) {
            I.refine(r, Omega, ws.factor);
            ++sol.refined;
        }
    }
    detail::sort_roots(sol.roots);
    if (!I.symmetric) return sol;  // no inertia theorem for a non-symmetric stiffening
    const int want = detail::sturm_count(*I.pencil, Omega, I.opt, ws);
    sol.sturm_count = want;
    if (detail::found_count(sol.roots, I.opt) == want && !detail::has_duplicates(sol.roots, *I.m.M)) {
        sol.certified = true;
        return sol;
    }
    // The basis missed something: the unreduced solver is slower but complete.
    GyroSolution full = solve_full(I.m, Omega, I.opt);
    full.sturm_count = want;
    full.certified = detail::found_count(full.roots, I.opt) == want;
    return full;
}

}  // namespace ew::solve
