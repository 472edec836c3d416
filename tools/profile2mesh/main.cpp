// profile2mesh: a wheel section (built-in wheel or text profile) -> quadrilateral mesh.
#include "cli/tool.hpp"
#include "core/errors.hpp"
#include "geometry/builtin_wheel.hpp"
#include "geometry/section_mesher.hpp"
#include "geometry/wheelset.hpp"
#include "io/container.hpp"
#include "io/text.hpp"
#include "mesh/mesh_quality.hpp"
#include "mesh/section_mesh.hpp"

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <unistd.h>

namespace g = ew::geometry;

namespace {

// Peak resident memory of meshing per CGAL triangle (bench/RESULTS-memory.md: 1500 B per
// area / size^2, 1.25 triangles each).
constexpr double kMesherBytesPerTriangle = 1200.0;

g::Profile text_profile(ew::cli::Context& ctx, const g::ParseOptions& po, std::vector<std::string>& notes) {
    const auto& a = ctx.args();
    std::string path = a.given("profile") ? a.str("profile") : a.str("input");
    if (path == "-" || path.empty()) {
        if (isatty(STDIN_FILENO)) throw ew::UsageError("--profile -: stdin is a terminal; pipe a profile in");
        return g::parse_profile(std::cin, "stdin", po, &notes);
    }
    return g::parse_profile(*ew::cli::open_input_file(path, "profile "), path, po, &notes);
}

}  // namespace

int main(int argc, char** argv) {
    ew::cli::Spec spec;
    spec.name = "profile2mesh";
    spec.purpose = "mesh a wheel or wheelset cross-section (built-in, or a text profile) with quadrilaterals";
    spec.synopsis =
        "profile2mesh [--wheel NAME | --wheelset NAME | -i FILE | --profile FILE|-] [--size MM] [--order 1|2] [-o FILE]";
    spec.description =
        "  Writes a section-mesh container (SI units, m): nodes (z, r), Q4 or Q8 elements\n"
        "  counter-clockwise in (z, r), the running-surface nodes, the flange-back nodes, the\n"
        "  contact node and R0 (its radius), and the validated profile polygon.\n"
        "\n"
        "  Source of the section: a text profile when -i FILE or --profile FILE is given\n"
        "  (--profile - reads stdin); otherwise the built-in wheel --wheel NAME, read from\n"
        "  share/eulerwheel/wheels/NAME.wheel (default paper853: an 853 mm monobloc wheel with an\n"
        "  S1002 tread, see that directory's README.md). stdin is never read implicitly.\n"
        "  --wheelset NAME: two wheels pressed on an axle (and optional brake discs), from\n"
        "  share/eulerwheel/wheelsets/NAME.wheelset (standard: two paper853 wheels, 1360 mm\n"
        "  back to back, on a 2180 mm passenger axle); z = 0 at the mid-plane, the section reaches\n"
        "  the axis. The right half is meshed and mirrored (exactly symmetric); the right wheel's\n"
        "  sets are the usual ones, the left wheel's are tread_nodes_2, flange_back_nodes_2 and\n"
        "  contact_node_2.\n"
        "\n"
        "  Text profile: one vertex 'z r' per line (mm, or m with --units m), '#' comments,\n"
        "  blank lines ignored; the polygon closes itself (repeating the first vertex is fine),\n"
        "  either orientation. 'arc ZC RC' between two vertices makes that edge the minor\n"
        "  circular arc centred at (ZC, RC) (after the last vertex: the closing edge).\n"
        "  'contact Z R' names the contact point (it must lie on the boundary). The profile must\n"
        "  be a simple polygon with r >= 0; it may reach the axis along an edge on r = 0 (a\n"
        "  solid shaft or disk), not at a single vertex.\n"
        "  Running surface of a text profile: the longest chain of edges along which z decreases\n"
        "  counter-clockwise (outward normal pointing away from the axis) through the outermost\n"
        "  vertex. Contact point without a 'contact' line: the outermost-radius point of that\n"
        "  chain nearest its middle (the middle of a flat top edge). Flange-back nodes: only the\n"
        "  built-in wheels have them (z = 0 face).\n"
        "\n"
        "  Meshing: CGAL constrained Delaunay refinement (min angle 20.7 deg, edges <= 2 x\n"
        "  --size), every triangle split into 3 quadrilaterals (all-quad, conforming); Q8 adds\n"
        "  mid-side nodes. Curves are re-sampled at the mesh spacing (vertices on the curve). A\n"
        "  section reaching the axis gets a strip of rectangles along it (up to 2 x --size high),\n"
        "  so that elements touch the axis along whole edges; it must leave the axis by faces of\n"
        "  constant z. The default --size gives paper853 345 nodes (1035 DOF at 3 per node) with\n"
        "  Q4, close to the paper's 1026-DOF section; with --order 2, 983 nodes.\n"
        "  Features far below --size: a vertex closer than 1e-4 x --size to the previous one is\n"
        "  merged into it (a warning names it); a part thinner than --size / 2 (material or a\n"
        "  slit of air between two walls, or a wedge under 30 deg) is meshed with triangles as\n"
        "  small as its thickness, about its length / thickness of them on each side: counted\n"
        "  before meshing, so that a sliver far thinner than the elements is refused by the\n"
        "  memory check (--max-memory) with its thickness and place; the refinement stops\n"
        "  (exit 1) beyond 4 x that count (docs/memory-limits.md).\n"
        "  -v prints nodes, elements, DOF, min angle and min scaled Jacobian. Elements with a\n"
        "  scaled Jacobian below 0.25 (a profile corner sharper than about 15 deg) are named in a\n"
        "  warning.";
    spec.options = {
        {"wheel", 0, "NAME", "built-in wheel (share/eulerwheel/wheels/NAME.wheel)", "paper853"},
        {"wheelset", 0, "NAME", "built-in wheelset (share/eulerwheel/wheelsets/NAME.wheelset), e.g. standard", ""},
        {"profile", 0, "FILE", "read a text profile from FILE ('-' = stdin); same as -i FILE", ""},
        {"units", 0, "mm|m", "units of a text profile's coordinates", "mm"},
        {"size", 0, "MM", "target element edge length in mm", ew::io::text::fmt("%.4g", g::kDefaultSizeMm),
         ew::cli::Range{0.05, 1000.0}},
        {"order", 0, "1|2", "1: Q4 elements, 2: Q8 (serendipity) elements", "1", ew::cli::Range{1, 2}},
    };
    spec.examples = {
        {"profile2mesh > wheel.mesh.mat", "the built-in 853 mm wheel, paper-size Q4 mesh (345 nodes)"},
        {"profile2mesh --order 2 --size 8 | matinfo", "a finer Q8 mesh, summarised"},
        {"profile2mesh --wheelset standard -v > wheelset.mesh.mat", "two paper853 wheels on a standard axle"},
        {"printf '0 100\\n20 100\\n20 400\\n0 400\\n' > disk.txt && profile2mesh -i disk.txt -o disk.mesh.mat",
         "a flat annular disk 20 mm thick from r = 100 to 400 mm"},
        {"printf '0 0.3\\n0.1 0.3\\n0.1 0.4\\narc 0.05 0.35\\n0 0.4\\n' | profile2mesh --profile - --units m -v > "
         "crown.mesh.mat",
         "a rim with a circular crown, in metres, from stdin"},
    };
    spec.reads_input = true;
    return ew::cli::run(argc, argv, spec, [](ew::cli::Context& ctx) {
        const auto& a = ctx.args();
        const bool from_text = a.given("input") || a.given("profile");
        if (a.given("input") && a.given("profile"))
            throw ew::UsageError("give the text profile with -i FILE or --profile FILE, not both");
        if (from_text && a.given("wheel"))
            throw ew::UsageError("--wheel and a text profile (-i/--profile) exclude each other");
        if (a.given("wheelset") && (from_text || a.given("wheel")))
            throw ew::UsageError("--wheelset excludes --wheel and a text profile (-i/--profile)");
        if (!from_text && a.given("units"))
            throw ew::UsageError("--units applies to text profiles (-i/--profile); built-in wheels are in mm");
        const double size = a.real("size") * 1e-3;
        const long order = a.integer("order");
        const double spacing = std::min(size / 2, 2e-3);
        ctx.check_container_output();

        std::vector<std::string> notes;
        g::Profile prof;
        g::WheelsetProfile ws;
        const bool wheelset = a.given("wheelset");
        if (wheelset) {
            ws = g::builtin_wheelset(a.str("wheelset"), spacing);
            prof = ws.full;
        } else if (from_text) {
            g::ParseOptions po;
            po.units = a.choice("units", {"mm", "m"}) == "m" ? g::LengthUnit::m : g::LengthUnit::mm;
            po.arc_spacing = spacing;
            prof = text_profile(ctx, po, notes);
        } else {
            prof = g::builtin_wheel(a.str("wheel"), spacing);
        }
        for (auto& n : notes) ctx.detail(n);

        g::MeshOptions mo;
        mo.size = size;
        mo.type = order == 2 ? ew::mesh::ElementType::Q8 : ew::mesh::ElementType::Q4;
        {
            // From the boundary the mesher will mesh (section_mesher.hpp): triangles of the
            // bulk and of the parts thinner than the elements, 1200 B each at the peak
            // resident memory (CGAL's triangulation and the mesh; Q8 half as much again).
            const g::MeshEstimate est = g::estimate_mesh(wheelset ? ws.half : prof, mo);
            if (!wheelset)
                for (const std::string& n : est.merged) ctx.warn(n);
            const double tri = (wheelset ? 2 : 1) * est.triangles;
            const bool thin = est.thin_triangles > 0.5 * est.triangles;
            std::string what = "meshing the section (about " + ew::io::text::fmt("%.3g", 3 * tri) + " elements";
            if (std::isfinite(est.thinnest))
                what += "; thinnest part " + ew::io::text::fmt("%.3g", est.thinnest * 1e3) + " mm near (" +
                        ew::io::text::fmt("%.6g", est.thinnest_at.z * 1e3) + ", " +
                        ew::io::text::fmt("%.6g", est.thinnest_at.r * 1e3) + ") mm";
            ctx.memory_budget().require(kMesherBytesPerTriangle * tri * (order == 2 ? 1.5 : 1.0), what + ")",
                                        thin ? "thicken the section there or remove the feature (elements cannot be larger "
                                               "than a part is thick)"
                                             : "use a larger --size");
        }
        g::MeshReport rep;
        ew::mesh::SectionMesh m = wheelset ? g::mesh_wheelset(ws, mo, &rep) : g::mesh_section(prof, mo, &rep);

        ctx.detail(prof.source + ": " + std::to_string(prof.size()) + " profile vertices, area " +
                   ew::io::text::fmt("%.6g", prof.area() * 1e6) + " mm^2, R0 = " + ew::io::text::fmt("%.6g", m.R0 * 1e3) +
                   " mm");
        ctx.detail(std::to_string(m.num_nodes()) + " nodes, " + std::to_string(m.num_elements()) + " " +
                   ew::mesh::to_string(m.type) + " elements (from " + std::to_string(rep.triangles) + " triangles), " +
                   std::to_string(3 * m.num_nodes()) + " DOF; min angle " + ew::io::text::fmt("%.1f", rep.min_angle_deg) +
                   " deg, min scaled Jacobian " + ew::io::text::fmt("%.3f", rep.min_scaled_jacobian));
        ctx.detail(std::to_string(m.tread_nodes.size()) + " tread nodes, " + std::to_string(m.flange_back_nodes.size()) +
                   " flange-back nodes, contact node " + std::to_string(m.contact_node + 1) +
                   " at z = " + ew::io::text::fmt("%.6g", m.nodes(m.contact_node, 0) * 1e3) + " mm");
        if (m.is_wheelset())
            ctx.detail("second wheel: " + std::to_string(m.tread_nodes_2.size()) + " tread nodes, contact node " +
                       std::to_string(m.contact_node_2 + 1) +
                       " at z = " + ew::io::text::fmt("%.6g", m.nodes(m.contact_node_2, 0) * 1e3) + " mm");

        if (const std::string w = ew::mesh::badly_shaped_warning(m); !w.empty()) ctx.warn(w);

        ew::io::MatFile file = ew::io::make_container("section-mesh", "SI: m", ctx.provenance());
        ew::mesh::put_section_mesh(file, m);
        ctx.write_container(file);
    });
}
