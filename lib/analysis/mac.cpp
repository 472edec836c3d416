#include "analysis/mac.hpp"

#include <cmath>

namespace ew::analysis {

double mac(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    double ab = a.dot(b), aa = a.squaredNorm(), bb = b.squaredNorm();
    return (aa > 0 && bb > 0) ? ab * ab / (aa * bb) : 0.0;
}

double mac(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const io::SparseReal& W) {
    Eigen::VectorXd Wb = W * b;
    double ab = a.dot(Wb), aa = a.dot(W * a), bb = b.dot(Wb);
    return (aa > 0 && bb > 0) ? ab * ab / (aa * bb) : 0.0;
}

double mac(const Eigen::VectorXcd& a, const Eigen::VectorXcd& b) {
    double aa = a.squaredNorm(), bb = b.squaredNorm();
    return (aa > 0 && bb > 0) ? std::norm(a.dot(b)) / (aa * bb) : 0.0;
}

Eigen::MatrixXd mac_matrix(const Eigen::MatrixXd& A, const Eigen::MatrixXd& B, const io::SparseReal* W) {
    Eigen::MatrixXd WB = W ? Eigen::MatrixXd(*W * B) : B;
    Eigen::MatrixXd WA = W ? Eigen::MatrixXd(*W * A) : A;
    Eigen::MatrixXd cross = A.transpose() * WB;
    Eigen::VectorXd na = (A.cwiseProduct(WA)).colwise().sum();
    Eigen::VectorXd nb = (B.cwiseProduct(WB)).colwise().sum();
    Eigen::MatrixXd out(A.cols(), B.cols());
    for (Eigen::Index i = 0; i < A.cols(); ++i)
        for (Eigen::Index j = 0; j < B.cols(); ++j) {
            double d = na[i] * nb[j];
            out(i, j) = d > 0 ? cross(i, j) * cross(i, j) / d : 0.0;
        }
    return out;
}

}  // namespace ew::analysis
