#include "solve/sparse_cholesky.hpp"

#include "core/errors.hpp"
#include "solve/blas_guard.hpp"

#include <Eigen/CholmodSupport>

namespace ew::solve {

struct SparseCholesky::Impl {
    Eigen::CholmodSupernodalLLT<io::SparseReal, Eigen::Lower> llt;
    Eigen::Index n = -1, nnz = -1;
};

SparseCholesky::SparseCholesky() : impl_(std::make_unique<Impl>()) {}
SparseCholesky::~SparseCholesky() = default;

void SparseCholesky::factorize(const io::SparseReal& A) {
    std::lock_guard<std::mutex> lock(blas_mutex());
    // Same size and nnz: same pattern (callers keep one pattern per matrix family).
    if (A.rows() != impl_->n || A.nonZeros() != impl_->nnz) {
        impl_->llt.analyzePattern(A);
        impl_->n = A.rows();
        impl_->nnz = A.nonZeros();
    }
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

Eigen::Index SparseCholesky::rows() const { return impl_->n; }

}  // namespace ew::solve
