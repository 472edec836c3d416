#include "mesh/extrude.hpp"

#include "core/errors.hpp"

#include <cmath>
#include <numbers>

namespace ew::mesh {
namespace {

// Why one helper: every station (including station 0, where c = 1, s = 0) goes through the
// same arithmetic on the same section point, so sector k is sector 0 turned by 2 pi k / N
// to the last bit, whatever k.
inline void place(Eigen::MatrixX3d& X, int row, double z, double r, double c, double s) {
    X(row, 0) = r * c;
    X(row, 1) = r * s;
    X(row, 2) = z;
}

std::string num(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%.6g", v);
    return b;
}

}  // namespace

SolidMesh revolve(const SectionMesh& sec, int sectors) {
    if (sectors < 3) throw UsageError("sectors: " + std::to_string(sectors) + " (at least 3 are needed for a solid of revolution)");
    const int ns = sec.num_nodes(), es = sec.num_elements();
    if (ns < 3 || es < 1) throw DataError("the section mesh is empty");
    const double rmax = sec.nodes.col(1).maxCoeff();
    if (!(rmax > 0)) throw DataError("the section has no node off the axis (max r = " + num(rmax) + " m)");
    for (int i = 0; i < ns; ++i)
        if (sec.nodes(i, 1) < 1e-12 * rmax)
            throw DataError("node " + std::to_string(i + 1) + " of the section is on the axis (r = 0, z = " +
                            num(sec.nodes(i, 0)) + " m): solids that reach the axis are not supported until wheelsets are (issue 3)");

    SolidMesh m;
    m.type = sec.type == ElementType::Q4 ? SolidType::H8 : SolidType::H20;
    m.sectors = sectors;
    m.section_nodes = ns;
    m.R0 = sec.R0;
    m.section = sec;

    // H20: the mid-angle station carries the section's corner nodes only (those used as a
    // Q8 corner), numbered in section order.
    std::vector<int> mid_of(ns, -1), mids;
    if (m.type == SolidType::H20) {
        std::vector<char> corner(ns, 0);
        for (int e = 0; e < es; ++e)
            for (int a = 0; a < 4; ++a) corner[sec.elements(e, a)] = 1;
        for (int i = 0; i < ns; ++i)
            if (corner[i]) {
                mid_of[i] = static_cast<int>(mids.size());
                mids.push_back(i);
            }
    }
    const int nm = static_cast<int>(mids.size());
    const int ring = ns + nm;  // nodes per sector: one full station, then (H20) one mid station
    const int stations = m.type == SolidType::H8 ? sectors : 2 * sectors;
    if (static_cast<long long>(ring) * sectors > 2'000'000'000LL)
        throw UsageError("sectors: " + std::to_string(sectors) + " x " + std::to_string(ring) + " nodes per sector is too many nodes");
    const int N = ring * sectors;

    m.nodes.resize(N, 3);
    m.node_section.resize(N);
    m.node_theta.resize(N);
    for (int st = 0; st < stations; ++st) {
        // Station st is at theta = 2 pi st / stations; the sector it belongs to and its
        // offset in the node numbering.
        const double theta = 2 * std::numbers::pi * st / stations;
        const double c = std::cos(theta), s = std::sin(theta);
        const bool mid = m.type == SolidType::H20 && st % 2 == 1;
        const int k = m.type == SolidType::H8 ? st : st / 2;
        const int base = k * ring + (mid ? ns : 0);
        const int count = mid ? nm : ns;
        for (int j = 0; j < count; ++j) {
            const int i = mid ? mids[j] : j;
            place(m.nodes, base + j, sec.nodes(i, 0), sec.nodes(i, 1), c, s);
            m.node_section[base + j] = i;
            m.node_theta[base + j] = theta;
        }
    }

    // Elements: sector by sector, section element order within a sector. The section is
    // counter-clockwise in (z, r) and (z, r, theta) is a right-handed frame for
    // (x, y, z) = (r cos t, r sin t, z) (its Jacobian is r > 0), so the section corners at
    // theta_k then the same corners at theta_k+1 give a positive Jacobian.
    const int npe = nodes_per_element(m.type);
    m.elements.resize(static_cast<Eigen::Index>(es) * sectors, npe);
    for (int k = 0; k < sectors; ++k) {
        const int b0 = k * ring, b1 = ((k + 1) % sectors) * ring, bm = k * ring + ns;
        for (int e = 0; e < es; ++e) {
            const Eigen::Index row = static_cast<Eigen::Index>(k) * es + e;
            for (int a = 0; a < 4; ++a) {
                m.elements(row, a) = b0 + sec.elements(e, a);
                m.elements(row, 4 + a) = b1 + sec.elements(e, a);
            }
            if (m.type == SolidType::H20) {
                // Q8 mid-sides (edges 1-2, 2-3, 3-4, 4-1) are the H20 bottom/top edge nodes;
                // the vertical edges 0-4 .. 3-7 are the corners at mid-angle.
                for (int a = 0; a < 4; ++a) {
                    m.elements(row, 8 + a) = b0 + sec.elements(e, 4 + a);
                    m.elements(row, 12 + a) = b1 + sec.elements(e, 4 + a);
                    m.elements(row, 16 + a) = bm + mid_of[sec.elements(e, a)];
                }
            }
        }
    }

    // Sets: station by station in increasing theta, each station in the section set's order.
    auto carry = [&](const std::vector<int>& set, std::vector<int>& out) {
        out.clear();
        for (int st = 0; st < stations; ++st) {
            const bool mid = m.type == SolidType::H20 && st % 2 == 1;
            const int k = m.type == SolidType::H8 ? st : st / 2;
            for (int i : set) {
                if (mid && mid_of[i] < 0) continue;
                out.push_back(k * ring + (mid ? ns + mid_of[i] : i));
            }
        }
    };
    carry(sec.tread_nodes, m.tread_nodes);
    carry(sec.flange_back_nodes, m.flange_back_nodes);
    carry({sec.contact_node}, m.contact_nodes);
    return m;
}

}  // namespace ew::mesh
