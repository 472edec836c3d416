// Model 2 (Eulerian modal coordinates) against Model 1 on a tiny 3-D mesh: the reduced
// matrices are the projections Phi^T A Phi with their exact structure; on the whole space
// the modal Campbell roots are those of the full 3-D problem (solved here densely, with a
// generic eigen-solver on the companion matrix); on growing bases they converge to them.
#include "analysis/quadrature_pairs.hpp"
#include "analysis/campbell_modal.hpp"
#include "analysis/campbell_fe3d.hpp"
#include "analysis/modes_fe3d.hpp"
#include "core/errors.hpp"
#include "core/units.hpp"
#include "io/container.hpp"
#include "mesh/extrude.hpp"
#include "mesh/structured.hpp"
#include "models/assembly_fe3d.hpp"
#include "models/assembly_modal.hpp"
#include "models/matrices_modal.hpp"

#include <Eigen/Eigenvalues>
#include "analysis/labels_fe3d.hpp"
#include "analysis/modes_axi.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

using namespace ew;
using models::Stiffening;

namespace {

const models::Material kSteel{2.1e11, 0.3, 7850.0};
constexpr double kOmega = 300.0 / 3.6 / 0.4;  // 300 km/h on a 0.4 m radius [rad/s]

// A revolved annulus (r 0.15..0.4 m, 40 mm thick), 3 x 2 Q4 section, 8 sectors: 288 DOF.
const models::Fe3dMatrices& tiny(Stiffening st) {
    static std::map<Stiffening, models::Fe3dMatrices> cache;
    auto it = cache.find(st);
    if (it == cache.end()) {
        auto sec = mesh::structured_rectangle({-0.02, 0.02, 0.15, 0.4}, 2, 3, mesh::ElementType::Q4);
        it = cache.emplace(st, models::assemble_fe3d(mesh::revolve(sec, 8), kSteel, st, 2)).first;
    }
    return it->second;
}

// Every mode of the tiny mesh by a dense generalized eigen-solver (no labels, no pairs).
models::ModalBasis whole_basis(const models::Fe3dMatrices& m) {
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Eigen::MatrixXd(m.K), Eigen::MatrixXd(m.M));
    models::ModalBasis b;
    b.mesh = m.mesh;
    b.X = es.eigenvectors();
    // Labelled as `modes` labels them (Model 2 names its roots from its basis' labels).
    const analysis::Fe3dModeLabeller labeller(m.mesh, kSteel);
    for (Eigen::Index i = 0; i < b.X.cols(); ++i) {
        models::ModalBasisMode md;
        md.number = static_cast<int>(i + 1);
        md.freq_hz = units::rad_to_hz(std::sqrt(std::max(0.0, es.eigenvalues()[i])));
        const analysis::Fe3dModeLabel l = labeller.label(b.X.col(i), Eigen::VectorXd(), md.freq_hz, analysis::kRigidHz);
        md.h = std::abs(l.h);
        md.nc = l.label.nc;
        md.family = l.label.family;
        md.h_fraction = l.h_fraction;
        b.modes.push_back(md);
    }
    return b;
}

std::vector<int> first(int k) {
    std::vector<int> v(k);
    for (int i = 0; i < k; ++i) v[i] = i;
    return v;
}

// The full 3-D problem M lambda^2 x + 2 Omega G lambda x + K0 x = 0 (lambda = -i omega) by
// a generic real eigen-solver on its companion matrix: roots with Re omega > 1 Hz, in the band.
std::vector<std::complex<double>> full_roots(const models::Fe3dMatrices& m, double Omega, double fmax_hz) {
    const Eigen::Index n = m.M.rows();
    Eigen::MatrixXd Md(m.M), K0 = Eigen::MatrixXd(m.K) + Omega * Omega * Eigen::MatrixXd(m.Ks), G(m.G);
    // lambda = s mu with s^2 ~ |M^-1 K0|: the companion form is then balanced.
    Eigen::LLT<Eigen::MatrixXd> llt(Md);
    const Eigen::MatrixXd MK = llt.solve(K0), MG = llt.solve(G);
    const double s = std::sqrt(MK.cwiseAbs().maxCoeff());
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    A.topRightCorner(n, n).setIdentity();
    A.bottomLeftCorner(n, n) = -MK / (s * s);
    A.bottomRightCorner(n, n) = (-2.0 * Omega / s) * MG;
    Eigen::EigenSolver<Eigen::MatrixXd> es(A, false);
    std::vector<std::complex<double>> out;
    const double wmax = units::hz_to_rad(fmax_hz);
    for (Eigen::Index k = 0; k < 2 * n; ++k) {
        const std::complex<double> w = std::complex<double>(0, s) * es.eigenvalues()[k];
        if (w.real() > units::hz_to_rad(1.0) && w.real() < wmax) out.push_back(w);
    }
    std::sort(out.begin(), out.end(), [](auto a, auto b) { return a.real() < b.real(); });
    return out;
}

analysis::CampbellSpec spec300(double fmax, int threads = 1) {
    analysis::CampbellSpec s;
    s.Omega = {kOmega};
    s.speed_kmh = {300.0};
    s.fmax_hz = fmax;
    s.threads = threads;
    return s;
}

// Elastic roots of a Campbell result as (|Re omega|, growth), ascending.
std::vector<std::complex<double>> elastic(const analysis::CampbellResult& r) {
    std::vector<std::complex<double>> out;
    for (const auto& x : r.roots)
        if (x.freq_hz() > 1.0) out.emplace_back(std::abs(x.omega.real()), x.omega.imag());
    std::sort(out.begin(), out.end(), [](auto a, auto b) { return a.real() < b.real(); });
    return out;
}

}  // namespace

TEST(ModalModel, ProjectionsAndIdentities) {
    const auto& m = tiny(Stiffening::Prestress);
    const models::ModalBasis b = whole_basis(m);
    const models::ModalMatrices r = analysis::pair_quadrature_partners(models::assemble_modal(m, b, first(60), 1), 1);
    ASSERT_EQ(r.size(), 60);
    const Eigen::MatrixXd& P = r.Phi;
    EXPECT_EQ(r.M, Eigen::MatrixXd::Identity(60, 60));
    EXPECT_LT((P.transpose() * Eigen::MatrixXd(m.M) * P - r.M).cwiseAbs().maxCoeff(), 1e-10);
    Eigen::VectorXd w2(60);
    for (int i = 0; i < 60; ++i) w2[i] = std::pow(units::hz_to_rad(b.modes[i].freq_hz), 2);
    const double ks = w2.maxCoeff();
    EXPECT_LT((r.K - Eigen::MatrixXd(w2.asDiagonal())).cwiseAbs().maxCoeff(), 1e-9 * ks);
    EXPECT_EQ(r.G, -r.G.transpose());
    EXPECT_EQ(r.B2, r.B2.transpose());
    EXPECT_EQ(r.Kg, r.Kg.transpose());
    EXPECT_EQ(r.Ks, r.Ks.transpose());
    auto dense = [&](const io::SparseReal& A) { return Eigen::MatrixXd(P.transpose() * Eigen::MatrixXd(A) * P); };
    auto rel = [](const Eigen::MatrixXd& A, const Eigen::MatrixXd& B) {
        return (A - B).cwiseAbs().maxCoeff() / B.cwiseAbs().maxCoeff();
    };
    EXPECT_LT(rel(r.G, dense(m.G)), 1e-12);
    EXPECT_LT(rel(r.B1, dense(m.B1)), 1e-12);
    EXPECT_LT(rel(r.B2, dense(m.B2)), 1e-12);
    EXPECT_LT(rel(r.Kg, dense(m.Kg)), 1e-12);
    EXPECT_LT(rel(r.Ks, dense(m.Ks)), 1e-12);
    EXPECT_LT(rel(r.Ks, dense(m.Kg) - dense(m.B2)), 1e-12);  // prestress = Kg - B2
    EXPECT_LT((r.c - P.transpose() * m.c).cwiseAbs().maxCoeff(), 1e-12 * r.c.cwiseAbs().maxCoeff());
    // The same bytes whatever the thread count.
    const models::ModalMatrices r4 = analysis::pair_quadrature_partners(models::assemble_modal(m, b, first(60), 4), 4);
    EXPECT_EQ(r4.G, r.G);
    EXPECT_EQ(r4.Ks, r.Ks);
    EXPECT_EQ(r4.B1, r.B1);
}

TEST(ModalModel, PaperStiffeningKeepsB1Unsymmetric) {
    const auto& m = tiny(Stiffening::Paper);
    const models::ModalMatrices r =
        analysis::pair_quadrature_partners(models::assemble_modal(m, whole_basis(m), first(40), 2), 2);
    const Eigen::MatrixXd P = r.Phi;
    const Eigen::MatrixXd ref = P.transpose() * (Eigen::MatrixXd(m.B1) - Eigen::MatrixXd(m.B2)) * P;
    EXPECT_LT((r.Ks - ref).cwiseAbs().maxCoeff(), 1e-12 * ref.cwiseAbs().maxCoeff());
    EXPECT_GT((r.B1 - r.B1.transpose()).cwiseAbs().maxCoeff(), 1e-6 * r.B1.cwiseAbs().maxCoeff());
}

TEST(ModalModel, ContainerRoundTripAndChecks) {
    const auto& m = tiny(Stiffening::Prestress);
    const models::ModalMatrices r =
        analysis::pair_quadrature_partners(models::assemble_modal(m, whole_basis(m), first(30), 1), 1);
    io::MatFile f;
    models::put_modal_matrices(f, r);
    const models::ModalMatrices g = models::get_modal_matrices(f);
    EXPECT_EQ(g.K, r.K);
    EXPECT_EQ(g.G, r.G);
    EXPECT_EQ(g.Phi, r.Phi);
    EXPECT_EQ(g.c, r.c);
    ASSERT_EQ(g.modes.size(), r.modes.size());
    EXPECT_EQ(g.modes[7].freq_hz, r.modes[7].freq_hz);
    EXPECT_EQ(g.stiffening, r.stiffening);
    auto broken = [&](const std::string& name, io::Value v) {
        io::MatFile h = f;
        h.set(name, std::move(v));
        return h;
    };
    Eigen::MatrixXd M = r.M;
    M(3, 4) = 1e-6;
    EXPECT_THROW(models::get_modal_matrices(broken("M", M)), DataError);
    Eigen::MatrixXd G = r.G;
    G(2, 2) = std::nan("");
    EXPECT_THROW(models::get_modal_matrices(broken("G", G)), DataError);
    EXPECT_THROW(models::get_modal_matrices(broken("c", Eigen::MatrixXd(Eigen::MatrixXd::Zero(29, 1)))), DataError);
    EXPECT_THROW(models::get_modal_matrices(broken("Ks", Eigen::MatrixXd(Eigen::MatrixXd::Zero(30, 31)))), DataError);
    EXPECT_THROW(models::get_modal_matrices(broken("Phi", Eigen::MatrixXd(r.Phi.topRows(10)))), DataError);
    Eigen::MatrixXd Gs = r.G;
    Gs(0, 1) += 1.0;  // no longer skew
    EXPECT_THROW(models::get_modal_matrices(broken("G", Gs)), DataError);
}

TEST(ModalModel, WholeSpaceBasisGivesTheFull3dRoots) {
    for (Stiffening st : {Stiffening::Prestress, Stiffening::Paper}) {
        const auto& m = tiny(st);
        const models::ModalBasis b = whole_basis(m);
        const models::ModalMatrices r =
            analysis::pair_quadrature_partners(models::assemble_modal(m, b, first(static_cast<int>(b.modes.size())), 2), 2);
        const double fmax = 20000;
        const auto modal = elastic(analysis::campbell_modal(r, spec300(fmax)));
        const auto full = full_roots(m, kOmega, fmax);
        ASSERT_GT(full.size(), 20u);
        ASSERT_EQ(modal.size(), full.size()) << models::to_string(st);
        double worst = 0, worst_growth = 0;
        for (size_t i = 0; i < full.size(); ++i) {
            worst = std::max(worst, std::abs(modal[i].real() - full[i].real()) / full[i].real());
            worst_growth =
                std::max(worst_growth, std::abs(std::abs(modal[i].imag()) - std::abs(full[i].imag())) / full[i].real());
        }
        EXPECT_LT(worst, 1e-8) << models::to_string(st);
        EXPECT_LT(worst_growth, 1e-8) << models::to_string(st);
        std::printf("whole space (%s): %zu roots below %.0f Hz at 300 km/h, max rel. difference %.2e\n",
                    models::to_string(st), full.size(), fmax, worst);
    }
}

TEST(ModalModel, LabelsAgreeWithTheSolidCampbell) {
    // Same roots and the same labels (h, direction, family, nc) as Model 1's own solver.
    const auto& m = tiny(Stiffening::Prestress);
    const models::ModalBasis b = whole_basis(m);
    const models::ModalMatrices r =
        analysis::pair_quadrature_partners(models::assemble_modal(m, b, first(static_cast<int>(b.modes.size())), 2), 2);
    analysis::CampbellSpec s = spec300(6000);
    s.rel_tol = 1e-6;
    const auto a = analysis::campbell_modal(r, s);
    const auto c = analysis::campbell_fe3d(m, s);
    ASSERT_EQ(a.roots.size(), c.roots.size());
    EXPECT_EQ(a.certified_points, 1);
    // The rigid zeros' shapes are any basis of the null space (Model 2 takes the rigid
    // motions by harmonic, Model 1 the solver's mixture): their h is not comparable.
    auto moving = [](const analysis::CampbellResult& res) {
        std::vector<analysis::CampbellRoot> out;
        for (const auto& q : res.roots)
            if (std::abs(q.omega.real()) > 2 * 3.141592653589793) out.push_back(q);
        return out;
    };
    const auto ra = moving(a), rc = moving(c);
    ASSERT_EQ(ra.size(), rc.size());
    ASSERT_GT(ra.size(), 10u);
    for (size_t i = 0; i < ra.size(); ++i) {
        const auto &x = ra[i], &y = rc[i];
        EXPECT_EQ(x.speed, y.speed);
        EXPECT_EQ(x.h, y.h) << i;
        // h = N_s / 2 (4 on 8 sectors) is a single discrete harmonic: no wave travels, Model 2
        // says standing where Model 1's labeller reports the sign it defaults to.
        if (2 * y.h != 8) {
            EXPECT_EQ(x.direction, y.direction) << i;
        }
        EXPECT_EQ(x.label.family, y.label.family) << i;
        EXPECT_EQ(x.label.nc, y.label.nc) << i;
        EXPECT_NEAR(x.omega.real(), y.omega.real(), 1e-6 * std::max(1.0, std::abs(y.omega.real()))) << i;
    }
    // Deterministic across thread counts.
    s.Omega = {0.0, kOmega, 2 * kOmega};
    s.speed_kmh = {0.0, 300.0, 600.0};
    const auto a1 = analysis::campbell_modal(r, s);
    s.threads = 3;
    const auto a3 = analysis::campbell_modal(r, s);
    ASSERT_EQ(a3.roots.size(), a1.roots.size());
    for (size_t i = 0; i < a1.roots.size(); ++i) {
        EXPECT_EQ(a3.roots[i].omega, a1.roots[i].omega);
        EXPECT_EQ(a3.roots[i].x, a1.roots[i].x);
    }
}

TEST(ModalModel, ConvergesToModel1AsTheBasisGrows) {
    const auto& m = tiny(Stiffening::Prestress);
    const models::ModalBasis b = whole_basis(m);
    const double fmax = 4000;
    const auto full = full_roots(m, kOmega, fmax);
    ASSERT_GT(full.size(), 5u);
    std::vector<double> err;
    for (double factor : {1.5, 2.0, 3.0, 5.0}) {
        const auto sel = models::select_below(b, factor * fmax);
        const models::ModalMatrices r = analysis::pair_quadrature_partners(models::assemble_modal(m, b, sel, 2), 2);
        // Roots a little above fmax too, so that one near the edge is not lost to the cut.
        const auto modal = elastic(analysis::campbell_modal(r, spec300(1.2 * fmax)));
        double worst = 0, sum = 0;
        for (auto w : full) {
            double best = INFINITY;
            for (auto z : modal) best = std::min(best, std::abs(z.real() - w.real()) / w.real());
            worst = std::max(worst, best);
            sum += best * best;
        }
        const double rms = std::sqrt(sum / full.size());
        std::printf("basis below %.1f x fmax (%zu modes): rel. frequency error max %.3e rms %.3e over %zu roots\n", factor,
                    sel.size(), worst, rms, full.size());
        err.push_back(rms);
    }
    // The truncation error is real (the band's roots move by 1e-6 with 1.5 x fmax) and
    // falls at every step of the cut-off.
    EXPECT_GT(err[0], 1e-7);
    for (size_t i = 1; i < err.size(); ++i) EXPECT_LT(err[i], err[i - 1]) << i;
    EXPECT_LT(err.back(), 0.1 * err[0]);
}

TEST(ModalModel, BasisSelectionKeepsPairsWhole) {
    const auto& m = tiny(Stiffening::Prestress);
    const analysis::Fe3dModes sm = analysis::fe3d_modes(m, 5000, 1);
    io::MatFile f = io::make_container("modes", "SI", {"modes", "test"}, nullptr);
    analysis::put_fe3d_modes(f, sm, m);
    const models::ModalBasis b = models::get_modal_basis(f, "test");
    ASSERT_EQ(b.modes.size(), sm.modes.size());
    int p = -1;
    for (size_t i = 0; i < b.modes.size(); ++i)
        if (b.modes[i].pair > static_cast<int>(i)) {
            p = static_cast<int>(i);
            break;
        }
    ASSERT_GE(p, 0);
    EXPECT_THROW(models::select_listed(b, {p + 1}), UsageError);
    const auto sel = models::select_listed(b, {p + 2, p + 1});
    EXPECT_EQ(sel, (std::vector<int>{p, p + 1}));
    EXPECT_THROW(models::select_listed(b, {static_cast<int>(b.modes.size()) + 1}), UsageError);
    const models::ModalMatrices r =
        analysis::pair_quadrature_partners(models::assemble_modal(m, b, models::select_below(b, 1e9), 1), 1);
    EXPECT_EQ(r.modes[p].pair, p + 1);
    // A basis from another mesh.
    auto sec = mesh::structured_rectangle({-0.02, 0.02, 0.15, 0.4}, 2, 2, mesh::ElementType::Q4);
    const auto other = models::assemble_fe3d(mesh::revolve(sec, 8), kSteel, Stiffening::Prestress, 1);
    EXPECT_THROW(models::assemble_modal(other, b, {0, 1}, 1), DataError);
    // An axi modes file.
    io::MatFile axi = io::make_container("modes", "SI", {"modes", "test"}, nullptr);
    axi.set("model", std::string("axi"));
    EXPECT_THROW(models::get_modal_basis(axi, "axi.mat"), DataError);
}
