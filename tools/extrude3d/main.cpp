// extrude3d: a section mesh -> the 3-D solid of revolution (hexahedra), with exports.
#include "cli/tool.hpp"
#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "io/container.hpp"
#include "export/inp.hpp"
#include "io/file_extension.hpp"
#include "export/mesh_files.hpp"
#include "mesh/extrude.hpp"
#include "mesh/perturbation.hpp"
#include "mesh/section_mesh.hpp"
#include "mesh/solid_mesh.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <optional>
#include <set>
#include <stdexcept>
#include <unistd.h>

namespace {

std::vector<std::string> split_exports(const std::string& list) {
    std::vector<std::string> out;
    size_t start = 0;
    while (true) {
        const size_t comma = list.find(',', start);
        std::string item = list.substr(start, comma == std::string::npos ? std::string::npos : comma - start);
        if (item.empty()) throw ew::UsageError("--export: empty file name in '" + list + "'");
        out.push_back(item);
        if (comma == std::string::npos) break;
        start = comma + 1;
    }
    return out;
}

// UsageError for an unsupported extension, before any work is done.
void check_extension(const std::string& path) {
    const auto slash = path.find_last_of('/');
    const auto dot = path.find_last_of('.');
    std::string ext = dot == std::string::npos || (slash != std::string::npos && dot < slash) ? "" : path.substr(dot);
    for (auto& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    const auto& all = ew::io::mesh_export_extensions();
    if (std::find(all.begin(), all.end(), ext) != all.end()) return;
    std::string list;
    for (const auto& e : all) list += (list.empty() ? "" : " ") + e;
    throw ew::UsageError("--export " + path + ": unknown format" +
                         (ext.empty() ? std::string(" (no extension)") : " '" + ext + "'") + "; supported: " + list);
}

std::string ms(double s) {
    char b[32];
    std::snprintf(b, sizeof b, "%.1f ms", s * 1e3);
    return b;
}

// " (W wedges, A nodes on the axis)" for meshes through the axis, else nothing.
std::string wedge_note(const ew::mesh::SolidMesh& m) {
    if (!m.has_wedges() && m.axis_nodes == 0) return "";
    int w = 0;
    for (int e = 0; e < m.num_elements(); ++e) w += ew::mesh::is_wedge(m.element_type(e));
    return " (" + std::to_string(w) + " of them " + ew::mesh::to_string(ew::mesh::wedge_of(m.type)) + ", " +
           std::to_string(m.axis_nodes) + " nodes on the axis)";
}

}  // namespace

int main(int argc, char** argv) {
    ew::cli::Spec spec;
    spec.name = "extrude3d";
    spec.purpose = "revolve a section mesh into a 3-D solid mesh of hexahedra and axis wedges (Model 1's geometry)";
    spec.synopsis =
        "extrude3d [--sectors N] [--perturb KIND:K:A] [--export FILE[,FILE...]] [--inp-modes N] [-i FILE] [-o FILE]";
    spec.description =
        "  Reads a section-mesh container (profile2mesh) and writes a solid-mesh container (SI\n"
        "  units, m): the section (z, r) revolved about the z axis into N equal sectors,\n"
        "  (x, y, z) = (r cos t, r sin t, z). Q4 sections give 8-node hexahedra (H8), Q8\n"
        "  sections 20-node hexahedra (H20, with a station of the section's corner nodes at\n"
        "  mid-angle), corner order of VTK/Abaqus with positive Jacobian. Nodes are numbered\n"
        "  sector by sector (H8: station k holds nodes k*n+1..(k+1)*n of an n-node section), so\n"
        "  sector k is sector 0 turned by 2 pi k / N node for node, bit for bit. The paper's\n"
        "  model is the default: 345-node section x 132 sectors = 45,540 nodes, 38,808 H8.\n"
        "\n"
        "  The section's sets are carried into 3-D: tread_nodes and flange_back_nodes at every\n"
        "  station, contact_nodes the circle of the contact point by increasing angle, and R0.\n"
        "  A section that reaches the axis (r = 0, a wheelset: profile2mesh --wheelset) is\n"
        "  revolved exactly cyclic without degenerate elements: each section node on the axis\n"
        "  becomes one node shared by all sectors (numbered after all the stations' nodes;\n"
        "  axis_nodes says how many), and each section element with an edge on the axis a\n"
        "  wedge in every sector, W6 from a Q4, W15 from a Q8 (Abaqus C3D6/C3D15 node order;\n"
        "  element_nodes holds each element's node count). A section element touching the\n"
        "  axis at a single corner is refused, naming it.\n"
        "\n"
        "  --export writes, by each file's extension (comma-separated list for several):\n"
        "    .vtu   VTK XML unstructured grid (ParaView), node sets as 0/1 point arrays\n"
        "    .msh   Gmsh 2.2 ASCII, node sets as physical groups of points\n"
        "    .inp   CalculiX/Abaqus deck (C3D8/C3D20, NSETs TREAD CONTACT FLANGE_BACK, steel\n"
        "           E = 210 GPa, nu = 0.3, rho = 7850 kg/m^3, a free-free *FREQUENCY step):\n"
        "           ccx -i NAME runs it as is\n"
        "    .stl .ply .obj .gltf .glb   the boundary surface as triangles (assimp; a .gltf\n"
        "           comes with its NAME.bin buffer)\n"
        "  Every file is built in memory and written through a temporary, so a failure leaves\n"
        "  none behind. The container still goes to stdout or -o.\n"
        "  --perturb KIND:K:A makes an imperfect wheel: a k-lobed change a = A cos(k theta) of\n"
        "  the geometry (k >= 2; k = 1 would unbalance the wheel), which couples harmonics h and\n"
        "  h +- k, so that modes of different h can veer. Only coordinates move: elements,\n"
        "  node_section, node_theta and the sets stay, so modes are still named by harmonic.\n"
        "  Zones from the section's axial width w(r): the rim is above the radius where w,\n"
        "  going down from the tread, falls below half the rim's width (paper853: 355.5 mm);\n"
        "  the hub below where w, going up from the bore, halves (150 mm); the web between.\n"
        "    rim-radius:K:A     A in m: the whole rim ring (tread included) moves radially by\n"
        "                       a; the web follows with a smoothstep to zero at the hub.\n"
        "                       |A| <= 10 % of the rim's radial depth and of the web's length\n"
        "    web-thickness:K:A  A relative (1 = 100 %): the web's axial thickness scales by\n"
        "                       1 + a about its mid-plane (tapered to 0 over the outer\n"
        "                       quarters of the web, so rim and hub stay). |A| <= 0.1\n"
        "  Exact C_k symmetry needs --sectors a multiple of k (a warning says otherwise), and\n"
        "  at least 2k sectors are needed. Elements that would be inverted or have det J\n"
        "  halved are refused. The container records perturbation (text), perturb_kind,\n"
        "  perturb_lobes and perturb_amplitude. assemble --model fe3d and modes accept the\n"
        "  result (the prestress takes the general, non-cyclic path).\n"
        "  -v prints the sizes and the time taken.";
    spec.options = {
        {"sectors", 0, "N", "number of sectors around the axis (>= 3)", "132", ew::cli::Range{3, 100000}},
        {"export", 0, "FILE[,FILE]", "also write the mesh to FILE, format by extension (see above)", ""},
        {"perturb", 0, "KIND:K:A", "k-lobed imperfection: rim-radius (A in m) or web-thickness (A relative)", ""},
        {"inp-modes", 0, "N", "eigenvalues the .inp's *FREQUENCY step requests, rigid modes included (1..10000)", "30",
         ew::cli::Range{1, 10000}},
    };
    spec.examples = {
        {"profile2mesh | extrude3d > wheel.solid.mat", "the paper's 3-D wheel: 45,540 nodes, 38,808 H8 elements"},
        {"profile2mesh --size 30 | extrude3d --sectors 24 --export wheel.vtu,wheel.stl -o coarse.solid.mat",
         "a coarse model, with a ParaView file and an STL surface"},
        {"profile2mesh --order 2 | extrude3d --sectors 48 -v | matinfo", "20-node bricks, summarised"},
        {"profile2mesh | extrude3d --export wheel.inp,wheel.msh -o wheel.solid.mat",
         "the paper's mesh for CalculiX (ccx -i wheel) and for Gmsh"},
        {"profile2mesh --size 30 | extrude3d --sectors 24 --export coarse.inp --inp-modes 60 > coarse.solid.mat",
         "a coarse deck whose *FREQUENCY step asks for 60 eigenvalues"},
        {"profile2mesh --size 35 | extrude3d --sectors 24 --perturb rim-radius:3:0.5e-3 -v > lobed.solid.mat",
         "a wheel whose rim has 3 lobes of 0.5 mm: harmonics h and h +- 3 couple"},
    };
    spec.reads_input = true;
    return ew::cli::run(argc, argv, spec, [](ew::cli::Context& ctx) {
        const auto& a = ctx.args();
        const int sectors = static_cast<int>(a.integer("sectors"));
        std::vector<std::string> exports;
        if (a.given("export")) exports = split_exports(a.str("export"));
        for (const auto& p : exports) check_extension(p);
        ew::io::InpOptions inp;
        inp.frequencies = static_cast<int>(a.integer("inp-modes"));
        const bool has_inp = std::any_of(exports.begin(), exports.end(),
                                         [](const std::string& p) { return ew::io::lower_extension(p) == ".inp"; });
        if (a.given("inp-modes") && !has_inp) throw ew::UsageError("--inp-modes: no .inp file in --export");
        // A path that cannot take its file (a directory, say w.bin for w.gltf) is refused now.
        for (const auto& p : exports)
            for (const auto& f : ew::io::export_companions(p)) ew::io::check_writable(f);
        std::optional<ew::mesh::Perturbation> perturb;
        if (a.given("perturb")) perturb = ew::mesh::parse_perturbation(a.str("perturb"));

        ctx.check_container_output();
        ew::io::MatFile in = ctx.read_container();
        ew::io::expect_kind(in, "section-mesh", ctx.input_name());
        const ew::mesh::SectionMesh section = ew::mesh::get_section_mesh(in);

        {
            // The 3-D mesh (coordinates, section index and angle per node, 36 B, and the
            // revolution's work arrays: 72 B a node measured; 4 B per element node), the
            // container's doubles (24 B a node, 8 B an element node) and the file's bytes as
            // buffered for writing (as many). A Q8 section gives H20 bricks, whose mid-sector
            // nodes add one per corner node. Checked against the peak resident memory at 2,000
            // and 8,000 sectors (bench/RESULTS-memory.md).
            const double ns = section.num_nodes(), es = section.num_elements();
            const bool q8 = section.type == ew::mesh::ElementType::Q8;
            const double nodes = ns * sectors * (q8 ? 1.5 : 1.0), elem_nodes = es * sectors * (q8 ? 20 : 8);
            const double container = 24 * nodes + 8 * elem_nodes;
            ctx.memory_budget().require(
                {{"3-D mesh", 72 * nodes + 4 * elem_nodes}, {"its container", container}, {"output buffer", container}},
                "use fewer --sectors or a coarser section (profile2mesh --size)");
        }
        const auto t0 = std::chrono::steady_clock::now();
        ew::mesh::SolidMesh m = ew::mesh::revolve(section, sectors);
        if (perturb) {
            ew::mesh::perturb(m, *perturb, "--perturb " + a.str("perturb"));
            if (sectors % perturb->lobes != 0)
                ctx.warn("--perturb: " + std::to_string(sectors) +
                         " sectors is not a multiple of k = " + std::to_string(perturb->lobes) +
                         ": the mesh is only approximately C_" + std::to_string(perturb->lobes) + " symmetric");
        }
        const auto t1 = std::chrono::steady_clock::now();
        ctx.detail(std::to_string(section.num_nodes()) + "-node " + ew::mesh::to_string(section.type) + " section x " +
                   std::to_string(sectors) + " sectors: " + std::to_string(m.num_nodes()) + " nodes, " +
                   std::to_string(m.num_elements()) + " " + ew::mesh::to_string(m.type) + " elements" + wedge_note(m) +
                   ", " + std::to_string(3L * m.num_nodes()) + " DOF (" +
                   ms(std::chrono::duration<double>(t1 - t0).count()) + ")");
        if (perturb) {
            const ew::mesh::WheelZones z = ew::mesh::wheel_zones(section);
            char b[160];
            std::snprintf(b, sizeof b, " (hub below r = %.6g mm, rim above r = %.6g mm)", z.r_hub * 1e3, z.r_rim * 1e3);
            ctx.detail("perturbed: " + m.perturbation + b);
        }
        // The exports and the container are one set of outputs: all or none.
        ew::io::FileSet files;
        if (!exports.empty()) {
            ew::io::export_mesh(exports, m, inp, files);
            const auto t2 = std::chrono::steady_clock::now();
            ctx.detail("exported " + a.str("export") + " (" + ms(std::chrono::duration<double>(t2 - t1).count()) + ")");
        }
        ew::io::MatFile out = ew::io::make_container("solid-mesh", "SI: m", ctx.provenance(), &in);
        ew::mesh::put_solid_mesh(out, m);
        if (perturb) ew::mesh::put_perturbation(out, *perturb);
        ctx.write_container(out, files);
    });
}
