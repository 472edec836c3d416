#include "analysis/orbit.hpp"

#include "analysis/shape_fields.hpp"

#include "core/errors.hpp"
#include "core/units.hpp"
#include "io/checked_read.hpp"
#include "io/text.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ew::analysis {
namespace {

using Cplx = std::complex<double>;

constexpr double kLineRatio = 1e-9;  // semi_minor / semi_major at or below which the orbit is a line

// Sign so that the largest component (the first of equal magnitude) is positive.
Eigen::Vector3d sign_fixed(const Eigen::Vector3d& v) {
    int k = 0;
    for (int i = 1; i < 3; ++i)
        if (std::abs(v(i)) > std::abs(v(k))) k = i;
    return v(k) < 0 ? Eigen::Vector3d(-v) : v;
}

// A unit component that is zero to round-off prints as 0, not -0.000000.
std::string fmt_zeroed(const char* f, double v) { return io::text::fmt(f, std::abs(v) < 5e-13 ? 0.0 : v); }

std::string unit(double v) { return std::abs(v) < 5e-7 ? "0.000000" : fmt_zeroed("%.6f", v); }

const char* direction_word(int d) { return d > 0 ? "forward" : d < 0 ? "backward" : "standing"; }

// The ring of nodes under a node of an extruded mesh (its section node's 3-D nodes), by
// angle, equally spaced: beta_a = beta_0 + 2 pi a / Nr (as frf --frame rotating's).
}  // namespace

Orbit orbit_of(const Eigen::Vector3cd& x) {
    const Eigen::Vector3d a = x.real(), b = x.imag();
    const double P = a.squaredNorm(), Q = b.squaredNorm(), R = a.dot(b);
    Orbit o;
    const double mean = 0.5 * (P + Q), half = std::hypot(0.5 * (P - Q), R);
    o.semi_major = std::sqrt(mean + half);
    if (o.semi_major == 0.0) return o;  // at rest
    // |u(phi)|^2 = mean + half cos(2 phi - 2 phi0): the major axis is u(phi0).
    const double phi0 = half > 0 ? 0.5 * std::atan2(2 * R, P - Q) : 0.0;
    const Eigen::Vector3d u0 = a * std::cos(phi0) + b * std::sin(phi0);
    o.major = sign_fixed(u0.normalized());
    // The area pi s1 s2 = pi |a x b|: the minor axis without the cancellation of
    // sqrt(mean - half), so that a line gives exactly 0.
    const Eigen::Vector3d axb = a.cross(b);
    o.semi_minor = axb.norm() / o.semi_major;
    if (o.semi_minor <= kLineRatio * o.semi_major) return o;
    o.normal = sign_fixed(axb.normalized());
    o.sense = axb.dot(o.normal) > 0 ? 1 : -1;
    return o;
}

double radial_axial_angle_deg(const Eigen::Vector3d& axis) {
    double r = axis(0), z = axis(2);
    // The axis is a unit vector known to about the eigenvectors' accuracy: a radial-axial
    // part below that is rounding, whose direction means nothing.
    if (std::hypot(r, z) < kTangentialTol) return std::nan("");
    if (z < 0 || (z == 0 && r < 0)) r = -r, z = -z;  // the same axis, z >= 0
    double deg = std::atan2(r, z) * 180.0 / M_PI;    // (-90, 90]
    if (deg <= -90.0) deg += 180.0;
    return deg;
}

Eigen::Matrix3Xd sample_orbit(const Eigen::Vector3cd& x, int n) {
    if (n < 2) throw UsageError("an orbit needs at least 2 samples");
    Eigen::Matrix3Xd u(3, n);
    for (int k = 0; k < n; ++k) {
        // k = n - 1 is the first point again (closed curve), exactly.
        const double phi = k == n - 1 ? 0.0 : 2.0 * M_PI * k / (n - 1);
        u.col(k) = x.real() * std::cos(phi) + x.imag() * std::sin(phi);
    }
    return u;
}

namespace {

// A rotating-frame root x e^{-i w t} (w > 0, the solver's) seen at P fixed in space at
// theta_P: the material under P at time t is at body angle theta_P - Omega t, and the ring
// interpolation of the shape's cylindrical components, c(theta) = sum_h C_h e^{i h theta},
// C_h = (mu_h / Nr) sum_a e^{-i h beta_a} c_a, gives u_P(t) = sum_h C_h e^{i h theta_P}
// e^{-i (w + h Omega) t}: one ellipse per harmonic at w + h Omega.
void add_ring_harmonics(OrbitSet& s, const OrbitRoot& base, const mesh::NodeRing& ring, const ContainerShapes& shapes,
                        Eigen::Index k, double scale) {
    const int n = static_cast<int>(ring.nodes.size());
    const int smax = n / 2;
    std::vector<Eigen::Vector3cd> cyl;
    for (int a = 0; a < n; ++a) {
        const Eigen::Vector3cd cart = shapes.at(k, ring.nodes[static_cast<size_t>(a)]) * scale;
        const double c = std::cos(ring.beta[static_cast<size_t>(a)]), sn = std::sin(ring.beta[static_cast<size_t>(a)]);
        cyl.emplace_back(c * cart(0) + sn * cart(1), -sn * cart(0) + c * cart(1), cart(2));
    }
    std::vector<OrbitRoot> rows;
    double total = 0;
    const double w = units::hz_to_rad(base.freq_hz);
    for (int h = -smax; h <= smax; ++h) {  // an even ring: both halves of its Nyquist pair
        const double mu = (n % 2 == 0 && std::abs(h) == smax) ? 0.5 : 1.0;
        Eigen::Vector3cd C = Eigen::Vector3cd::Zero();
        for (int a = 0; a < n; ++a)
            C += std::polar(1.0, -h * ring.beta[static_cast<size_t>(a)]) * cyl[static_cast<size_t>(a)];
        OrbitRoot o = base;
        o.harmonic = h;
        o.x = C * (mu / n) * std::polar(1.0, h * s.point.theta);
        const double nu = w + h * base.Omega;  // signed fixed-frame frequency
        if (nu < 0) o.x = o.x.conjugate();     // the component at |nu|
        o.fixed_hz = units::rad_to_hz(std::abs(nu));
        // exp(i (h theta - nu t)) travels towards +theta when nu / h > 0.
        o.fixed_direction = (h == 0 || nu == 0) ? 0 : ((nu > 0) == (h > 0) ? 1 : -1);
        o.weight = o.x.squaredNorm();
        total += o.weight;
        rows.push_back(std::move(o));
    }
    if (!(total > 0)) throw DataError("campbell: root " + std::to_string(k + 1) + " does not move the point's ring");
    std::vector<OrbitRoot> kept;
    for (OrbitRoot& o : rows) {
        o.weight /= total;
        if (o.weight < kOrbitHarmonicFloor) continue;
        o.orbit = orbit_of(o.x);
        kept.push_back(std::move(o));
    }
    std::stable_sort(kept.begin(), kept.end(), [](const OrbitRoot& a, const OrbitRoot& b) { return a.weight > b.weight; });
    for (OrbitRoot& o : kept) s.roots.push_back(std::move(o));
}

}  // namespace

OrbitSet campbell_orbits(const io::MatFile& f, const OrbitSelection& sel) {
    OrbitSet s;
    s.model = f.text("model");
    if (s.model != "fe3d" && s.model != "modal" && s.model != "axi")
        throw DataError("campbell container of model '" + s.model + "': orbits need model fe3d, modal or axi");
    s.frame = f.text("frame");
    const io::IntArray sp = f.ints("root_speed"), h = f.ints("root_h"), dir = f.ints("root_direction");
    const Eigen::MatrixXd& om = io::finite_dense(f, "root_omega");
    const Eigen::MatrixXd& gr = io::finite_dense(f, "root_growth");
    const Eigen::MatrixXd& kmh = io::finite_dense(f, "speed_kmh");
    const Eigen::MatrixXd& Om = io::finite_dense(f, "Omega");
    const Eigen::Index R = static_cast<Eigen::Index>(sp.data.size());
    if (static_cast<Eigen::Index>(h.data.size()) != R || static_cast<Eigen::Index>(dir.data.size()) != R || om.size() != R ||
        gr.size() != R)
        throw DataError("campbell: root arrays differ in length");
    if (kmh.size() != Om.size()) throw DataError("campbell: speed_kmh and Omega differ in length");
    io::IntArray track;
    if (f.has("root_track")) {
        track = f.ints("root_track");
        if (static_cast<Eigen::Index>(track.data.size()) != R)
            throw DataError("root_track has " + std::to_string(track.data.size()) + " entries for " + std::to_string(R) +
                            " roots");
    }

    // The roots asked for, 0-based.
    std::vector<Eigen::Index> pick;
    if (sel.track > 0) {
        if (!f.has("root_track")) throw DataError("not a tracks file (no root_track): run mactrack first");
        std::int64_t tmax = 0;
        for (Eigen::Index k = 0; k < R; ++k) {
            tmax = std::max(tmax, track.data[k]);
            if (track.data[k] == sel.track) pick.push_back(k);
        }
        if (pick.empty())
            throw DataError("track " + std::to_string(sel.track) + " has no roots (the tracks are 1.." +
                            std::to_string(tmax) + ")");
    } else {
        for (int k : sel.roots) {
            if (k < 1 || k > R)
                throw UsageError("--roots: root " + std::to_string(k) + " is out of range (the file has " +
                                 std::to_string(R) + " roots)");
            pick.push_back(k - 1);
        }
        if (pick.empty()) throw UsageError("no roots selected");
    }
    // The point and the shapes' values there: x_P = sum_a w_a x_a.
    Eigen::Index mesh_nodes = 0;
    mesh::NodeRing ring;
    if (s.model == "axi") {
        const mesh::SectionMesh mesh = mesh::get_section_mesh(f, "mesh_");
        s.point = sel.point ? mesh::locate_in_section(mesh, (*sel.point)(0), (*sel.point)(1), (*sel.point)(2))
                            : mesh::section_contact_point(mesh);
        mesh_nodes = mesh.num_nodes();
    } else {
        const mesh::SolidMesh mesh = mesh::get_solid_mesh(f, "mesh_");
        s.point = sel.point ? mesh::locate_in_solid(mesh, (*sel.point)(0), (*sel.point)(1), (*sel.point)(2))
                            : mesh::solid_contact_point(mesh);
        mesh_nodes = mesh.num_nodes();
        if (s.frame == "rotating") {  // Models 1 and 2
            // The material under P turns through the ring: P must be one of its nodes.
            int a0 = -1;
            for (size_t j = 0; j < s.point.nodes.size(); ++j)
                if (s.point.weights[j] > 1 - 1e-9) a0 = s.point.nodes[j];
            if (a0 < 0)
                throw UsageError(
                    "orbits: --point is not a node of the mesh; a rotating-frame root is seen at a "
                    "point fixed in space through its ring of nodes: give the z, r of a section node");
            s.harmonics = true;
            s.point.nodes = {a0};
            s.point.weights = {1.0};
            s.point.theta = mesh.node_theta[static_cast<size_t>(a0)];
            ring = mesh::node_ring(mesh, a0, "orbits --frame rotating: the point");
        }
    }
    const ContainerShapes shapes(f, mesh_nodes);
    if (shapes.count() != R)
        throw DataError("campbell: X has " + std::to_string(shapes.count()) + " columns for " + std::to_string(R) +
                        " roots");
    const double c = std::cos(s.point.theta), sn = std::sin(s.point.theta);

    for (Eigen::Index k : pick) {
        OrbitRoot o;
        o.root = static_cast<int>(k + 1);
        o.track = f.has("root_track") ? static_cast<int>(track.data[k]) : 0;
        const std::int64_t si = sp.data[k];
        if (si < 1 || si > kmh.size())
            throw DataError("campbell: root " + std::to_string(k + 1) + " has speed index out of range");
        o.speed_kmh = kmh(si - 1);
        o.Omega = Om(si - 1);
        o.freq_hz = units::rad_to_hz(std::abs(om(k)));
        o.growth = gr(k);
        o.h = static_cast<int>(h.data[k]);
        o.direction = static_cast<int>(dir.data[k]);
        const double norm2 = shapes.mass_norm2(k);
        if (!(norm2 > 0) || !std::isfinite(norm2))
            throw DataError("campbell: root " + std::to_string(k + 1) + " has a zero or non-finite shape");
        if (s.harmonics) {
            add_ring_harmonics(s, o, ring, shapes, k, 1.0 / std::sqrt(norm2));
            continue;
        }
        Eigen::Vector3cd x = Eigen::Vector3cd::Zero();
        for (size_t j = 0; j < s.point.nodes.size(); ++j) x += s.point.weights[j] * shapes.at(k, s.point.nodes[j]);
        if (s.model == "axi") {
            // Model 3: the section amplitude times the harmonic exp(i h theta); the root's
            // time factor is exp(-i omega t) with omega signed: a negative omega is the
            // conjugate amplitude at the positive frequency.
            x *= std::polar(1.0, o.h * s.point.theta);
            if (om(k) < 0) x = x.conjugate();
        } else {
            // Models 1 and 2: the shape is that of the solver's root at +|omega| (the
            // stored omega only carries the direction's sign), Cartesian: to cylindrical at P.
            const Eigen::Vector3cd cart = x;
            x = Eigen::Vector3cd(c * cart(0) + sn * cart(1), -sn * cart(0) + c * cart(1), cart(2));
        }
        o.x = x / std::sqrt(norm2);
        o.orbit = orbit_of(o.x);
        s.roots.push_back(std::move(o));
    }
    return s;
}

std::string orbits_tsv(const OrbitSet& s) {
    std::ostringstream t;
    t << "root\ttrack\tspeed_kmh\tfreq_hz\th\tdirection"
      << (s.harmonics ? "\tharmonic\tweight\tfixed_freq_hz\tfixed_direction" : "")
      << "\tsemi_major_m\tsemi_minor_m\tmajor_r\tmajor_t\tmajor_z\tangle_rz_deg\tnormal_r\tnormal_t\tnormal_z\tsense\n";
    for (const auto& o : s.roots) {
        const Orbit& e = o.orbit;
        const double ang = radial_axial_angle_deg(e.major);
        t << o.root << '\t' << o.track << '\t' << fmt_zeroed("%.9g", o.speed_kmh) << '\t' << fmt_zeroed("%.6f", o.freq_hz)
          << '\t' << o.h << '\t' << direction_word(o.direction);
        if (s.harmonics)
            t << '\t' << o.harmonic << '\t' << io::text::fmt("%.9e", o.weight) << '\t' << fmt_zeroed("%.6f", o.fixed_hz)
              << '\t' << direction_word(o.fixed_direction);
        t << '\t' << fmt_zeroed("%.6e", e.semi_major) << '\t' << fmt_zeroed("%.6e", e.semi_minor);
        for (int i = 0; i < 3; ++i) t << '\t' << unit(e.major(i));
        t << '\t' << (std::isnan(ang) ? std::string("-") : fmt_zeroed("%.4f", ang));
        for (int i = 0; i < 3; ++i) t << '\t' << unit(e.normal(i));
        t << '\t' << e.sense << '\n';
    }
    return t.str();
}

std::string orbit_curves_tsv(const OrbitSet& s, int samples) {
    std::ostringstream t;
    t << "root\tspeed_kmh\tfreq_hz\tk\tphase_deg\tu_r\tu_t\tu_z\n";
    bool first = true;
    for (const auto& o : s.roots) {
        if (!first) t << "\n\n";  // gnuplot: a new data block per orbit
        first = false;
        const Eigen::Matrix3Xd u = sample_orbit(o.x, samples);
        for (int k = 0; k < samples; ++k) {
            t << o.root << '\t' << fmt_zeroed("%.9g", o.speed_kmh) << '\t'
              << fmt_zeroed("%.6f", s.harmonics ? o.fixed_hz : o.freq_hz) << '\t' << k << '\t'
              << fmt_zeroed("%.4f", k == samples - 1 ? 360.0 : 360.0 * k / (samples - 1));
            for (int i = 0; i < 3; ++i) t << '\t' << fmt_zeroed("%.6e", u(i, k));
            t << '\n';
        }
    }
    return t.str();
}

void put_orbits(io::MatFile& out, const OrbitSet& s, int samples) {
    const Eigen::Index R = static_cast<Eigen::Index>(s.roots.size());
    std::vector<std::int64_t> root, track, h, dir, sense, pn, defined;
    Eigen::MatrixXd kmh(R, 1), freq(R, 1), growth(R, 1), smaj(R, 1), smin(R, 1), ang(R, 1), major(R, 3), normal(R, 3),
        xre(R, 3), xim(R, 3), ur(R, samples), ut(R, samples), uz(R, samples);
    for (Eigen::Index k = 0; k < R; ++k) {
        const OrbitRoot& o = s.roots[k];
        root.push_back(o.root);
        track.push_back(o.track);
        h.push_back(o.h);
        dir.push_back(o.direction);
        sense.push_back(o.orbit.sense);
        kmh(k) = o.speed_kmh;
        freq(k) = o.freq_hz;
        growth(k) = o.growth;
        smaj(k) = o.orbit.semi_major;
        smin(k) = o.orbit.semi_minor;
        // No NaN in a container: an undefined angle is 0 with angle_rz_defined = 0.
        const double a = radial_axial_angle_deg(o.orbit.major);
        ang(k) = std::isnan(a) ? 0.0 : a;
        defined.push_back(std::isnan(a) ? 0 : 1);
        major.row(k) = o.orbit.major.transpose();
        normal.row(k) = o.orbit.normal.transpose();
        xre.row(k) = o.x.real().transpose();
        xim.row(k) = o.x.imag().transpose();
        const Eigen::Matrix3Xd u = sample_orbit(o.x, samples);
        ur.row(k) = u.row(0);
        ut.row(k) = u.row(1);
        uz.row(k) = u.row(2);
    }
    Eigen::MatrixXd zrt(1, 3);
    zrt << s.point.z, s.point.r, s.point.theta;
    Eigen::MatrixXd w(static_cast<Eigen::Index>(s.point.weights.size()), 1);
    for (size_t j = 0; j < s.point.nodes.size(); ++j) {
        pn.push_back(s.point.nodes[j] + 1);
        w(static_cast<Eigen::Index>(j)) = s.point.weights[j];
    }
    out.set("model", s.model);
    out.set("frame", s.frame);
    out.set("components", std::string("radial,tangential,axial"));
    out.set("point_zrt", zrt);
    out.set("point_nodes", io::IntArray::column(pn));
    out.set("point_weights", w);
    out.set("point_element", io::scalar_value(s.point.element + 1));
    out.set("point_offset", io::scalar_value(s.point.offset));
    out.set("root", io::IntArray::column(root));
    out.set("track", io::IntArray::column(track));
    out.set("speed_kmh", kmh);
    out.set("freq_hz", freq);
    out.set("growth_1_s", growth);
    out.set("h", io::IntArray::column(h));
    out.set("direction", io::IntArray::column(dir));
    out.set("semi_major", smaj);
    out.set("semi_minor", smin);
    out.set("major", major);
    out.set("angle_rz_deg", ang);
    out.set("angle_rz_defined", io::IntArray::column(defined));
    out.set("normal", normal);
    out.set("sense", io::IntArray::column(sense));
    out.set("x_re", xre);
    out.set("x_im", xim);
    out.set("orbit_r", ur);
    out.set("orbit_t", ut);
    out.set("orbit_z", uz);
    if (s.harmonics) {
        std::vector<std::int64_t> harm, fdir;
        Eigen::MatrixXd weight(R, 1), fixed(R, 1);
        for (Eigen::Index k = 0; k < R; ++k) {
            harm.push_back(s.roots[k].harmonic);
            fdir.push_back(s.roots[k].fixed_direction);
            weight(k) = s.roots[k].weight;
            fixed(k) = s.roots[k].fixed_hz;
        }
        out.set("harmonic", io::IntArray::column(harm));
        out.set("weight", weight);
        out.set("fixed_freq_hz", fixed);
        out.set("fixed_direction", io::IntArray::column(fdir));
    }
}

}  // namespace ew::analysis
