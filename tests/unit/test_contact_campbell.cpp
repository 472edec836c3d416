// The wheel on the track in the eigen-analysis (analysis/campbell_axi_track.hpp,
// analysis/contact_spring.hpp), against independent answers:
//  - a two-mode wheel with a point spring: the veering gap at the crossing, 2 k phi_i phi_j
//    in omega^2 (exact for two modes), k phi_i phi_j / omega in frequency to first order,
//    growing linearly with k;
//  - Model 3 on the track as k -> 0: the free Campbell roots;
//  - Model 3 on the track against the coupled problem over its blocks assembled whole and
//    solved densely (every root in the band: the inertia certificate's count too);
//  - Model 2 on the whole basis against Model 1 with the spring, solved densely.
#include "analysis/campbell_axi_track.hpp"
#include "analysis/campbell_modal.hpp"
#include "analysis/contact_spring.hpp"
#include "analysis/labels_fe3d.hpp"
#include "analysis/modes_axi.hpp"
#include "core/units.hpp"
#include "mesh/extrude.hpp"
#include "mesh/structured.hpp"
#include "models/assembly_axi.hpp"
#include "models/assembly_fe3d.hpp"
#include "models/assembly_modal.hpp"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace ew;

namespace {

const models::Material kSteel{2.1e11, 0.3, 7850.0};
constexpr double kR = 0.4;

// An annulus r 0.15..0.4 m, 30 mm thick, Q8, its contact node on the outer rim mid-width.
mesh::SectionMesh annulus(int nz, int nr) {
    mesh::SectionMesh s = mesh::structured_rectangle({0.0, 0.03, 0.15, kR}, nz, nr, mesh::ElementType::Q8);
    int best = -1;
    for (int a = 0; a < s.num_nodes(); ++a)
        if (s.nodes(a, 1) == kR && (best < 0 || std::abs(s.nodes(a, 0) - 0.015) < std::abs(s.nodes(best, 0) - 0.015)))
            best = a;
    s.contact_node = best;
    s.R0 = kR;
    return s;
}

analysis::CampbellSpec spec(const std::vector<double>& Omega, double fmax) {
    analysis::CampbellSpec s;
    s.Omega = Omega;
    for (double O : Omega) s.speed_kmh.push_back(O * kR / units::kmh_to_ms);
    s.fmax_hz = fmax;
    s.keep_vectors = false;
    return s;
}

std::vector<double> positive(const analysis::CampbellResult& r, int speed) {
    std::vector<double> f;
    for (const auto& c : r.roots)
        if (c.speed == speed && c.freq_hz() > 1.0) f.push_back(c.freq_hz());
    std::sort(f.begin(), f.end());
    return f;
}

// A two-mode "wheel": M = I, K = diag(w1^2, w2^2), Ks = diag(s1, s2) (their squares cross
// as Omega grows), G = 0, the basis' radial values phi_i, phi_j at the contact node.
models::ModalMatrices two_modes(double phi_i, double phi_j) {
    models::ModalMatrices m;
    m.mesh.nodes = Eigen::MatrixX3d(1, 3);
    m.mesh.nodes << kR, 0, 0.015;
    m.mesh.node_theta = {0.0};
    m.mesh.contact_nodes = {0};
    m.mesh.R0 = kR;
    m.material = kSteel;
    const double w1 = units::hz_to_rad(1000), w2 = units::hz_to_rad(1100);
    m.M = Eigen::MatrixXd::Identity(2, 2);
    m.K = Eigen::Vector2d(w1 * w1, w2 * w2).asDiagonal();
    m.Ks = Eigen::Vector2d(4.0, -4.0).asDiagonal();
    m.G = m.B1 = m.B2 = m.Kg = Eigen::MatrixXd::Zero(2, 2);
    m.c = Eigen::VectorXd::Zero(2);
    m.Phi = Eigen::MatrixXd::Zero(3, 2);
    m.Phi(0, 0) = phi_i;
    m.Phi(0, 1) = phi_j;
    for (int i = 0; i < 2; ++i) {
        models::ModalBasisMode md;
        md.number = i + 1;
        md.freq_hz = units::rad_to_hz(std::sqrt(m.K(i, i)));
        md.h = 2 + i;
        m.modes.push_back(md);
    }
    return m;
}

TEST(ContactCampbell, TwoModeVeeringGapIsTwoKPhiPhi) {
    const double phi_i = 0.05, phi_j = 0.03;  // [1/sqrt(kg)]
    double previous = 0;
    for (double k : {1e5, 2e5, 4e5}) {
        models::ModalMatrices m = two_modes(phi_i, phi_j);
        analysis::ContactSpring s;
        s.normal = k;
        analysis::add_contact(m, analysis::fe3d_contact_directions(m.mesh, s));
        // The free diagonals with the spring's own shifts cross where
        // w1^2 + k phi_i^2 + 4 O^2 = w2^2 + k phi_j^2 - 4 O^2: there the gap is smallest.
        const double w1 = units::hz_to_rad(1000), w2 = units::hz_to_rad(1100);
        const double O = std::sqrt((w2 * w2 + k * phi_j * phi_j - w1 * w1 - k * phi_i * phi_i) / 8.0);
        analysis::CampbellSpec cs = spec({O - 1.0, O, O + 1.0}, 2000);
        cs.coupling_tol = 0;
        const analysis::CampbellResult r = analysis::campbell_modal(m, cs);
        const std::vector<double> f = positive(r, 1);
        ASSERT_EQ(f.size(), 2u);
        const double l0 = std::pow(units::hz_to_rad(f[0]), 2), l1 = std::pow(units::hz_to_rad(f[1]), 2);
        EXPECT_NEAR((l1 - l0) / (2 * k * phi_i * phi_j), 1.0, 1e-8);
        // The neighbours' gaps are larger: a minimum.
        for (int s2 : {0, 2}) {
            const std::vector<double> g = positive(r, s2);
            EXPECT_GT(g[1] - g[0], f[1] - f[0]);
        }
        // First order in frequency: k phi_i phi_j / omega (omega at the crossing).
        const double gap_hz = f[1] - f[0], w0 = units::hz_to_rad(0.5 * (f[0] + f[1]));
        EXPECT_NEAR(units::hz_to_rad(gap_hz) / (k * phi_i * phi_j / w0), 1.0, 1e-3);
        if (previous > 0) EXPECT_NEAR(gap_hz / previous, 2.0, 2e-3);  // linear in k
        previous = gap_hz;
        EXPECT_EQ(r.certified_points, r.points);
    }
}

TEST(ContactCampbell, Model3TendsToTheFreeWheelAsKVanishes) {
    const models::AxiMatrices m = models::assemble_axi(annulus(2, 5), kSteel, {0, 1, 2, 3, 4, 5},
                                                       models::Stiffening::Prestress, models::Kinematics::Exact, 1);
    const analysis::CampbellSpec cs = spec({0.0, 200.0, 400.0}, 3000);
    const analysis::CampbellResult free = analysis::campbell_axi(m, cs);
    analysis::ContactSpring s;
    s.normal = 1.0;  // N/m: nothing beside the wheel's modal stiffnesses
    const analysis::CampbellResult on =
        analysis::campbell_axi_on_track(m, cs, analysis::section_contact_directions(m.mesh, s));
    for (int k = 0; k < 3; ++k) {
        const std::vector<double> a = positive(free, k), b = positive(on, k);
        ASSERT_EQ(a.size(), b.size()) << "speed " << k;
        for (size_t i = 0; i < a.size(); ++i) EXPECT_NEAR(b[i] / a[i], 1.0, 1e-6) << "speed " << k << " root " << i;
    }
    EXPECT_EQ(on.certified_points, on.points);
}

// The coupled problem over the signed blocks 0, +-1, .., +-H assembled whole (dense) with the
// spring, its roots by a generic eigen-solver of the companion matrix: omega > 1 Hz in band.
std::vector<double> coupled_dense(const models::AxiMatrices& m, const std::vector<analysis::ContactDirection>& d, double Om,
                                  double fmax) {
    std::vector<std::pair<int, int>> blocks;
    for (const auto& [h, b] : m.harmonic) {
        blocks.emplace_back(h, 1);
        if (h > 0) blocks.emplace_back(h, -1);
    }
    const Eigen::Index n = m.M.rows(), N = n * static_cast<Eigen::Index>(blocks.size());
    Eigen::MatrixXd K0 = Eigen::MatrixXd::Zero(N, N), G = K0, M = K0;
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(N, static_cast<Eigen::Index>(d.size()));
    for (size_t b = 0; b < blocks.size(); ++b) {
        const auto& hb = m.harmonic.at(blocks[b].first);
        const Eigen::Index o = static_cast<Eigen::Index>(b) * n;
        K0.block(o, o, n, n) = Eigen::MatrixXd(hb.K) + Om * Om * Eigen::MatrixXd(hb.Ks);
        G.block(o, o, n, n) = blocks[b].second * 2.0 * Om * Eigen::MatrixXd(hb.Gs);
        M.block(o, o, n, n) = Eigen::MatrixXd(m.M);
        for (size_t j = 0; j < d.size(); ++j) {
            C(o + 3 * d[j].node, static_cast<Eigen::Index>(j)) = d[j].dr;
            C(o + 3 * d[j].node + 2, static_cast<Eigen::Index>(j)) = d[j].dz;
        }
    }
    for (size_t j = 0; j < d.size(); ++j)
        K0 += d[j].k * C.col(static_cast<Eigen::Index>(j)) * C.col(static_cast<Eigen::Index>(j)).transpose();
    // (K0 + omega G - omega^2 M) x = 0 as omega z = [[0, I], [M^-1 K0, M^-1 G]] z, scaled.
    const Eigen::LLT<Eigen::MatrixXd> llt(M);
    const Eigen::MatrixXd MK = llt.solve(K0), MG = llt.solve(G);
    const double s = std::sqrt(MK.cwiseAbs().maxCoeff());
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * N, 2 * N);
    A.topRightCorner(N, N).setIdentity();
    A.bottomLeftCorner(N, N) = MK / (s * s);
    A.bottomRightCorner(N, N) = MG / s;
    Eigen::EigenSolver<Eigen::MatrixXd> es(A, false);
    std::vector<double> f;
    for (Eigen::Index k = 0; k < 2 * N; ++k) {
        const std::complex<double> w = s * es.eigenvalues()[k];
        if (std::abs(w) > units::hz_to_rad(1.0))  // (zero roots: Jordan blocks, split by rounding)
            EXPECT_LT(std::abs(w.imag()), 1e-7 * std::abs(w)) << "a conservative gyroscopic system has real roots";
        const double hz = units::rad_to_hz(w.real());
        if (hz > 1.0 && hz < fmax) f.push_back(hz);
    }
    std::sort(f.begin(), f.end());
    return f;
}

TEST(ContactCampbell, Model3OnTrackMatchesTheWholeCoupledProblem) {
    const models::AxiMatrices m = models::assemble_axi(annulus(1, 2), kSteel, {0, 1, 2, 3}, models::Stiffening::Prestress,
                                                       models::Kinematics::Exact, 1);
    for (double angle : {0.0, 0.3}) {
        analysis::ContactSpring s;
        s.normal = 2e9;  // Hertz's order: strong coupling
        s.lateral = angle > 0 ? 5e8 : 0.0;
        s.angle = angle;
        const auto d = analysis::section_contact_directions(m.mesh, s);
        const analysis::CampbellSpec cs = spec({0.0, 150.0, 300.0}, 8000);
        const analysis::CampbellResult on = analysis::campbell_axi_on_track(m, cs, d);
        EXPECT_EQ(on.certified_points, on.points);  // the inertia count of the coupled model matched
        for (int k = 0; k < 3; ++k) {
            const std::vector<double> a = coupled_dense(m, d, cs.Omega[static_cast<size_t>(k)], cs.fmax_hz);
            std::vector<std::pair<double, double>> b;  // (frequency, its error bound) of the reduced solution
            for (const auto& c : on.roots)
                if (c.speed == k && c.freq_hz() > 1.0) b.emplace_back(c.freq_hz(), c.error_hz);
            std::sort(b.begin(), b.end());
            ASSERT_EQ(a.size(), b.size()) << "speed " << k << " angle " << angle;
            // Within the bound each root reports (plus the dense reference's own ~1e-8 of the
            // band), and that bound small.
            for (size_t i = 0; i < a.size(); ++i) {
                EXPECT_LE(std::abs(b[i].first - a[i]), b[i].second + 1e-8 * cs.fmax_hz) << "speed " << k << " root " << i;
                EXPECT_LT(b[i].second, 1e-2 * a[i]) << "speed " << k << " root " << i;
                EXPECT_NEAR(b[i].first / a[i], 1.0, 2e-4) << "speed " << k << " root " << i;
            }
        }
    }
}

// Model 1 (the revolved annulus, 8 sectors) with the spring, solved densely, against Model 2
// on its whole basis of modes with the spring k Phi_c^T Phi_c: the same problem.
TEST(ContactCampbell, Model2OnItsWholeBasisIsModel1OnTheTrack) {
    const auto sec = mesh::structured_rectangle({-0.02, 0.02, 0.15, kR}, 2, 3, mesh::ElementType::Q4);
    mesh::SolidMesh sm = mesh::revolve(sec, 8);
    models::Fe3dMatrices f = models::assemble_fe3d(sm, kSteel, models::Stiffening::Prestress, 1);
    ASSERT_FALSE(f.mesh.contact_nodes.empty());  // the circle of the section's contact node; theta = 0 first
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Eigen::MatrixXd(f.K), Eigen::MatrixXd(f.M));
    models::ModalBasis b;
    b.mesh = f.mesh;
    b.X = es.eigenvectors();
    std::vector<int> all;
    for (Eigen::Index i = 0; i < b.X.cols(); ++i) {
        models::ModalBasisMode md;
        md.number = static_cast<int>(i + 1);
        md.freq_hz = units::rad_to_hz(std::sqrt(std::max(0.0, es.eigenvalues()[i])));
        b.modes.push_back(md);
        all.push_back(static_cast<int>(i));
    }
    models::ModalMatrices mm = models::assemble_modal(f, b, all, 1);
    analysis::ContactSpring s;
    s.normal = 1e9;
    s.lateral = 3e8;
    s.angle = 0.2;
    analysis::add_contact(f, analysis::fe3d_contact_directions(f.mesh, s));
    analysis::add_contact(mm, analysis::fe3d_contact_directions(mm.mesh, s));
    const double Om = 150.0, fmax = 6000;
    analysis::CampbellSpec cs = spec({Om}, fmax);
    cs.coupling_tol = 0;
    const std::vector<double> modal = positive(analysis::campbell_modal(mm, cs), 0);
    // Model 1 whole: (K0 + omega 2 Omega (-i G)... as the real companion of M l^2 + 2 Omega G l + K0 = 0, l = -i omega.
    const Eigen::Index n = f.M.rows();
    const Eigen::MatrixXd Md(f.M), K0 = Eigen::MatrixXd(f.K) + Om * Om * Eigen::MatrixXd(f.Ks), G(f.G);
    const Eigen::LLT<Eigen::MatrixXd> llt(Md);
    const Eigen::MatrixXd MK = llt.solve(K0), MG = llt.solve(G);
    const double sc = std::sqrt(MK.cwiseAbs().maxCoeff());
    Eigen::MatrixXd A = Eigen::MatrixXd::Zero(2 * n, 2 * n);
    A.topRightCorner(n, n).setIdentity();
    A.bottomLeftCorner(n, n) = -MK / (sc * sc);
    A.bottomRightCorner(n, n) = (-2.0 * Om / sc) * MG;
    Eigen::EigenSolver<Eigen::MatrixXd> e3(A, false);
    std::vector<double> full;
    for (Eigen::Index k = 0; k < 2 * n; ++k) {
        const std::complex<double> w = std::complex<double>(0, sc) * e3.eigenvalues()[k];
        const double hz = units::rad_to_hz(w.real());
        if (hz > 1.0 && hz < fmax) full.push_back(hz);
    }
    std::sort(full.begin(), full.end());
    ASSERT_EQ(modal.size(), full.size());
    for (size_t i = 0; i < full.size(); ++i) EXPECT_NEAR(modal[i] / full[i], 1.0, 1e-7) << "root " << i;
}

TEST(ContactCampbell, RefusesWhatIsNotAConservativeSpring) {
    const models::AxiMatrices m =
        models::assemble_axi(annulus(1, 2), kSteel, {0, 1}, models::Stiffening::Prestress, models::Kinematics::Exact, 1);
    analysis::ContactSpring s;
    s.normal = -1e9;
    EXPECT_THROW(analysis::section_contact_directions(m.mesh, s), UsageError);
    s.normal = 1e9;
    s.lateral = -1;
    EXPECT_THROW(analysis::section_contact_directions(m.mesh, s), UsageError);
    s.lateral = 0;
    analysis::CampbellSpec cs = spec({0.0}, 3000);
    cs.frame = analysis::Frame::Rotating;
    EXPECT_THROW(analysis::campbell_axi_on_track(m, cs, analysis::section_contact_directions(m.mesh, s)), UsageError);
}

}  // namespace
