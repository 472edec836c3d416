// Dense blocks between Eigen and PETSc: a rank's rows of n x k column blocks, and the
// solves of a factor with a block of right-hand sides at once (MUMPS solves a block in a
// fraction of the time of as many single solves: docs/distributed.md).
#pragma once
#include <Eigen/Dense>
#include <petscmat.h>

namespace ew::distributed {

// A dense PETSc matrix of `cols` columns with the row layout of A (the caller destroys it).
Mat dense_like(Mat A, PetscInt cols);
// This rank's rows of X into D, and back (D's local rows x cols, X's size).
void to_dense(const Eigen::Ref<const Eigen::MatrixXd>& X, Mat D);
void from_dense(Mat D, Eigen::Ref<Eigen::MatrixXd> X);

// B <- F^-1 B for a factored matrix F (a MUMPS factor: PCFactorGetMatrix) whose rows this
// rank's rows of B are, in column blocks of at most `block` (MatMatSolve). Collective.
void solve_blocks(Mat F, Eigen::MatrixXd& B, Eigen::Index block);

}  // namespace ew::distributed
