// Model 2 (Eulerian modal coordinates) against Model 3 (axisymmetric) and Model 1 (the full
// 3-D model) on a coarse H20 wheel, branch by branch with the labels (h, direction, family,
// nc), at rest and at a high speed:
//  - every Model 3 branch below fmax is in Model 2 with the same labels, as close to it as
//    Model 1 is (the mesh's own discretisation difference) plus the basis' truncation;
//  - Model 2 converges to Model 1 as basis modes are added (below 1e-3 for a rich basis);
//  - a basis of every mode of a tiny mesh is no truncation at all: Model 1's roots to round-off.
// The bases come through the modes container, as `modes` writes them and `assemble --model
// modal` reads them, so the labels Model 2 names its roots by are the real ones.
#include "analysis/quadrature_pairs.hpp"
#include "analysis/modes_axi.hpp"
#include "analysis/campbell_axi.hpp"
#include "analysis/campbell_modal.hpp"
#include "analysis/campbell_fe3d.hpp"
#include "analysis/modes_fe3d.hpp"
#include "core/units.hpp"
#include "io/container.hpp"
#include "mesh/extrude.hpp"
#include "mesh/structured.hpp"
#include "models/assembly_axi.hpp"
#include "models/assembly_fe3d.hpp"
#include "models/assembly_modal.hpp"
#include "sanitized_sizes.hpp"

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <string>
#include <tuple>

using namespace ew;
using analysis::CampbellResult;
using analysis::CampbellRoot;
using models::Stiffening;

namespace {

const models::Material kSteel{2.1e11, 0.3, 7850.0};
constexpr double kFmax = 2500;
constexpr double kR = 0.4;
constexpr double kHighKmh = 600;
const double kHighOmega = kHighKmh / 3.6 / kR;  // [rad/s]

// The annulus of test_fe3d_rotating (r 0.15..0.4 m, 30 mm thick), Q8 -> H20 on 48 sectors:
// the 3-D model is within ~1 % of the axi one up to h = 6. Under the sanitizers
// (sanitized_sizes.hpp) on 24 sectors: the first test's tolerance is the mesh's own
// Model 1 - Model 3 difference, measured per branch (7.1 % worst there, 0.62 % on 48), and
// every one of the 38 branches is still found with its labels.
mesh::SectionMesh section() { return mesh::structured_rectangle({0.0, 0.03, 0.15, kR}, 2, 5, mesh::ElementType::Q8); }

const models::Fe3dMatrices& wheel() {
    static const models::Fe3dMatrices m =
        models::assemble_fe3d(mesh::revolve(section(), test::sanitized_sizes() ? 24 : 48), kSteel, Stiffening::Prestress, 2);
    return m;
}

analysis::CampbellSpec spec(std::vector<double> kmh, double fmax, double rel_tol = 1e-7) {
    analysis::CampbellSpec s;
    for (double v : kmh) {
        s.speed_kmh.push_back(v);
        s.Omega.push_back(v / 3.6 / kR);
    }
    s.fmax_hz = fmax;
    s.threads = 2;
    s.rel_tol = rel_tol;
    s.basis_factor = 2.0;
    return s;
}

// The basis as `modes` makes it and `assemble --model modal` reads it: through the container.
models::ModalBasis basis_of(const analysis::Fe3dModes& sm, const models::Fe3dMatrices& m) {
    io::MatFile f = io::make_container("modes", "SI", {"modes", "test"}, nullptr);
    analysis::put_fe3d_modes(f, sm, m);
    return models::get_modal_basis(f, "test");
}

// Model 2 on the modes of `b` below basis_fmax.
CampbellResult model2(const models::Fe3dMatrices& m, const models::ModalBasis& b, double basis_fmax,
                      const analysis::CampbellSpec& s, int* size = nullptr) {
    const models::ModalMatrices r =
        analysis::pair_quadrature_partners(models::assemble_modal(m, b, models::select_below(b, basis_fmax), 2), 2);
    if (size) *size = static_cast<int>(r.size());
    return analysis::campbell_modal(r, s);
}

// Elastic roots keyed by (speed, h, direction, family, nc, rank by frequency within that key).
// fold_rest: at rest the direction is dropped (Model 1 names the two members of a
// degenerate pair by whichever waves its solver returned; Models 2 and 3 by pure waves).
using Key = std::tuple<int, int, int, int, int, int>;
std::map<Key, double> branches(const CampbellResult& r, bool fold_rest = false) {
    std::vector<const CampbellRoot*> sorted;
    for (const auto& x : r.roots) sorted.push_back(&x);
    std::stable_sort(sorted.begin(), sorted.end(), [](auto* a, auto* b) { return a->freq_hz() < b->freq_hz(); });
    std::map<std::tuple<int, int, int, int, int>, int> rank;
    std::map<Key, double> out;
    for (const CampbellRoot* x : sorted) {
        if (x->label.family == analysis::Family::Rigid) continue;
        const int dir = fold_rest && r.Omega[x->speed] == 0.0 ? 0 : x->direction;
        auto k5 = std::make_tuple(x->speed, x->h, dir, int(x->label.family), x->label.nc);
        out[{x->speed, x->h, dir, int(x->label.family), x->label.nc, rank[k5]++}] = x->freq_hz();
    }
    return out;
}

std::string name(const Key& k) {
    static const char* dirs[] = {"backward", "standing", "forward"};
    char b[160];
    std::snprintf(b, sizeof b, "speed %d h %d %s %s nc %d #%d", std::get<0>(k), std::get<1>(k), dirs[std::get<2>(k) + 1],
                  analysis::to_string(static_cast<analysis::Family>(std::get<3>(k))), std::get<4>(k), std::get<5>(k));
    return b;
}

}  // namespace

TEST(ModalVsAxi, EveryAxiBranchBelowFmaxIsInModel2WithItsLabels) {
    const models::Fe3dMatrices& m = wheel();
    const models::AxiMatrices axi = models::assemble_axi(section(), kSteel, {0, 1, 2, 3, 4, 5, 6, 7, 8},
                                                         Stiffening::Prestress, models::Kinematics::Exact, 2);
    const auto f3 = branches(analysis::campbell_axi(axi, spec({0.0, kHighKmh}, kFmax)));
    // The basis is Model 1 at rest: its modes to 2.5 x fmax.
    const analysis::Fe3dModes sm = analysis::fe3d_modes(m, 2.5 * kFmax, 2);
    // The mesh's own discretisation, Model 1 against Model 3 per branch: at rest its modes
    // (each 3-D pair once, as the forward wave of Model 3's pair), at speed its Campbell
    // roots (the speed changes the 3-D-vs-axi difference: 0.37 -> 0.62 % for h = 7 here).
    std::map<Key, double> f1;
    {
        std::map<std::tuple<int, int, int>, int> rank;
        for (size_t i = 0; i < sm.modes.size(); ++i) {
            const auto& md = sm.modes[i];
            if (md.label.label.family == analysis::Family::Rigid || (md.pair >= 0 && md.pair < static_cast<int>(i)))
                continue;
            const int h = std::abs(md.label.h), fam = int(md.label.label.family), nc = md.label.label.nc;
            const int dir = h == 0 ? analysis::kStanding : analysis::kForward;
            f1[{0, h, dir, fam, nc, rank[{h, fam, nc}]++}] = md.freq_hz;
            if (h > 0) f1[{0, h, analysis::kBackward, fam, nc, rank[{h, fam, nc}] - 1}] = md.freq_hz;
        }
        analysis::CampbellSpec s1 = spec({kHighKmh}, 1.1 * kFmax, 1e-6);
        for (const auto& [k, f] : branches(analysis::campbell_fe3d(m, s1, {false}))) {
            Key k1 = k;
            std::get<0>(k1) = 1;
            f1[k1] = f;
        }
    }
    std::map<Key, double> mesh_tol;
    double worst_mesh = 0;
    for (const auto& [k, f] : f3)
        if (f1.count(k)) worst_mesh = std::max(worst_mesh, mesh_tol[k] = std::abs(f1.at(k) / f - 1));
    std::printf("Model 1 vs Model 3: %zu of %zu branches, worst %.3f %% (the mesh's discretisation)\n", mesh_tol.size(),
                f3.size(), 100 * worst_mesh);
    // Model 2 a little beyond the band, so that a branch just below fmax in Model 3 that the
    // 3-D mesh lifts above it is still there.
    int size = 0;
    const auto f2 = branches(model2(m, basis_of(sm, m), 2.5 * kFmax, spec({0.0, kHighKmh}, 1.1 * kFmax), &size));
    int found = 0;
    double worst = 0;
    for (const auto& [k, f] : f3) {
        auto it = f2.find(k);
        if (it == f2.end()) {
            ADD_FAILURE() << "Model 3 branch " << name(k) << " at " << f << " Hz has no Model 2 root with its labels";
            continue;
        }
        ++found;
        const double e = std::abs(it->second / f - 1);
        worst = std::max(worst, e);
        // As close as Model 1 is, plus the truncation of the basis (~1e-4 here).
        const double tol = (mesh_tol.count(k) ? mesh_tol.at(k) : worst_mesh) + 1e-3;
        EXPECT_LE(e, tol) << name(k) << ": Model 3 " << f << " Hz, Model 2 " << it->second << " Hz";
    }
    std::printf("Model 2 (%d basis modes) vs Model 3: %d of %zu branches found with their labels, worst %.3f %%\n", size,
                found, f3.size(), 100 * worst);
    EXPECT_GE(found, 30);
    // And the speed effect itself, branch by branch: Model 2's shift from rest follows Model 3's.
    for (const auto& [k, f] : f3) {
        if (std::get<0>(k) != 1) continue;
        Key rest = k;
        std::get<0>(rest) = 0;
        if (!f3.count(rest) || !f2.count(rest) || !f2.count(k)) continue;
        const double d3 = f - f3.at(rest), d2 = f2.at(k) - f2.at(rest);
        EXPECT_NEAR(d2, d3, 0.05 * std::abs(d3) + 0.5) << "shift of " << name(k);
    }
}

TEST(ModalVsAxi, Model2ConvergesToModel1AsBasisModesAreAdded) {
    // A smaller wheel (1 x 4 Q8 section, 24 sectors, H20): the convergence is to Model 1 of
    // the same mesh, whatever its own discretisation error.
    const auto sec = mesh::structured_rectangle({0.0, 0.03, 0.15, kR}, 1, 4, mesh::ElementType::Q8);
    const models::Fe3dMatrices m = models::assemble_fe3d(mesh::revolve(sec, 24), kSteel, Stiffening::Prestress, 2);
    const auto s = spec({kHighKmh}, kFmax, 1e-10);
    // Model 1 to 1e-10, far below the truncation errors measured here.
    const auto f1 = branches(analysis::campbell_fe3d(m, s));
    ASSERT_GE(f1.size(), 15u);
    const models::ModalBasis b = basis_of(analysis::fe3d_modes(m, 4 * kFmax, 2), m);
    auto s2 = s;
    s2.fmax_hz = 1.1 * kFmax;
    std::vector<double> worst_of, total_of;
    int previous_size = 0;
    for (double factor : {1.25, 1.5, 2.0, 3.0, 4.0}) {
        int size = 0;
        const auto f2 = branches(model2(m, b, factor * kFmax, s2, &size));
        EXPECT_GT(size, previous_size);
        previous_size = size;
        double worst = 0, total = 0;
        for (const auto& [k, f] : f1) {
            auto it = f2.find(k);
            if (it == f2.end()) {
                ADD_FAILURE() << "basis below " << factor << " x fmax: Model 1 branch " << name(k) << " at " << f
                              << " Hz has no Model 2 root with its labels";
                continue;
            }
            const double e = std::abs(it->second / f - 1);
            worst = std::max(worst, e);
            total += e;
        }
        std::printf("basis below %.1f x fmax (%d modes): worst |f2/f1 - 1| %.3e, mean %.3e over %zu Model 1 branches\n",
                    factor, size, worst, total / f1.size(), f1.size());
        worst_of.push_back(worst);
        total_of.push_back(total);
    }
    // The truncation is real with the smallest basis and falls as modes are added: the sum
    // at every step, the worst (one branch, that improves when a mode of its own harmonic
    // joins) never rises.
    EXPECT_GT(worst_of.front(), 1e-6);
    for (size_t i = 1; i < total_of.size(); ++i) {
        EXPECT_LT(total_of[i], total_of[i - 1]) << i;
        EXPECT_LE(worst_of[i], worst_of[i - 1] * (1 + 1e-9)) << i;
    }
    EXPECT_LT(worst_of.back(), 1e-3);
    EXPECT_LT(worst_of.back(), 0.2 * worst_of.front());
    EXPECT_LT(total_of.back(), 0.1 * total_of.front());
}

TEST(ModalVsAxi, EveryModeOfATinyMeshReproducesModel1ToRoundOff) {
    // Section 1 x 2 Q8 on 8 sectors: 456 DOF, every mode by a dense generalized eigen-solver,
    // labelled and paired as `modes` does.
    const auto sec = mesh::structured_rectangle({0.0, 0.03, 0.15, kR}, 1, 2, mesh::ElementType::Q8);
    const models::Fe3dMatrices m = models::assemble_fe3d(mesh::revolve(sec, 8), kSteel, Stiffening::Prestress, 2);
    const Eigen::Index n = m.M.rows();
    ASSERT_LT(n, 600);
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Eigen::MatrixXd(m.K), Eigen::MatrixXd(m.M));
    ASSERT_EQ(es.info(), Eigen::Success);
    analysis::Fe3dModes sm;
    sm.X = es.eigenvectors();
    sm.fmax_hz = units::rad_to_hz(std::sqrt(es.eigenvalues().maxCoeff()));
    const analysis::Fe3dModeLabeller labeller(m.mesh, kSteel);
    for (Eigen::Index i = 0; i < n; ++i) {
        analysis::Fe3dMode md;
        md.column = i;
        md.freq_hz = units::rad_to_hz(std::sqrt(std::max(0.0, es.eigenvalues()[i])));
        md.label = labeller.label(sm.X.col(i), Eigen::VectorXd(), md.freq_hz, analysis::kRigidHz);
        sm.modes.push_back(md);
    }
    for (Eigen::Index i = 0; i + 1 < n; ++i) {
        auto &a = sm.modes[i], &c = sm.modes[i + 1];
        if (a.pair < 0 && a.label.h != 0 && a.label.label.family != analysis::Family::Rigid &&
            std::abs(a.label.h) == std::abs(c.label.h) &&
            std::abs(a.freq_hz - c.freq_hz) <= analysis::kPairRelTol * c.freq_hz) {
            a.pair = static_cast<int>(i + 1);
            c.pair = static_cast<int>(i);
        }
    }
    const models::ModalBasis b = basis_of(sm, m);
    const models::ModalMatrices r =
        analysis::pair_quadrature_partners(models::assemble_modal(m, b, models::select_below(b, INFINITY), 2), 2);
    ASSERT_EQ(r.size(), n);  // the whole space
    // Model 1's own solver, converged to 1e-9 (on this mesh a tighter rel_tol, 1e-10 and
    // below, makes campbell_fe3d report spurious zero roots at rest); band: the lower 15 % of the
    // spectrum, 170 modes (its reduced basis, modes to 2 x fmax, stays short of all n).
    const double fmax = 0.15 * sm.fmax_hz;
    const auto s = spec({0.0, kHighKmh}, fmax, 1e-9);
    const CampbellResult c1 = analysis::campbell_fe3d(m, s);
    const CampbellResult c2 = analysis::campbell_modal(r, s);
    // Every root, labels aside (the rigid ones' zeros too): the same sorted frequencies.
    double worst = 0;
    for (int sp = 0; sp < 2; ++sp) {
        std::vector<double> a, z;
        for (const auto& x : c1.roots)
            if (x.speed == sp) a.push_back(x.freq_hz());
        for (const auto& x : c2.roots)
            if (x.speed == sp) z.push_back(x.freq_hz());
        std::sort(a.begin(), a.end());
        std::sort(z.begin(), z.end());
        ASSERT_GE(a.size(), 150u);
        ASSERT_EQ(z.size(), a.size()) << "speed " << sp;
        for (size_t i = 0; i < a.size(); ++i) {
            EXPECT_NEAR(z[i], a[i], 1e-8 * std::max(a[i], 1.0)) << "speed " << sp << " root " << i;
            if (a[i] > 1.0) worst = std::max(worst, std::abs(z[i] / a[i] - 1));
        }
    }
    // At rest every root is a basis mode: Model 2 names it by that mode's label, Model 1 by
    // its shape, the same label (directions folded: Model 1's pair members are any two waves).
    // At speed a root mixes basis modes and the two namings (dominant content, 3-D shape)
    // may differ on this 8-sector mesh; the frequencies above are the identity.
    const auto f1 = branches(c1, true), f2 = branches(c2, true);
    int at_rest = 0;
    for (const auto& [k, f] : f1) {
        if (std::get<0>(k) != 0) continue;
        // Not the mesh's Nyquist harmonic h = N/2: its shapes are standing waves whose phase
        // the mesh fixes, the section field Model 1 reads from them is round-off where
        // sin(h theta) vanishes at every station, and so their nodal circles are too (which
        // rounding decides: OpenBLAS's Zen and Haswell kernels flip two of them here).
        if (2 * std::abs(std::get<1>(k)) == m.mesh.sectors) continue;
        ++at_rest;
        auto it = f2.find(k);
        if (it == f2.end()) {
            ADD_FAILURE() << "Model 1 mode " << name(k) << " at " << f << " Hz is not in Model 2 with its labels";
            continue;
        }
        EXPECT_NEAR(it->second / f, 1.0, 1e-8) << name(k);
    }
    EXPECT_GE(at_rest, 60);
    std::printf("whole space (%lld modes): %zu roots below %.0f Hz at 0 and %.0f km/h, worst |f2/f1 - 1| %.2e\n",
                static_cast<long long>(n), c1.roots.size(), fmax, kHighKmh, worst);
}
