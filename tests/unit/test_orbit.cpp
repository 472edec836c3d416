// Modal orbits: the ellipse of u(t) = Re(x e^{-i w t}) against hand-made amplitudes (circle,
// line, tilted ellipse) and dense sampling; phase invariance; the point location on the
// meshes (node, interior, just off, far away); and a travelling wave written by hand into
// campbell containers of Models 1, 2 and 3, whose orbit at a fixed point is known in
// closed form and must be the same in all three.
#include "analysis/campbell_axi.hpp"
#include "analysis/campbell_modal.hpp"
#include "analysis/orbit.hpp"
#include "analysis/campbell_fe3d.hpp"
#include "core/errors.hpp"
#include "mesh/extrude.hpp"
#include "mesh/fixed_point.hpp"
#include "mesh/structured.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace ew;
using Cplx = std::complex<double>;
using analysis::orbit_of;

namespace {

const Cplx I(0, 1);

// max and min of |u(phi)| and the signed swept area about n, by sampling the curve.
struct Sampled {
    double rmax = 0, rmin = 1e300, area_about_n = 0;
};
Sampled sample(const Eigen::Vector3cd& x, const Eigen::Vector3d& n, int k = 200000) {
    Sampled s;
    Eigen::Vector3d prev = x.real();
    for (int j = 1; j <= k; ++j) {
        const double phi = 2 * M_PI * j / k;
        const Eigen::Vector3d u = x.real() * std::cos(phi) + x.imag() * std::sin(phi);
        s.rmax = std::max(s.rmax, u.norm());
        s.rmin = std::min(s.rmin, u.norm());
        s.area_about_n += 0.5 * prev.cross(u).dot(n);
        prev = u;
    }
    return s;
}

void expect_vec(const Eigen::Vector3d& got, const Eigen::Vector3d& want, double tol, const char* what) {
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(got(i), want(i), tol) << what << " component " << i;
}

}  // namespace

TEST(OrbitShape, CircleCounterClockwiseAboutAxial) {
    // u = e_r cos wt + e_t sin wt: a unit circle run from +r towards +t, about +z.
    const Eigen::Vector3cd x(1.0, I, 0.0);
    auto o = orbit_of(x);
    EXPECT_NEAR(o.semi_major, 1.0, 1e-14);
    EXPECT_NEAR(o.semi_minor, 1.0, 1e-14);
    expect_vec(o.normal, {0, 0, 1}, 1e-14, "normal");
    EXPECT_EQ(o.sense, 1);
    auto c = orbit_of(x.conjugate());
    EXPECT_NEAR(c.semi_minor, 1.0, 1e-14);
    expect_vec(c.normal, {0, 0, 1}, 1e-14, "normal of the conjugate");
    EXPECT_EQ(c.sense, -1);
}

TEST(OrbitShape, LineHasNoMinorAxisNormalOrSense) {
    const Eigen::Vector3cd x = std::polar(2.0, 0.7) * Eigen::Vector3cd(-0.6, 0.0, 0.8);
    auto o = orbit_of(x);
    EXPECT_NEAR(o.semi_major, 2.0, 1e-14);
    EXPECT_EQ(o.semi_minor, 0.0);
    EXPECT_EQ(o.sense, 0);
    EXPECT_EQ(o.normal.norm(), 0.0);
    expect_vec(o.major, {-0.6, 0.0, 0.8}, 1e-14, "major axis (largest component positive)");
    EXPECT_NEAR(analysis::radial_axial_angle_deg(o.major), std::atan2(-0.6, 0.8) * 180 / M_PI, 1e-12);
    // A point at rest.
    auto z = orbit_of(Eigen::Vector3cd::Zero());
    EXPECT_EQ(z.semi_major, 0.0);
    EXPECT_EQ(z.sense, 0);
}

TEST(OrbitShape, TiltedEllipseFromItsAxes) {
    // Semi-axes 2 along e1 and 0.5 along e2, starting at a phase psi: x = e^{-i psi}(A e1 + i B e2)
    // gives u(t) = A e1 cos(wt - psi) + B e2 sin(wt - psi): counter-clockwise about e1 x e2.
    const Eigen::Vector3d e1 = Eigen::Vector3d(1, 0.3, 2).normalized();
    const Eigen::Vector3d e2 = e1.cross(Eigen::Vector3d(0, 1, 0)).normalized();
    const Eigen::Vector3d n = e1.cross(e2);
    const double A = 2.0, B = 0.5;
    for (double psi : {0.0, 0.4, 2.5, -1.2}) {
        const Eigen::Vector3cd x = std::polar(1.0, -psi) * (A * e1.cast<Cplx>() + I * B * e2.cast<Cplx>());
        auto o = orbit_of(x);
        EXPECT_NEAR(o.semi_major, A, 1e-13);
        EXPECT_NEAR(o.semi_minor, B, 1e-13);
        expect_vec(o.major, e1, 1e-12, "major = e1 (its largest component is positive)");
        // n = e1 (e1 . e_y) - e_y: its dominant component is y, and negative.
        ASSERT_GT(std::abs(n(1)), std::max(std::abs(n(0)), std::abs(n(2))));
        ASSERT_LT(n(1), 0);
        const Eigen::Vector3d nf = -n;
        expect_vec(o.normal, nf, 1e-12, "normal");
        EXPECT_EQ(o.sense, -1);  // counter-clockwise about n = clockwise about the normal -n
        EXPECT_EQ(orbit_of(x.conjugate()).sense, -o.sense);
    }
}

TEST(OrbitShape, RandomAmplitudesAgainstSamplingAndPhase) {
    std::mt19937 rng(7);
    std::normal_distribution<double> g;
    for (int trial = 0; trial < 20; ++trial) {
        Eigen::Vector3cd x;
        for (int i = 0; i < 3; ++i) x(i) = Cplx(g(rng), g(rng));
        auto o = orbit_of(x);
        Sampled s = sample(x, o.normal);
        EXPECT_NEAR(o.semi_major, s.rmax, 1e-9 * s.rmax);
        EXPECT_NEAR(o.semi_minor, s.rmin, 1e-6 * s.rmax);  // the minimum is flat: sampling is O(dphi^2)
        EXPECT_NEAR(std::abs(s.area_about_n), M_PI * o.semi_major * o.semi_minor, 1e-6 * s.rmax * s.rmax);
        EXPECT_EQ(s.area_about_n > 0 ? 1 : -1, o.sense);
        // u(t) at the major axis: |u| is semi_major, and u is parallel to `major`.
        EXPECT_NEAR(std::abs(o.major.norm() - 1.0), 0.0, 1e-14);
        for (double phase : {0.3, 1.7, -2.9, M_PI}) {
            auto p = orbit_of(std::polar(1.0, phase) * x);
            EXPECT_NEAR(p.semi_major, o.semi_major, 1e-12 * o.semi_major);
            EXPECT_NEAR(p.semi_minor, o.semi_minor, 1e-12 * o.semi_major);
            expect_vec(p.major, o.major, 1e-9, "major under a phase");
            expect_vec(p.normal, o.normal, 1e-12, "normal under a phase");
            EXPECT_EQ(p.sense, o.sense);
        }
    }
}

TEST(OrbitShape, SampledCurveIsClosedAndOnTheEllipse) {
    const Eigen::Vector3cd x(Cplx(0.2, -1.0), Cplx(0.5, 0.1), Cplx(-0.3, 0.7));
    auto u = analysis::sample_orbit(x, 73);
    ASSERT_EQ(u.cols(), 73);
    EXPECT_EQ((u.col(0) - u.col(72)).norm(), 0.0);
    expect_vec(u.col(0), x.real(), 1e-15, "u(0) = Re x");
    expect_vec(u.col(18), x.imag(), 1e-14, "u(quarter period) = Im x");
    EXPECT_THROW(analysis::sample_orbit(x, 1), UsageError);
}

TEST(OrbitShape, RadialAxialAngle) {
    EXPECT_NEAR(analysis::radial_axial_angle_deg({1, 0, 1}), 45.0, 1e-12);
    EXPECT_NEAR(analysis::radial_axial_angle_deg({1, 0, -1}), -45.0, 1e-12);
    EXPECT_NEAR(analysis::radial_axial_angle_deg({-1, 0, -1}), 45.0, 1e-12);
    EXPECT_NEAR(analysis::radial_axial_angle_deg({1, 0, 0}), 90.0, 1e-12);
    EXPECT_NEAR(analysis::radial_axial_angle_deg({-1, 0, 0}), 90.0, 1e-12);
    EXPECT_NEAR(analysis::radial_axial_angle_deg({0, 0.5, 1}), 0.0, 1e-12);
    EXPECT_TRUE(std::isnan(analysis::radial_axial_angle_deg({0, 1, 0})));
}

// ---- point location -----------------------------------------------------------------

namespace {

constexpr int kSectors = 24;
const mesh::SectionMesh& section() {
    static mesh::SectionMesh s = mesh::structured_rectangle({0.0, 0.1, 0.3, 0.4}, 2, 2, mesh::ElementType::Q4);
    return s;
}
const mesh::SolidMesh& solid() {
    static mesh::SolidMesh m = mesh::revolve(section(), kSectors);
    return m;
}

Eigen::Vector3d interpolated(const mesh::SolidMesh& m, const mesh::FixedPoint& p) {
    Eigen::Vector3d x = Eigen::Vector3d::Zero();
    double w = 0;
    for (size_t k = 0; k < p.nodes.size(); ++k) x += p.weights[k] * m.nodes.row(p.nodes[k]).transpose(), w += p.weights[k];
    EXPECT_NEAR(w, 1.0, 1e-12);
    return x;
}

}  // namespace

TEST(FixedPoint, NodeInteriorOffAndFar) {
    const mesh::SolidMesh& m = solid();
    // A node: itself, weight 1.
    const int a = m.contact_nodes[3];
    const double th = m.node_theta[a], r = std::hypot(m.nodes(a, 0), m.nodes(a, 1));
    auto pn = mesh::locate_in_solid(m, m.nodes(a, 2), r, th);
    ASSERT_EQ(pn.nodes.size(), 1u);
    EXPECT_EQ(pn.nodes[0], a);
    EXPECT_NEAR(pn.weights[0], 1.0, 1e-12);
    EXPECT_TRUE(pn.inside);
    // Interior, between stations: the weights reproduce the point (linear completeness).
    const double z = 0.031, rr = 0.362, t = 0.37;
    auto pi = mesh::locate_in_solid(m, z, rr, t);
    EXPECT_TRUE(pi.inside);
    EXPECT_EQ(pi.nodes.size(), 8u);
    expect_vec(interpolated(m, pi), {rr * std::cos(t), rr * std::sin(t), z}, 1e-12, "interpolated position");
    // On the true outer circle half-way between stations: outside the chord of the H8 face by
    // r (1 - cos(pi / N)), taken at the nearest point found, within that distance.
    const double half = M_PI / kSectors, gap = 0.4 * (1 - std::cos(half));
    auto po = mesh::locate_in_solid(m, 0.05, 0.4, half);
    EXPECT_FALSE(po.inside);
    EXPECT_GT(po.offset, 0.5 * gap);
    EXPECT_LE(po.offset, gap * (1 + 1e-6));
    EXPECT_LT(po.offset, po.nearest_distance);
    // Far away: more than an element size from every node.
    EXPECT_THROW(mesh::locate_in_solid(m, 0.05, 0.6, 0.0), UsageError);
    EXPECT_THROW(mesh::locate_in_solid(m, 0.05, -0.1, 0.0), UsageError);
    // The contact point: the first node of the contact circle, at theta 0.
    auto pc = mesh::solid_contact_point(m);
    EXPECT_EQ(pc.nodes[0], m.contact_nodes[0]);
    EXPECT_EQ(pc.theta, 0.0);
    EXPECT_NEAR(pc.r, m.R0, 1e-15);
}

TEST(FixedPoint, Section) {
    const mesh::SectionMesh& s = section();
    auto p = mesh::locate_in_section(s, 0.013, 0.377, 1.0);
    EXPECT_TRUE(p.inside);
    Eigen::Vector2d x = Eigen::Vector2d::Zero();
    for (size_t k = 0; k < p.nodes.size(); ++k) x += p.weights[k] * s.nodes.row(p.nodes[k]).transpose();
    EXPECT_NEAR(x(0), 0.013, 1e-13);
    EXPECT_NEAR(x(1), 0.377, 1e-13);
    EXPECT_EQ(p.theta, 1.0);
    EXPECT_THROW(mesh::locate_in_section(s, 0.5, 0.35, 0), UsageError);
    auto c = mesh::section_contact_point(s);
    EXPECT_EQ(c.nodes[0], s.contact_node);
}

// ---- a travelling wave in the three models' containers -------------------------------

namespace {

// W(r, z) = (Ur, i Ut, Uz) (cylindrical, constant over the section) times exp(i h theta):
// a wave of h diameters. In the real form of Model 3, V = (Ur, Ut, Uz) per node.
constexpr double Ur = 0.8, Ut = -0.45, Uz = 0.3;
constexpr int kH = 3;

Eigen::VectorXcd travelling_cartesian(const mesh::SolidMesh& m, bool conjugate) {
    Eigen::VectorXcd x(3 * m.num_nodes());
    for (int a = 0; a < m.num_nodes(); ++a) {
        const double th = m.node_theta[a];
        Eigen::Vector3cd w(Ur, I * Ut, Uz);
        w *= std::polar(1.0, kH * th);
        if (conjugate) w = w.conjugate();
        x(3 * a) = std::cos(th) * w(0) - std::sin(th) * w(1);
        x(3 * a + 1) = std::sin(th) * w(0) + std::cos(th) * w(1);
        x(3 * a + 2) = w(2);
    }
    return x;
}

analysis::CampbellResult one_speed() {
    analysis::CampbellSpec spec;
    spec.Omega = {200.0};
    spec.speed_kmh = {200.0 * 0.4 * 3.6};
    return analysis::empty_campbell(spec);
}

analysis::CampbellRoot root(double omega, int direction) {
    analysis::CampbellRoot r;
    r.speed = 0;
    r.h = kH;
    r.omega = omega;
    r.direction = direction;
    return r;
}

io::SparseReal scaled_identity(Eigen::Index n, double s) {
    io::SparseReal M(n, n);
    M.setIdentity();
    return M * s;
}

// The expected orbit: that of W at theta = 0 (the phase e^{i h theta} does not change it),
// scaled to x^H M x = 1 with M = identity / sectors: the squared norm of the whole field is
// sum over the section nodes of |W|^2.
analysis::Orbit expected(bool conjugate) {
    const double norm = std::sqrt(section().num_nodes() * (Ur * Ur + Ut * Ut + Uz * Uz));
    analysis::Orbit o;
    const Eigen::Vector3d a(Ur, 0, Uz), b(0, conjugate ? -Ut : Ut, 0);
    o.semi_major = std::max(a.norm(), std::abs(Ut)) / norm;
    o.semi_minor = std::min(a.norm(), std::abs(Ut)) / norm;
    o.major = a.normalized();                           // |a| > |Ut| here; r is its largest component, positive
    const Eigen::Vector3d n = a.cross(b).normalized();  // (-Uz Ut, 0, Ur Ut) / |.|: dominant z
    o.normal = n(2) < 0 ? Eigen::Vector3d(-n) : n;
    o.sense = a.cross(b).dot(o.normal) > 0 ? 1 : -1;
    return o;
}

void expect_orbit(const analysis::OrbitRoot& r, const analysis::Orbit& e, const std::string& what) {
    EXPECT_NEAR(r.orbit.semi_major, e.semi_major, 1e-12 * e.semi_major) << what;
    EXPECT_NEAR(r.orbit.semi_minor, e.semi_minor, 1e-12 * e.semi_major) << what;
    expect_vec(r.orbit.major, e.major, 1e-10, (what + ": major").c_str());
    expect_vec(r.orbit.normal, e.normal, 1e-10, (what + ": normal").c_str());
    EXPECT_EQ(r.orbit.sense, e.sense) << what;
}

// The point: inside the section, at station 5 (75 degrees), where the constant-W field is
// interpolated exactly.
const Eigen::Vector3d kPoint(0.031, 0.362, 5 * 2 * M_PI / kSectors);

}  // namespace

TEST(CampbellOrbits, TravellingWaveInModels1And2And3) {
    const mesh::SolidMesh& m = solid();
    const Eigen::Index n = 3 * m.num_nodes();
    const Eigen::VectorXcd fwd = travelling_cartesian(m, false), bwd = travelling_cartesian(m, true);
    // Model 1: forward (omega > 0), backward (stored with omega < 0, shape unchanged), and a
    // standing mode (the real part: cos(h theta) shape, which only moves along a line).
    analysis::CampbellResult r = one_speed();
    auto r1 = root(2 * M_PI * 500, analysis::kForward);
    r1.x = fwd.real(), r1.xi = fwd.imag();
    auto r2 = root(-2 * M_PI * 480, analysis::kBackward);
    r2.x = 7.0 * bwd.real(), r2.xi = 7.0 * bwd.imag();  // the scale must not matter
    auto r3 = root(2 * M_PI * 490, analysis::kStanding);
    r3.x = fwd.real(), r3.xi = Eigen::VectorXd::Zero(n);
    r.roots = {r1, r2, r3};
    models::Fe3dMatrices f3;
    f3.mesh = m;
    f3.M = scaled_identity(n, 1.0 / kSectors);
    io::MatFile c1;
    analysis::put_fe3d_campbell(c1, r, f3);

    analysis::OrbitSelection sel;
    sel.roots = {1, 2, 3};
    sel.point = kPoint;
    auto s1 = analysis::campbell_orbits(c1, sel);
    ASSERT_EQ(s1.roots.size(), 3u);
    EXPECT_EQ(s1.model, "fe3d");
    expect_orbit(s1.roots[0], expected(false), "fe3d forward");
    expect_orbit(s1.roots[1], expected(true), "fe3d backward");
    EXPECT_EQ(s1.roots[0].orbit.sense, -s1.roots[1].orbit.sense);
    EXPECT_LT(s1.roots[2].orbit.semi_minor, 1e-12 * s1.roots[2].orbit.semi_major);
    EXPECT_EQ(s1.roots[2].orbit.sense, 0);
    EXPECT_NEAR(s1.roots[0].freq_hz, 500.0, 1e-9);
    EXPECT_NEAR(s1.roots[1].freq_hz, 480.0, 1e-9);
    // Every angle on the circle sees the same ellipse of a travelling wave (nodes of the
    // contact circle; the contact point by default).
    for (int k : {0, 7, 13}) {
        const int a = m.contact_nodes[k];
        analysis::OrbitSelection at = sel;
        at.point = Eigen::Vector3d(m.nodes(a, 2), std::hypot(m.nodes(a, 0), m.nodes(a, 1)), m.node_theta[a]);
        expect_orbit(analysis::campbell_orbits(c1, at).roots[0], expected(false), "fe3d forward on the contact circle");
    }
    sel.point.reset();
    expect_orbit(analysis::campbell_orbits(c1, sel).roots[0], expected(false), "fe3d forward at the contact point");
    sel.point = kPoint;

    // Model 2: a basis of the wave's real and imaginary parts, M-orthonormal (they are
    // orthogonal with equal norms on the full cyclic mesh), z = their coefficients.
    models::ModalMatrices mm;
    mm.mesh = m;
    mm.Phi.resize(n, 2);
    const double nr = std::sqrt(fwd.real().squaredNorm() / kSectors), ni = std::sqrt(fwd.imag().squaredNorm() / kSectors);
    ASSERT_NEAR(nr, ni, 1e-12 * nr);
    ASSERT_NEAR(fwd.real().dot(fwd.imag()), 0.0, 1e-12 * nr * nr);
    mm.Phi.col(0) = fwd.real() / nr;
    mm.Phi.col(1) = fwd.imag() / ni;
    for (auto* A : {&mm.M, &mm.K, &mm.G, &mm.B1, &mm.B2, &mm.Kg, &mm.Ks}) *A = Eigen::MatrixXd::Identity(2, 2);
    mm.G.setZero();
    mm.c = Eigen::VectorXd::Zero(2);
    mm.modes.resize(2);
    analysis::CampbellResult r2m = one_speed();
    auto z1 = root(2 * M_PI * 500, analysis::kForward);
    z1.x = Eigen::Vector2d(0.0, 3 * ni);  // x = -3 i (Re + i Im): any scale and phase
    z1.xi = Eigen::Vector2d(-3 * nr, 0.0);
    auto z2 = root(-2 * M_PI * 480, analysis::kBackward);
    z2.x = Eigen::Vector2d(nr, 0.0);  // conj: Re - i Im
    z2.xi = Eigen::Vector2d(0.0, -ni);
    r2m.roots = {z1, z2};
    io::MatFile c2;
    analysis::put_modal_campbell(c2, r2m, mm, 1e-8);
    sel.roots = {1, 2};
    auto s2 = analysis::campbell_orbits(c2, sel);
    EXPECT_EQ(s2.model, "modal");
    expect_orbit(s2.roots[0], expected(false), "modal forward");
    expect_orbit(s2.roots[1], expected(true), "modal backward");

    // Model 3: V = (Ur, Ut, Uz) at every section node, omega > 0 forward; omega < 0 is the
    // backward wave of the same harmonic (conjugate amplitude at +|omega|). M = identity.
    analysis::CampbellResult r3m = one_speed();
    const Eigen::Index ns = 3 * section().num_nodes();
    Eigen::VectorXd V(ns);
    for (int a = 0; a < section().num_nodes(); ++a) V.segment(3 * a, 3) = Eigen::Vector3d(Ur, Ut, Uz);
    auto a1 = root(2 * M_PI * 500, analysis::kForward);
    a1.x = V;
    auto a2 = root(-2 * M_PI * 480, analysis::kBackward);
    a2.x = -2.0 * V;
    r3m.roots = {a1, a2};
    models::AxiMatrices am;
    am.mesh = section();
    am.M = scaled_identity(ns, 1.0);
    io::MatFile c3;
    analysis::put_campbell(c3, r3m, am);
    auto s3 = analysis::campbell_orbits(c3, sel);
    EXPECT_EQ(s3.model, "axi");
    expect_orbit(s3.roots[0], expected(false), "axi forward");
    expect_orbit(s3.roots[1], expected(true), "axi backward");
    // Models 1 and 3 give the same amplitude at the point, phase included.
    EXPECT_LT((s3.roots[0].x - s1.roots[0].x).norm(), 1e-12 * s1.roots[0].x.norm());

    // Selection errors.
    analysis::OrbitSelection bad = sel;
    bad.roots = {4};
    EXPECT_THROW(analysis::campbell_orbits(c1, bad), UsageError);
    bad.roots.clear();
    bad.track = 1;
    EXPECT_THROW(analysis::campbell_orbits(c1, bad), DataError);  // no root_track
    c1.set("root_track", io::IntArray::column({2, 1, 2}));
    auto t2 = analysis::campbell_orbits(c1, [&] {
        auto s = sel;
        s.roots.clear();
        s.track = 2;
        return s;
    }());
    ASSERT_EQ(t2.roots.size(), 2u);
    EXPECT_EQ(t2.roots[0].root, 1);
    EXPECT_EQ(t2.roots[1].root, 3);
    EXPECT_EQ(t2.roots[1].track, 2);
    bad.track = 3;
    EXPECT_THROW(analysis::campbell_orbits(c1, bad), DataError);  // no such track
    bad.track = 0;
    bad.roots = {1};
    bad.point = Eigen::Vector3d(0.05, 0.9, 0.0);
    EXPECT_THROW(analysis::campbell_orbits(c1, bad), UsageError);
}
