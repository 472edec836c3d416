#include "solve/sym_modes.hpp"

#include "core/errors.hpp"
#include "core/memory_budget.hpp"
#include "solve/block_lanczos.hpp"
#include "solve/canonical_basis.hpp"
#include "solve/inertia_process.hpp"
#include "solve/memory_estimates.hpp"
#include "solve/sparse_cholesky.hpp"
#include "solve/sparse_inertia.hpp"
#include "solve/sturm.hpp"

#include <Eigen/SparseCholesky>
#include <Spectra/SymEigsSolver.h>
#include <Spectra/SymGEigsShiftSolver.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <new>
#include <numeric>
#include <optional>
#include <string>

namespace ew::solve {
namespace {

[[noreturn]] void not_positive_definite(double sigma) {
    throw NumericalError("K - sigma M is not positive definite at sigma = " + std::to_string(sigma) +
                         ": the stiffness has negative eigenvalues (unstable or inconsistent model: assemble "
                         "never writes one); rebuild the matrices with assemble");
}

// Below this size the per-harmonic matrices of Model 3 are factorised by Eigen's
// simplicial methods (no BLAS call overhead, 11 harmonics in 26 ms); above it (Model 1)
// by CHOLMOD's supernodal Cholesky and MUMPS' LDL^T (solve/sparse_cholesky.hpp,
// solve/sparse_inertia.hpp), whose BLAS-3 kernels are 30x faster there.
constexpr Eigen::Index kLargeModel = 20000;

// y = (K - sigma M)^{-1} x, the operator Spectra iterates with on the small models (the
// large ones: StandardShiftInvertOp below). K - sigma M is SPD for sigma < 0 (K >= 0), so a
// sparse Cholesky is enough.
class ShiftInvertOp {
public:
    using Scalar = double;
    ShiftInvertOp(const io::SparseReal& K, const io::SparseReal& M) : K_(K), M_(M) {}
    Eigen::Index rows() const { return K_.rows(); }
    Eigen::Index cols() const { return K_.cols(); }
    void set_shift(double sigma) {
        if (factorised_ && sigma == sigma_) return;  // Spectra sets it again on every restart of the driver
        llt_.compute(io::SparseReal(K_ - sigma * M_));
        if (llt_.info() != Eigen::Success) not_positive_definite(sigma);
        factorised_ = true;
        sigma_ = sigma;
    }
    void perform_op(const double* x, double* y) const {
        Eigen::Map<const Eigen::VectorXd> xv(x, rows());
        Eigen::Map<Eigen::VectorXd> yv(y, rows());
        yv = llt_.solve(xv);
    }

private:
    const io::SparseReal& K_;
    const io::SparseReal& M_;
    bool factorised_ = false;
    double sigma_ = 0;
    Eigen::SimplicialLLT<io::SparseReal, Eigen::Lower, Eigen::AMDOrdering<int>> llt_;
};

// The Sturm count's matrix and MUMPS' copy of it [bytes] (K - lambda M has K's pattern:
// assemble's M shares it).
double count_input_bytes(const io::SparseReal& K) { return sparse_bytes(K) + SparseInertia::input_bytes(K); }

int negatives_below(const io::SparseReal& K, const io::SparseReal& M, double lambda_max, bool large) {
    if (large) {
        const MemoryBudget::Hold input =
            process_memory_budget().hold(count_input_bytes(K), "K - lambda M and its MUMPS copy");
        process_memory_budget().require({}, "use a coarser mesh (--size, --sectors)");
        io::SparseReal Kmax = K - lambda_max * M;
        SparseInertia inertia;
        return inertia.negatives(Kmax);
    }
    io::SparseReal Kmax = K - lambda_max * M;
    InertiaCounter inertia;
    return inertia.negatives(Kmax);
}

class MassOp {
public:
    using Scalar = double;
    explicit MassOp(const io::SparseReal& M) : M_(M) {}
    Eigen::Index rows() const { return M_.rows(); }
    Eigen::Index cols() const { return M_.cols(); }
    void perform_op(const double* x, double* y) const {
        Eigen::Map<const Eigen::VectorXd> xv(x, rows());
        Eigen::Map<Eigen::VectorXd> yv(y, rows());
        yv.noalias() = M_ * xv;
    }

private:
    const io::SparseReal& M_;
};

// Why shift-invert Lanczos failed, in words a user can act on. Spectra's own exceptions (a
// failed tridiagonal eigen-solution, a breakdown) name its internals only; the usual cause
// is a mass matrix that is not positive definite, which makes the M inner product of
// Lanczos indefinite. Only run on the failure path: it factorises M once.
[[noreturn]] void lanczos_failed(const io::SparseReal& M, const std::string& what) {
    Eigen::SimplicialLLT<io::SparseReal, Eigen::Lower, Eigen::AMDOrdering<int>> llt(M);
    if (llt.info() != Eigen::Success) mass_not_positive_definite("Lanczos cannot run (" + what + ")");
    throw NumericalError("shift-invert Lanczos failed (" + what + "): try a lower --fmax or --count");
}

}  // namespace

void mass_not_positive_definite(const std::string& stops) {
    throw NumericalError("the mass matrix M is not positive definite, so " + stops +
                         ": the matrices are damaged or not from assemble; rebuild them with assemble (a positive --rho)");
}

void normalise_sign(Eigen::Ref<Eigen::VectorXd> x) {
    Eigen::Index imax = 0;
    double amax = -1.0;
    for (Eigen::Index i = 0; i < x.size(); ++i) {
        // A relative margin keeps the choice stable under round-off between entries of
        // nearly equal magnitude (symmetric meshes).
        if (std::abs(x[i]) > amax * (1.0 + 1e-9)) {
            amax = std::abs(x[i]);
            imax = i;
        }
    }
    if (x[imax] < 0.0) x = -x;
}

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t0) { return std::chrono::duration<double>(Clock::now() - t0).count(); }

// The large models' operator in standard form: with P (K - sigma M) P^T = L L^T (CHOLMOD),
// C = L^{-1} P M P^T L^{-T} is symmetric with the eigenvalues theta = 1 / (lambda - sigma)
// and the eigenvectors y = L^T P x. Lanczos on C needs Euclidean inner products only; on
// A^{-1} M (Spectra's generalised shift-invert) every inner product, norm and
// re-orthogonalisation is an M product: five or six of them a step, about 9 % of the
// previous run against 20 % for its solves (perf, paper-size wheel: docs/performance.md §16).
class StandardShiftInvertOp {
public:
    using Scalar = double;
    StandardShiftInvertOp(const SparseCholesky& factor, const io::SparseReal& M) : factor_(factor), M_(M), t_(M.rows()) {}
    Eigen::Index rows() const { return M_.rows(); }
    Eigen::Index cols() const { return M_.rows(); }
    void perform_op(const double* x, double* y) const {
        t_ = Eigen::Map<const Eigen::VectorXd>(x, rows());
        factor_.upper_solve(t_);
        Eigen::Map<Eigen::VectorXd> yv(y, rows());
        yv.noalias() = M_ * t_;
        factor_.lower_solve(yv);
        ++solves_;
    }
    long solves() const { return solves_; }

private:
    const SparseCholesky& factor_;
    const io::SparseReal& M_;
    mutable Eigen::VectorXd t_;
    mutable long solves_ = 0;
};

// The eigenpairs below lambda_max among Lanczos' converged ones, ascending, canonical
// (degenerate clusters, signs); NumericalError if more than the Sturm count.
SymModes keep_below(const Eigen::VectorXd& lam, const Eigen::MatrixXd& X, const io::SparseReal& M, double lambda_max,
                    int want, SymModes out) {
    std::vector<Eigen::Index> idx;
    for (Eigen::Index i = 0; i < lam.size(); ++i)
        if (lam[i] < lambda_max) idx.push_back(i);
    std::sort(idx.begin(), idx.end(), [&](auto a, auto b) { return lam[a] < lam[b]; });
    const Eigen::Index got = static_cast<Eigen::Index>(idx.size());
    out.lambda.resize(got);
    out.X.resize(X.rows(), got);
    for (Eigen::Index k = 0; k < got; ++k) {
        out.lambda[k] = lam[idx[k]];
        out.X.col(k) = X.col(idx[k]);
    }
    canonicalise_degenerate(out.lambda, out.X, M, 1e-8 * lambda_max);
    for (Eigen::Index k = 0; k < got; ++k) normalise_sign(out.X.col(k));
    if (got > want)
        throw NumericalError("Lanczos found " + std::to_string(got) +
                             " eigenvalues below the bound but the Sturm count is " + std::to_string(want) +
                             " (ill-conditioned stiffness?)");
    return out;
}

// Lanczos' subspace for nev wanted eigenpairs.
Eigen::Index krylov_dimension(Eigen::Index nev, Eigen::Index n) {
    return std::min<Eigen::Index>(n, std::max<Eigen::Index>(2 * nev + 1, nev + 20));
}

// The large models (CHOLMOD, MUMPS): the count made first (inline) or started beside the
// analysis of K - sigma M (its factor's memory held), the numeric factorisation, then
// Lanczos on the standard form. known >= 0: the count at lambda_max is already made (first_modes).
SymModes lowest_modes_large(const io::SparseReal& K, const io::SparseReal& M, double lambda_max, int known, CountRun run) {
    const Eigen::Index n = K.rows();
    SymModes out;
    out.lambda_max = lambda_max;
    const double sigma = -1e-2 * lambda_max;
    auto t0 = Clock::now();
    SparseCholesky factor;
    std::optional<InertiaProcess> beside;
    // What the count's process holds (the process tree's memory is checked, not this
    // process's alone): its matrix and MUMPS' copy while it analyses, then that copy and
    // MUMPS' estimate of its factorisation, until the count is collected.
    MemoryBudget::Hold counting;
    int want = known;
    if (want < 0 && run != CountRun::Beside) {
        // Inline: the count first, its factorisation gone before CHOLMOD's is analysed (never
        // two side by side in one process: the BLAS is serial and not thread-safe), so that
        // the peak is the larger of the two stages, not their sum: what --threads 1 offers
        // a run refused for the two together.
        const auto tc = Clock::now();
        want = negatives_below(K, M, lambda_max, true);
        out.times.count = since(tc);
        t0 = Clock::now();
    }
    {
        MemoryBudget::Hold shifted = process_memory_budget().hold(12.0 * static_cast<double>(K.nonZeros()), "K - sigma M");
        const bool fork = want < 0 && run == CountRun::Beside;
        if (fork) counting = process_memory_budget().hold(count_input_bytes(K), "K - lambda M in the Sturm count's process");
        process_memory_budget().require({}, "use a coarser mesh (--size, --sectors)");
        // The count's analysis runs beside this one; neither factorises before the two
        // estimates are checked together.
        if (fork) {
            out.times.beside = true;
            beside.emplace(K, M, lambda_max);
        }
        const io::SparseReal A = K - sigma * M;
        factor.analyze(A);  // the factor's memory is checked and held before either factorises
        if (fork) {
            const double child = beside->factorisation_bytes();
            counting.release();  // its matrix is freed once MUMPS has its copy
            counting = process_memory_budget().hold(child, "MUMPS LDL^T in the Sturm count's process");
            // The margin: the two processes' own memory (code, stacks, allocator: 14 MB
            // measured beside the parts at 21,060 DOF) and 10 % of the two factorisations,
            // whose sizes are estimates (docs/memory-limits.md, "The process tree").
            const double margin = 16e6 + 0.1 * (child + factor.factor_bytes() + factor.work_bytes());
            process_memory_budget().require(
                {{"CHOLMOD's work space", factor.work_bytes()}, {"margin", margin}},
                "use --threads 1 (the Sturm count before the factorisation, not beside it), a coarser mesh or a "
                "machine with more memory");
            beside->proceed();
        }
        try {
            factor.factorize(A);
        } catch (const NumericalError&) {
            not_positive_definite(sigma);
        }
    }
    out.times.factorise += since(t0);
    if (beside) {
        const auto tw = Clock::now();
        want = beside->wait();
        counting.release();
        out.times.wait = since(tw);
        out.times.count = beside->seconds();
    }
    out.sturm_count = want;
    if (want == 0) {
        out.lambda.resize(0);
        out.X.resize(n, 0);
        return out;
    }
    // Block Lanczos first (solve/block_lanczos.hpp): its basis, the eigenvectors and their copy.
    const double nd = static_cast<double>(n);
    const Eigen::Index max_dim = block_krylov_dimension(want, n);
    {
        MemoryBudget::Hold basis =
            process_memory_budget().hold(8 * nd * static_cast<double>(max_dim + kLanczosBlock), "Lanczos basis");
        MemoryBudget::Hold vectors = process_memory_budget().hold(2 * 8 * nd * want, "eigenvectors");
        process_memory_budget().require({}, "ask for fewer modes (a lower --fmax or --count) or use a coarser mesh");
        const auto tl = Clock::now();
        const BlockOperator C = [&](Eigen::Ref<Eigen::MatrixXd> X) {
            factor.upper_solve(X);
            const Eigen::MatrixXd MX = M * X;
            X = MX;
            factor.lower_solve(X);
        };
        BlockLanczosResult r = block_lanczos(C, n, want, 1.0 / (lambda_max - sigma), kLanczosBlock, max_dim, 1e-12);
        out.times.solves = r.applications;
        if (r.converged) {
            // lambda = sigma + 1 / theta; x = P^T L^{-T} y, scaled to x^T M x = 1.
            const Eigen::VectorXd lam = sigma + r.theta.array().inverse();
            factor.upper_solve(r.Y);
            for (Eigen::Index k = 0; k < r.Y.cols(); ++k) r.Y.col(k) /= std::sqrt(r.Y.col(k).dot(M * r.Y.col(k)));
            SymModes kept = keep_below(lam, r.Y, M, lambda_max, want, std::move(out));
            kept.times.lanczos = since(tl);
            return kept;
        }
        out.times.lanczos = since(tl);
        out.times.block_fallback = true;
    }
    // Not converged within its space (not seen on the wheels measured): Spectra's restarted
    // Lanczos on the same operator, one vector at a time; -v says it ran.
    MemoryBudget::Hold lanczos =
        process_memory_budget().hold(8 * nd * static_cast<double>(krylov_dimension(want, n)), "Lanczos basis");
    MemoryBudget::Hold vectors = process_memory_budget().hold(3 * 8 * nd * want, "eigenvectors");
    process_memory_budget().require({}, "ask for fewer modes (a lower --fmax or --count) or use a coarser mesh");
    const auto tl = Clock::now();
    StandardShiftInvertOp op(factor, M);
    Eigen::Index nev = want, got = 0;
    for (int attempt = 0; attempt < 4; ++attempt) {
        if (nev >= n) nev = n - 1;
        Spectra::SymEigsSolver<StandardShiftInvertOp> eigs(op, nev, krylov_dimension(nev, n));
        try {
            eigs.init();
            eigs.compute(Spectra::SortRule::LargestAlge, 2000, 1e-12, Spectra::SortRule::LargestAlge);
        } catch (const NumericalError&) {
            throw;
        } catch (const std::bad_alloc&) {
            throw;
        } catch (const std::exception& e) {
            lanczos_failed(M, std::string("Spectra: ") + e.what());
        }
        if (eigs.info() != Spectra::CompInfo::Successful) {
            nev = nev + 10;
            continue;
        }
        // lambda = sigma + 1 / theta; x = P^T L^{-T} y, scaled to x^T M x = 1.
        const Eigen::VectorXd theta = eigs.eigenvalues();
        Eigen::VectorXd lam = sigma + theta.array().inverse();
        got = (lam.array() < lambda_max).count();
        if (got < want) {
            nev = nev + std::max<Eigen::Index>(5, want - got);
            continue;
        }
        Eigen::MatrixXd X = eigs.eigenvectors();
        for (Eigen::Index k = 0; k < X.cols(); ++k) {
            factor.upper_solve(X.col(k));
            X.col(k) /= std::sqrt(X.col(k).dot(M * X.col(k)));
        }
        out.times.solves += op.solves();
        SymModes kept = keep_below(lam, X, M, lambda_max, want, std::move(out));
        kept.times.lanczos += since(tl);
        return kept;
    }
    lanczos_failed(M, "found " + std::to_string(got) + " of the " + std::to_string(want) +
                          " modes below the frequency bound (Sturm count)");
}

// lowest_modes with the Sturm count at lambda_max already known (known >= 0), so that
// first_modes does not factorise K - lambda_max M a second time.
SymModes lowest_modes_counted(const io::SparseReal& K, const io::SparseReal& M, double lambda_max, Factorization f,
                              int known, CountRun run = CountRun::Inline) {
    const Eigen::Index n = K.rows();
    const bool large = f == Factorization::Supernodal || (f == Factorization::Auto && n > kLargeModel);
    if (large) return lowest_modes_large(K, M, lambda_max, known, run);
    SymModes out;
    // A shift well below the rigid modes but not so far that convergence suffers.
    const double sigma = -1e-2 * lambda_max;
    ShiftInvertOp op(K, M);
    // The count (an LDL^T of K - lambda_max M) first: it also checks the input.
    out.sturm_count = known >= 0 ? known : negatives_below(K, M, lambda_max, false);
    out.lambda_max = lambda_max;
    const int want = out.sturm_count;
    // What Lanczos keeps beside the factor: its basis (ncv vectors, at the first attempt)
    // and the eigenvectors (Spectra's Ritz vectors, their copy and the result), so that the
    // factor's memory check below counts them.
    const double nd = static_cast<double>(n), nwant = std::max(1, want);
    const double ncv0 = std::min(nd, std::max(2 * nwant + 1, nwant + 20));
    MemoryBudget::Hold lanczos = process_memory_budget().hold(8 * nd * ncv0, "Lanczos basis");
    MemoryBudget::Hold vectors = process_memory_budget().hold(3 * 8 * nd * nwant, "eigenvectors");
    MemoryBudget::Hold shifted = process_memory_budget().hold(12.0 * static_cast<double>(K.nonZeros()), "K - sigma M");
    process_memory_budget().require({}, "ask for fewer modes (a lower --fmax or --count) or use a coarser mesh");
    op.set_shift(sigma);
    if (want == 0) {
        out.lambda.resize(0);
        out.X.resize(n, 0);
        return out;
    }
    MassOp bop(M);
    Eigen::Index nev = want, got = 0;
    for (int attempt = 0; attempt < 4; ++attempt) {
        if (nev >= n) nev = n - 1;
        Spectra::SymGEigsShiftSolver<ShiftInvertOp, MassOp, Spectra::GEigsMode::ShiftInvert> eigs(
            op, bop, nev, krylov_dimension(nev, n), sigma);
        try {
            eigs.init();
            eigs.compute(Spectra::SortRule::LargestMagn, 2000, 1e-12, Spectra::SortRule::SmallestAlge);
        } catch (const NumericalError&) {
            throw;  // ours (the shift's factorisation), already worded
        } catch (const std::bad_alloc&) {
            throw;  // out of memory: the tool says so (and another factorisation would not help)
        } catch (const std::exception& e) {
            lanczos_failed(M, std::string("Spectra: ") + e.what());
        }
        if (eigs.info() != Spectra::CompInfo::Successful) {
            nev = nev + 10;
            continue;
        }
        const Eigen::VectorXd lam = eigs.eigenvalues();
        got = (lam.array() < lambda_max).count();
        if (got < want) {
            nev = nev + std::max<Eigen::Index>(5, want - got);
            continue;
        }
        return keep_below(lam, eigs.eigenvectors(), M, lambda_max, want, std::move(out));
    }
    lanczos_failed(M, "found " + std::to_string(got) + " of the " + std::to_string(want) +
                          " modes below the frequency bound (Sturm count)");
}

}  // namespace

SymModes lowest_modes(const io::SparseReal& K, const io::SparseReal& M, double lambda_max, Factorization f, CountRun run) {
    return lowest_modes_counted(K, M, lambda_max, f, -1, run);
}

SymModes first_modes(const io::SparseReal& K, const io::SparseReal& M, int count, Factorization f) {
    if (count < 1) throw UsageError("the number of modes must be >= 1");
    const Eigen::Index n = K.rows();
    if (count >= n)
        throw UsageError("asked for " + std::to_string(count) + " modes of a model with " + std::to_string(n) + " DOFs");
    const bool large = f == Factorization::Supernodal || (f == Factorization::Auto && n > kLargeModel);
    const double start = std::pow(2 * 3.141592653589793 * 500.0, 2);
    double lo = 0, hi = start;
    int neg = negatives_below(K, M, hi, large);
    while (neg <= count) {
        lo = hi;
        hi *= 4;
        if (hi > 1e30) throw NumericalError("no bound found below which the model has " + std::to_string(count) + " modes");
        neg = negatives_below(K, M, hi, large);
    }
    // Keep the Lanczos run near the size asked for: bisect (geometrically) while the bound
    // holds many more modes than wanted.
    for (int it = 0; it < 6 && neg > 2 * count + 10 && lo > 0; ++it) {
        const double mid = std::sqrt(lo * hi);
        const int nm = negatives_below(K, M, mid, large);
        if (nm > count) {
            hi = mid;
            neg = nm;
        } else {
            lo = mid;
        }
    }
    SymModes all = lowest_modes_counted(K, M, hi, f, neg);
    Eigen::Index keep = count;
    while (keep < all.lambda.size() &&
           all.lambda[keep] - all.lambda[count - 1] <= 1e-8 * std::max(std::abs(all.lambda[count - 1]), 1e-300))
        ++keep;
    SymModes out;
    out.lambda = all.lambda.head(keep);
    out.X = all.X.leftCols(keep);
    out.sturm_count = all.sturm_count;
    out.lambda_max = all.lambda_max;
    return out;
}

}  // namespace ew::solve
