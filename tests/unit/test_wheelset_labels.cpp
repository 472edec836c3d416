// The wheelset's own mode families (analysis/labels_wheelset.hpp) on the built-in standard
// wheelset, Model 3: the parts found from the mesh against the wheelset file, the labels of
// its low modes, and the two frequencies that have textbook estimates (two-disk torsion,
// a free stepped beam carrying two wheels).
#include "analysis/modes_axi.hpp"
#include "analysis/labels_wheelset.hpp"
#include "core/errors.hpp"
#include "core/paths.hpp"
#include "core/units.hpp"
#include "geometry/builtin_wheel.hpp"
#include "geometry/wheelset.hpp"
#include "analysis/labels_fe3d.hpp"
#include "mesh/extrude.hpp"
#include "mesh/structured.hpp"
#include "models/assembly_fe3d.hpp"
#include "models/assembly_axi.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <numbers>
#include <string>
#include <tuple>
#include <vector>

using namespace ew;
using analysis::Family;
using analysis::Wheels;

namespace {

constexpr double kPi = std::numbers::pi;

geometry::WheelsetDimensions dims(const std::string& name) {
    const std::string path = share_dir() + "/wheelsets/" + name + ".wheelset";
    std::ifstream in(path);
    return geometry::parse_wheelset(in, path);
}

geometry::WheelDimensions wheel_dims(const std::string& name) {
    const std::string path = share_dir() + "/wheels/" + name + ".wheel";
    std::ifstream in(path);
    return geometry::parse_wheel(in, path);
}

mesh::SectionMesh wheelset_mesh(const std::string& name, double size) {
    geometry::MeshOptions mo;
    mo.size = size;
    mo.type = mesh::ElementType::Q8;
    return geometry::mesh_wheelset(geometry::builtin_wheelset(name, std::min(size / 2, 2e-3)), mo);
}

struct Bench {
    models::AxiMatrices m;
    analysis::AxiModes modes;
};

const Bench& bench() {
    static const Bench b = [] {
        Bench r;
        r.m = models::assemble_axi(wheelset_mesh("standard", 30e-3), models::Material{}, {0, 1, 2},
                                   models::Stiffening::Prestress, models::Kinematics::Exact, 2);
        r.modes = analysis::axi_modes(r.m, 1500.0, 2);
        return r;
    }();
    return b;
}

std::vector<analysis::AxiMode> of(int h) {
    std::vector<analysis::AxiMode> v;
    for (const auto& md : bench().modes.modes)
        if (md.h == h) v.push_back(md);
    return v;
}

Eigen::VectorXd lumped(const models::AxiMatrices& m) {
    Eigen::VectorXd ones = Eigen::VectorXd::Zero(m.M.rows());
    for (Eigen::Index a = 0; a < ones.size() / 3; ++a) ones[3 * a] = 1;
    Eigen::VectorXd l = m.M * ones, out(l.size() / 3);
    for (Eigen::Index a = 0; a < out.size(); ++a) out[a] = l[3 * a];
    return out;
}

void print_modes() {
    for (const auto& md : bench().modes.modes)
        std::printf("  h %d  %9.3f Hz  %-16s nc %d  wheels %-13s axle %.3f strain %.3f disc %.3f rigid %.3f corr %+.3f\n",
                    md.h, md.freq_hz, analysis::to_string(md.label.family), md.label.nc,
                    analysis::to_string(md.label.wheels), md.label.axle_share, md.label.axle_strain, md.label.disc_strain,
                    md.label.rigid_wheels, md.label.wheel_correlation);
}

}  // namespace

// The parts from the mesh alone agree with the file's dimensions: bottleneck = body radius,
// seat = the wheels' hub bore, each wheel above its seat around its own contact point,
// each brake disc above the body around its centre.
TEST(WheelsetLabels, PartsFromTheGeometry) {
    for (const std::string name : {"standard", "standard_discs"}) {
        const auto d = dims(name);
        const auto w = wheel_dims(d.wheel);
        const mesh::SectionMesh m = wheelset_mesh(name, 40e-3);
        const analysis::WheelsetParts p = analysis::wheelset_parts(m);
        EXPECT_NEAR(p.z_mid, 0.0, 1e-12) << name;
        EXPECT_NEAR(p.bottleneck_radius, d.axle.body_radius * 1e-3, 1e-9) << name;
        int count[4] = {0, 0, 0, 0};
        for (int a = 0; a < m.num_nodes(); ++a) {
            ++count[p.part[a]];
            const double z = m.nodes(a, 0), r = m.nodes(a, 1);
            // Wheel 1 spans its hub (z = back_to_back/2 + hub_z_min .. + hub_z_max) and rim.
            const double zlo = 1e-3 * (d.back_to_back / 2 + std::min(w.hub_z_min, w.rim_z_min)),
                         zhi = 1e-3 * (d.back_to_back / 2 + std::max(w.hub_z_max, w.rim_z_max));
            const bool in_wheel1 = r > 1e-3 * w.hub_bore_radius + 1e-9 && z >= zlo - 1e-9 && z <= zhi + 1e-9;
            const bool in_wheel2 = r > 1e-3 * w.hub_bore_radius + 1e-9 && -z >= zlo - 1e-9 && -z <= zhi + 1e-9;
            int disc = -1;  // 2 discs at +-pitch/2, 3 at 0 and +-pitch; numbered from wheel 1's side (+z)
            const auto& c = d.discs;
            for (int k = 0; k < c.count; ++k) {
                const double zc = 1e-3 * c.pitch * (c.count == 2 ? 0.5 - k : 1.0 - k);
                if (r > 1e-3 * c.inner_radius + 1e-9 && std::abs(z - zc) <= 0.5e-3 * c.thickness + 1e-9) disc = k;
            }
            const bool in_disc = disc >= 0;
            EXPECT_EQ(p.disc[a], disc) << name << " node " << a + 1 << " at (" << z << ", " << r << ")";
            EXPECT_EQ(p.part[a], in_wheel1   ? 1
                                 : in_wheel2 ? 2
                                 : in_disc   ? 3
                                             : 0)
                << name << " node " << a + 1 << " at (" << z << ", " << r << ")";
            EXPECT_EQ(p.part[p.mirror[a]], p.part[a] == 1 || p.part[a] == 2 ? 3 - p.part[a] : p.part[a])
                << name << " node " << a + 1;
            EXPECT_NEAR(m.nodes(p.mirror[a], 0), -z, 1e-12);
        }
        for (int k = 0; k < 2; ++k) EXPECT_NEAR(p.seat_radius[k], d.axle.seat_radius * 1e-3, 1e-9) << name;
        EXPECT_EQ(count[1], count[2]) << name;
        EXPECT_GT(count[0], 0) << name;
        EXPECT_EQ(count[3] > 0, d.discs.count > 0) << name;
    }
    // A single wheel is not a wheelset.
    mesh::SectionMesh single = wheelset_mesh("standard", 60e-3);
    single.contact_node_2 = -1;
    EXPECT_THROW(analysis::wheelset_parts(single), DataError);
}

// Rigid-body modes: the rigid share of the wheels is 1 (this checks the real-form rigid
// motions (1, 1, 0), (z, z, -r), (0, r, 0) of wheelset_shares against the solver's null space).
TEST(WheelsetLabels, RigidModesAreRigidWheels) {
    int rigid = 0;
    for (const auto& md : bench().modes.modes)
        if (md.label.family == Family::Rigid && md.h <= 1) {
            ++rigid;
            EXPECT_GT(md.label.rigid_wheels, 1 - 1e-6) << "h " << md.h << " " << md.freq_hz << " Hz";
        }
    EXPECT_EQ(rigid, 4);  // h = 0: turning, axial shift; h = 1: lateral shift, tilt
}

TEST(WheelsetLabels, AxleBendingIsTheFirstFlexibleH1Mode) {
    print_modes();
    const auto h1 = of(1);
    const analysis::AxiMode* first = nullptr;
    for (const auto& md : h1)
        if (md.label.family != Family::Rigid) {
            first = &md;
            break;
        }
    ASSERT_NE(first, nullptr);
    EXPECT_EQ(first->label.family, Family::AxleBending) << first->freq_hz << " Hz";
    EXPECT_EQ(first->label.wheels, Wheels::Symmetric);  // both wheels tilt outwards: the mirror image
    // Every h = 1 mode is labelled symmetric or antisymmetric, never mixed.
    for (const auto& md : h1) EXPECT_NE(md.label.wheels, Wheels::Mixed) << md.freq_hz << " Hz";
}

// Two disks J on a shaft of torsional stiffness k_t = G J_p / L, turning against each other
// (node at the mid-plane): f = sqrt(2 k_t / J) / 2 pi. J is the wheel part's polar inertia
// from the mesh, L the axle between the two hubs' inner faces, J_p the body's.
TEST(WheelsetLabels, AxleTorsionAgainstTwoDisks) {
    const auto& b = bench();
    const auto h0 = of(0);  // kept: tors points into it
    const analysis::AxiMode* tors = nullptr;
    for (const auto& md : h0)
        if (md.label.family == Family::AxleTorsion) {
            tors = &md;
            break;
        }
    ASSERT_NE(tors, nullptr);
    EXPECT_EQ(tors->label.wheels, Wheels::Antisymmetric);
    for (const auto& md : h0)  // no lower circumferential elastic mode was left unnamed
        if (md.freq_hz < tors->freq_hz) {
            EXPECT_EQ(md.label.family, Family::Rigid);
        }

    const auto d = dims("standard");
    const auto w = wheel_dims(d.wheel);
    const analysis::WheelsetParts p = analysis::wheelset_parts(b.m.mesh);
    const Eigen::VectorXd ml = lumped(b.m);
    double J = 0;
    for (int a = 0; a < b.m.mesh.num_nodes(); ++a)
        if (p.part[a] == 1) J += ml[a] * b.m.mesh.nodes(a, 1) * b.m.mesh.nodes(a, 1);
    const models::Material mat;
    const double G = mat.E / (2 * (1 + mat.nu));
    const double rb = d.axle.body_radius * 1e-3, Jp = kPi * std::pow(rb, 4) / 2;
    const double L = 2e-3 * (d.back_to_back / 2 + w.hub_z_min);
    const double f_est = std::sqrt(2 * G * Jp / L / J) / (2 * kPi);
    std::printf("axle torsion: %.2f Hz, two-disk estimate %.2f Hz (J = %.2f kg m^2, L = %.3f m): %+.1f %%\n", tors->freq_hz,
                f_est, J, L, 100 * (tors->freq_hz / f_est - 1));
    EXPECT_NEAR(tors->freq_hz / f_est, 1.0, 0.15);
}

// The wheels' umbrella (h = 0, axial, nc = 0) modes: a symmetric and an antisymmetric one,
// close together (the axle couples the wheels weakly through its axial stiffness).
// First free-free bending frequency of the stepped axle (Euler-Bernoulli, cubic elements)
// carrying each wheel as a rigid body (mass and diametral inertia about its centre of mass,
// both from the mesh's wheel part). It neglects the hub's and web's flexibility and the
// axle's shear, so it lies above Model 3.
double beam_estimate(const geometry::WheelsetDimensions& d, const models::AxiMatrices& m, const analysis::WheelsetParts& p) {
    const Eigen::VectorXd ml = lumped(m);
    double mw = 0, zc = 0;
    for (int a = 0; a < m.mesh.num_nodes(); ++a)
        if (p.part[a] == 1) mw += ml[a], zc += ml[a] * m.mesh.nodes(a, 0);
    zc /= mw;
    double Id = 0;
    for (int a = 0; a < m.mesh.num_nodes(); ++a)
        if (p.part[a] == 1) {
            const double r = m.mesh.nodes(a, 1), dz = m.mesh.nodes(a, 0) - zc;
            Id += ml[a] * (r * r / 2 + dz * dz);
        }
    const auto& ax = d.axle;
    const double half = ax.length / 2e3;
    auto radius = [&](double z) {  // the axle's radius at |z| [m]
        const double u = std::abs(z) * 1e3, out = ax.length / 2;
        if (u > out - ax.journal_length) return ax.journal_radius * 1e-3;
        if (u > out - ax.journal_length - ax.collar_length) return ax.collar_radius * 1e-3;
        if (u > out - ax.journal_length - ax.collar_length - ax.seat_length) return ax.seat_radius * 1e-3;
        return ax.body_radius * 1e-3;
    };
    const int ne = 436;  // 5 mm elements: every step of the axle on a node
    const int n = 2 * (ne + 1);
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(n, n), M = Eigen::MatrixXd::Zero(n, n);
    const models::Material mat;
    const double le = 2 * half / ne;
    for (int e = 0; e < ne; ++e) {
        const double z = -half + (e + 0.5) * le, r = radius(z);
        const double A = kPi * r * r, I = kPi * std::pow(r, 4) / 4;
        Eigen::Matrix4d k, mm;
        const double l = le;
        k << 12, 6 * l, -12, 6 * l, 6 * l, 4 * l * l, -6 * l, 2 * l * l, -12, -6 * l, 12, -6 * l, 6 * l, 2 * l * l, -6 * l,
            4 * l * l;
        mm << 156, 22 * l, 54, -13 * l, 22 * l, 4 * l * l, 13 * l, -3 * l * l, 54, 13 * l, 156, -22 * l, -13 * l, -3 * l * l,
            -22 * l, 4 * l * l;
        K.block<4, 4>(2 * e, 2 * e) += mat.E * I / (l * l * l) * k;
        M.block<4, 4>(2 * e, 2 * e) += mat.rho * A * l / 420 * mm;
    }
    for (double zw : {zc, -zc}) {
        const int node = static_cast<int>(std::lround((zw + half) / le));
        M(2 * node, 2 * node) += mw;
        M(2 * node + 1, 2 * node + 1) += Id;
    }
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(K, M, Eigen::EigenvaluesOnly);
    return std::sqrt(es.eigenvalues()[2]) / (2 * kPi);  // past the two rigid modes
}

TEST(WheelsetLabels, AxleBendingAgainstABeamWithTwoWheels) {
    const auto& b = bench();
    const auto h1 = of(1);  // kept: first points into it
    const analysis::AxiMode* first = nullptr;
    for (const auto& md : h1)
        if (md.label.family != Family::Rigid) {
            first = &md;
            break;
        }
    ASSERT_NE(first, nullptr);
    const double f_est = beam_estimate(dims("standard"), b.m, analysis::wheelset_parts(b.m.mesh));
    std::printf("axle bending: %.2f Hz, beam + rigid wheels estimate %.2f Hz: %+.1f %%\n", first->freq_hz, f_est,
                100 * (first->freq_hz / f_est - 1));
    EXPECT_LT(first->freq_hz, f_est * 1.01);
    EXPECT_GT(first->freq_hz, f_est * 0.8);
}

// The wheels' umbrella mode (h = 0, axial) comes twice: the wheels mirror images of each
// other (symmetric) and moving the same way along the axle (antisymmetric, which the axle's
// axial stiffness and the hub's rocking stiffen: measured 339 vs 521 Hz on the coarse mesh,
// where the hub motion gives the second one a circle on the web). The two lowest axial
// h = 0 modes must be one of each parity, since every mode of a mirror-symmetric solid is.
TEST(WheelsetLabels, UmbrellaModesComeAsAPair) {
    std::vector<analysis::AxiMode> umb;
    for (const auto& md : of(0))
        if (md.label.family == Family::Axial && umb.size() < 2) umb.push_back(md);
    ASSERT_GE(umb.size(), 2u);
    EXPECT_EQ(umb[0].label.nc, 0);
    const bool one_each = (umb[0].label.wheels == Wheels::Symmetric && umb[1].label.wheels == Wheels::Antisymmetric) ||
                          (umb[0].label.wheels == Wheels::Antisymmetric && umb[1].label.wheels == Wheels::Symmetric);
    EXPECT_TRUE(one_each) << analysis::to_string(umb[0].label.wheels) << ", " << analysis::to_string(umb[1].label.wheels);
    const double gap = std::abs(umb[1].freq_hz - umb[0].freq_hz);
    std::printf("umbrella pair: %.2f Hz (%s), %.2f Hz (%s)\n", umb[0].freq_hz, analysis::to_string(umb[0].label.wheels),
                umb[1].freq_hz, analysis::to_string(umb[1].label.wheels));
    EXPECT_GT(gap, 1.0);  // resolved: not a degenerate pair
}

// h = 2: the axle hardly carries an ovalling wave from one wheel to the other, so every
// wheel mode is a symmetric + antisymmetric pair at one frequency, split by axi_modes into
// mirror-parity vectors.
TEST(WheelsetLabels, H2WheelModesComeInParityPairs) {
    const auto h2 = of(2);
    ASSERT_GE(h2.size(), 2u);
    ASSERT_EQ(h2.size() % 2, 0u);
    for (size_t i = 0; i + 1 < h2.size(); i += 2) {
        EXPECT_NEAR(h2[i + 1].freq_hz / h2[i].freq_hz, 1.0, 1e-6);
        EXPECT_EQ(h2[i].label.wheels, Wheels::Symmetric) << h2[i].freq_hz << " Hz";
        EXPECT_EQ(h2[i + 1].label.wheels, Wheels::Antisymmetric) << h2[i + 1].freq_hz << " Hz";
        EXPECT_EQ(h2[i].label.family, h2[i + 1].label.family);
        EXPECT_EQ(h2[i].label.nc, h2[i + 1].label.nc);
        EXPECT_NE(h2[i].label.family, Family::AxleBending);
        EXPECT_NE(h2[i].label.family, Family::AxleTorsion);
    }
}

TEST(WheelsetLabels, FamilyNamesRoundTrip) {
    for (int c = 0; c <= analysis::kFamilyCodeMax; ++c)
        EXPECT_EQ(static_cast<int>(analysis::parse_family(analysis::to_string(static_cast<Family>(c)))), c);
    EXPECT_EQ(analysis::parse_family("axle-bending"), Family::AxleBending);
    EXPECT_EQ(analysis::parse_family("axle-torsion"), Family::AxleTorsion);
    EXPECT_THROW(analysis::parse_family("axle"), DataError);
    EXPECT_STREQ(analysis::family_names(false), "rigid,axial,radial,circumferential");
}

// The parts' stiffness adds up to the model's: K_h = axle + discs + wheels for h = 0 and 1,
// entry by entry (the same element integrals, split by the element's owner).
TEST(WheelsetLabels, PartStiffnessSumsToTheModel) {
    const mesh::SectionMesh m = wheelset_mesh("standard_discs", 40e-3);
    const models::Material mat;
    const auto A = models::assemble_axi(m, mat, {0, 1}, models::Stiffening::None, models::Kinematics::Exact);
    const analysis::WheelsetParts p = analysis::wheelset_parts(m);
    const analysis::WheelsetStiffness k = analysis::wheelset_stiffness(p, m, mat);
    for (int h = 0; h <= 1; ++h) {
        const io::SparseReal& K = A.harmonic.at(h).K;
        const io::SparseReal sum = k.axle[h] + k.discs[h] + k.wheels[h];
        const io::SparseReal lower = K.triangularView<Eigen::Lower>();
        EXPECT_LT((sum - lower).norm(), 1e-13 * K.norm()) << "h " << h;
        for (const io::SparseReal* part : {&k.axle[h], &k.discs[h], &k.wheels[h]})
            EXPECT_GT(part->norm(), 1e-3 * K.norm()) << "h " << h;
    }
}

// Kinetic energy cannot tell which part a mode deforms; strain energy can. The axle moving
// as a rigid body (the lateral shift of h = 1: no strain) under wheels that bend axially
// (the mirror images of each other) is a wheel mode, however much of the kinetic energy
// the axle holds.
TEST(WheelsetLabels, RigidAxleUnderBendingWheelsIsAWheelMode) {
    const mesh::SectionMesh m = wheelset_mesh("standard", 40e-3);
    const models::Material mat;
    const auto A = models::assemble_axi(m, mat, {1}, models::Stiffening::None, models::Kinematics::Exact);
    const analysis::WheelsetParts p = analysis::wheelset_parts(m);
    const double rs = p.seat_radius[0], R = m.nodes.col(1).maxCoeff();
    Eigen::VectorXd x = Eigen::VectorXd::Zero(3 * m.num_nodes());
    for (int a = 0; a < m.num_nodes(); ++a) {
        const double r = m.nodes(a, 1);
        if (p.part[a] == 0) x[3 * a] = x[3 * a + 1] = 1;  // (1, 1, 0): u = e_x
        else x[3 * a + 2] = (p.part[a] == 1 ? 0.5 : -0.5) * std::sin(kPi * (r - rs) / (R - rs));
    }
    const analysis::ModeLabel lab = analysis::label_axi_mode(m, A.M, mat, x, 300.0, analysis::kRigidHz, 1);
    ASSERT_GT(lab.axle_share, analysis::kAxleStrainShare);  // the old kinetic-energy rule: axle-bending
    ASSERT_LT(lab.rigid_wheels, analysis::kRigidWheelShare);
    EXPECT_LT(lab.axle_strain, 1e-9);
    EXPECT_EQ(lab.family, Family::Axial);
    EXPECT_EQ(lab.wheels, Wheels::Symmetric);
    EXPECT_EQ(lab.nc, 0);
}

// h = 1 below 1.5 kHz on the built-in wheelset: first bending (both wheels tilting
// outwards), second bending (antisymmetric), then the wheels' own (1, 0) axial modes (the
// rim rocking on the web while the hub turns the other way with the axle: one nodal circle),
// a symmetric and an antisymmetric one, then the third and fourth bending. The (1, 0) pair
// holds under 0.5 of its strain energy in the axle although the axle has over half of the
// kinetic energy.
TEST(WheelsetLabels, H1SequenceOfTheStandardWheelset) {
    const auto h1 = of(1);
    std::vector<std::tuple<Family, int, Wheels>> got;
    for (const auto& md : h1)
        if (md.label.family != Family::Rigid) got.emplace_back(md.label.family, md.label.nc, md.label.wheels);
    const std::vector<std::tuple<Family, int, Wheels>> want{
        {Family::AxleBending, 0, Wheels::Symmetric}, {Family::AxleBending, 0, Wheels::Antisymmetric},
        {Family::Axial, 1, Wheels::Symmetric},       {Family::Axial, 1, Wheels::Antisymmetric},
        {Family::AxleBending, 0, Wheels::Symmetric}, {Family::AxleBending, 0, Wheels::Antisymmetric}};
    EXPECT_EQ(got, want);
    for (const auto& md : h1)
        if (md.label.family == Family::Axial) {
            EXPECT_LT(md.label.axle_strain, analysis::kAxleStrainShare) << md.freq_hz << " Hz";
            EXPECT_GT(md.label.axle_share, 0.5) << md.freq_hz << " Hz";
        }
}

// The labels are the mesh's shape, not its size: at 30 and 20 mm the wheelsets' h <= 1 modes
// below 2 kHz come in the same order with the same names.
TEST(WheelsetLabels, LabelsDoNotDependOnTheMeshSize) {
    for (const std::string name : {"standard", "standard_discs"}) {
        std::vector<std::string> seq[2];
        const double sizes[2] = {30e-3, 20e-3};
        for (int i = 0; i < 2; ++i) {
            const auto A = models::assemble_axi(wheelset_mesh(name, sizes[i]), models::Material{}, {0, 1},
                                                models::Stiffening::Prestress, models::Kinematics::Exact, 2);
            for (const auto& md : analysis::axi_modes(A, 2000.0, 2).modes)
                seq[i].push_back("h" + std::to_string(md.h) + " " + analysis::to_string(md.label.family) + " nc" +
                                 std::to_string(md.label.nc) + " " + analysis::to_string(md.label.wheels));
        }
        EXPECT_EQ(seq[0], seq[1]) << name;
        EXPECT_GE(seq[0].size(), 16u) << name;
    }
}

// A brake disc's own modes (h = 0 umbrella, h = 2 axial) on the wheelset with discs are
// named brake-disc, come in near-degenerate symmetric / antisymmetric pairs (the two discs
// barely couple) and lie below those of the disc alone with its bore clamped: the clamp is
// stiffer than the axle body, which the disc's bore bends and ovalises. Measured at 30 mm:
// 9 % and 10 % below (1206 vs 1325 Hz at h = 0, 1370 vs 1519 Hz at h = 2); 15 % bounds a
// disc mode that has lost its identity to the axle's.
double clamped_disc_axial_hz(const geometry::DiscDimensions& c, int h) {
    const mesh::SectionMesh s = mesh::structured_rectangle(
        {-0.5e-3 * c.thickness, 0.5e-3 * c.thickness, 1e-3 * c.inner_radius, 1e-3 * c.outer_radius}, 8, 16,
        mesh::ElementType::Q8);
    const auto A = models::assemble_axi(s, models::Material{}, {h}, models::Stiffening::None, models::Kinematics::Exact);
    std::vector<int> keep;
    for (int a = 0; a < s.num_nodes(); ++a)
        if (s.nodes(a, 1) > 1e-3 * c.inner_radius + 1e-9)
            for (int j = 0; j < 3; ++j) keep.push_back(3 * a + j);
    const Eigen::MatrixXd K(A.harmonic.at(h).K), M(A.M);
    const Eigen::Index n = static_cast<Eigen::Index>(keep.size());
    Eigen::MatrixXd Kr(n, n), Mr(n, n);
    for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j) Kr(i, j) = K(keep[i], keep[j]), Mr(i, j) = M(keep[i], keep[j]);
    Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> es(Kr, Mr);
    for (Eigen::Index k = 0; k < n; ++k) {  // the lowest mode with most kinetic energy in u_z
        const Eigen::VectorXd v = es.eigenvectors().col(k);
        double ez = 0, et = 0;
        for (Eigen::Index i = 0; i < n; ++i) {
            const double e = v[i] * Mr.row(i).dot(v);
            et += e;
            if (keep[i] % 3 == 2) ez += e;
        }
        if (ez > 0.5 * et) return std::sqrt(es.eigenvalues()[k]) / (2 * kPi);
    }
    return 0;
}

TEST(WheelsetLabels, BrakeDiscModesAgainstTheClampedDisc) {
    const auto d = dims("standard_discs");
    const auto A = models::assemble_axi(wheelset_mesh("standard_discs", 30e-3), models::Material{}, {0, 2},
                                        models::Stiffening::Prestress, models::Kinematics::Exact, 2);
    const auto modes = analysis::axi_modes(A, 1500.0, 2).modes;
    for (int h : {0, 2}) {
        std::vector<analysis::AxiMode> disc;
        for (const auto& md : modes)
            if (md.h == h && md.label.family == Family::BrakeDisc) disc.push_back(md);
        ASSERT_GE(disc.size(), 2u) << "h " << h;
        EXPECT_NEAR(disc[1].freq_hz / disc[0].freq_hz, 1.0, 1e-3) << "h " << h;
        EXPECT_NE(disc[0].label.wheels, disc[1].label.wheels) << "h " << h;
        const double ref = clamped_disc_axial_hz(d.discs, h);
        std::printf("brake disc h = %d: %.1f / %.1f Hz, clamped-bore disc %.1f Hz: %+.1f %%\n", h, disc[0].freq_hz,
                    disc[1].freq_hz, ref, 100 * (disc[0].freq_hz / ref - 1));
        EXPECT_LT(disc[0].freq_hz, ref) << "h " << h;
        EXPECT_GT(disc[0].freq_hz, 0.85 * ref) << "h " << h;
    }
}

// Model 1's mirror (for the parity split of its coincident modes): on a revolved wheelset
// (Q8 -> H20 with mid-angle nodes, wedges, axis nodes) each node's image sits at
// (x, y, 2 z_mid - z) and the map is an involution. A mix of a symmetric and an
// antisymmetric field sharing one eigenvalue comes back as the two fields.
TEST(WheelsetLabels, SolidMirrorSplitsAMixedPair) {
    const mesh::SolidMesh m = mesh::revolve(wheelset_mesh("standard", 80e-3), 6);
    const models::Material mat;
    const analysis::Fe3dModeLabeller L(m, mat);
    ASSERT_NE(L.wheelset(), nullptr);
    const std::vector<int>& mir = L.mirror();
    ASSERT_EQ(static_cast<int>(mir.size()), m.num_nodes());
    ASSERT_GT(m.axis_nodes, 0);
    const double zm = L.wheelset()->z_mid;
    for (int a = 0; a < m.num_nodes(); ++a) {
        const int b = mir[a];
        ASSERT_GE(b, 0);
        EXPECT_EQ(mir[b], a);
        EXPECT_NEAR(m.nodes(b, 0), m.nodes(a, 0), 1e-12) << a;
        EXPECT_NEAR(m.nodes(b, 1), m.nodes(a, 1), 1e-12) << a;
        EXPECT_NEAR(m.nodes(b, 2), 2 * zm - m.nodes(a, 2), 1e-12) << a;
    }
    const auto f = models::assemble_fe3d(m, mat, models::Stiffening::None, 1);
    const Eigen::Index n = 3 * m.num_nodes();
    Eigen::VectorXd v(n), sv(n);
    for (int a = 0; a < m.num_nodes(); ++a) {
        const double x = m.nodes(a, 0), y = m.nodes(a, 1), z = m.nodes(a, 2);
        v.segment<3>(3 * a) << std::sin(3 * z) + y, x * z, std::cos(2 * z) + x * y;
    }
    for (int a = 0; a < m.num_nodes(); ++a) sv.segment<3>(3 * a) << v[3 * mir[a]], v[3 * mir[a] + 1], -v[3 * mir[a] + 2];
    Eigen::VectorXd s = v + sv, t = v - sv;  // symmetric, antisymmetric: M-orthogonal by the mirror
    s /= std::sqrt(s.dot(f.M * s));
    t /= std::sqrt(t.dot(f.M * t));
    ASSERT_LT(std::abs(s.dot(f.M * t)), 1e-12);
    Eigen::MatrixXd X(n, 2);
    X.col(0) = 0.6 * s + 0.8 * t;
    X.col(1) = -0.8 * s + 0.6 * t;
    analysis::split_mirror_clusters(mir, f.M, Eigen::Vector2d(1e6, 1e6), X);
    EXPECT_NEAR(std::abs(X.col(0).dot(f.M * s)), 1.0, 1e-12);  // symmetric first
    EXPECT_NEAR(std::abs(X.col(1).dot(f.M * t)), 1.0, 1e-12);
}
