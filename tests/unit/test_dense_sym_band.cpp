// The band eigen-solver (LAPACK tridiagonalisation, dsterf, dstein, dormtr) against Eigen's
// full symmetric eigen-solution of the same matrices, including an exactly degenerate
// pair and a band with no eigenvalue.
#include "solve/dense_sym_band.hpp"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

using namespace ew;

namespace {

// Q diag(lambda) Q^T with a fixed random orthogonal Q.
Eigen::MatrixXd with_spectrum(const Eigen::VectorXd& lambda) {
    std::srand(7);
    const Eigen::MatrixXd R = Eigen::MatrixXd::Random(lambda.size(), lambda.size());
    const Eigen::MatrixXd Q = Eigen::HouseholderQR<Eigen::MatrixXd>(R).householderQ();
    return Q * lambda.asDiagonal() * Q.transpose();
}

}  // namespace

TEST(DenseSymBand, ValuesAndBandVectorsMatchTheFullSolution) {
    std::srand(3);
    Eigen::MatrixXd S = Eigen::MatrixXd::Random(60, 60);
    S = (0.5 * (S + S.transpose())).eval();
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ref(S);
    Eigen::MatrixXd A = S;
    const solve::BandEigen b = solve::sym_eigen_band(A, -1.0, 1.0);
    ASSERT_EQ(b.values.size(), 60);
    EXPECT_LT((b.values - ref.eigenvalues()).cwiseAbs().maxCoeff(), 1e-12);
    Eigen::Index inside = 0;
    for (Eigen::Index i = 0; i < 60; ++i) inside += std::abs(ref.eigenvalues()[i]) <= 1.0 ? 1 : 0;
    ASSERT_EQ(b.vectors.cols(), inside);
    ASSERT_GT(inside, 3);
    for (Eigen::Index k = 0; k < b.vectors.cols(); ++k) {
        const double lam = b.values[b.first + k];
        EXPECT_LE(std::abs(lam), 1.0);
        EXPECT_LT((S * b.vectors.col(k) - lam * b.vectors.col(k)).norm(), 1e-12);
    }
    EXPECT_LT((b.vectors.transpose() * b.vectors - Eigen::MatrixXd::Identity(inside, inside)).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(DenseSymBand, DegeneratePairGetsAnOrthonormalBasisOfItsSpace) {
    Eigen::VectorXd lambda = Eigen::VectorXd::LinSpaced(20, -3.0, 3.0);
    lambda[9] = lambda[10] = 0.25;  // exactly degenerate, inside the band
    const Eigen::MatrixXd S = with_spectrum(lambda);
    Eigen::MatrixXd A = S;
    const solve::BandEigen b = solve::sym_eigen_band(A, -0.5, 0.5);
    Eigen::Index pair = -1;
    for (Eigen::Index k = 0; k + 1 < b.vectors.cols(); ++k)
        if (std::abs(b.values[b.first + k] - 0.25) < 1e-12 && std::abs(b.values[b.first + k + 1] - 0.25) < 1e-12) pair = k;
    ASSERT_GE(pair, 0);
    const Eigen::MatrixXd X = b.vectors.middleCols(pair, 2);
    EXPECT_LT((S * X - 0.25 * X).norm(), 1e-12);
    EXPECT_LT((X.transpose() * X - Eigen::Matrix2d::Identity()).norm(), 1e-12);
}

TEST(DenseSymBand, EmptyBandGivesAllValuesAndNoVectors) {
    Eigen::VectorXd lambda = Eigen::VectorXd::LinSpaced(10, 1.0, 10.0);
    Eigen::MatrixXd A = with_spectrum(lambda);
    const solve::BandEigen b = solve::sym_eigen_band(A, -0.5, 0.5);
    EXPECT_EQ(b.vectors.cols(), 0);
    EXPECT_LT((b.values - lambda).cwiseAbs().maxCoeff(), 1e-12);
}
