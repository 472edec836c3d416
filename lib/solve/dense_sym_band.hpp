// Dense symmetric eigen-solution when only the eigenvectors of a band are wanted (LAPACK:
// Householder tridiagonalisation, all eigenvalues by dsterf, the band's eigenvectors by
// inverse iteration, dstein, back-transformed by dormtr). The reduced gyroscopic problem needs every
// eigenvalue (they bound the Ritz gaps) but the vectors of the in-band third only; a full
// eigen-decomposition spends most of its time accumulating the vectors it then discards.
#pragma once
#include <Eigen/Dense>

namespace ew::solve {

struct BandEigen {
    Eigen::VectorXd values;   // all eigenvalues, ascending
    Eigen::Index first = 0;   // vectors.col(k) belongs to values[first + k]
    Eigen::MatrixXd vectors;  // orthonormal; one column per eigenvalue in [lo, hi]
};

// A symmetric (its lower triangle is read; it is overwritten). NumericalError if LAPACK fails.
// Thread-safe: calls are serialised (blas_mutex).
BandEigen sym_eigen_band(Eigen::MatrixXd& A, double lo, double hi);

}  // namespace ew::solve
