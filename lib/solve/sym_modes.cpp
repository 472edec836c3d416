#include "solve/sym_modes.hpp"

#include "core/errors.hpp"
#include "solve/canonical_basis.hpp"
#include "solve/sturm.hpp"

#include <Eigen/SparseCholesky>
#include <Spectra/SymGEigsShiftSolver.h>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

namespace ew::solve {
namespace {

// y = (K - sigma M)^{-1} x, the operator Spectra iterates with. K - sigma M is SPD for
// sigma < 0 (K >= 0), so a sparse Cholesky is enough.
class ShiftInvertOp {
public:
    using Scalar = double;
    ShiftInvertOp(const io::SparseReal& K, const io::SparseReal& M) : K_(K), M_(M) {}
    Eigen::Index rows() const { return K_.rows(); }
    Eigen::Index cols() const { return K_.cols(); }
    void set_shift(double sigma) {
        io::SparseReal A = K_ - sigma * M_;
        llt_.compute(A);
        if (llt_.info() != Eigen::Success)
            throw NumericalError("K - sigma M is not positive definite at sigma = " + std::to_string(sigma) +
                                 ": the stiffness has negative eigenvalues (unstable or inconsistent model)");
    }
    void perform_op(const double* x, double* y) const {
        Eigen::Map<const Eigen::VectorXd> xv(x, rows());
        Eigen::Map<Eigen::VectorXd> yv(y, rows());
        yv = llt_.solve(xv);
    }

private:
    const io::SparseReal& K_;
    const io::SparseReal& M_;
    Eigen::SimplicialLLT<io::SparseReal, Eigen::Lower, Eigen::AMDOrdering<int>> llt_;
};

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

}  // namespace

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

SymModes lowest_modes(const io::SparseReal& K, const io::SparseReal& M, double lambda_max) {
    const Eigen::Index n = K.rows();
    SymModes out;
    InertiaCounter inertia;
    io::SparseReal Kmax = K - lambda_max * M;
    out.sturm_count = inertia.negatives(Kmax);
    const int want = out.sturm_count;
    if (want == 0) {
        out.lambda.resize(0);
        out.X.resize(n, 0);
        return out;
    }
    // A shift well below the rigid modes but not so far that convergence suffers.
    const double sigma = -1e-2 * lambda_max;
    ShiftInvertOp op(K, M);
    MassOp bop(M);
    Eigen::Index nev = want, got = 0;
    for (int attempt = 0; attempt < 4; ++attempt) {
        if (nev >= n) nev = n - 1;
        Eigen::Index ncv = std::min<Eigen::Index>(n, std::max<Eigen::Index>(2 * nev + 1, nev + 20));
        Spectra::SymGEigsShiftSolver<ShiftInvertOp, MassOp, Spectra::GEigsMode::ShiftInvert> eigs(op, bop, nev, ncv,
                                                                                                  sigma);
        eigs.init();
        eigs.compute(Spectra::SortRule::LargestMagn, 2000, 1e-12, Spectra::SortRule::SmallestAlge);
        if (eigs.info() != Spectra::CompInfo::Successful) {
            nev = nev + 10;
            continue;
        }
        Eigen::VectorXd lam = eigs.eigenvalues();
        Eigen::MatrixXd X = eigs.eigenvectors();
        // Keep those below the bound, ascending.
        std::vector<Eigen::Index> idx;
        for (Eigen::Index i = 0; i < lam.size(); ++i)
            if (lam[i] < lambda_max) idx.push_back(i);
        std::sort(idx.begin(), idx.end(), [&](auto a, auto b) { return lam[a] < lam[b]; });
        got = static_cast<Eigen::Index>(idx.size());
        if (got < want) {
            nev = nev + std::max<Eigen::Index>(5, want - got);
            continue;
        }
        out.lambda.resize(got);
        out.X.resize(n, got);
        for (Eigen::Index k = 0; k < got; ++k) {
            out.lambda[k] = lam[idx[k]];
            out.X.col(k) = X.col(idx[k]);
        }
        canonicalise_degenerate(out.lambda, out.X, M, 1e-8 * lambda_max);
        for (Eigen::Index k = 0; k < got; ++k) normalise_sign(out.X.col(k));
        if (got > want)
            throw NumericalError("Lanczos found " + std::to_string(got) + " eigenvalues below the bound but the Sturm count is " +
                                 std::to_string(want) + " (ill-conditioned stiffness?)");
        return out;
    }
    throw NumericalError("shift-invert Lanczos found " + std::to_string(got) + " of the " + std::to_string(want) +
                         " modes below the frequency bound (Sturm count); try a lower --fmax or a finer mesh check");
}

}  // namespace ew::solve
