#include "distributed/dense_petsc.hpp"

#include "distributed/petsc_check.hpp"

#include <algorithm>

namespace ew::distributed {

Mat dense_like(Mat A, PetscInt cols) {
    PetscInt nloc = 0, n = 0;
    petsc_check(MatGetLocalSize(A, &nloc, nullptr), "MatGetLocalSize");
    petsc_check(MatGetSize(A, &n, nullptr), "MatGetSize");
    MPI_Comm comm;
    petsc_check(PetscObjectGetComm(reinterpret_cast<PetscObject>(A), &comm), "PetscObjectGetComm");
    Mat D = nullptr;
    petsc_check(MatCreateDense(comm, nloc, PETSC_DECIDE, n, cols, nullptr, &D), "MatCreateDense");
    return D;
}

void to_dense(const Eigen::Ref<const Eigen::MatrixXd>& X, Mat D) {
    PetscScalar* a = nullptr;
    PetscInt lda = 0;
    petsc_check(MatDenseGetLDA(D, &lda), "MatDenseGetLDA");
    petsc_check(MatDenseGetArrayWrite(D, &a), "MatDenseGetArrayWrite");
    Eigen::Map<Eigen::MatrixXd, 0, Eigen::OuterStride<>>(a, X.rows(), X.cols(), Eigen::OuterStride<>(lda)) = X;
    petsc_check(MatDenseRestoreArrayWrite(D, &a), "MatDenseRestoreArrayWrite");
}

void from_dense(Mat D, Eigen::Ref<Eigen::MatrixXd> X) {
    const PetscScalar* a = nullptr;
    PetscInt lda = 0;
    petsc_check(MatDenseGetLDA(D, &lda), "MatDenseGetLDA");
    petsc_check(MatDenseGetArrayRead(D, &a), "MatDenseGetArrayRead");
    X = Eigen::Map<const Eigen::MatrixXd, 0, Eigen::OuterStride<>>(a, X.rows(), X.cols(), Eigen::OuterStride<>(lda));
    petsc_check(MatDenseRestoreArrayRead(D, &a), "MatDenseRestoreArrayRead");
}

void solve_blocks(Mat F, Eigen::MatrixXd& B, Eigen::Index block) {
    // Every rank runs the same number of blocks of the same widths: B.cols() is replicated.
    for (Eigen::Index c0 = 0; c0 < B.cols(); c0 += block) {
        const Eigen::Index w = std::min(block, B.cols() - c0);
        Mat R = dense_like(F, static_cast<PetscInt>(w)), X = dense_like(F, static_cast<PetscInt>(w));
        PetscErrorCode e = 0;
        try {
            to_dense(B.middleCols(c0, w), R);
            e = MatMatSolve(F, R, X);
            if (e == 0) from_dense(X, B.middleCols(c0, w));
        } catch (...) {
            MatDestroy(&R);
            MatDestroy(&X);
            throw;
        }
        MatDestroy(&R);
        MatDestroy(&X);
        petsc_check(e, "a block of solves (MatMatSolve)");
    }
}

}  // namespace ew::distributed
