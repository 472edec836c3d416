// The dense gyroscopic eigenproblem of a model reduced on a mass-orthonormal real basis
// (the 3-D solver's Rayleigh-Ritz step, Model 2's whole problem):
//
//     (K0 - omega^2 I - 2 i Omega omega G) z = 0,   K0 = K + Omega^2 Ks,  G skew,
//
// solved through its first-order companion form (lambda = -i omega). Every root is
// returned, both signs of Re omega, Jordan-block zeros included.
#pragma once
#include <Eigen/Dense>

namespace ew::solve {

struct DenseGyroRoots {
    Eigen::VectorXcd omega;  // e^{-i omega t}: Re frequency [rad/s], Im growth rate [1/s]
    Eigen::MatrixXcd Z;      // the reduced coordinates of each root (columns), unnormalised
};

// NumericalError if the dense eigen-solver does not converge.
DenseGyroRoots dense_gyroscopic_roots(const Eigen::MatrixXd& K0, const Eigen::MatrixXd& G, double Omega);

}  // namespace ew::solve
