// Receptances at points fixed in space, against independent answers:
//  - Model 3's reduced solve (modes + static responses) against the direct sparse solve of
//    the damped equations, at and between the resonances, at rest and at speed;
//  - reciprocity at rest, H_ij(A <- B) = H_ji(B <- A), its breaking by the gyroscopic terms
//    at speed and its exact form there, H_ij(Omega) = H_ji(-Omega);
//  - the resonances the grid is refined on are the Campbell roots at that speed;
//  - the half-power bandwidth of a peak is the loss factor times its frequency, and the
//    material frame moves it: a wave of harmonic s at w is damped at w + s Omega;
//  - Model 1 (3-D, direct) and Model 2 (its modes) against Model 3 on the same section.
#include "analysis/quadrature_pairs.hpp"
#include "analysis/campbell_axi.hpp"
#include "analysis/modes_fe3d.hpp"
#include "core/units.hpp"
#include "io/container.hpp"
#include "mesh/extrude.hpp"
#include "mesh/structured.hpp"
#include "models/assembly_axi.hpp"
#include "models/assembly_fe3d.hpp"
#include "models/assembly_modal.hpp"
#include "response/frf.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace ew;
using response::FrfMethod;
using response::FrfResult;
using response::FrfSpec;

namespace {

const models::Material kSteel{2.1e11, 0.3, 7850.0};
constexpr double kR = 0.4;
const double kOmega = 600 / 3.6 / kR;                   // 600 km/h on a 0.4 m wheel [rad/s]
const Eigen::Vector3d kRim(0.015, kR, 0.0);             // mid-width of the outer face
const Eigen::Vector3d kWeb(0.0, 0.3, 60 * M_PI / 180);  // on a side face, 60 degrees round

mesh::SectionMesh section() { return mesh::structured_rectangle({0.0, 0.03, 0.15, kR}, 2, 5, mesh::ElementType::Q8); }

const models::AxiMatrices& axi() {
    static const models::AxiMatrices m = models::assemble_axi(section(), kSteel, {0, 1, 2, 3, 4, 5, 6},
                                                              models::Stiffening::Prestress, models::Kinematics::Exact, 2);
    return m;
}

FrfSpec spec(double Omega, std::vector<double> f, FrfMethod method, response::Damping d) {
    FrfSpec s;
    s.Omega = Omega;
    s.frequencies_hz = std::move(f);
    s.method = method;
    s.damping = std::move(d);
    s.threads = 2;
    return s;
}

response::Damping hysteretic(double eta) { return response::make_damping("hysteretic", std::to_string(eta), "", ""); }
response::Damping undamped() { return response::make_damping("none", "", "", ""); }

// max over frequencies of max_terms |A - B| / max_terms |B|.
double rel_diff(const Eigen::MatrixXcd& A, const Eigen::MatrixXcd& B) {
    double worst = 0;
    for (Eigen::Index k = 0; k < A.rows(); ++k)
        worst = std::max(worst, (A.row(k) - B.row(k)).cwiseAbs().maxCoeff() / B.row(k).cwiseAbs().maxCoeff());
    return worst;
}

// The 3 x 3 terms transposed (ij -> ji).
Eigen::MatrixXcd transposed_terms(const Eigen::MatrixXcd& H) {
    Eigen::MatrixXcd T(H.rows(), 9);
    for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) T.col(3 * i + j) = H.col(3 * j + i);
    return T;
}

std::vector<double> resonance_freqs(const FrfResult& r, double lo, double hi) {
    std::vector<double> f;
    for (const auto& p : r.resonances)
        if (p.freq_hz > lo && p.freq_hz < hi) f.push_back(p.freq_hz);
    return f;
}

}  // namespace

TEST(FrfAxi, ReducedEqualsDirectSolveOfTheDampedEquations) {
    for (double Omega : {0.0, kOmega}) {
        const std::vector<double> kOffPeak = {50, 400, 1234, 2500};
        FrfSpec s = spec(Omega, kOffPeak, FrfMethod::Reduced, hysteretic(2e-3));
        s.point = kRim;
        s.force_point = kWeb;
        // Add every resonance below 3 kHz: the peaks are where a poor basis shows.
        const FrfResult probe = response::frf_axi(axi(), s);
        // (Not the free wheel's rigid tilt whirl: without strain it is undamped, its peak infinite.)
        for (const auto& p : probe.resonances)
            if (p.freq_hz > 20 && p.freq_hz < 3000 && p.bandwidth_hz > 1e-5 * p.freq_hz)
                s.frequencies_hz.push_back(p.freq_hz);
        std::sort(s.frequencies_hz.begin(), s.frequencies_hz.end());
        s.frequencies_hz.erase(std::unique(s.frequencies_hz.begin(), s.frequencies_hz.end()), s.frequencies_hz.end());
        ASSERT_GT(s.frequencies_hz.size(), 12u);
        const FrfResult red = response::frf_axi(axi(), s);
        s.method = FrfMethod::Direct;
        const FrfResult dir = response::frf_axi(axi(), s);
        // On a peak the value is 1/eta times more sensitive to the basis: 1e-3 there, 1e-4 between.
        for (Eigen::Index k = 0; k < red.H.rows(); ++k) {
            const bool peak = std::count(kOffPeak.begin(), kOffPeak.end(), red.freq_hz(k)) == 0;
            EXPECT_LT(rel_diff(red.H.row(k), dir.H.row(k)), peak ? 1e-3 : 1e-4)
                << "Omega " << Omega << " at " << red.freq_hz(k) << " Hz";
        }
    }
}

TEST(FrfAxi, ReciprocityAtRestAndItsGyroscopicFormAtSpeed) {
    const std::vector<double> f = {150, 700, 1500, 2800};
    for (FrfMethod method : {FrfMethod::Direct, FrfMethod::Reduced}) {
        auto between = [&](double Omega, const Eigen::Vector3d& resp, const Eigen::Vector3d& force) {
            FrfSpec s = spec(Omega, f, method, hysteretic(1e-3));
            s.point = resp;
            s.force_point = force;
            return response::frf_axi(axi(), s).H;
        };
        const Eigen::MatrixXcd rest_ab = between(0, kRim, kWeb), rest_ba = between(0, kWeb, kRim);
        EXPECT_LT(rel_diff(rest_ab, transposed_terms(rest_ba)), 1e-9);
        const Eigen::MatrixXcd fwd_ab = between(kOmega, kRim, kWeb), fwd_ba = between(kOmega, kWeb, kRim);
        const Eigen::MatrixXcd bwd_ba = between(-kOmega, kWeb, kRim);
        EXPECT_LT(rel_diff(fwd_ab, transposed_terms(bwd_ba)), 1e-9);
        EXPECT_GT(rel_diff(fwd_ab, transposed_terms(fwd_ba)), 1e-2) << "the rotation must break plain reciprocity";
    }
}

TEST(FrfAxi, ResonancesAreTheCampbellRootsAtThatSpeed) {
    FrfSpec s = spec(kOmega, {}, FrfMethod::Reduced, hysteretic(1e-3));
    s.grid.f_lo = 20, s.grid.f_hi = 3000;
    s.point = kRim;
    const FrfResult r = response::frf_axi(axi(), s);
    analysis::CampbellSpec cs;
    cs.Omega = {kOmega};
    cs.speed_kmh = {600};
    cs.fmax_hz = 3100;
    const analysis::CampbellResult c = analysis::campbell_axi(axi(), cs);
    std::vector<double> roots;
    for (const auto& root : c.roots)
        if (root.freq_hz() > 25 && root.freq_hz() < 2900) roots.push_back(root.freq_hz());
    std::sort(roots.begin(), roots.end());
    const std::vector<double> poles = resonance_freqs(r, 25, 2900);
    ASSERT_EQ(poles.size(), roots.size());
    for (size_t k = 0; k < roots.size(); ++k) EXPECT_NEAR(poles[k], roots[k], 1e-6 * roots[k]) << "root " << k;
    // The grid resolves every peak: points at most a quarter bandwidth apart across it.
    for (const auto& p : r.resonances) {
        if (p.freq_hz < 25 || p.freq_hz > 2900 || p.bandwidth_hz < 1e-6 * p.freq_hz) continue;  // (undamped: rigid whirl)
        const double* lo =
            std::lower_bound(r.freq_hz.data(), r.freq_hz.data() + r.freq_hz.size(), p.freq_hz - p.bandwidth_hz);
        const double* hi =
            std::upper_bound(r.freq_hz.data(), r.freq_hz.data() + r.freq_hz.size(), p.freq_hz + p.bandwidth_hz);
        EXPECT_GE(hi - lo, 8) << "resonance at " << p.freq_hz << " Hz, bandwidth " << p.bandwidth_hz;
    }
}

TEST(FrfAxi, HalfPowerBandwidthIsTheLossFactorInTheMaterialFrame) {
    // Harmonic 3 alone, one axial mode; eta = 4e-3. At rest its peak is eta f wide. At speed the
    // viscous form beta (w + s Omega) damps the forward and the backward wave differently,
    // each by its material frequency: bandwidth_k = beta |w_k + s Omega| (its strain-energy share).
    const double eta = 4e-3;
    FrfSpec s = spec(0, {}, FrfMethod::Reduced, hysteretic(eta));
    s.harmonics = {3};
    s.grid.f_lo = 100, s.grid.f_hi = 3000;
    s.grid.per_bandwidth = 40;
    s.point = kRim;
    const FrfResult r = response::frf_axi(axi(), s);
    ASSERT_FALSE(r.resonances.empty());
    const response::Resonance p = r.resonances.front();
    EXPECT_NEAR(p.bandwidth_hz, eta * p.freq_hz, 0.02 * eta * p.freq_hz);
    // Measure the half-power width on the computed curve (the zz or rr term, whichever peaks).
    int term = 0;
    double peak = 0;
    Eigen::Index kp = 0;
    for (int j : {0, 8})
        for (Eigen::Index k = 0; k < r.H.rows(); ++k)
            if (std::abs(p.freq_hz - r.freq_hz(k)) < 2 * p.bandwidth_hz && std::abs(r.H(k, j)) > peak)
                peak = std::abs(r.H(k, j)), term = j, kp = k;
    Eigen::Index a = kp, b = kp;
    while (a > 0 && std::abs(r.H(a, term)) > peak / std::sqrt(2.0)) --a;
    while (b + 1 < r.H.rows() && std::abs(r.H(b, term)) > peak / std::sqrt(2.0)) ++b;
    EXPECT_NEAR(r.freq_hz(b) - r.freq_hz(a), eta * p.freq_hz, 0.1 * eta * p.freq_hz);

    // Viscous material damping at speed: the pole shift of each wave follows w + s Omega.
    FrfSpec v = spec(kOmega, {}, FrfMethod::Reduced, response::make_damping("viscous", "", "1e-7", ""));
    v.harmonics = {3};
    v.grid.f_lo = 100, v.grid.f_hi = 3000;
    v.point = kRim;
    const FrfResult rv = response::frf_axi(axi(), v);
    FrfSpec v0 = v;
    v0.Omega = 0;
    const FrfResult rest = response::frf_axi(axi(), v0);
    ASSERT_GE(rv.resonances.size(), 2u);
    const double fn = rest.resonances.front().freq_hz;
    for (const auto& q : rv.resonances) {
        if (std::abs(q.freq_hz - fn) > 0.2 * fn) continue;
        // The wave's harmonic s = q.h (signed); its material frequency w + s Omega ~ omega_n.
        const double w_mat = units::hz_to_rad(q.freq_hz) + q.h * kOmega;
        EXPECT_NEAR(w_mat / units::hz_to_rad(fn), 1.0, 0.05) << "wave h " << q.h;
        // bandwidth = beta omega_n^2 w_mat / (omega (1 + gyroscopic share)): compare with the rest
        // value scaled by w_mat / omega_n, within the gyroscopic share of this mode (few %).
        const double expect = rest.resonances.front().bandwidth_hz * w_mat / units::hz_to_rad(fn) * fn / q.freq_hz;
        EXPECT_NEAR(q.bandwidth_hz, expect, 0.1 * expect) << "wave h " << q.h << " at " << q.freq_hz << " Hz";
    }
}

namespace {

// The same section revolved into 48 H20 sectors; Model 3 sums the harmonics they carry (0..24).
constexpr int kSectors = 48;

const models::AxiMatrices& axi_to_12() {
    static const models::AxiMatrices m = [] {
        std::vector<int> hs;
        for (int h = 0; h <= kSectors / 2; ++h) hs.push_back(h);
        return models::assemble_axi(section(), kSteel, hs, models::Stiffening::Prestress, models::Kinematics::Exact, 2);
    }();
    return m;
}

const models::Fe3dMatrices& solid() {
    static const models::Fe3dMatrices m =
        models::assemble_fe3d(mesh::revolve(section(), kSectors), kSteel, models::Stiffening::Prestress, 2);
    return m;
}

// Model 2 on the 3-D modes below 6 kHz (three times the band compared).
const models::ModalMatrices& modal() {
    static const models::ModalMatrices m = [] {
        const analysis::Fe3dModes sm = analysis::fe3d_modes(solid(), 6000, 2);
        io::MatFile f = io::make_container("modes", "SI", {"modes", "test"}, nullptr);
        analysis::put_fe3d_modes(f, sm, solid());
        const models::ModalBasis b = models::get_modal_basis(f, "test");
        return analysis::pair_quadrature_partners(models::assemble_modal(solid(), b, models::select_below(b, 6000), 2), 2);
    }();
    return m;
}

}  // namespace

TEST(FrfModels, Model1AndModel2AgreeWithModel3OnTheSameSection) {
    // Cross receptances between a rim point and a point of the side face 45 degrees round,
    // between resonances, at rest (damped) and at 600 km/h (undamped: Model 1's material
    // damping at speed is refused). The models differ by Model 1's mesh in theta and, for
    // Model 2, by the modes left out of its basis: 1-3 %, and a few times less once their
    // static flexibility (the residual) is added.
    const Eigen::Vector3d force(0.03, 0.3, M_PI / 4);
    for (double Omega : {0.0, kOmega}) {
        FrfSpec s = spec(Omega, {300, 900}, FrfMethod::Direct, Omega == 0 ? hysteretic(2e-3) : undamped());
        s.point = kRim;
        s.force_point = force;
        const FrfResult m3 = response::frf_axi(axi_to_12(), s);
        const FrfResult m1 = response::frf_fe3d(solid(), s);
        s.method = FrfMethod::Reduced;
        const FrfResult m2 = response::frf_modal(modal(), s);
        const FrfResult m2r = response::frf_modal(modal(), s, &solid());
        std::printf("Omega %.1f rad/s: Model 1 vs 3 %.2e, Model 2 vs 1 %.2e, with the residual flexibility %.2e\n", Omega,
                    rel_diff(m1.H, m3.H), rel_diff(m2.H, m1.H), rel_diff(m2r.H, m1.H));
        EXPECT_LT(rel_diff(m1.H, m3.H), 0.03) << "Model 1 vs 3, Omega " << Omega;
        EXPECT_LT(rel_diff(m2.H, m1.H), 0.04) << "Model 2 vs 1, Omega " << Omega;
        EXPECT_LT(rel_diff(m2r.H, m1.H), 2e-3) << "Model 2 with its residual flexibility vs Model 1, Omega " << Omega;
        // And the speed changes them by more than that (the comparison is not blind to it).
        if (Omega > 0) {
            FrfSpec rest = spec(0, {300, 900}, FrfMethod::Direct, undamped());
            rest.point = kRim;
            rest.force_point = force;
            EXPECT_GT(rel_diff(response::frf_axi(axi_to_12(), rest).H, m3.H), 0.1);
        }
    }
}

TEST(FrfModels, Model2ReciprocityAndDeterminism) {
    const std::vector<double> f = {250, 800, 1600};
    auto between = [&](double Omega, const Eigen::Vector3d& resp, const Eigen::Vector3d& force, int threads) {
        FrfSpec s = spec(Omega, f, FrfMethod::Reduced, response::make_damping("modal", "", "", ""));
        s.point = resp;
        s.force_point = force;
        s.threads = threads;
        return response::frf_modal(modal(), s).H;
    };
    const Eigen::Vector3d other(0.03, 0.3, M_PI / 4);
    EXPECT_LT(rel_diff(between(0, kRim, other, 2), transposed_terms(between(0, other, kRim, 2))), 1e-9);
    const Eigen::MatrixXcd fwd = between(kOmega, kRim, other, 2);
    EXPECT_LT(rel_diff(fwd, transposed_terms(between(-kOmega, other, kRim, 2))), 1e-9);
    EXPECT_TRUE(fwd == between(kOmega, kRim, other, 1)) << "threads change the result";
}
