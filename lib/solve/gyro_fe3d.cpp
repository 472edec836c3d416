#include "solve/gyro_fe3d.hpp"

#include "core/errors.hpp"
#include "core/memory_budget.hpp"
#include "core/parallel.hpp"
#include "solve/gyro_dense.hpp"
#include "solve/gyro_qep_common.hpp"
#include "solve/sparse_cholesky.hpp"
#include "solve/sparse_inertia.hpp"
#include "solve/sym_modes.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <string>

namespace ew::solve {
namespace {

using Cplx = std::complex<double>;
constexpr Eigen::Index kBlock = 16;  // columns per task of the parallel products
// A Rayleigh discriminant this far below zero (relative to its terms) is a double root's.
// The vector of a defective root split by round-off r is accurate to sqrt(r) ~ 1e-8; the
// rotating frame's translations measured below 1e-10 on the coarse wheel.
constexpr double kDoubleRootTol = 1e-6;

// A * X by column blocks in parallel: each column is computed by one thread, in the same
// order whatever the thread count.
Eigen::MatrixXd times(const io::SparseReal& A, const Eigen::MatrixXd& X, int threads) {
    Eigen::MatrixXd Y(A.rows(), X.cols());
    const int blocks = static_cast<int>((X.cols() + kBlock - 1) / kBlock);
    parallel_for(blocks, threads, [&](int b, int) {
        const Eigen::Index c0 = b * kBlock, nc = std::min<Eigen::Index>(kBlock, X.cols() - c0);
        Y.middleCols(c0, nc) = A * X.middleCols(c0, nc);
    });
    return Y;
}

// U^T Y by column blocks of Y in parallel.
Eigen::MatrixXd inner(const Eigen::MatrixXd& U, const Eigen::MatrixXd& Y, int threads) {
    Eigen::MatrixXd R(U.cols(), Y.cols());
    const int blocks = static_cast<int>((Y.cols() + kBlock - 1) / kBlock);
    parallel_for(blocks, threads, [&](int b, int) {
        const Eigen::Index c0 = b * kBlock, nc = std::min<Eigen::Index>(kBlock, Y.cols() - c0);
        R.middleCols(c0, nc).noalias() = U.transpose() * Y.middleCols(c0, nc);
    });
    return R;
}

}  // namespace

// The reduced model on basis V (M-orthonormal): the projections of K, G, Ks. (Outside the
// anonymous namespace: Fe3dGyroscopicSolver::Impl, of external linkage, holds one.)
struct Fe3dReducedModel {
    Eigen::MatrixXd V, Kr, Gr, Ksr;
};

namespace {

// Makes W M-orthonormal and M-orthogonal to V (two passes of block Gram-Schmidt, then an
// eigen-decomposition of the Gram matrix drops directions V already spans).
Eigen::MatrixXd orthonormal_complement(const Eigen::MatrixXd& V, Eigen::MatrixXd W, const io::SparseReal& M, int threads) {
    for (int pass = 0; pass < 2; ++pass)
        if (V.cols() > 0) W -= V * inner(V, times(M, W, threads), threads);
    Eigen::MatrixXd C = inner(W, times(M, W, threads), threads);
    C = (0.5 * (C + C.transpose())).eval();  // eval: the right side reads C
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(C);
    const double top = es.eigenvalues().size() ? es.eigenvalues().maxCoeff() : 0.0;
    std::vector<Eigen::Index> keep;
    for (Eigen::Index i = es.eigenvalues().size() - 1; i >= 0; --i)
        if (es.eigenvalues()[i] > 1e-10 * top && top > 0) keep.push_back(i);
    Eigen::MatrixXd T(W.cols(), keep.size());
    for (size_t j = 0; j < keep.size(); ++j)
        T.col(j) = es.eigenvectors().col(keep[j]) / std::sqrt(es.eigenvalues()[keep[j]]);
    return W * T;
}

// Appends the columns W (already M-orthonormal and orthogonal to red.V) and their
// projections, using the symmetry of K, the skewness of G and Ks^T for the cross blocks.
void extend(Fe3dReducedModel& red, const Eigen::MatrixXd& W, const Fe3dGyroMatrices& m, bool ks_symmetric, int threads) {
    const Eigen::Index m0 = red.V.cols(), p = W.cols(), m1 = m0 + p;
    auto grow = [&](Eigen::MatrixXd& R, const io::SparseReal& A, int sym) {
        // sym: +1 symmetric, -1 skew (W^T A V = sym (V^T A W)^T), 0 general (needs A^T W).
        Eigen::MatrixXd AW = times(A, W, threads);
        Eigen::MatrixXd upper = inner(red.V, AW, threads);  // V^T A W
        Eigen::MatrixXd R1(m1, m1);
        R1.topLeftCorner(m0, m0) = R;
        R1.topRightCorner(m0, p) = upper;
        if (sym != 0) {
            R1.bottomLeftCorner(p, m0) = sym * upper.transpose();
        } else {
            io::SparseReal At = A.transpose();
            R1.bottomLeftCorner(p, m0) = inner(times(At, W, threads), red.V, threads);
        }
        R1.bottomRightCorner(p, p) = inner(W, AW, threads);
        R = R1;
    };
    if (m0 == 0) {
        red.Kr = inner(W, times(*m.K, W, threads), threads);
        red.Gr = inner(W, times(*m.G, W, threads), threads);
        red.Ksr = inner(W, times(*m.Ks, W, threads), threads);
    } else {
        grow(red.Kr, *m.K, 1);
        grow(red.Gr, *m.G, -1);
        grow(red.Ksr, *m.Ks, ks_symmetric ? 1 : 0);
    }
    red.Kr = (0.5 * (red.Kr + red.Kr.transpose())).eval();  // eval: no aliasing with the transpose
    red.Gr = (0.5 * (red.Gr - red.Gr.transpose())).eval();
    if (ks_symmetric) red.Ksr = (0.5 * (red.Ksr + red.Ksr.transpose())).eval();
    Eigen::MatrixXd V1(red.V.rows() ? red.V.rows() : W.rows(), m1);
    if (m0) V1.leftCols(m0) = red.V;
    V1.rightCols(p) = W;
    red.V = std::move(V1);
}

}  // namespace

int hermitian_negatives(const io::SparseReal& A, const io::SparseReal& B) {
    const Eigen::Index n = A.rows();
    // Counted by MUMPS' check of its factor: the embedding's triplets (32 B an entry of A
    // and B), its matrix (24 B) and MUMPS' copy of the lower triangle (16 B), with A and B
    // themselves (12 B). Speeds solved at once each hold theirs.
    const double entries = static_cast<double>(A.nonZeros() + B.nonZeros());
    const MemoryBudget::Hold held = process_memory_budget().hold(84.0 * entries, "Hermitian embeddings of P");
    std::vector<Eigen::Triplet<double>> t;
    t.reserve(2 * (A.nonZeros() + B.nonZeros()));
    // Interleaved (re, im) per DOF: the embedding keeps the locality of the mesh.
    for (Eigen::Index k = 0; k < A.outerSize(); ++k)
        for (io::SparseReal::InnerIterator it(A, k); it; ++it) {
            t.emplace_back(2 * it.row(), 2 * it.col(), it.value());
            t.emplace_back(2 * it.row() + 1, 2 * it.col() + 1, it.value());
        }
    for (Eigen::Index k = 0; k < B.outerSize(); ++k)
        for (io::SparseReal::InnerIterator it(B, k); it; ++it) {
            t.emplace_back(2 * it.row(), 2 * it.col() + 1, -it.value());
            t.emplace_back(2 * it.row() + 1, 2 * it.col(), it.value());
        }
    io::SparseReal R(2 * n, 2 * n);
    R.setFromTriplets(t.begin(), t.end());
    t = {};
    SparseInertia inertia;
    const int neg = inertia.negatives(R);
    if (neg % 2 != 0)
        throw NumericalError("inertia of a Hermitian matrix's real embedding is odd (" + std::to_string(neg) +
                             "): the matrix is not Hermitian");
    return neg / 2;
}

struct Fe3dGyroscopicSolver::Impl {
    Fe3dGyroMatrices m;
    Fe3dGyroOptions opt;
    bool ks_symmetric = true;
    Fe3dReducedModel base;
    SparseCholesky kshift;  // K - sigma M, for the correction vectors
    SparseCholesky mass;    // M, for the residual norms
    double sigma = 0;

    void check(const Fe3dGyroMatrices& mm) const {
        const Eigen::Index n = mm.K->rows();
        for (const io::SparseReal* A : {mm.K, mm.Ks, mm.G, mm.M})
            if (A->rows() != n || A->cols() != n) throw DataError("the 3-D model's matrices differ in size");
    }

    // Reduced roots of the linearisation, all of them.
    void reduced_roots(const Fe3dReducedModel& red, double Omega, Eigen::VectorXcd& omega, Eigen::MatrixXcd& Z) const {
        DenseGyroRoots d = dense_gyroscopic_roots(red.Kr + (Omega * Omega) * red.Ksr, red.Gr, Omega);
        omega = std::move(d.omega);
        Z = std::move(d.Z);
    }

    // Residual r = P(omega) x of the full model; returns the first-order error estimate
    // ||r||_{M^-1} ||x||_M / |x^H P'(omega) x| (P'(0) is replaced by the zero band's scale:
    // rigid roots are double). `rayleigh`, for symmetric Ks, receives the root of the
    // Rayleigh functional x^H P(w) x = 0 nearest to omega: real, since P is Hermitian, and
    // accurate to second order in the residual.
    // `double_root` (may be null) is set when the root is a defective double root (below).
    double estimate(double Omega, Cplx omega, const Eigen::VectorXcd& x, Eigen::VectorXcd& r, Cplx* rayleigh,
                    bool* double_root = nullptr) const {
        Eigen::VectorXd xr = x.real(), xi = x.imag();
        auto apply = [&](const io::SparseReal& A) {
            Eigen::VectorXcd y(x.size());
            y.real() = A * xr;
            y.imag() = A * xi;
            return y;
        };
        Eigen::VectorXcd Kx = apply(*m.K) + (Omega * Omega) * apply(*m.Ks), Gx = apply(*m.G), Mx = apply(*m.M);
        const Cplx i(0, 1);
        r = Kx - omega * omega * Mx - (2.0 * i * Omega * omega) * Gx;
        Eigen::VectorXd rr = r.real(), ri = r.imag();
        double rn2 = rr.dot(mass.solve(rr)) + ri.dot(mass.solve(ri));
        double xn2 = xr.dot(Mx.real()) + xi.dot(Mx.imag());
        if (rayleigh) {
            // -a w^2 + b w + c = 0 with a = x^H M x, b = x^H (-2 i Omega G) x, c = x^H K0 x.
            const double a = xn2, b = (x.dot(-2.0 * i * Omega * Gx)).real(), c = (x.dot(Kx)).real();
            double disc = b * b + 4 * a * c;
            // A double root of the functional (a defective root: the rotating frame's rigid
            // translations at +-Omega, docs/rotating-frame.md) has disc = 0, negative here
            // by the vector's error only: that root is real.
            if (disc < 0 && -disc <= kDoubleRootTol * (b * b + 4 * a * std::abs(c))) {
                disc = 0;
                if (double_root) *double_root = true;
            }
            if (a > 0 && disc >= 0) {
                const double w1 = (b + std::sqrt(disc)) / (2 * a), w2 = (b - std::sqrt(disc)) / (2 * a);
                *rayleigh = std::abs(w1 - omega.real()) <= std::abs(w2 - omega.real()) ? w1 : w2;
            } else {
                *rayleigh = omega;
            }
        }
        Cplx slope =
            std::abs(omega) < opt.zero_band ? Cplx(2 * opt.zero_band) : x.dot(-2.0 * omega * Mx - (2.0 * i * Omega) * Gx);
        if (std::abs(slope) == 0) return std::numeric_limits<double>::infinity();
        return std::sqrt(std::max(0.0, rn2) * std::max(0.0, xn2)) / std::abs(slope);
    }
};

Fe3dGyroscopicSolver::Fe3dGyroscopicSolver(const Fe3dGyroMatrices& m, const Fe3dGyroOptions& opt)
    : impl_(std::make_unique<Impl>()) {
    Impl& s = *impl_;
    s.m = m;
    s.opt = opt;
    s.check(m);
    if (!(opt.omega_max > 0) || !(opt.basis_factor >= 1))
        throw UsageError("3-D gyroscopic solver: omega_max must be > 0 and the basis factor >= 1");
    s.ks_symmetric = is_symmetric(*m.Ks);
    const double wb = opt.basis_factor * opt.omega_max;
    SymModes sm = lowest_modes(*m.K, *m.M, wb * wb);
    s.sigma = -1e-2 * opt.omega_max * opt.omega_max;
    s.kshift.factorize(*m.K - s.sigma * *m.M);
    s.mass.factorize(*m.M);
    // Modal-truncation vectors of the modes in the band: what the truncated modes would
    // contribute to the gyroscopic and stiffening couplings, statically.
    std::vector<Eigen::Index> band;
    for (Eigen::Index k = 0; k < sm.lambda.size(); ++k)
        if (sm.lambda[k] < opt.omega_max * opt.omega_max) band.push_back(k);
    Eigen::MatrixXd F(m.K->rows(), 2 * band.size());
    for (size_t j = 0; j < band.size(); ++j) {
        F.col(2 * j) = *m.G * sm.X.col(band[j]);
        F.col(2 * j + 1) = *m.Ks * sm.X.col(band[j]);
    }
    s.kshift.solve_in_place(F);
    extend(s.base, sm.X, m, s.ks_symmetric, opt.threads);
    extend(s.base, orthonormal_complement(s.base.V, std::move(F), *m.M, opt.threads), m, s.ks_symmetric, opt.threads);
}

Fe3dGyroscopicSolver::~Fe3dGyroscopicSolver() = default;

Eigen::Index Fe3dGyroscopicSolver::basis_size() const { return impl_->base.V.cols(); }

Fe3dGyroSolution Fe3dGyroscopicSolver::solve(double Omega) const {
    const Impl& s = *impl_;
    const Fe3dGyroOptions& opt = s.opt;
    Fe3dReducedModel red = s.base;  // enriched locally: speeds stay independent (and parallel)
    Fe3dGyroSolution out;
    for (int round = 0;; ++round) {
        Eigen::VectorXcd omega;
        Eigen::MatrixXcd Z;
        s.reduced_roots(red, Omega, omega, Z);
        const Eigen::Index nr = omega.size();
        // Band members, both signs, and their gaps.
        std::vector<Eigen::Index> in_band;
        for (Eigen::Index k = 0; k < nr; ++k)
            if (std::abs(omega[k].real()) < opt.omega_max) in_band.push_back(k);
        out.found_count = static_cast<int>(in_band.size());
        std::vector<Eigen::Index> zeros, positive;
        for (Eigen::Index k : in_band) {
            if (std::abs(omega[k]) < opt.zero_band) zeros.push_back(k);
            else if (omega[k].real() > 0) positive.push_back(k);
        }
        // A rigid motion is a double zero root of the linearisation (and the pair of a
        // physical mode is its conjugate): report half of them, as exact zeros.
        std::sort(zeros.begin(), zeros.end(), [&](auto a, auto b) { return omega[a].real() > omega[b].real(); });
        zeros.resize((zeros.size() + 1) / 2);
        out.roots.clear();
        std::vector<Eigen::VectorXd> corrections;
        out.max_rel_error = 0;
        // Rigid roots: the defective zero eigenvalue's eigenvectors are ill-determined; the
        // null space of the reduced K0 (its eigenvalues nearest zero: in the rotating frame
        // K0 is negative on the lateral translations) is what they span.
        if (!zeros.empty()) {
            Eigen::MatrixXd K0r = red.Kr + (Omega * Omega) * red.Ksr;
            Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(0.5 * (K0r + K0r.transpose()));
            std::vector<Eigen::Index> nearest(static_cast<size_t>(es.eigenvalues().size()));
            for (size_t j = 0; j < nearest.size(); ++j) nearest[j] = static_cast<Eigen::Index>(j);
            std::stable_sort(nearest.begin(), nearest.end(), [&](Eigen::Index p, Eigen::Index q) {
                return std::abs(es.eigenvalues()[p]) < std::abs(es.eigenvalues()[q]);
            });
            for (size_t j = 0; j < zeros.size(); ++j) {
                Fe3dGyroRoot root;
                root.omega = 0.0;
                root.x = (red.V * es.eigenvectors().col(nearest[j])).cast<Cplx>();
                detail::normalise_mode(root.x, *s.m.M);
                Eigen::VectorXcd r;
                root.error_estimate = s.estimate(Omega, 0.0, root.x, r, nullptr);
                out.roots.push_back(std::move(root));
            }
        }
        for (Eigen::Index k : positive) {
            Fe3dGyroRoot root;
            root.omega = omega[k];
            root.gap = std::numeric_limits<double>::infinity();
            for (Eigen::Index j = 0; j < nr; ++j)
                if (j != k) root.gap = std::min(root.gap, std::abs(omega[j] - omega[k]));
            root.x = red.V * Z.col(k);
            detail::normalise_mode(root.x, *s.m.M);
            Eigen::VectorXcd r;
            Cplx rq = root.omega;
            bool double_root = false;
            const double e1 = s.estimate(Omega, root.omega, root.x, r, s.ks_symmetric ? &rq : nullptr, &double_root);
            root.error_estimate = std::min(e1, e1 * e1 / root.gap);
            // Symmetric Ks: P is Hermitian and, for a root whose imaginary part is noise of
            // the dense solver, the Rayleigh root is the better (real) estimate; that every
            // root in the band is real is then proved by the inertia count below (it counts
            // real roots only). A genuinely complex root (flutter) keeps its growth rate.
            if (s.ks_symmetric && rq.imag() == 0.0 &&
                std::abs(root.omega.imag()) <= std::max(opt.rel_tol * std::abs(root.omega), 10 * root.error_estimate))
                root.omega = rq;
            const double rel = root.error_estimate / std::max(std::abs(root.omega), opt.zero_band);
            out.max_rel_error = std::max(out.max_rel_error, rel);
            // A defective root's estimate is large by its zero slope, not by the basis: no
            // correction would lower it (the translations in the rotating frame).
            if (rel > opt.rel_tol && !double_root) {
                corrections.push_back(r.real());
                corrections.push_back(r.imag());
            }
            out.roots.push_back(std::move(root));
        }
        if (corrections.empty() || round == opt.enrich_rounds) break;
        Eigen::MatrixXd C(red.V.rows(), corrections.size());
        for (size_t j = 0; j < corrections.size(); ++j) C.col(j) = corrections[j];
        s.kshift.solve_in_place(C);
        Eigen::MatrixXd Wn = orthonormal_complement(red.V, std::move(C), *s.m.M, 1);
        if (Wn.cols() == 0) break;
        out.enriched += static_cast<int>(Wn.cols());
        extend(red, Wn, s.m, s.ks_symmetric, 1);
    }
    std::stable_sort(out.roots.begin(), out.roots.end(),
                     [](const Fe3dGyroRoot& a, const Fe3dGyroRoot& b) { return a.omega.real() < b.omega.real(); });
    if (opt.sturm && s.ks_symmetric) {
        const double w = opt.omega_max;
        io::SparseReal A = *s.m.K + (Omega * Omega) * *s.m.Ks - (w * w) * *s.m.M;
        io::SparseReal B = (-2.0 * Omega * w) * *s.m.G;
        out.sturm_count = 2 * hermitian_negatives(A, B);
        out.certified = out.sturm_count == out.found_count;
    }
    return out;
}

}  // namespace ew::solve
