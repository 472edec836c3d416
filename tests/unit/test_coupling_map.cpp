// Coupling maps of Model 2 (the paper's Fig. 4) on a coarse, exactly cyclic 3-D wheel
// (the built-in section at 35 mm, 24 sectors), checked against the physics they show:
// G skew, harmonics decoupled by cyclic symmetry, the +-h pair split by G with strength ~h,
// no gyroscopic coupling between h = 0 meridional modes (reflection symmetry), Ks dominated
// by its diagonal. A mesh whose cyclic symmetry is broken must show inter-h coupling, so
// that the round-off level measured on the cyclic one means something.
#include "analysis/quadrature_pairs.hpp"
#include "analysis/coupling_map.hpp"
#include "analysis/modes_fe3d.hpp"
#include "core/errors.hpp"
#include "geometry/builtin_wheel.hpp"
#include "geometry/section_mesher.hpp"
#include "io/container.hpp"
#include "mesh/extrude.hpp"
#include "models/assembly_fe3d.hpp"
#include "models/assembly_modal.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

using namespace ew;
using analysis::Family;

namespace {

const models::Material kSteel{2.1e11, 0.3, 7850.0};

mesh::SolidMesh coarse_wheel() {
    const geometry::Profile p = geometry::builtin_wheel("paper853", 2e-3);
    geometry::MeshOptions o;
    o.size = 35e-3;
    return mesh::revolve(geometry::mesh_section(p, o), 24);
}

// The share of each basis mode's kinetic energy in the in-plane (x, y) components.
std::vector<double> in_plane_share(const models::ModalMatrices& m, const io::SparseReal& M) {
    std::vector<double> f;
    for (Eigen::Index i = 0; i < m.size(); ++i) {
        Eigen::VectorXd p = m.Phi.col(i);
        for (Eigen::Index k = 2; k < p.size(); k += 3) p(k) = 0;
        f.push_back(p.dot(M * p));
    }
    return f;
}

// The Model 2 matrices on every mode below fmax of the mesh's own modes.
models::ModalMatrices modal_of(const mesh::SolidMesh& solid, double fmax_hz, std::vector<double>* share = nullptr) {
    const models::Fe3dMatrices f = models::assemble_fe3d(solid, kSteel, models::Stiffening::Prestress, 2);
    const analysis::Fe3dModes sm = analysis::fe3d_modes(f, fmax_hz, 2);
    io::MatFile mf = io::make_container("modes", "SI", {"modes", "test"}, nullptr);
    analysis::put_fe3d_modes(mf, sm, f);
    const models::ModalBasis b = models::get_modal_basis(mf, "test");
    models::ModalMatrices m =
        analysis::pair_quadrature_partners(models::assemble_modal(f, b, models::select_below(b, fmax_hz), 2), 2);
    if (share) *share = in_plane_share(m, f.M);
    return m;
}

// Up to 4.5 kHz: rigid modes, h = 0..5, and at h = 0 radial, axial and circumferential modes.
std::vector<double> g_share;
const models::ModalMatrices& cyclic() {
    static const models::ModalMatrices m = modal_of(coarse_wheel(), 4500, &g_share);
    return m;
}
const std::vector<double>& share() {
    cyclic();
    return g_share;
}

bool elastic(const models::ModalBasisMode& b) { return b.family != Family::Rigid; }

}  // namespace

TEST(CouplingMap, MapsAreNormalisedMagnitudes) {
    const auto& m = cyclic();
    const analysis::CouplingMap c = analysis::coupling_map(m);
    ASSERT_EQ(c.G_map.rows(), m.size());
    EXPECT_DOUBLE_EQ(c.G_map.maxCoeff(), 1.0);
    EXPECT_DOUBLE_EQ(c.Ks_map.maxCoeff(), 1.0);
    EXPECT_GE(c.G_map.minCoeff(), 0.0);
    EXPECT_GE(c.Ks_map.minCoeff(), 0.0);
    for (Eigen::Index i = 0; i < m.size(); ++i)
        for (Eigen::Index j = 0; j < m.size(); ++j) {
            EXPECT_NEAR(c.G_map(i, j) * c.G_max, std::abs(m.G(i, j)), 1e-12 * c.G_max);
            EXPECT_NEAR(c.Ks_map(i, j) * c.Ks_max, std::abs(m.Ks(i, j)), 1e-12 * c.Ks_max);
        }
}

TEST(CouplingMap, GyroscopicMapIsSymmetricWithZeroDiagonal) {
    const auto& m = cyclic();
    const analysis::CouplingMap c = analysis::coupling_map(m);
    // G skew (G^T = -G, continuum periodicity in theta): |G| symmetric, diagonal nil.
    EXPECT_LT((m.G + m.G.transpose()).cwiseAbs().maxCoeff(), 1e-10 * c.G_max);
    EXPECT_LT((c.G_map - c.G_map.transpose()).cwiseAbs().maxCoeff(), 1e-10);
    EXPECT_LT(c.G_map.diagonal().maxCoeff(), 1e-10);
}

TEST(CouplingMap, DifferentHarmonicsAreDecoupledOnACyclicMesh) {
    const auto& m = cyclic();
    const analysis::CrossCoupling x = analysis::inter_harmonic_coupling(m);
    ASSERT_FALSE(x.empty());
    EXPECT_NE(m.modes[x.g_i].h, m.modes[x.g_j].h);
    EXPECT_LT(x.g, 1e-8);
    EXPECT_LT(x.ks, 1e-8);
    std::printf("coarse cyclic wheel (%d modes): inter-h coupling G %.3e, Ks %.3e\n", static_cast<int>(m.size()), x.g, x.ks);
    // The same through explicit sets, h = 2 against h = 3.
    std::vector<int> h2, h3;
    for (int i = 0; i < m.size(); ++i) {
        if (!elastic(m.modes[i])) continue;
        if (m.modes[i].h == 2) h2.push_back(i);
        if (m.modes[i].h == 3) h3.push_back(i);
    }
    ASSERT_GE(h2.size(), 4u);
    ASSERT_GE(h3.size(), 4u);
    const analysis::CrossCoupling y = analysis::cross_coupling(m.G, m.Ks, h2, h3);
    EXPECT_LE(y.g, x.g);
    EXPECT_LE(y.ks, x.ks);
    // Within one harmonic the coupling is not small: h = 3 with itself (pairs, radial-axial).
    const analysis::CrossCoupling s = analysis::cross_coupling(m.G, m.Ks, h3, h3);
    EXPECT_GT(s.g, 0.1);
    EXPECT_GT(s.ks, 1e-3);
}

TEST(CouplingMap, BrokenCyclicSymmetryCouplesHarmonicsByItsSelectionRule) {
    // Two opposite stations (theta = 0 and pi) pushed 3 % outward: the mesh keeps only the
    // half-turn symmetry (and balance, so the prestress exists). Harmonics of equal parity
    // then couple (h = 1 with 3), harmonics of different parity stay apart (2 with 3).
    mesh::SolidMesh w = coarse_wheel();
    const int n = w.section_nodes;
    for (int station : {0, w.sectors / 2})
        for (int a = station * n; a < (station + 1) * n; ++a) {
            w.nodes(a, 0) *= 1.03;
            w.nodes(a, 1) *= 1.03;
        }
    const models::ModalMatrices m = modal_of(w, 3500);
    std::vector<int> h1, h2, h3;
    for (int i = 0; i < m.size(); ++i) {
        if (!elastic(m.modes[i])) continue;
        if (m.modes[i].h == 1) h1.push_back(i);
        if (m.modes[i].h == 2) h2.push_back(i);
        if (m.modes[i].h == 3) h3.push_back(i);
    }
    ASSERT_FALSE(h1.empty() || h2.empty() || h3.empty());
    const analysis::CrossCoupling odd = analysis::cross_coupling(m.G, m.Ks, h1, h3);
    const analysis::CrossCoupling mixed = analysis::cross_coupling(m.G, m.Ks, h2, h3);
    const analysis::CrossCoupling all = analysis::inter_harmonic_coupling(m);
    std::printf("half-turn symmetric wheel: h1-h3 G %.3e Ks %.3e; h2-h3 G %.3e Ks %.3e; any h G %.3e Ks %.3e\n", odd.g,
                odd.ks, mixed.g, mixed.ks, all.g, all.ks);
    EXPECT_GT(odd.g, 1e-5);
    EXPECT_GT(odd.ks, 1e-5);
    EXPECT_LT(mixed.g, 1e-8);
    EXPECT_LT(mixed.ks, 1e-8);
    EXPECT_GE(all.g, odd.g);
}

// For a travelling wave W(r, z) exp(i h theta) in cylindrical components the exact
// theta-derivative is i h W + J W (the basis vectors turn), so the gyroscopic Rayleigh
// quotient of a degenerate pair (cos/sin standing waves, in any rotation of the pair) is
//   g = |G_ij| = h + <W, -iJ W> / <W, W>,   |correction| <= f_xy (in-plane energy share),
// the term that splits the pair into backward/forward waves, omega_n -+ g Omega (the
// paper's eqs. 56-57 take g = h). The paper's eq. (48) is the first term alone. For the
// rim's in-plane ring modes (u_r = -d u_t / d theta, inextensional) the quotient is
// g = h (h^2 - 1) / (h^2 + 1). The 24-sector mesh adds a theta-discretisation error.
TEST(CouplingMap, GyroscopicCouplingOfAPairIsHPlusTheInPlaneCoriolisTerm) {
    const auto& m = cyclic();
    const analysis::CouplingMap c = analysis::coupling_map(m);
    int pairs = 0, ring = 0;
    for (int i = 0; i < m.size(); ++i) {
        const auto& b = m.modes[i];
        if (!elastic(b) || b.h < 1 || b.pair < i) continue;
        ++pairs;
        const double g = std::abs(m.G(i, b.pair)), f = share()[i];
        const std::string where = "pair at " + std::to_string(b.freq_hz) + " Hz, h " + std::to_string(b.h) + " " +
                                  analysis::to_string(b.family) + ", in-plane share " + std::to_string(f);
        EXPECT_GT(c.G_map(i, b.pair), 0.1) << where;
        EXPECT_LE(std::abs(g - b.h), f + 0.07 * b.h) << where;
        if (b.family == Family::Radial && b.nc == 0 && b.h >= 2) {
            ++ring;
            const double h2 = b.h * b.h;
            EXPECT_NEAR(g, b.h * (h2 - 1) / (h2 + 1), 0.03 * b.h) << where;
        }
    }
    EXPECT_GE(pairs, 15);
    EXPECT_GE(ring, 3);
}

// The paper's eq. (50): B2 (the kinematic softening in Ks = Kg - B2) has self terms h^2 in
// its literal form; exactly, the quotient of h^2 I - 2 i h J + Jt lies between (h - 1)^2
// and (h + 1)^2 on the in-plane components, so |B2_ii - h^2| <= (2h + 1) f_xy; for the
// ring modes it is (h^2 - 1)^2 / (h^2 + 1). Allowance: the 24-sector mesh's
// theta-discretisation (chords for arcs: a field constant along the circle is not constant
// inside the element), measured up to 0.27 on the h = 0 bending modes.
TEST(CouplingMap, KinematicSofteningSelfTermsAreHSquared) {
    const auto& m = cyclic();
    int n = 0;
    for (int i = 0; i < m.size(); ++i) {
        const auto& b = m.modes[i];
        if (!elastic(b)) continue;
        ++n;
        const double h2 = b.h * b.h, f = share()[i];
        const std::string where = std::to_string(b.freq_hz) + " Hz, h " + std::to_string(b.h) + " " +
                                  analysis::to_string(b.family) + ", in-plane share " + std::to_string(f);
        EXPECT_LE(std::abs(m.B2(i, i) - h2), (2 * b.h + 1) * f + 0.1 * h2 + 0.3) << where;
        if (b.family == Family::Radial && b.nc == 0 && b.h >= 2) {
            EXPECT_NEAR(m.B2(i, i), (h2 - 1) * (h2 - 1) / (h2 + 1), 0.1 * h2) << where;
        }
    }
    EXPECT_GE(n, 30);
}

TEST(CouplingMap, NoGyroscopicCouplingBetweenMeridionalModesWithoutNodalDiameters) {
    // h = 0 modes with radial/axial motion only are even under the mesh's reflection
    // theta -> -theta, under which G (a theta-derivative) is odd: G between them is nil, as
    // the paper says. h = 0 torsional (circumferential) modes are odd: exact kinematics
    // couple them to the meridional ones (Coriolis of the in-plane components), which the
    // paper's literal eq. (48) leaves out.
    const auto& m = cyclic();
    const analysis::CouplingMap c = analysis::coupling_map(m);
    std::vector<int> meridional, torsional;
    for (int i = 0; i < m.size(); ++i) {
        const auto& b = m.modes[i];
        if (!elastic(b) || b.h != 0) continue;
        (b.family == Family::Circumferential ? torsional : meridional).push_back(i);
    }
    ASSERT_GE(meridional.size(), 3u);
    ASSERT_GE(torsional.size(), 1u);
    const analysis::CrossCoupling mm = analysis::cross_coupling(m.G, m.Ks, meridional, meridional);
    EXPECT_LT(mm.g, 1e-8);
    EXPECT_GT(mm.ks, 1e-3);  // the stiffening does couple them
    const analysis::CrossCoupling mt = analysis::cross_coupling(m.G, m.Ks, meridional, torsional);
    std::printf("h = 0: G meridional-meridional %.3e, meridional-torsional %.3e\n", mm.g, mt.g);
    EXPECT_GT(mt.g, 1e-4);
    (void)c;
}

TEST(CouplingMap, RigidModesAndEmptySets) {
    const auto& m = cyclic();
    // Only rigid modes and one harmonic: no pair of different h to report.
    models::ModalMatrices one = m;
    std::vector<int> keep;
    for (int i = 0; i < m.size(); ++i)
        if (!elastic(m.modes[i]) || m.modes[i].h == 2) keep.push_back(i);
    one.modes.clear();
    Eigen::MatrixXd G(keep.size(), keep.size()), Ks(keep.size(), keep.size());
    for (size_t a = 0; a < keep.size(); ++a) {
        one.modes.push_back(m.modes[keep[a]]);
        for (size_t b = 0; b < keep.size(); ++b) {
            G(a, b) = m.G(keep[a], keep[b]);
            Ks(a, b) = m.Ks(keep[a], keep[b]);
        }
    }
    one.G = G;
    one.Ks = Ks;
    EXPECT_TRUE(analysis::inter_harmonic_coupling(one).empty());
    EXPECT_TRUE(analysis::cross_coupling(m.G, m.Ks, {3}, {3}).empty());
    EXPECT_THROW(analysis::cross_coupling(m.G, m.Ks, {0}, {static_cast<int>(m.size())}), UsageError);
}

TEST(CouplingMap, ContainerAndTableAgree) {
    const auto& m = cyclic();
    const analysis::CouplingMap c = analysis::coupling_map(m);
    io::MatFile f;
    analysis::put_coupling_map(f, c);
    EXPECT_EQ(f.dense("G_map"), c.G_map);
    EXPECT_EQ(f.ints("h").data.size(), static_cast<size_t>(m.size()));
    ASSERT_TRUE(f.has("inter_h_G"));
    EXPECT_EQ(f.scalar("inter_h_Ks"), c.inter_h.ks);
    const std::string t = analysis::coupling_tsv(c);
    EXPECT_EQ(t.substr(0, t.find('\n')), "i\tj\tfreq_i\th_i\tnc_i\tfamily_i\tfreq_j\th_j\tnc_j\tfamily_j\tg\tks");
    EXPECT_EQ(std::count(t.begin(), t.end(), '\n'), 1 + m.size() * m.size());
}
