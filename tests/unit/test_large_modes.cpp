// The large models' modes path (issue 22): block Lanczos against a closed-form spectrum, the
// halves of the supernodal solve against the whole, the Sturm count made in a child process
// against the one made in the caller, and lowest_modes with the count beside against inline.
#include "core/errors.hpp"
#include "core/memory_budget.hpp"
#include "mesh/extrude.hpp"
#include "mesh/structured.hpp"
#include "models/assembly_fe3d.hpp"
#include "solve/block_lanczos.hpp"
#include "solve/inertia_process.hpp"
#include "solve/memory_estimates.hpp"
#include "solve/sparse_cholesky.hpp"
#include "solve/sparse_inertia.hpp"
#include "solve/sym_modes.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

using namespace ew;

namespace {

const models::Material kSteel{2.1e11, 0.3, 7850.0};

models::Fe3dMatrices small_wheel(int sectors) {
    mesh::SectionMesh s = mesh::structured_rectangle({0.0, 0.04, 0.2, 0.4}, 2, 3, mesh::ElementType::Q4);
    return models::assemble_fe3d(mesh::revolve(s, sectors), kSteel, models::Stiffening::Prestress, 1);
}

}  // namespace

// C = Q diag(d) Q^T with a known spectrum: a six-fold top eigenvalue (the rigid motions of the
// shift-invert operator), pairs below it, then a tail. Every eigenvalue above the bound is
// found, the six-fold one six times, with orthonormal vectors and small residuals.
TEST(BlockLanczos, FindsAClosedFormSpectrumWithASixFoldEigenvalue) {
    const Eigen::Index n = 400;
    Eigen::VectorXd d(n);
    for (Eigen::Index i = 0; i < n; ++i) d[i] = 1.0 / (1.0 + static_cast<double>(i / 2) * 0.37);  // pairs
    d.head(6).setConstant(2.0);
    Eigen::MatrixXd Q = Eigen::HouseholderQR<Eigen::MatrixXd>(Eigen::MatrixXd::Random(n, n)).householderQ();
    const Eigen::MatrixXd C = Q * d.asDiagonal() * Q.transpose();
    // d = 1 / (1 + 0.37 k) > 0.2 for k <= 10: entries 0..21, of which 0..5 are the six-fold
    // 2.0 and 6..21 the pairs k = 3..10.
    const double bound = 0.2;
    int above = 0;
    for (Eigen::Index i = 0; i < n; ++i) above += d[i] > bound;
    ASSERT_EQ(above, 6 + 2 * 8);
    long applied = 0;
    const solve::BlockOperator op = [&](Eigen::Ref<Eigen::MatrixXd> X) {
        applied += X.cols();
        X = (C * X).eval();
    };
    const solve::BlockLanczosResult r = solve::block_lanczos(op, n, above, bound, 8, 200, 1e-12);
    ASSERT_TRUE(r.converged);
    EXPECT_EQ(r.applications, applied);
    ASSERT_EQ(r.theta.size(), above);
    Eigen::VectorXd expect = d.head(above);
    std::sort(expect.data(), expect.data() + above, std::greater<double>());
    for (int i = 0; i < above; ++i) EXPECT_NEAR(r.theta[i], expect[i], 1e-12) << i;
    EXPECT_LT((r.Y.transpose() * r.Y - Eigen::MatrixXd::Identity(above, above)).norm(), 1e-12);
    for (int i = 0; i < above; ++i) EXPECT_LT((C * r.Y.col(i) - r.theta[i] * r.Y.col(i)).norm(), 1e-10) << i;
    // Too small a space: not converged, and said so.
    const solve::BlockLanczosResult s = solve::block_lanczos(op, n, above, bound, 8, 32, 1e-12);
    EXPECT_FALSE(s.converged);
}

// The B-inner product form (the distributed modes' one, here on one process): the pencil
// A v = lambda B v with a closed-form spectrum (A = B V diag(lambda) V^T B, V B-orthonormal),
// a six-fold lowest eigenvalue, C = A^{-1} B given to block_lanczos as B X -> A^{-1} (B X).
// The eigenvalues below the bound are found, the six-fold one six times, with B-orthonormal
// vectors and small residuals A y - lambda B y; with B = I it agrees with the plain form.
TEST(BlockLanczos, FindsAPencilsSpectrumInTheBInnerProduct) {
    const Eigen::Index n = 300;
    const Eigen::MatrixXd G = Eigen::MatrixXd::Random(n, n);
    const Eigen::MatrixXd B = G * G.transpose() / static_cast<double>(n) + Eigen::MatrixXd::Identity(n, n);
    const Eigen::LLT<Eigen::MatrixXd> llt(B);
    const Eigen::MatrixXd U = Eigen::HouseholderQR<Eigen::MatrixXd>(Eigen::MatrixXd::Random(n, n)).householderQ();
    const Eigen::MatrixXd V = llt.matrixU().solve(U);  // V^T B V = I
    Eigen::VectorXd lam(n);
    for (Eigen::Index i = 0; i < n; ++i) lam[i] = 1.0 + static_cast<double>(i / 2) * 0.37;  // pairs
    lam.head(6).setConstant(0.5);
    const Eigen::MatrixXd A = B * V * lam.asDiagonal() * V.transpose() * B;
    const Eigen::LLT<Eigen::MatrixXd> alt(A);
    // lambda < 4.8: the six-fold 0.5 and the pairs k = 3..10 (entries 6..21).
    const double bound = 1.0 / 4.8;
    const int below = 6 + 2 * 8;
    solve::BlockInnerProduct ip;
    ip.rows = n;
    int sums = 0;
    ip.apply = [&](const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::MatrixXd> BX) { BX = B * X; };
    ip.sum = [&](double*, Eigen::Index) { ++sums; };  // one process: the sum is the value
    const solve::BlockOperator op = [&](Eigen::Ref<Eigen::MatrixXd> BX) { BX = alt.solve(BX).eval(); };
    const solve::BlockLanczosResult r = solve::block_lanczos(op, n, below, bound, 8, 200, 1e-12, ip);
    ASSERT_TRUE(r.converged);
    EXPECT_GT(sums, 0);
    ASSERT_EQ(r.theta.size(), below);
    for (int i = 0; i < below; ++i) EXPECT_NEAR(1.0 / r.theta[i], lam[i], 1e-11 * lam[i]) << i;
    EXPECT_LT((r.Y.transpose() * B * r.Y - Eigen::MatrixXd::Identity(below, below)).norm(), 1e-11);
    for (int i = 0; i < below; ++i)
        EXPECT_LT((A * r.Y.col(i) - B * r.Y.col(i) / r.theta[i]).norm(), 1e-9 * (A * r.Y.col(i)).norm()) << i;
    // B = I, C = A^{-1}: the plain form's Ritz values.
    solve::BlockInnerProduct plain;
    plain.rows = n;
    const solve::BlockLanczosResult p = solve::block_lanczos(op, n, 10, 0.0, 8, 200, 1e-12, plain);
    const solve::BlockLanczosResult q = solve::block_lanczos(op, n, 10, 0.0, 8, 200, 1e-12);
    ASSERT_TRUE(p.converged && q.converged);
    for (int i = 0; i < 10; ++i) EXPECT_NEAR(p.theta[i], q.theta[i], 1e-12 * q.theta[0]) << i;
}

TEST(SparseCholesky, HalfSolvesComposeToTheSolveAndGiveASymmetricOperator) {
    models::Fe3dMatrices m = small_wheel(12);
    const io::SparseReal A = m.K + 1e6 * m.M;
    solve::SparseCholesky llt;
    llt.factorize(A);
    const Eigen::Index n = A.rows();
    Eigen::MatrixXd B = Eigen::MatrixXd::Random(n, 3);
    Eigen::MatrixXd X = B;
    llt.lower_solve(X);
    llt.upper_solve(X);
    EXPECT_LT((A * X - B).norm(), 1e-10 * B.norm());
    // L^{-1} P M P^T L^{-T} is symmetric: u^T C v = v^T C u.
    auto C = [&](Eigen::MatrixXd Y) {
        llt.upper_solve(Y);
        Y = (m.M * Y).eval();
        llt.lower_solve(Y);
        return Y;
    };
    const Eigen::MatrixXd CB = C(B);
    const Eigen::MatrixXd S = B.transpose() * CB;
    EXPECT_LT((S - S.transpose()).norm(), 1e-12 * S.norm());
}

TEST(InertiaProcess, CountsAsInTheCallerAndPassesItsErrorBack) {
    models::Fe3dMatrices m = small_wheel(12);
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Eigen::MatrixXd(m.K), Eigen::MatrixXd(m.M),
                                                                 Eigen::EigenvaluesOnly);
    int k = 30;
    while (es.eigenvalues()[k] - es.eigenvalues()[k - 1] < 1e-6 * es.eigenvalues()[k]) ++k;
    const double lam = 0.5 * (es.eigenvalues()[k - 1] + es.eigenvalues()[k]);
    solve::InertiaProcess child(m.K, m.M, lam);
    solve::SparseInertia here;
    EXPECT_EQ(here.negatives(io::SparseReal(m.K - lam * m.M)), k);
    EXPECT_EQ(child.wait(), k);
    EXPECT_GE(child.seconds(), 0.0);
    // K itself is singular (six rigid motions): the child's error, in its words.
    solve::InertiaProcess singular(m.K, m.M, 0.0);
    try {
        singular.wait();
        FAIL() << "no error";
    } catch (const NumericalError& e) {
        EXPECT_NE(std::string(e.what()).find("zero pivot"), std::string::npos) << e.what();
    }
    // Left without wait() (an exception unwinding): the destructor ends the child.
    { solve::InertiaProcess abandoned(m.K, m.M, lam); }
}

// The two steps of the exchange: the child's estimate is MUMPS' own after the same analysis
// in this process plus its copy of the matrix, and the count that follows is the same; a
// child never let go ends when its object does (a refused run).
TEST(InertiaProcess, SendsItsEstimateBeforeFactorising) {
    models::Fe3dMatrices m = small_wheel(12);
    const double lam = std::pow(2 * 3.141592653589793 * 3000, 2);
    const io::SparseReal A = m.K - lam * m.M;
    solve::SparseInertia here;
    const double mumps = here.analyze(A);
    const int count = here.negatives_of_analysed();
    solve::InertiaProcess child(m.K, m.M, lam);
    const double bytes = child.factorisation_bytes();
    EXPECT_GT(mumps, 0.0);
    EXPECT_DOUBLE_EQ(bytes, mumps + solve::SparseInertia::input_bytes(A));
    child.proceed();
    EXPECT_EQ(child.wait(), count);
    {
        solve::InertiaProcess refused(m.K, m.M, lam);
        EXPECT_GT(refused.factorisation_bytes(), 0.0);
    }
}

// The limit is on the two processes together: one the parent's parts fit in but not with
// the child's MUMPS estimate is refused (UsageError naming it) before either factorises
// (the refused run's tree staying under the limit: tests/cli/memory_tree.sh).
TEST(LowestModes, CountBesideIsCheckedWithTheParent) {
    models::Fe3dMatrices m = small_wheel(16);
    const double lmax = std::pow(2 * 3.141592653589793 * 4000, 2);
    MemoryBudget& b = process_memory_budget();
    const double old_limit = b.limit();
    const std::string old_origin = b.origin();
    // The parent's parts alone (K - sigma M, the CHOLMOD factor and its work space) and the
    // child's matrix fit; MUMPS' estimate (and the margin) do not.
    double parent = 12.0 * static_cast<double>(m.K.nonZeros());
    {
        solve::SparseCholesky llt;  // its factor is held while it lives: gone before the run
        llt.analyze(io::SparseReal(m.K + 1e-2 * lmax * m.M));
        parent += llt.factor_bytes() + llt.work_bytes();
    }
    const double input = solve::sparse_bytes(m.K) + solve::SparseInertia::input_bytes(m.K);
    b.set_limit(parent + input + 1e5, "--max-memory test");
    try {
        solve::lowest_modes(m.K, m.M, lmax, solve::Factorization::Supernodal, solve::CountRun::Beside);
        ADD_FAILURE() << "not refused";
    } catch (const UsageError& e) {
        // Refused by the parent's check or by the child's own (its copy of the budget holds
        // what the parent held at the fork): either names MUMPS and the count's process.
        EXPECT_NE(std::string(e.what()).find("MUMPS LDL^T"), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("Sturm count's process"), std::string::npos) << e.what();
    }
    b.set_limit(old_limit, old_origin);
}

// The count beside the factorisation changes when it is made, not what is found: the same
// count, eigenvalues and vectors, bit for bit; and the block path agrees with Spectra's
// generalised shift-invert on the simplicial factorisations.
TEST(LowestModes, CountBesideIsTheCountInline) {
    models::Fe3dMatrices m = small_wheel(16);
    const double lmax = std::pow(2 * 3.141592653589793 * 4000, 2);
    const solve::SymModes a = solve::lowest_modes(m.K, m.M, lmax, solve::Factorization::Supernodal);
    const solve::SymModes b = solve::lowest_modes(m.K, m.M, lmax, solve::Factorization::Supernodal, solve::CountRun::Beside);
    const solve::SymModes c = solve::lowest_modes(m.K, m.M, lmax, solve::Factorization::Simplicial);
    EXPECT_FALSE(a.times.beside);
    EXPECT_TRUE(b.times.beside);
    EXPECT_FALSE(a.times.block_fallback);
    ASSERT_EQ(a.sturm_count, b.sturm_count);
    ASSERT_EQ(a.sturm_count, c.sturm_count);
    ASSERT_EQ(a.lambda.size(), a.sturm_count);
    EXPECT_TRUE(a.lambda == b.lambda);
    EXPECT_TRUE(a.X == b.X);
    ASSERT_EQ(a.lambda.size(), c.lambda.size());
    for (Eigen::Index k = 6; k < a.lambda.size(); ++k) EXPECT_NEAR(a.lambda[k], c.lambda[k], 1e-10 * a.lambda[k]) << k;
    // M-orthonormal, and eigenvectors: ||K x - lambda M x|| small against ||K x||.
    const Eigen::MatrixXd G = a.X.transpose() * (m.M * a.X);
    EXPECT_LT((G - Eigen::MatrixXd::Identity(G.rows(), G.cols())).norm(), 1e-9);
    for (Eigen::Index k = 6; k < a.lambda.size(); ++k) {
        const Eigen::VectorXd Kx = m.K * a.X.col(k);
        EXPECT_LT((Kx - a.lambda[k] * (m.M * a.X.col(k))).norm(), 1e-8 * Kx.norm()) << k;
    }
}
