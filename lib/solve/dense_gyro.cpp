#include "solve/dense_gyro.hpp"

#include "core/errors.hpp"

#include <Eigen/Eigenvalues>

namespace ew::solve {

DenseGyroRoots dense_gyroscopic_roots(const Eigen::MatrixXd& K0, const Eigen::MatrixXd& G, double Omega) {
    const Eigen::Index r = K0.rows();
    if (K0.cols() != r || G.rows() != r || G.cols() != r)
        throw NumericalError("dense gyroscopic problem: K0 and G differ in size");
    DenseGyroRoots out;
    if (r == 0) return out;  // an empty basis has no roots (Eigen's solver must not see 0 x 0)
    // omega = s nu balances the companion form (|K0| / s^2 ~ |I|): unscaled, the basis'
    // highest modes (|K0| ~ 1e12) cost the lowest roots ~1e-6 of their accuracy (measured).
    const double s = std::sqrt(std::max(K0.diagonal().cwiseAbs().maxCoeff(), 1.0));
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * r, 2 * r);
    A.topRightCorner(r, r).setIdentity();
    A.bottomLeftCorner(r, r) = -K0 / (s * s);
    A.bottomRightCorner(r, r) = (-2.0 * Omega / s) * G;
    Eigen::EigenSolver<Eigen::MatrixXd> es(A, true);
    if (es.info() != Eigen::Success) throw NumericalError("reduced gyroscopic eigenproblem did not converge");
    out.omega = std::complex<double>(0, s) * es.eigenvalues().array();
    out.Z = es.eigenvectors().topRows(r);
    return out;
}

}  // namespace ew::solve
