// Solids through the axis in Model 1 (H20 + W15, shared axis nodes) against independent
// answers: a free solid steel cylinder (radius 0.08 m, length 1 m) against the
// Timoshenko beam (bending, h = 1) and the exact torsion frequencies n c_t / (2 L)
// (h = 0), and both it and a thin solid disk against the axisymmetric model (Model 3) on
// the same section. The harmonic of each 3-D mode comes from Fe3dModeLabeller, which
// must read the axis nodes' motion as h = 0 (u_z) and h = 1 (lateral) content.
#include "analysis/modes_axi.hpp"
#include "analysis/labels_fe3d.hpp"
#include "mesh/extrude.hpp"
#include "mesh/structured.hpp"
#include "models/assembly_axi.hpp"
#include "models/assembly_fe3d.hpp"
#include "solve/sym_modes.hpp"

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <map>
#include <numbers>
#include <vector>

using namespace ew;

namespace {

constexpr double kPi = std::numbers::pi;
const models::Material kSteel{2.1e11, 0.3, 7850.0};
constexpr double kRadius = 0.08, kLength = 1.0;

// Free-free Timoshenko beam: w = sum of cosh, sinh (root s = +-alpha) and cos, sin
// (s = +-i beta) of the characteristic equation, rotation psi from the first equation;
// free ends psi' = 0 and w' - psi = 0 at x = 0 and L. det of those four conditions.
double timoshenko_free_free_det(double omega, double E, double G, double rho, double A, double I, double kappa, double L) {
    const double kGA = kappa * G * A, EI = E * I, w2 = omega * omega;
    // kGA EI s^4 + rho w2 (kGA I + A EI) s^2 + rho A w2 (rho I w2 - kGA) = 0 in s^2.
    const double a = kGA * EI, b = rho * w2 * (kGA * I + A * EI), c = rho * A * w2 * (rho * I * w2 - kGA);
    const double disc = std::sqrt(b * b - 4 * a * c);
    const double s2p = (-b + disc) / (2 * a), s2m = (-b - disc) / (2 * a);  // > 0 and < 0 below the cutoff
    const double al = std::sqrt(s2p), be = std::sqrt(-s2m);
    const double p = (kGA * al * al + rho * A * w2) / (kGA * al), q = (rho * A * w2 - kGA * be * be) / (kGA * be);
    const double ch = std::cosh(al * L), sh = std::sinh(al * L), co = std::cos(be * L), si = std::sin(be * L);
    // Columns: cosh, sinh, cos, sin terms of w (psi = p sinh, p cosh, q sin, -q cos). Rows:
    // psi' and w' - psi at x = 0, then at x = L. The hyperbolic columns are divided by
    // cosh(alpha L) (> 0: same roots, no overflow).
    Eigen::Matrix4d B;
    B << p * al / ch, 0, q * be, 0,                          //
        0, (al - p) / ch, 0, be + q,                         //
        p * al, p * al * sh / ch, q * be * co, q * be * si,  //
        (al - p) * sh / ch, al - p, -(be + q) * si, (be + q) * co;
    return B.determinant();
}

std::vector<double> timoshenko_bending_hz(int count) {
    const double G = kSteel.E / (2 * (1 + kSteel.nu)), A = kPi * kRadius * kRadius, I = kPi * std::pow(kRadius, 4) / 4;
    const double kappa = 6 * (1 + kSteel.nu) / (7 + 6 * kSteel.nu);  // Cowper, solid circle
    auto det = [&](double f) {
        return timoshenko_free_free_det(2 * kPi * f, kSteel.E, G, kSteel.rho, A, I, kappa, kLength);
    };
    std::vector<double> out;
    double f0 = 20, d0 = det(f0);
    for (double f = f0 + 1; out.size() < static_cast<size_t>(count) && f < 20000; f += 1) {
        const double d = det(f);
        if ((d < 0) != (d0 < 0)) {
            double lo = f - 1, hi = f;
            for (int it = 0; it < 60; ++it) {
                const double mid = 0.5 * (lo + hi);
                ((det(mid) < 0) == (det(lo) < 0) ? lo : hi) = mid;
            }
            out.push_back(0.5 * (lo + hi));
        }
        d0 = d;
    }
    return out;
}

struct Mode3D {
    double f;
    int h;
    double tangential;  // share of |u|^2 along e_theta (unweighted)
};

std::vector<Mode3D> fe3d_modes(const mesh::SectionMesh& sec, int sectors, double fmax) {
    const mesh::SolidMesh m = mesh::revolve(sec, sectors);
    const auto A = models::assemble_fe3d(m, kSteel, models::Stiffening::Prestress);
    const double lmax = std::pow(2 * kPi * fmax, 2);
    const auto modes = solve::lowest_modes(A.K, A.M, lmax);
    const analysis::Fe3dModeLabeller labeller(m, kSteel);
    std::vector<Mode3D> out;
    for (Eigen::Index i = 0; i < modes.lambda.size(); ++i) {
        const double f = std::sqrt(std::max(0.0, modes.lambda(i))) / (2 * kPi);
        if (f < 1.0) continue;  // the six rigid motions
        const Eigen::VectorXd x = modes.X.col(i);
        const auto l = labeller.label(x, Eigen::VectorXd(), f, analysis::kRigidHz);
        double t = 0, all = 0;
        for (int a = 0; a < m.num_nodes(); ++a) {
            const double th = std::atan2(m.nodes(a, 1), m.nodes(a, 0));
            const double ut = -std::sin(th) * x(3 * a) + std::cos(th) * x(3 * a + 1);
            t += ut * ut;
            all += x.segment<3>(3 * a).squaredNorm();
        }
        out.push_back({f, l.h, t / all});
    }
    return out;
}

// Frequencies by harmonic; the 3-D pairs of h >= 1 (degenerate by the cyclic symmetry)
// counted once.
std::map<int, std::vector<double>> by_harmonic(const std::vector<Mode3D>& modes) {
    std::map<int, std::vector<double>> out;
    for (const auto& m : modes) {
        auto& v = out[m.h];
        if (m.h > 0 && !v.empty() && std::abs(v.back() / m.f - 1) < 1e-6) continue;
        v.push_back(m.f);
    }
    return out;
}

std::map<int, std::vector<double>> axi_by_harmonic(const mesh::SectionMesh& sec, const std::vector<int>& hs, double fmax) {
    const auto axi = models::assemble_axi(sec, kSteel, hs, models::Stiffening::Prestress, models::Kinematics::Exact);
    const auto modes = analysis::axi_modes(axi, fmax, 1);
    std::map<int, std::vector<double>> out;
    for (const auto& m : modes.modes)
        if (m.freq_hz > 1.0) out[m.h].push_back(m.freq_hz);
    return out;
}

double worst(const std::vector<double>& a, const std::vector<double>& b, size_t n) {
    double e = 0;
    for (size_t i = 0; i < n; ++i) e = std::max(e, std::abs(a[i] / b[i] - 1));
    return e;
}

}  // namespace

TEST(SolidCylinder3D, BendingTorsionAgainstTimoshenkoTheExactTorsionAndTheAxiModel) {
    const auto sec = mesh::structured_rectangle({0.0, kLength, 0.0, kRadius}, 16, 2, mesh::ElementType::Q8);
    const double fmax = 3400;  // torsion 1-2, axial 1, bending 1-3
    const auto modes = fe3d_modes(sec, 24, fmax);
    const auto h = by_harmonic(modes);
    ASSERT_TRUE(h.count(0) && h.count(1));

    // Torsion: the h = 0 modes that are almost purely tangential.
    std::vector<double> torsion;
    for (const auto& m : modes)
        if (m.h == 0 && m.tangential > 0.99) torsion.push_back(m.f);
    const double ct = std::sqrt(kSteel.E / (2 * (1 + kSteel.nu)) / kSteel.rho);
    ASSERT_GE(torsion.size(), 2u);
    for (size_t n = 1; n <= 2; ++n) {
        const double exact = n * ct / (2 * kLength);
        std::printf("torsion %zu: 3-D %.3f Hz, exact %.3f Hz (%+.2e)\n", n, torsion[n - 1], exact,
                    torsion[n - 1] / exact - 1);
        EXPECT_NEAR(torsion[n - 1] / exact, 1.0, 1e-4) << n;  // the section's quadratic fields carry torsion almost exactly
    }

    // Bending: h = 1 pairs against the Timoshenko beam. The beam theory itself departs
    // from 3-D elasticity as the wavelength nears the diameter (here L / 2R = 6.25), so the
    // tolerance grows with the mode number; the sharp check of the 3-D discretisation is
    // the axi comparison below.
    constexpr double kBeamTol[3] = {3e-3, 6e-3, 1e-2};
    const auto beam = timoshenko_bending_hz(3);
    ASSERT_EQ(beam.size(), 3u);
    const auto& b3 = h.at(1);
    ASSERT_GE(b3.size(), 3u);
    for (size_t n = 0; n < 3; ++n) {
        std::printf("bending %zu: 3-D %.3f Hz, Timoshenko %.3f Hz (%+.2e)\n", n + 1, b3[n], beam[n], b3[n] / beam[n] - 1);
        EXPECT_NEAR(b3[n] / beam[n], 1.0, kBeamTol[n]) << n;
    }

    // The axi model on the same section, h = 0 and 1, every mode below fmax.
    const auto axi = axi_by_harmonic(sec, {0, 1}, fmax);
    for (int k : {0, 1}) {
        ASSERT_EQ(h.at(k).size(), axi.at(k).size()) << "h = " << k;
        const double e = worst(h.at(k), axi.at(k), axi.at(k).size());
        std::printf("h = %d: %zu modes, max relative difference 3-D / axi %.2e\n", k, axi.at(k).size(), e);
        EXPECT_LT(e, 1e-4) << "h = " << k;  // the same section fields: only the sectors' angular interpolation differs
    }
}

TEST(SolidCylinder3D, ThinSolidDiskAgainstTheAxiModel) {
    const auto sec = mesh::structured_rectangle({0.0, 0.02, 0.0, 0.3}, 1, 8, mesh::ElementType::Q8);
    const double fmax = 1500;
    // 48 sectors: the sectors' angular interpolation costs ~ (h dtheta)^4 (h = 3: 1.05e-2
    // with 24 sectors, 9e-4 with 48), the wedges around the axis nothing measurable.
    const auto h3 = by_harmonic(fe3d_modes(sec, 48, fmax));
    const auto axi = axi_by_harmonic(sec, {0, 1, 2, 3}, fmax);
    int compared = 0;
    for (int k : {0, 1, 2, 3}) {
        if (!axi.count(k)) continue;
        ASSERT_TRUE(h3.count(k)) << "h = " << k;
        ASSERT_EQ(h3.at(k).size(), axi.at(k).size()) << "h = " << k;
        const double e = worst(h3.at(k), axi.at(k), axi.at(k).size());
        std::printf("disk h = %d: %zu modes, max relative difference 3-D / axi %.2e\n", k, axi.at(k).size(), e);
        EXPECT_LT(e, 2e-3) << "h = " << k;
        compared += static_cast<int>(axi.at(k).size());
    }
    EXPECT_GE(compared, 4);
}
