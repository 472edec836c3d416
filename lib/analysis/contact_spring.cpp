#include "analysis/contact_spring.hpp"

#include "contact/hertz.hpp"
#include "contact/tread_curvature.hpp"
#include "core/errors.hpp"
#include "io/text.hpp"
#include "mesh/fixed_point.hpp"

#include <cmath>

namespace ew::analysis {
namespace {

// The rail: UIC60 steel (docs/track.md's defaults).
constexpr double kRailE = 210e9, kRailNu = 0.3;

void check(const ContactSpring& s) {
    if (!(std::isfinite(s.normal) && s.normal > 0)) throw UsageError("the contact stiffness must be > 0 N/m");
    if (!(std::isfinite(s.lateral) && s.lateral >= 0)) throw UsageError("the lateral contact stiffness must be >= 0 N/m");
    if (!(std::isfinite(s.angle) && std::abs(s.angle) < 1.5))
        throw UsageError("the contact angle must be within +-85 degrees");
}

// n and t of the header in (r, z) at a contact whose lateral direction is s z.
void directions_at(int node, double theta, double z, const ContactSpring& s, std::vector<ContactDirection>& out) {
    const double sign = z < 0 ? -1.0 : 1.0, c = std::cos(s.angle), sn = std::sin(s.angle);
    out.push_back({node, theta, c, sign * sn, s.normal});
    if (s.lateral > 0) out.push_back({node, theta, -sn, sign * c, s.lateral});
}

}  // namespace

std::vector<ContactDirection> section_contact_directions(const mesh::SectionMesh& m, const ContactSpring& s) {
    check(s);
    std::vector<ContactDirection> d;
    const mesh::FixedPoint p = mesh::section_contact_point(m);
    directions_at(p.nodes.front(), 0.0, p.z, s, d);
    if (m.is_wheelset()) directions_at(m.contact_node_2, 0.0, m.nodes(m.contact_node_2, 0), s, d);
    return d;
}

std::vector<ContactDirection> fe3d_contact_directions(const mesh::SolidMesh& m, const ContactSpring& s) {
    check(s);
    std::vector<ContactDirection> d;
    const mesh::FixedPoint p = mesh::solid_contact_point(m);
    directions_at(p.nodes.front(), p.theta, p.z, s, d);
    return d;
}

HertzSpring hertz_spring(const mesh::SectionMesh& m, const models::Material& wheel, double load, double rail_head_radius,
                         bool stick, double angle) {
    if (!(std::isfinite(load) && load > 0)) throw UsageError("--load must be > 0 N");
    if (!(std::isfinite(rail_head_radius) && rail_head_radius > 0)) throw UsageError("--rail-head-radius must be > 0 m");
    const mesh::FixedPoint p = mesh::section_contact_point(m);
    if (!(p.r > 0)) throw DataError("the section's contact node has no rolling radius");
    HertzSpring h;
    contact::ContactCurvatures cc;
    cc.wheel_rolling = 1.0 / p.r;
    cc.wheel_transverse = contact::tread_curvature(m.profile, p.z, p.r);
    cc.rail_transverse = 1.0 / rail_head_radius;
    const double Estar = contact::contact_modulus(wheel.E, wheel.nu, kRailE, kRailNu);
    const contact::HertzContact hz = contact::hertz_contact(load, cc, Estar);
    h.spring.normal = hz.stiffness;
    h.spring.lateral = stick ? contact::tangential_stiffness(hz, wheel.E, wheel.nu, kRailE, kRailNu) : 0.0;
    h.spring.angle = angle;
    h.tread_curvature = cc.wheel_transverse;
    h.semi_axis_a = hz.a;
    h.semi_axis_b = hz.b;
    return h;
}

void add_contact(models::Fe3dMatrices& m, const std::vector<ContactDirection>& d) {
    std::vector<Eigen::Triplet<double>> t;
    for (const ContactDirection& c : d) {
        // Cartesian components of dr e_r + dz e_z at the node's angle.
        const double v[3] = {c.dr * std::cos(c.theta), c.dr * std::sin(c.theta), c.dz};
        for (int i = 0; i < 3; ++i)
            for (int j = 0; j < 3; ++j)
                if (v[i] != 0 && v[j] != 0) t.emplace_back(3 * c.node + i, 3 * c.node + j, c.k * v[i] * v[j]);
    }
    io::SparseReal S(m.K.rows(), m.K.cols());
    S.setFromTriplets(t.begin(), t.end());
    m.K = io::SparseReal(m.K + S);
}

void add_contact(models::ModalMatrices& m, const std::vector<ContactDirection>& d) {
    for (const ContactDirection& c : d) {
        const Eigen::RowVectorXd row = c.dr * std::cos(c.theta) * m.Phi.row(3 * c.node) +
                                       c.dr * std::sin(c.theta) * m.Phi.row(3 * c.node + 1) +
                                       c.dz * m.Phi.row(3 * c.node + 2);
        m.K += c.k * row.transpose() * row;
    }
}

std::string describe(const ContactSpring& s) {
    return io::text::fmt("normal %.6g N/m", s.normal) +
           (s.lateral > 0 ? io::text::fmt(", lateral %.6g N/m", s.lateral) : std::string(", laterally free")) +
           io::text::fmt(", contact angle %.6g deg", s.angle * 180.0 / 3.141592653589793) + ", rigid rail";
}

}  // namespace ew::analysis
