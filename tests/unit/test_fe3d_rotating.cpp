// The rotating 3-D model (Model 1) against the axisymmetric one (Model 3) on the same
// section, and the exact facts of a free spinning solid (docs/formulation.md §13): translations and
// spin stay at zero frequency, the rigid tilt whirls forward at Omega Ip / It, every root in
// the band is found (inertia count), the result does not depend on the thread count.
#include "analysis/campbell_axi.hpp"
#include "analysis/campbell_fe3d.hpp"
#include "mesh/extrude.hpp"
#include "mesh/structured.hpp"
#include "models/assembly_axi.hpp"
#include "models/assembly_fe3d.hpp"
#include "models/prestress_fe3d.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <tuple>

using namespace ew;
using analysis::CampbellResult;
using analysis::CampbellRoot;
using models::Stiffening;

namespace {

const models::Material kSteel{2.1e11, 0.3, 7850.0};
constexpr double kFmax = 2500;
constexpr double kOmega = 300.0 / 3.6 / 0.4;  // 300 km/h on a 0.4 m radius [rad/s]

// A thin disk-like annulus (r 0.15..0.4 m, 30 mm thick), Q8 -> H20: the 3-D model then
// is within 1 % of the axi one on 48 sectors up to h = 6 (24 sectors: 4 %).
mesh::SectionMesh section() { return mesh::structured_rectangle({0.0, 0.03, 0.15, 0.4}, 2, 5, mesh::ElementType::Q8); }

analysis::CampbellSpec spec(int threads = 1) {
    analysis::CampbellSpec s;
    s.Omega = {0.0, kOmega};
    s.speed_kmh = {0.0, 300.0};
    s.fmax_hz = kFmax;
    s.threads = threads;
    s.rel_tol = 1e-6;
    s.basis_factor = 2.0;
    return s;
}

struct Models {
    models::Fe3dMatrices solid;
    models::AxiMatrices axi;
};

const Models& models_for(Stiffening st) {
    static std::map<Stiffening, Models> cache;
    auto it = cache.find(st);
    if (it != cache.end()) return it->second;
    Models m{models::assemble_fe3d(mesh::revolve(section(), 48), kSteel, st, 2),
             models::assemble_axi(section(), kSteel, {0, 1, 2, 3, 4, 5, 6}, st, models::Kinematics::Exact, 2)};
    return cache.emplace(st, std::move(m)).first->second;
}

// Elastic roots keyed by (speed, h, direction, family, nc, rank within that key).
using Key = std::tuple<int, int, int, int, int, int>;
std::map<Key, double> elastic(const CampbellResult& r) {
    std::map<std::tuple<int, int, int, int, int>, int> rank;
    std::map<Key, double> out;
    std::vector<const CampbellRoot*> sorted;
    for (const auto& x : r.roots) sorted.push_back(&x);
    std::stable_sort(sorted.begin(), sorted.end(), [](auto* a, auto* b) { return a->freq_hz() < b->freq_hz(); });
    for (const CampbellRoot* x : sorted) {
        if (x->label.family == analysis::Family::Rigid) continue;
        auto k5 = std::make_tuple(x->speed, x->h, x->direction, int(x->label.family), x->label.nc);
        int k = rank[k5]++;
        out[{x->speed, x->h, x->direction, int(x->label.family), x->label.nc, k}] = x->freq_hz();
    }
    return out;
}

// The 3-D Campbell result on one thread, computed once per stiffening.
const CampbellResult& solid_result(Stiffening st) {
    static std::map<Stiffening, CampbellResult> cache;
    auto it = cache.find(st);
    if (it == cache.end()) it = cache.emplace(st, analysis::campbell_fe3d(models_for(st).solid, spec())).first;
    return it->second;
}

int zero_roots(const CampbellResult& r, int speed) {
    int n = 0;
    for (const auto& x : r.roots) n += x.speed == speed && x.omega == 0.0;
    return n;
}

}  // namespace

TEST(Fe3dRotating, MatchesTheAxiModelBranchByBranchAtRestAndAt300kmh) {
    const Models& m = models_for(Stiffening::Prestress);
    const CampbellResult& s = solid_result(Stiffening::Prestress);
    CampbellResult a = analysis::campbell_axi(m.axi, spec());
    auto fs = elastic(s), fa = elastic(a);
    int matched = 0;
    for (const auto& [key, f3] : fs) {
        auto it = fa.find(key);
        if (it == fa.end() || it->second > 0.97 * kFmax) continue;  // near the band edge: may fall out of one model
        ++matched;
        EXPECT_NEAR(f3 / it->second, 1.0, 0.01) << "h " << std::get<1>(key) << " dir " << std::get<2>(key);
        // The speed effect itself (rotating minus rest), branch by branch.
        if (std::get<0>(key) == 1) {
            Key rest = key;
            std::get<0>(rest) = 0;
            if (std::get<1>(key) > 0) std::get<2>(rest) = 0;  // at rest a pair is standing
            if (fs.count(rest) && fa.count(rest)) {
                const double d3 = f3 - fs.at(rest), da = it->second - fa.at(rest);
                EXPECT_NEAR(d3, da, 0.05 * std::abs(da) + 0.2) << "shift of h " << std::get<1>(key);
            }
        }
    }
    EXPECT_GE(matched, 20);
    EXPECT_EQ(s.certified_points, 2);
}

TEST(Fe3dRotating, RigidMotionsTranslationsSpinAndTheTiltWhirl) {
    const Models& m = models_for(Stiffening::Prestress);
    const CampbellResult& s = solid_result(Stiffening::Prestress);
    EXPECT_EQ(zero_roots(s, 0), 6);  // six rigid motions at rest
    EXPECT_EQ(zero_roots(s, 1), 5);  // spinning: 3 translations, spin, and the tilt's static root
    // Rigid tilt: It theta'' + Omega Ip J theta' = 0 -> forward whirl at Omega Ip / It.
    const Eigen::MatrixXd R = models::rigid_motions(m.solid.mesh.nodes);
    Eigen::VectorXd zc = R.col(2);
    const double mass = zc.dot(m.solid.M * zc);
    // Tilt about the centre of mass (x axis through z_c).
    double zbar = 0;
    {
        Eigen::VectorXd z(R.rows());
        for (int a = 0; a < m.solid.mesh.num_nodes(); ++a) z.segment<3>(3 * a).setConstant(m.solid.mesh.nodes(a, 2));
        Eigen::VectorXd ez = R.col(2);
        zbar = ez.dot(m.solid.M * Eigen::VectorXd(z.cwiseProduct(ez))) / mass;
    }
    Eigen::VectorXd tilt = R.col(3) + zbar * R.col(1);  // e_x x (X - zbar e_z): about x through (0, 0, zbar)
    Eigen::VectorXd spin = R.col(5);
    const double Ip = spin.dot(m.solid.M * spin), It = tilt.dot(m.solid.M * tilt);
    const double whirl_hz = kOmega * Ip / It / (2 * 3.141592653589793);
    const CampbellRoot* best = nullptr;
    for (const auto& x : s.roots)
        if (x.speed == 1 && x.h == 1 && x.omega != 0.0 && (!best || x.freq_hz() < best->freq_hz())) best = &x;
    ASSERT_NE(best, nullptr);
    EXPECT_EQ(best->direction, analysis::kForward);
    EXPECT_NEAR(best->freq_hz() / whirl_hz, 1.0, 1e-3);
    EXPECT_EQ(best->label.family, analysis::Family::Rigid);  // a rigid motion at a nonzero frequency
}

TEST(Fe3dRotating, PaperStiffeningIsSolvedButNotCertified) {
    const Models& m = models_for(Stiffening::Paper);
    CampbellResult s = analysis::campbell_fe3d(m.solid, spec());
    CampbellResult a = analysis::campbell_axi(m.axi, spec());
    EXPECT_EQ(s.certified_points, 0);  // Ks = B1 - B2 is not symmetric: no inertia argument
    auto fs = elastic(s), fa = elastic(a);
    int matched = 0;
    for (const auto& [key, f3] : fs)
        if (fa.count(key) && fa.at(key) < 0.97 * kFmax) {
            ++matched;
            EXPECT_NEAR(f3 / fa.at(key), 1.0, 0.01);
        }
    EXPECT_GE(matched, 20);
}

TEST(Fe3dRotating, SameResultWhateverTheThreadCount) {
    // The same section on 12 sectors: the threads split the same work (the basis, one speed
    // per worker) on any mesh, and bit-identity is no property of the size; the 48-sector
    // model's second solve cost a quarter of this executable (a third under the sanitizers).
    const models::Fe3dMatrices m = models::assemble_fe3d(mesh::revolve(section(), 12), kSteel, Stiffening::Prestress, 2);
    const CampbellResult one = analysis::campbell_fe3d(m, spec(1));
    CampbellResult two = analysis::campbell_fe3d(m, spec(2));
    ASSERT_GE(one.roots.size(), 20u);
    ASSERT_EQ(one.roots.size(), two.roots.size());
    for (size_t k = 0; k < one.roots.size(); ++k) {
        EXPECT_EQ(one.roots[k].omega, two.roots[k].omega);
        EXPECT_EQ(one.roots[k].error_hz, two.roots[k].error_hz);
        EXPECT_EQ(one.roots[k].x, two.roots[k].x);
    }
}
