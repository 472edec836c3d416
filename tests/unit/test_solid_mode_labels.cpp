// Labels of Model 1 (3-D) modes: synthetic fields whose harmonic content is known in
// closed form (standing and travelling harmonics, rigid motions, mixtures), the real
// modes of a revolved annulus against Model 3's labels of the same section, and the
// refusal of meshes that are not exactly cyclic.
#include "analysis/modes_axi.hpp"
#include "analysis/labels_fe3d.hpp"
#include "core/errors.hpp"
#include "core/units.hpp"
#include "mesh/extrude.hpp"
#include "mesh/structured.hpp"
#include "models/assembly_axi.hpp"
#include "models/assembly_fe3d.hpp"
#include "solve/sym_modes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <cstdio>
#include <functional>
#include <numbers>

using namespace ew;
using analysis::Family;
using cd = std::complex<double>;

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double Z0 = 0.0, Z1 = 0.05, R0 = 0.2, R1 = 0.4;
const models::Material kSteel{2.1e11, 0.3, 7850.0};

mesh::ElementType section_type(mesh::SolidType t) {
    return t == mesh::SolidType::H8 ? mesh::ElementType::Q4 : mesh::ElementType::Q8;
}
mesh::SolidMesh solid(mesh::SolidType t, int sectors, int nz = 2, int nr = 3) {
    return mesh::revolve(mesh::structured_rectangle({Z0, Z1, R0, R1}, nz, nr, section_type(t)), sectors);
}

// Section shapes (z, r) -> value: smooth, different per component, with sign changes.
double f_r(double z, double r) { return 1.0 + 3.0 * (r - R0) - 20.0 * z * (r - 0.3); }
double f_t(double z, double r) { return 0.4 - 2.0 * (r - 0.3) + 5.0 * z; }
double f_z(double z, double r) { return 0.7 * std::cos(12.0 * (r - R0)) + 4.0 * z; }

using CylField = std::function<std::array<cd, 3>(double z, double r, double theta)>;

// The complex Cartesian field (real and imaginary DOF vectors) of a field given in
// cylindrical components, at every node (mid-angle nodes of H20 included).
std::pair<Eigen::VectorXd, Eigen::VectorXd> cartesian(const mesh::SolidMesh& m, const CylField& u) {
    Eigen::VectorXd xr(3 * m.num_nodes()), xi(3 * m.num_nodes());
    for (int a = 0; a < m.num_nodes(); ++a) {
        const int s = m.node_section[a];
        const double t = m.node_theta[a], c = std::cos(t), sn = std::sin(t);
        const auto w = u(m.section.nodes(s, 0), m.section.nodes(s, 1), t);
        const cd ux = c * w[0] - sn * w[1], uy = sn * w[0] + c * w[1];
        xr[3 * a] = ux.real(), xi[3 * a] = ux.imag();
        xr[3 * a + 1] = uy.real(), xi[3 * a + 1] = uy.imag();
        xr[3 * a + 2] = w[2].real(), xi[3 * a + 2] = w[2].imag();
    }
    return {xr, xi};
}

// The real-form section vector (V_r, V_t, V_z) of the shapes above, with `on` masking
// components, and its Model 3 label: what the 3-D label must reproduce.
Eigen::VectorXd section_vector(const mesh::SectionMesh& s, std::array<double, 3> on) {
    Eigen::VectorXd v(3 * s.num_nodes());
    for (int a = 0; a < s.num_nodes(); ++a) {
        const double z = s.nodes(a, 0), r = s.nodes(a, 1);
        v[3 * a] = on[0] * f_r(z, r), v[3 * a + 1] = on[1] * f_t(z, r), v[3 * a + 2] = on[2] * f_z(z, r);
    }
    return v;
}
analysis::ModeLabel axi_label(const mesh::SectionMesh& s, const Eigen::VectorXd& v, double freq_hz) {
    const auto A = models::assemble_axi(s, kSteel, {0}, models::Stiffening::None, models::Kinematics::Exact);
    return analysis::label_axi_mode(s, A.M, kSteel, v, freq_hz, analysis::kRigidHz);
}

void expect_same_label(const analysis::ModeLabel& a, const analysis::ModeLabel& b, const std::string& what) {
    EXPECT_EQ(a.family, b.family) << what;
    EXPECT_EQ(a.nc, b.nc) << what;
    EXPECT_NEAR(a.frac_r, b.frac_r, 1e-9) << what;
    EXPECT_NEAR(a.frac_t, b.frac_t, 1e-9) << what;
    EXPECT_NEAR(a.frac_z, b.frac_z, 1e-9) << what;
}

class Fe3dLabels : public ::testing::TestWithParam<mesh::SolidType> {};

}  // namespace

TEST_P(Fe3dLabels, StandingHarmonicOfAnyOrientation) {
    const auto m = solid(GetParam(), 16);
    const analysis::Fe3dModeLabeller L(m, kSteel);
    const Eigen::VectorXd v = section_vector(m.section, {1, 1, 1});
    const auto want = axi_label(m.section, v, 500.0);
    for (int h : {1, 2, 3, 5, 8}) {
        for (double phi : {0.0, 0.7, kPi / 2}) {
            // Re(T V e^{i(h t + phi)}): u_r = V_r cos, u_t = -V_t sin, u_z = V_z cos.
            auto [xr, xi] = cartesian(m, [&](double z, double r, double t) {
                const double c = std::cos(h * t + phi), s = std::sin(h * t + phi);
                return std::array<cd, 3>{f_r(z, r) * c, -f_t(z, r) * s, f_z(z, r) * c};
            });
            for (bool as_complex : {false, true}) {
                // The same real field, also given as a complex vector with a global phase.
                Eigen::VectorXd yr = xr, yi;
                if (as_complex) yr = 0.6 * xr, yi = 0.8 * xr;
                const auto got = L.label(yr, yi, 500.0, analysis::kRigidHz);
                const std::string what = "h " + std::to_string(h) + " phi " + std::to_string(phi);
                EXPECT_EQ(got.h, h) << what;
                EXPECT_NEAR(got.h_fraction, 1.0, 1e-12) << what;
                EXPECT_DOUBLE_EQ(got.sign_fraction, h == 8 ? 1.0 : 0.5) << what;  // 8 = N/2: one harmonic
                if (h != 8) expect_same_label(got.label, want, what);
            }
        }
    }
}

TEST_P(Fe3dLabels, AxisymmetricFieldsAreHarmonicZero) {
    const auto m = solid(GetParam(), 12);
    const analysis::Fe3dModeLabeller L(m, kSteel);
    // h = 0 splits into (V_r, V_z) modes and torsion (V_t alone).
    auto [xr, xi] = cartesian(m, [](double z, double r, double) { return std::array<cd, 3>{f_r(z, r), 0.0, f_z(z, r)}; });
    auto got = L.label(xr, xi, 900.0, analysis::kRigidHz);
    EXPECT_EQ(got.h, 0);
    EXPECT_NEAR(got.h_fraction, 1.0, 1e-12);
    EXPECT_EQ(got.sign_fraction, 1.0);
    expect_same_label(got.label, axi_label(m.section, section_vector(m.section, {1, 0, 1}), 900.0), "breathing");

    auto [tr, ti] = cartesian(m, [](double z, double r, double) { return std::array<cd, 3>{0.0, f_t(z, r), 0.0}; });
    got = L.label(tr, Eigen::VectorXd(), 900.0, analysis::kRigidHz);
    EXPECT_EQ(got.h, 0);
    EXPECT_NEAR(got.h_fraction, 1.0, 1e-12);
    EXPECT_EQ(got.label.family, Family::Circumferential);
    expect_same_label(got.label, axi_label(m.section, section_vector(m.section, {0, 1, 0}), 900.0), "torsion");
}

TEST_P(Fe3dLabels, TravellingWavesAreSigned) {
    const auto m = solid(GetParam(), 16);
    const analysis::Fe3dModeLabeller L(m, kSteel);
    const auto want = axi_label(m.section, section_vector(m.section, {1, 1, 1}), 500.0);
    for (int h : {1, 3, 6}) {
        // Forward: q = T V e^{i h t}, so q e^{-i w t} = T V e^{i(h t - w t)} travels to +theta.
        auto fwd = [&](double z, double r, double t) {
            const cd e = std::polar(1.0, h * t);
            return std::array<cd, 3>{f_r(z, r) * e, cd(0, 1) * f_t(z, r) * e, f_z(z, r) * e};
        };
        // Backward: the conjugate field, the same motion with theta reversed.
        auto bwd = [&](double z, double r, double t) {
            auto w = fwd(z, r, t);
            return std::array<cd, 3>{std::conj(w[0]), std::conj(w[1]), std::conj(w[2])};
        };
        auto [fr, fi] = cartesian(m, fwd);
        auto [br, bi] = cartesian(m, bwd);
        auto got = L.label(fr, fi, 500.0, analysis::kRigidHz);
        EXPECT_EQ(got.h, h);
        EXPECT_NEAR(got.sign_fraction, 1.0, 1e-12);
        EXPECT_NEAR(got.h_fraction, 1.0, 1e-12);
        expect_same_label(got.label, want, "forward h " + std::to_string(h));
        got = L.label(br, bi, 500.0, analysis::kRigidHz);
        EXPECT_EQ(got.h, -h);
        EXPECT_NEAR(got.sign_fraction, 1.0, 1e-12);
        expect_same_label(got.label, want, "backward h " + std::to_string(h));
        // 0.9 forward + 0.3 backward (equal shapes): energies 0.81 : 0.09.
        got = L.label(0.9 * fr + 0.3 * br, 0.9 * fi + 0.3 * bi, 500.0, analysis::kRigidHz);
        EXPECT_EQ(got.h, h);
        EXPECT_NEAR(got.sign_fraction, 0.9, 1e-12);
        // Their sum with equal weights is a real standing wave: cos + cos.
        got = L.label(fr + br, fi + bi, 500.0, analysis::kRigidHz);
        EXPECT_EQ(got.h, h);
        EXPECT_EQ(got.sign_fraction, 0.5);
        expect_same_label(got.label, want, "standing h " + std::to_string(h));
    }
}

TEST_P(Fe3dLabels, RigidMotions) {
    const auto m = solid(GetParam(), 12);
    const analysis::Fe3dModeLabeller L(m, kSteel);
    const int n = m.num_nodes();
    auto motion = [&](int which) {
        Eigen::VectorXd v = Eigen::VectorXd::Zero(3 * n);
        for (int a = 0; a < n; ++a) {
            if (which < 3) v[3 * a + which] = 1.0;
            else v[3 * a] = -m.nodes(a, 1), v[3 * a + 1] = m.nodes(a, 0);  // spin about z
        }
        return v;
    };
    for (int k = 0; k < 2; ++k) {  // translations x, y: u_r = cos, u_t = -sin (or sin, cos)
        const auto got = L.label(motion(k), {}, 0.0, analysis::kRigidHz);
        EXPECT_EQ(got.h, 1) << k;
        EXPECT_NEAR(got.h_fraction, 1.0, 1e-12) << k;
        EXPECT_EQ(got.sign_fraction, 0.5) << k;
        EXPECT_EQ(got.label.family, Family::Rigid) << k;
        EXPECT_NEAR(got.label.frac_r, 0.5, 1e-12) << k;
        EXPECT_NEAR(got.label.frac_t, 0.5, 1e-12) << k;
    }
    auto got = L.label(motion(2), {}, 0.0, analysis::kRigidHz);
    EXPECT_EQ(got.h, 0);
    EXPECT_NEAR(got.label.frac_z, 1.0, 1e-12);
    EXPECT_EQ(got.label.family, Family::Rigid);
    got = L.label(motion(3), {}, 0.0, analysis::kRigidHz);
    EXPECT_EQ(got.h, 0);
    EXPECT_NEAR(got.h_fraction, 1.0, 1e-12);
    EXPECT_NEAR(got.label.frac_t, 1.0, 1e-12);
    // The same motions at a frequency above the rigid threshold are still rigid: they carry
    // no strain (as the gyroscopic whirl of a spinning free body). A deformation of the same
    // harmonic at that frequency gets its family.
    EXPECT_EQ(L.label(motion(3), {}, 1.0, analysis::kRigidHz).label.family, Family::Rigid);
    EXPECT_EQ(L.label(motion(2), {}, 1.0, analysis::kRigidHz).label.family, Family::Rigid);
    Eigen::VectorXd twist = motion(3);  // u_t growing with z: the section twists
    for (int a = 0; a < m.num_nodes(); ++a) twist.segment<3>(3 * a) *= 1.0 + 10.0 * m.nodes(a, 2);
    EXPECT_EQ(L.label(twist, {}, 1.0, analysis::kRigidHz).label.family, Family::Circumferential);
}

TEST_P(Fe3dLabels, MixtureGivesTheDominantHarmonicAndItsShare) {
    const auto m = solid(GetParam(), 16);
    const analysis::Fe3dModeLabeller L(m, kSteel);
    // u_r = 2 cos 2t + cos 3t, uniform over the section: every ring has the energy split
    // 4 : 1 whatever the lumped weights.
    auto [xr, xi] = cartesian(m, [](double, double, double t) {
        return std::array<cd, 3>{2 * std::cos(2 * t) + std::cos(3 * t + 0.3), 0.0, 0.0};
    });
    auto got = L.label(xr, xi, 100.0, analysis::kRigidHz);
    EXPECT_EQ(got.h, 2);
    EXPECT_NEAR(got.h_fraction, 0.8, 1e-12);
    EXPECT_EQ(got.label.family, Family::Radial);
    // Swapping the amplitudes swaps the answer.
    std::tie(xr, xi) = cartesian(m, [](double, double, double t) {
        return std::array<cd, 3>{std::cos(2 * t) + 2 * std::cos(3 * t + 0.3), 0.0, 0.0};
    });
    got = L.label(xr, xi, 100.0, analysis::kRigidHz);
    EXPECT_EQ(got.h, 3);
    EXPECT_NEAR(got.h_fraction, 0.8, 1e-12);
}

TEST_P(Fe3dLabels, RefusesMeshesThatAreNotExactlyCyclic) {
    const auto m = solid(GetParam(), 12);
    EXPECT_NO_THROW(analysis::Fe3dModeLabeller(m, kSteel));
    auto bad = m;
    bad.node_theta[m.num_nodes() / 2] += 1e-6;
    EXPECT_THROW(analysis::Fe3dModeLabeller(bad, kSteel), DataError);
    bad = m;
    bad.node_section[5] = bad.node_section[4];  // two nodes claim the same ring position
    EXPECT_THROW(analysis::Fe3dModeLabeller(bad, kSteel), DataError);
    bad = m;
    bad.node_section.pop_back();
    EXPECT_THROW(analysis::Fe3dModeLabeller(bad, kSteel), DataError);
    // Wrong-sized mode vectors are refused too.
    const analysis::Fe3dModeLabeller L(m, kSteel);
    EXPECT_THROW(L.label(Eigen::VectorXd::Zero(3 * m.num_nodes() - 3), {}, 1.0, 0.01), DataError);
    EXPECT_THROW(L.label(Eigen::VectorXd::Zero(3 * m.num_nodes()), Eigen::VectorXd::Zero(3), 1.0, 0.01), DataError);
}

INSTANTIATE_TEST_SUITE_P(Types, Fe3dLabels, ::testing::Values(mesh::SolidType::H8, mesh::SolidType::H20),
                         [](const auto& i) { return std::string(mesh::to_string(i.param)); });

// Model 1 modes of a revolved annulus against Model 3 on the same section. Without
// rotation the 3-D modes split exactly by harmonic (cyclic symmetry, docs/formulation.md
// §13, identity 7), pairs for h >= 1, at the axi frequencies within the discretisation error
// in theta. `Nearest`: each 3-D mode must get the label of the axi mode nearest in
// frequency, and every axi mode must be met as often as its multiplicity; fit for H20,
// whose error in theta (up to 4.4 % here, the h = 6 pair with 4 elements per wavelength)
// keeps the spectra in the same order. `PerHarmonic`: H8 locks in circumferential
// bending (5-10 % stiffer here), which reorders modes of different h, so the 3-D modes
// labelled h are compared, in order, with the axi modes of harmonic h.
enum class Match { Nearest, PerHarmonic };

void compare_with_axi(const mesh::Rectangle& rect, mesh::ElementType type, int nz, int nr, int sectors, double fmax,
                      double tol, int min_elastic, Match match) {
    const auto sec = mesh::structured_rectangle(rect, nz, nr, type);
    const auto m = mesh::revolve(sec, sectors);
    const auto A3 = models::assemble_fe3d(m, kSteel, models::Stiffening::None, 1);
    std::vector<int> hs;
    for (int h = 0; h <= sectors / 2; ++h) hs.push_back(h);
    const auto Ax = models::assemble_axi(sec, kSteel, hs, models::Stiffening::None, models::Kinematics::Exact);
    const auto axi = analysis::axi_modes(Ax, fmax, 1);
    const double w = units::hz_to_rad(fmax);
    const auto sm = solve::lowest_modes(A3.K, A3.M, w * w);
    const analysis::Fe3dModeLabeller L(m, kSteel);

    struct Solid {
        double f;
        analysis::Fe3dModeLabel lab;
    };
    std::vector<Solid> modes;
    int rigid = 0, pairs = 0;
    for (Eigen::Index k = 0; k < sm.lambda.size(); ++k) {
        const double f = units::rad_to_hz(std::sqrt(std::max(0.0, sm.lambda[k])));
        const auto lab = L.label(sm.X.col(k), {}, f, analysis::kRigidHz);
        // (The six rigid motions share lambda = 0, so the solver returns any basis of
        // them, mixing h = 0 and h = 1: no purity to expect there.)
        if (lab.label.family == Family::Rigid) {
            ++rigid;
            continue;
        }
        EXPECT_GT(lab.h_fraction, 0.99) << "mode " << k << " at " << f << " Hz";
        EXPECT_EQ(lab.sign_fraction, lab.h == 0 || 2 * lab.h == sectors ? 1.0 : 0.5) << "mode " << k;
        // An M-orthonormal real basis (x1, x2) of a degenerate pair is the cos/sin pair
        // turned by some angle, so x1 + i x2 is a pure travelling wave and x1 - i x2 the
        // opposite one, whatever basis the solver chose.
        if (!modes.empty() && lab.h > 0 && 2 * lab.h != sectors && modes.back().lab.h == lab.h &&
            std::abs(modes.back().f - f) < 1e-6 * f && (modes.size() < 2 || modes[modes.size() - 2].f != modes.back().f)) {
            const Eigen::VectorXd x1 = sm.X.col(k - 1), x2 = sm.X.col(k);
            const auto p = L.label(x1, x2, f, analysis::kRigidHz), q = L.label(x1, -x2, f, analysis::kRigidHz);
            EXPECT_EQ(std::abs(p.h), lab.h) << "pair at " << f << " Hz";
            EXPECT_EQ(q.h, -p.h) << "pair at " << f << " Hz";
            EXPECT_GT(p.sign_fraction, 1 - 1e-9) << "pair at " << f << " Hz";
            EXPECT_GT(q.sign_fraction, 1 - 1e-9) << "pair at " << f << " Hz";
            EXPECT_GT(p.h_fraction, 0.99);
            EXPECT_EQ(p.label.family, lab.label.family);
            EXPECT_EQ(p.label.nc, lab.label.nc);
            ++pairs;
        }
        modes.push_back({f, lab});
    }
    EXPECT_GE(pairs, 5);
    EXPECT_EQ(rigid, 6);  // the six rigid motions, all recognised
    EXPECT_GE(static_cast<int>(modes.size()), min_elastic);

    auto report = [](const Solid& s, const analysis::AxiMode& a) {
        std::printf("3-D %7.1f Hz  h %2d (%.4f) nc %d %-15s | axi %7.1f Hz  h %2d nc %d %s\n", s.f, s.lab.h,
                    s.lab.h_fraction, s.lab.label.nc, analysis::to_string(s.lab.label.family), a.freq_hz, a.h, a.label.nc,
                    analysis::to_string(a.label.family));
        const std::string what = "3-D mode at " + std::to_string(s.f) + " Hz";
        EXPECT_EQ(s.lab.h, a.h) << what;
        EXPECT_EQ(s.lab.label.family, a.label.family) << what;
        EXPECT_EQ(s.lab.label.nc, a.label.nc) << what;
    };
    if (match == Match::Nearest) {
        std::vector<int> met(axi.modes.size(), 0);
        for (const Solid& s : modes) {
            size_t near = axi.modes.size();
            for (size_t i = 0; i < axi.modes.size(); ++i)
                if (axi.modes[i].label.family != Family::Rigid &&
                    (near == axi.modes.size() ||
                     std::abs(axi.modes[i].freq_hz - s.f) < std::abs(axi.modes[near].freq_hz - s.f)))
                    near = i;
            ASSERT_LT(near, axi.modes.size());
            ++met[near];
            report(s, axi.modes[near]);
            EXPECT_LT(std::abs(axi.modes[near].freq_hz - s.f), tol * s.f);
        }
        for (size_t i = 0; i < axi.modes.size(); ++i)
            if (axi.modes[i].label.family != Family::Rigid && axi.modes[i].freq_hz < fmax / (1 + tol)) {
                EXPECT_EQ(met[i], axi.modes[i].h == 0 ? 1 : 2)
                    << "axi h " << axi.modes[i].h << " at " << axi.modes[i].freq_hz << " Hz";
            }
    } else {
        for (int h : hs) {
            std::vector<const Solid*> mine;
            for (const Solid& s : modes)
                if (s.lab.h == h) mine.push_back(&s);
            std::vector<const analysis::AxiMode*> theirs;
            for (const auto& a : axi.modes)
                if (a.h == h && a.label.family != Family::Rigid) theirs.push_back(&a);
            const size_t mult = (h == 0 || 2 * h == sectors) ? 1 : 2;
            ASSERT_EQ(mine.size() % mult, 0u) << "h " << h << ": an unpaired mode";
            ASSERT_LE(mine.size() / mult, theirs.size()) << "h " << h;  // 3-D is stiffer, never softer
            for (size_t j = 0; j < mine.size(); ++j) {
                const auto& a = *theirs[j / mult];
                report(*mine[j], a);
                EXPECT_NEAR(mine[j]->f, mine[j - j % mult]->f, 1e-6 * mine[j]->f) << "pair not degenerate";
                EXPECT_GT(mine[j]->f, a.freq_hz * (1 - 1e-3));
                EXPECT_LT(mine[j]->f, a.freq_hz * (1 + tol));
            }
        }
    }
}

TEST(SolidLabelsVsAxi, RealModesOfARevolvedAnnulusH20) {
    compare_with_axi({Z0, 0.03, R0, R1}, mesh::ElementType::Q8, 1, 4, 24, 2500.0, 0.05, 15, Match::Nearest);
}

TEST(SolidLabelsVsAxi, RealModesOfARevolvedRingH8) {
    compare_with_axi({Z0, 0.08, 0.3, 0.4}, mesh::ElementType::Q4, 4, 5, 48, 4000.0, 0.15, 15, Match::PerHarmonic);
}
