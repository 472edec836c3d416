#include "solve/sparse_cholesky.hpp"

#include "core/errors.hpp"
#include "core/memory_budget.hpp"
#include "solve/blas_guard.hpp"

#include <Eigen/CholmodSupport>
#include <algorithm>

namespace ew::solve {

struct SparseCholesky::Impl {
    // Eigen keeps CHOLMOD's factor object protected; its symbolic part is what says, before
    // the numeric factorisation allocates it, how large the factor will be. (A member type, not
    // one of the anonymous namespace: Impl, which holds one, has external linkage.)
    class SupernodalLLT : public Eigen::CholmodSupernodalLLT<io::SparseReal, Eigen::Lower> {
    public:
        // Bytes of the supernodal factor (values L->xsize, row indices L->ssize) after analysis.
        double factor_bytes() const {
            const cholmod_factor* L = m_cholmodFactor;
            if (!L) return 0;
            if (L->is_super) return 8.0 * static_cast<double>(L->xsize) + 4.0 * static_cast<double>(L->ssize);
            return 12.0 * const_cast<SupernodalLLT*>(this)->cholmod().lnz;
        }
        // The largest update matrix of the supernodal numeric factorisation [doubles].
        double max_update() const { return m_cholmodFactor && m_cholmodFactor->is_super ? m_cholmodFactor->maxcsize : 0; }
        // x <- the solution of system `sys` (CHOLMOD_L, CHOLMOD_Lt, CHOLMOD_P, CHOLMOD_Pt) in
        // place; the workspace is kept between calls (one solve per Lanczos step).
        void solve_system(int sys, Eigen::Ref<Eigen::MatrixXd> x) {
            cholmod_dense b{};
            b.nrow = static_cast<size_t>(x.rows());
            b.ncol = static_cast<size_t>(x.cols());
            b.d = static_cast<size_t>(x.outerStride());
            b.nzmax = b.d * b.ncol;
            b.x = x.data();
            b.xtype = CHOLMOD_REAL;
            b.dtype = CHOLMOD_DOUBLE;
            if (!cholmod_solve2(sys, m_cholmodFactor, &b, nullptr, &x_, nullptr, &y_, &e_, &cholmod()))
                throw NumericalError("CHOLMOD triangular solve failed (status " + std::to_string(cholmod().status) + ")");
            const double* r = static_cast<const double*>(x_->x);
            for (Eigen::Index c = 0; c < x.cols(); ++c)
                std::copy_n(r + c * static_cast<Eigen::Index>(x_->d), x.rows(), x.col(c).data());
        }
        ~SupernodalLLT() {
            cholmod_free_dense(&x_, &cholmod());
            cholmod_free_dense(&y_, &cholmod());
            cholmod_free_dense(&e_, &cholmod());
        }

    private:
        cholmod_dense *x_ = nullptr, *y_ = nullptr, *e_ = nullptr;
    };
    SupernodalLLT llt;
    Eigen::Index n = -1, nnz = -1;
    double factor_bytes = 0, work_bytes = 0;
    // The factor lives as long as this object: every later check of the run counts it.
    MemoryBudget::Hold factor_held;
};

SparseCholesky::SparseCholesky() : impl_(std::make_unique<Impl>()) {}
SparseCholesky::~SparseCholesky() = default;

void SparseCholesky::analyze(const io::SparseReal& A) {
    std::lock_guard<std::mutex> lock(blas_mutex());
    analyze_locked(A);
}

void SparseCholesky::analyze_locked(const io::SparseReal& A) {
    // Same size and nnz: same pattern (callers keep one pattern per matrix family).
    if (A.rows() != impl_->n || A.nonZeros() != impl_->nnz) {
        impl_->llt.analyzePattern(A);
        impl_->n = A.rows();
        impl_->nnz = A.nonZeros();
        impl_->factor_bytes = impl_->llt.factor_bytes();
        double lower = 0;
        for (Eigen::Index k = 0; k < A.outerSize(); ++k)
            for (io::SparseReal::InnerIterator it(A, k); it; ++it)
                if (it.row() >= it.col()) ++lower;
        impl_->work_bytes = 12.0 * lower + 8.0 * impl_->llt.max_update() + 24.0 * static_cast<double>(A.rows());
        impl_->factor_held.release();
        const std::string what = "CHOLMOD factor of a " + std::to_string(A.rows()) + "-DOF matrix";
        process_memory_budget().require(impl_->factor_bytes, what,
                                        "use a coarser mesh (--size, --sectors) or a machine with more memory");
        impl_->factor_held = process_memory_budget().hold(impl_->factor_bytes, what);
    }
}

void SparseCholesky::factorize(const io::SparseReal& A) {
    std::lock_guard<std::mutex> lock(blas_mutex());
    analyze_locked(A);
    const MemoryBudget::Hold work = process_memory_budget().hold(impl_->work_bytes, "CHOLMOD's work space");
    process_memory_budget().require({}, "use a coarser mesh (--size, --sectors) or a machine with more memory");
    impl_->llt.factorize(A);
    if (impl_->llt.info() != Eigen::Success)
        throw NumericalError("sparse Cholesky failed: the matrix is not positive definite");
}

Eigen::VectorXd SparseCholesky::solve(const Eigen::VectorXd& b) const {
    std::lock_guard<std::mutex> lock(blas_mutex());
    return impl_->llt.solve(b);
}

void SparseCholesky::solve_in_place(Eigen::Ref<Eigen::MatrixXd> B) const {
    std::lock_guard<std::mutex> lock(blas_mutex());
    Eigen::MatrixXd X = impl_->llt.solve(B);
    B = X;
}

void SparseCholesky::lower_solve(Eigen::Ref<Eigen::MatrixXd> x) const {
    std::lock_guard<std::mutex> lock(blas_mutex());
    impl_->llt.solve_system(CHOLMOD_P, x);
    impl_->llt.solve_system(CHOLMOD_L, x);
}

void SparseCholesky::upper_solve(Eigen::Ref<Eigen::MatrixXd> x) const {
    std::lock_guard<std::mutex> lock(blas_mutex());
    impl_->llt.solve_system(CHOLMOD_Lt, x);
    impl_->llt.solve_system(CHOLMOD_Pt, x);
}

Eigen::Index SparseCholesky::rows() const { return impl_->n; }

double SparseCholesky::factor_bytes() const { return impl_->factor_bytes; }

double SparseCholesky::work_bytes() const { return impl_->work_bytes; }

}  // namespace ew::solve
