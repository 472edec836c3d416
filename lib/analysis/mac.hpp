// Modal assurance criterion, |a^H W b|^2 / ((a^H W a)(b^H W b)), with W = I or the mass.
#pragma once
#include "io/matfile.hpp"

#include <Eigen/Dense>

namespace ew::analysis {

double mac(const Eigen::VectorXd& a, const Eigen::VectorXd& b);
double mac(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const io::SparseReal& W);
double mac(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b);

// MAC matrix between the columns of A and B (mass-weighted if W is given).
Eigen::MatrixXd mac_matrix(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const io::SparseReal* W);

}  // namespace ew::analysis
