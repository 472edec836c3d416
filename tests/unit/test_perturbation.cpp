// Imperfect (k-lobed) wheels: the perturbed node positions against the documented
// formulas with paper853's dimensions from docs/formulation.md §14 (not from the code's zone search),
// the volume change against its closed form, positive Jacobians, unchanged structure,
// the C_k symmetry of the mesh, and the group theory of the modes: a cos(k theta)
// imperfection splits the +-h pairs with 2h = 0 (mod k) and leaves the others degenerate.
#include "analysis/labels_fe3d.hpp"
#include "core/errors.hpp"
#include "geometry/builtin_wheel.hpp"
#include "geometry/section_mesher.hpp"
#include "mesh/extrude.hpp"
#include "mesh/hex_geometry.hpp"
#include "mesh/perturbation.hpp"
#include "models/assembly_fe3d.hpp"
#include "models/prestress_fe3d.hpp"
#include "solve/sym_modes.hpp"
#include "sanitized_sizes.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <numbers>
#include <string>
#include <vector>

namespace {

using namespace ew;
using mesh::Perturbation;
using mesh::PerturbationKind;

// paper853 (docs/formulation.md §14), m.
constexpr double kHubR = 0.150, kRimR = 0.3555;
constexpr double kWebHubZ0 = 0.054, kWebHubZ1 = 0.097, kWebRimZ0 = 0.059, kWebRimZ1 = 0.092;
constexpr double kWebMid = 0.0755;  // (54 + 97) / 2 = (59 + 92) / 2 mm: a flat mid-plane

mesh::SectionMesh wheel_section(double size_mm, mesh::ElementType t = mesh::ElementType::Q4) {
    const geometry::Profile p = geometry::builtin_wheel("paper853", std::min(size_mm / 2, 2.0) * 1e-3);
    geometry::MeshOptions o;
    o.size = size_mm * 1e-3;
    o.type = t;
    return geometry::mesh_section(p, o);
}

double smoothstep(double t) { return t <= 0 ? 0 : (t >= 1 ? 1 : t * t * (3 - 2 * t)); }

double volume(const mesh::SolidMesh& m) {
    double v = 0;
    for (int e = 0; e < m.num_elements(); ++e) v += mesh::hex_volume(m, e);
    return v;
}

Perturbation make(PerturbationKind kind, int k, double a) {
    Perturbation p;
    p.kind = kind;
    p.lobes = k;
    p.amplitude = a;
    return p;
}

template <class F>
std::string usage_message(F&& f) {
    try {
        f();
    } catch (const UsageError& e) {
        return e.what();
    }
    return "(no UsageError)";
}

TEST(Perturbation, ParsesAndRefusesOneLineUsageErrors) {
    const Perturbation p = mesh::parse_perturbation("rim-radius:3:0.5e-3");
    EXPECT_EQ(p.kind, PerturbationKind::RimRadius);
    EXPECT_EQ(p.lobes, 3);
    EXPECT_EQ(p.amplitude, 0.5e-3);
    EXPECT_EQ(mesh::to_string(p), "rim-radius:3:0.0005");
    EXPECT_EQ(mesh::parse_perturbation("web-thickness:7:-0.05").amplitude, -0.05);
    for (const char* bad : {"rim-radius:3", "rim-radius:3:1e-3:x", "rim:3:1e-3", "rim-radius:1:1e-3", "rim-radius:0:1e-3",
                            "rim-radius:2.5:1e-3", "rim-radius:-3:1e-3", "rim-radius:3:abc", "rim-radius:3:0",
                            "rim-radius:3:inf", "web-thickness:3:0.2", "rim-radius:3:"}) {
        const std::string msg = usage_message([&] { mesh::parse_perturbation(bad); });
        EXPECT_EQ(msg.rfind(std::string("--perturb ") + bad + ": ", 0), 0u) << bad << " -> " << msg;
        EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
    }
    EXPECT_NE(usage_message([] { mesh::parse_perturbation("rim-radius:1:1e-3"); }).find("unbalanced"), std::string::npos);
}

TEST(Perturbation, ZonesOfPaper853AreItsRimAndHubFaces) {
    const mesh::WheelZones z = mesh::wheel_zones(wheel_section(35));
    EXPECT_NEAR(z.r_hub, kHubR, 1e-9);
    EXPECT_NEAR(z.r_rim, kRimR, 1e-9);
    EXPECT_NEAR(z.r_bore, 0.095, 1e-12);
    EXPECT_NEAR(z.rim_width, 0.135, 1e-6);
    EXPECT_NEAR(z.web_min_width, kWebRimZ1 - kWebRimZ0, 1e-6);
    // A plain annulus has no web.
    mesh::SectionMesh ring = wheel_section(35);
    ring.profile.resize(4, 2);
    ring.profile << 0, 0.3, 0.1, 0.3, 0.1, 0.45, 0, 0.45;
    EXPECT_THROW(mesh::wheel_zones(ring), DataError);
}

// Node by node against the definition, on H8 and H20 (whose mid-angle nodes have their
// own theta), with the documented zones' radii taken from docs/formulation.md §14.
void check_rim_radius_nodes(mesh::ElementType t) {
    const mesh::SolidMesh m0 = mesh::revolve(wheel_section(35, t), 24);
    mesh::SolidMesh m = m0;
    const double A = 2e-3;
    const int k = 3;
    mesh::perturb(m, make(PerturbationKind::RimRadius, k, A));
    int rim = 0, web = 0, hub = 0;
    for (int a = 0; a < m.num_nodes(); ++a) {
        const double x0 = m0.nodes(a, 0), y0 = m0.nodes(a, 1), r0 = std::hypot(x0, y0);
        const double th = std::atan2(y0, x0);
        double expect = r0;
        if (r0 >= kRimR - 1e-12) expect += A * std::cos(k * th), ++rim;
        else if (r0 > kHubR + 1e-12) expect += A * std::cos(k * th) * smoothstep((r0 - kHubR) / (kRimR - kHubR)), ++web;
        else ++hub;
        const double r = std::hypot(m.nodes(a, 0), m.nodes(a, 1));
        ASSERT_NEAR(r, expect, 1e-13) << "node " << a << " at r0 = " << r0;
        ASSERT_NEAR(std::atan2(m.nodes(a, 1), m.nodes(a, 0)), th, 1e-13) << "node " << a << " changed its angle";
        ASSERT_EQ(m.nodes(a, 2), m0.nodes(a, 2)) << "node " << a << " moved axially";
    }
    EXPECT_GT(rim, 0);
    EXPECT_GT(web, 0);
    EXPECT_GT(hub, 0);
    EXPECT_NE(m.perturbation.find("rim-radius:3:0.002"), std::string::npos) << m.perturbation;
}
TEST(Perturbation, RimRadiusMovesTheRimRigidlyAndBlendsTheWebH8) { check_rim_radius_nodes(mesh::ElementType::Q4); }
TEST(Perturbation, RimRadiusMovesTheRimRigidlyAndBlendsTheWebH20) { check_rim_radius_nodes(mesh::ElementType::Q8); }

TEST(Perturbation, WebThicknessScalesAboutTheMidPlane) {
    const mesh::SolidMesh m0 = mesh::revolve(wheel_section(20), 24);
    mesh::SolidMesh m = m0;
    const double A = 0.08;
    const int k = 4;
    mesh::perturb(m, make(PerturbationKind::WebThickness, k, A));
    int middle = 0, moved = 0;
    for (int a = 0; a < m.num_nodes(); ++a) {
        const double r0 = std::hypot(m0.nodes(a, 0), m0.nodes(a, 1)), z0 = m0.nodes(a, 2);
        const double th = std::atan2(m0.nodes(a, 1), m0.nodes(a, 0));
        ASSERT_EQ(m.nodes(a, 0), m0.nodes(a, 0));
        ASSERT_EQ(m.nodes(a, 1), m0.nodes(a, 1));
        const double t = (r0 - kHubR) / (kRimR - kHubR), z = m.nodes(a, 2);
        if (t <= 1e-12 || t >= 1 - 1e-12) {
            ASSERT_EQ(z, z0) << "rim or hub node " << a << " moved";
            continue;
        }
        if (z != z0) ++moved;
        // Never more than the full scaling, never across the mid-plane.
        ASSERT_LE(std::abs(z - kWebMid), (1 + A) * std::abs(z0 - kWebMid) + 1e-15);
        ASSERT_GE((z - kWebMid) * (z0 - kWebMid), 0.0);
        if (t >= 0.25 && t <= 0.75) {
            ++middle;
            ASSERT_NEAR(z - kWebMid, (1 + A * std::cos(k * th)) * (z0 - kWebMid), 1e-14) << "node " << a;
        }
    }
    EXPECT_GT(middle, 24 * 4);
    EXPECT_GT(moved, middle);
    // The web's faces at mid-radius: the thickness at station angle th is (1 + A cos k th)
    // times the perfect one, 38 mm at the web's mid radius (the taper of docs/formulation.md §14).
    const double rm = 0.5 * (kHubR + kRimR);
    const double w_mid = (kWebHubZ1 - kWebHubZ0) + 0.5 * ((kWebRimZ1 - kWebRimZ0) - (kWebHubZ1 - kWebHubZ0));
    EXPECT_NEAR(mesh::section_width(m.section, rm), w_mid, 1e-12);
    // det d(z')/d(z) = 1 + A b cos k theta and sum_j cos(k theta_j) = 0: the volume, which
    // is linear in the axial coordinates of an element's nodes, does not change.
    EXPECT_NEAR(volume(m), volume(m0), 1e-13 * volume(m0));
}

// V(A) - V(0) = pi A^2 int_web s ds/dr dr dz exactly for the revolved solid (the rim ring
// translates, which keeps its volume); with the taper of docs/formulation.md §14 w = w_h + (w_r - w_h) t and
// s = smoothstep(t): int = w_h / 2 + (w_r - w_h) 11/35. The H8 mesh (chords between 144
// stations) agrees to O((k / N)^2).
TEST(Perturbation, RimRadiusVolumeChangeIsTheSecondOrderClosedForm) {
    const mesh::SolidMesh m0 = mesh::revolve(wheel_section(20), 144);
    const double A = 5e-3;
    const double wh = kWebHubZ1 - kWebHubZ0, wr = kWebRimZ1 - kWebRimZ0;
    const double expect = std::numbers::pi * A * A * (wh / 2 + (wr - wh) * 11.0 / 35.0);
    const double V0 = volume(m0);
    for (double a : {A, -A}) {
        mesh::SolidMesh m = m0;
        mesh::perturb(m, make(PerturbationKind::RimRadius, 3, a));
        const double dV = volume(m) - V0;
        EXPECT_NEAR(dV, expect, 0.02 * expect) << "A = " << a << ": V0 = " << V0;
    }
}

TEST(Perturbation, StructureUnchangedAndJacobiansPositiveAtTheBounds) {
    for (auto t : {mesh::ElementType::Q4, mesh::ElementType::Q8}) {
        const mesh::SolidMesh m0 = mesh::revolve(wheel_section(35, t), 24);
        const mesh::WheelZones z = mesh::wheel_zones(m0.section);
        const double a_max = 0.1 * std::min(z.r_tread_min - z.r_rim, z.r_rim - z.r_hub);
        for (const Perturbation& p :
             {make(PerturbationKind::RimRadius, 2, a_max), make(PerturbationKind::RimRadius, 12, -a_max),
              make(PerturbationKind::WebThickness, 5, 0.1), make(PerturbationKind::WebThickness, 12, -0.1)}) {
            mesh::SolidMesh m = m0;
            mesh::perturb(m, p);
            EXPECT_TRUE(m.elements == m0.elements);
            EXPECT_EQ(m.node_section, m0.node_section);
            EXPECT_EQ(m.node_theta, m0.node_theta);
            EXPECT_EQ(m.sectors, m0.sectors);
            EXPECT_EQ(m.section_nodes, m0.section_nodes);
            EXPECT_EQ(m.tread_nodes, m0.tread_nodes);
            EXPECT_EQ(m.flange_back_nodes, m0.flange_back_nodes);
            EXPECT_EQ(m.contact_nodes, m0.contact_nodes);
            EXPECT_EQ(m.R0, m0.R0);
            EXPECT_TRUE(m.section.nodes == m0.section.nodes);
            EXPECT_GT((m.nodes - m0.nodes).cwiseAbs().maxCoeff(), 0.0);
            for (int e = 0; e < m.num_elements(); ++e) ASSERT_GT(mesh::hex_min_jacobian_det(m, e), 0.0) << e;
            // The labeller still accepts it (it reads the structure).
            EXPECT_NO_THROW(analysis::Fe3dModeLabeller(m, models::Material{}));
        }
        // Beyond the bounds, and too many lobes for the sectors: refused, naming the option.
        mesh::SolidMesh m = m0;
        EXPECT_NE(usage_message([&] {
                      mesh::perturb(m, make(PerturbationKind::RimRadius, 3, 1.01 * a_max));
                  }).find("--perturb rim-radius:3:"),
                  std::string::npos);
        EXPECT_NE(usage_message([&] { mesh::perturb(m, make(PerturbationKind::RimRadius, 13, 1e-3)); }).find("26 sectors"),
                  std::string::npos);
        EXPECT_TRUE(m.nodes == m0.nodes);
        mesh::perturb(m, make(PerturbationKind::RimRadius, 3, 1e-3));
        EXPECT_THROW(mesh::perturb(m, make(PerturbationKind::RimRadius, 3, 1e-3)), DataError);  // twice
    }
}

// Turning the mesh by s stations maps it onto itself exactly when k s / N is an integer:
// C_k symmetry needs N % k == 0 (k = 3, N = 24: s = 8, 16); k = 5, N = 24: never.
TEST(Perturbation, KFoldSymmetryOfTheMesh) {
    const mesh::SolidMesh m0 = mesh::revolve(wheel_section(35), 24);
    const int N = 24, ring = m0.num_nodes() / N;
    for (int k : {3, 5}) {
        mesh::SolidMesh m = m0;
        mesh::perturb(m, make(PerturbationKind::RimRadius, k, 3e-3));
        for (int s = 1; s < N; ++s) {
            const double t = 2 * std::numbers::pi * s / N, c = std::cos(t), sn = std::sin(t);
            double err = 0;
            for (int a = 0; a < m.num_nodes(); ++a) {
                const int b = (a + s * ring) % m.num_nodes();  // same section node, s stations on
                ASSERT_EQ(m.node_section[a], m.node_section[b]);
                const double x = c * m.nodes(a, 0) - sn * m.nodes(a, 1), y = sn * m.nodes(a, 0) + c * m.nodes(a, 1);
                err = std::max({err, std::abs(x - m.nodes(b, 0)), std::abs(y - m.nodes(b, 1)),
                                std::abs(m.nodes(a, 2) - m.nodes(b, 2))});
            }
            if ((k * s) % N == 0) EXPECT_LT(err, 1e-15 * 1e3) << "k " << k << " s " << s;
            else EXPECT_GT(err, 1e-5) << "k " << k << " s " << s;
        }
    }
}

// The fe3d prestress of a perturbed wheel: the mesh is no longer N-cyclic (the fast path
// does not apply), yet K u1 = c holds and u1 is free of rigid motion. k >= 2 keeps the
// centrifugal load self-equilibrated.
TEST(Perturbation, PrestressOfAPerturbedWheelIsAStaticSolution) {
    mesh::SolidMesh m = mesh::revolve(wheel_section(35), 24);
    mesh::perturb(m, make(PerturbationKind::RimRadius, 3, 3e-3));
    const models::Fe3dMatrices f = models::assemble_fe3d(m, models::Material{}, models::Stiffening::Prestress, 1);
    const Eigen::VectorXd res = f.K * f.u1 - f.c;
    EXPECT_LT(res.norm(), 1e-8 * f.c.norm());
    const Eigen::MatrixXd R = models::rigid_motions(m.nodes);
    const Eigen::VectorXd Ru = R.transpose() * (f.M * f.u1);
    EXPECT_LT(Ru.norm(), 1e-10 * (f.M * f.u1).norm() * R.norm());
    EXPECT_GT(f.u1.norm(), 0.0);
    // Sector 1 is not sector 0 turned: the cyclic reduction would be wrong here.
    const int ring = m.num_nodes() / m.sectors;
    const double t = 2 * std::numbers::pi / m.sectors;
    double err = 0;
    for (int i = 0; i < ring; ++i)
        err = std::max(err, std::abs(std::cos(t) * m.nodes(i, 0) - std::sin(t) * m.nodes(i, 1) - m.nodes(ring + i, 0)));
    EXPECT_GT(err, 1e-4);
}

// ---- group theory -------------------------------------------------------------------

struct Pair {
    int h;
    double f1, f2;
};

// The elastic modes in +-h pairs: consecutive modes (by frequency) of the same |h| >= 1.
std::vector<Pair> harmonic_pairs(const mesh::SolidMesh& m, int count) {
    const models::Fe3dMatrices f = models::assemble_fe3d(m, models::Material{}, models::Stiffening::None, 1);
    const solve::SymModes s = solve::first_modes(f.K, f.M, count);
    const analysis::Fe3dModeLabeller lab(m, models::Material{});
    std::map<int, std::vector<double>> by_h;
    for (Eigen::Index j = 0; j < s.lambda.size(); ++j) {
        const double hz = std::sqrt(std::max(s.lambda[j], 0.0)) / (2 * std::numbers::pi);
        if (hz < 1.0) continue;  // rigid
        const analysis::Fe3dModeLabel l = lab.label(s.X.col(j), Eigen::VectorXd(), hz, 1.0);
        if (l.h != 0 && 2 * std::abs(l.h) != m.sectors) by_h[std::abs(l.h)].push_back(hz);  // N/2: no pair
    }
    std::vector<Pair> out;
    for (auto& [h, fs] : by_h)
        for (size_t i = 0; i + 1 < fs.size(); i += 2) out.push_back({h, fs[i], fs[i + 1]});
    return out;
}

// The paper's wheel, coarse (profile2mesh --size 35 | extrude3d --sectors 24), its first
// 60 modes (up to ~5.6 kHz: h = 0..6). A cos(3 theta) perturbation belongs to C_3:
// harmonics h and h' mix when h - h' = 0 (mod 3). The pair +-h stays degenerate (a 2-D
// irreducible representation) unless h = -h (mod 3), i.e. h = 3, 6: those pairs split, by
// an amount of order A^2 (h = 3: +3 -> 0 -> -3) and A^4 (h = 6: four steps of 3 from +6
// to -6), which is why the amplitudes are the largest allowed. Solver round-off on a
// degenerate pair is ~1e-13 relative.
constexpr int kModes = 60;
constexpr double kDegenerate = 1e-10;

// Under the sanitizers (sanitized_sizes.hpp) the perfect and the rim-lobed wheels have a
// coarser section, 60 mm, on the same 24 sectors: degeneracy and the selection rule are the
// group's (C_3 in C_24) whatever the section's mesh, and the rim's h = 6 split keeps 18 x
// its bound there. The web-lobed wheel stays at 35 mm: its h = 6 split (order A^4) is 1.5 x
// its bound at 60 mm and below it at 50 mm.
mesh::SolidMesh coarse_wheel(bool reducible = true) {
    return mesh::revolve(wheel_section(reducible && test::sanitized_sizes() ? 60 : 35), 24);
}

TEST(PerturbationModes, PerfectWheelHasEveryPairDegenerate) {
    const auto pairs = harmonic_pairs(coarse_wheel(), kModes);
    EXPECT_GE(pairs.size(), 20u);
    for (const auto& pr : pairs)
        EXPECT_LT(std::abs(pr.f2 - pr.f1), kDegenerate * pr.f1) << "h = " << pr.h << " at " << pr.f1 << " Hz";
}

void group_theory(const Perturbation& p, double split3_min, double split6_min, bool reducible = true) {
    mesh::SolidMesh m = coarse_wheel(reducible);
    mesh::perturb(m, p);
    double s3 = 0, s6 = 0, other = 0;
    int n3 = 0, n6 = 0, n_other = 0;
    for (const auto& pr : harmonic_pairs(m, kModes)) {
        const double d = std::abs(pr.f2 - pr.f1), rel = d / pr.f1;
        std::printf("  %s: h = %2d  %10.4f %10.4f Hz  split %.3e Hz (%.2e)\n", mesh::to_string(p).c_str(), pr.h, pr.f1,
                    pr.f2, d, rel);
        if (pr.h % 3 == 0) {
            EXPECT_GT(rel, pr.h == 3 ? split3_min : split6_min) << "h = " << pr.h << " at " << pr.f1 << " Hz should split";
            if (pr.h == 3) s3 = std::max(s3, d), ++n3;
            if (pr.h == 6) s6 = std::max(s6, d), ++n6;
        } else {
            EXPECT_LT(rel, kDegenerate) << "h = " << pr.h << " at " << pr.f1 << " Hz should stay degenerate";
            other = std::max(other, rel);
            ++n_other;
        }
    }
    EXPECT_GE(n3, 3);
    EXPECT_GE(n6, 1);
    EXPECT_GE(n_other, 15);
    std::printf("%s: largest split h = 3: %.4g Hz, h = 6: %.4g Hz; other pairs within %.2e relative\n",
                mesh::to_string(p).c_str(), s3, s6, other);
}

TEST(PerturbationModes, ThreeLobedRimSplitsOnlyTheMultiplesOfThree) {
    group_theory(make(PerturbationKind::RimRadius, 3, 6e-3), 1e-5, 1e-6);
}

TEST(PerturbationModes, ThreeLobedWebSplitsOnlyTheMultiplesOfThree) {
    group_theory(make(PerturbationKind::WebThickness, 3, 0.1), 1e-5, 1e-8, false);
}

}  // namespace
