// assemble: a section mesh -> the Eulerian matrices of Model 3 (axisymmetric harmonics).
#include "analysis/quadrature_pairs.hpp"
#include "cli/tool.hpp"
#include "core/errors.hpp"
#include "io/container.hpp"
#include "io/text.hpp"
#include "mesh/mesh_quality.hpp"
#include "mesh/section_mesh.hpp"
#include "models/assembly_axi.hpp"
#include "models/matrices_axi.hpp"
#include "mesh/solid_mesh.hpp"
#include "mesh/node_pattern.hpp"
#include "models/assembly_fe3d.hpp"
#include "models/assembly_modal.hpp"
#include "cli/ranges.hpp"

#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

namespace {

double material_value(const ew::cli::Args& a, const std::string& name, bool positive) {
    const double v = a.real(name, -1e300, 1e300);
    if (positive && !(v > 0)) throw ew::UsageError("--" + name + ": must be > 0; got " + a.str(name));
    return v;
}

}  // namespace

int main(int argc, char** argv) {
    ew::cli::Spec spec;
    spec.name = "assemble";
    spec.purpose = "build the Eulerian matrices of a rotating wheel from its section mesh";
    spec.synopsis =
        "assemble [--model axi] [--harmonics A:B|LIST] [--stiffening prestress|paper|none]\n"
        "         [--kinematics exact|paper] [--E PA] [--nu X] [--rho KG_M3] [-i MESH] [-o FILE]\n"
        "assemble --model modal --basis MODES [--basis-fmax HZ | --basis-modes LIST] [-i FE3D] [-o FILE]";
    spec.description =
        "  Reads a section-mesh container (profile2mesh) and writes an axi-matrices container:\n"
        "  per Fourier harmonic h the blocks of (K_h + Omega^2 Ks_h + 2 Omega omega Gs_h\n"
        "  - omega^2 M) V = 0, in the real form W = T V (T = diag(1, i, 1) per node; see\n"
        "  lib/models/matrices_axi.hpp for every variable), plus M, SC, Mj, B1, the centrifugal\n"
        "  load c, the static prestress displacement u1 (K_0 u1 = c at Omega = 1), the material,\n"
        "  the choices below and the mesh (mesh_*). SI units.\n"
        "\n"
        "  --stiffening (the Omega^2 term Ks):\n"
        "    prestress  Kg - B2: geometric stiffness of the centrifugal prestress minus the\n"
        "               kinematic softening. The default: it is the consistent linearisation\n"
        "               (rigid translations and spin stay at 0 Hz, the free rotor's tilt\n"
        "               frequency is Omega Ip/It), as in rotating-frame rotordynamics codes.\n"
        "    paper      B1 - B2: eq. (53) of Baeza et al. as published (B1 not symmetric).\n"
        "    none       -B2: kinematics alone (makes the spin mode unstable).\n"
        "  --kinematics (the theta-derivative of cylindrical components):\n"
        "    exact      includes the turning of the basis vectors (the default: Coriolis\n"
        "               coupling of in-plane components, rigid translations at 0 Hz).\n"
        "    paper      the literal eq. (47)/(54): Gs = h M, B2 = h^2 M (for comparison).\n"
        "  Kg and u1 are written whatever the choice, so variants can be compared from one file.\n"
        "\n"
        "  Nodes on the axis (r = 0, a wheelset's axle) carry the regularity conditions of each\n"
        "  harmonic (h = 0: u_z only; h = 1: lateral; h >= 2: none), applied by the solvers.\n"
        "  Full Gauss integration (2x2 Q4, 3x3 Q8). Harmonics are\n"
        "  assembled in parallel (--threads); the bytes do not depend on the thread count.\n"
        "  -v prints DOFs, harmonics and times.\n"
        "\n"
        "  --model modal (Model 2, eq. 29-33): -i/stdin is then an fe3d-matrices container and\n"
        "  --basis FILE a modes container of the same matrices (modes -i FE3D); every matrix is\n"
        "  projected, Phi^T A Phi (M = I, K = diag(omega^2), G skew), on the modes below\n"
        "  --basis-fmax (default: every mode of the file) or the listed --basis-modes (1-based,\n"
        "  a degenerate pair must be taken whole). The stiffening is that of the fe3d matrices.\n"
        "  Accuracy needs modes well above the band of interest (2-3 x fmax).\n"
        "\n"
        "  A perturbed mesh (extrude3d --perturb) needs --asymmetry: its lobes turn with the wheel,\n"
        "  so in the fixed frame its coefficients are periodic in time and only the rotating frame\n"
        "  has constant matrices (--asymmetry rotating: campbell --frame rotating, modes); the\n"
        "  Eulerian model of the same mesh freezes the lobes in space while the material flows\n"
        "  through them, a stationary asymmetry (--asymmetry stationary: every Eulerian use).\n"
        "  docs/rotating-frame.md.";
    using ew::models::bit;
    using ew::models::Model;
    constexpr unsigned not_modal = bit(Model::Axi) | bit(Model::Fe3d);  // Model 2 reduces the fe3d matrices as they are
    spec.options = {
        {"model", 0, "axi",
         "model: axi (axisymmetric harmonics, section-mesh input), fe3d (3-D solid, solid-mesh input from extrude3d) or "
         "modal (fe3d matrices input, reduced on --basis)",
         "axi"},
        {"basis", 0, "FILE", "the modes container (of the fe3d input) to reduce on", "", {}, bit(Model::Modal)},
        {"basis-fmax", 0, "HZ", "the basis modes below HZ", "all modes of --basis", ew::cli::Range{1e-3, 1e7},
         bit(Model::Modal)},
        {"basis-modes", 0, "LIST", "the basis modes by number, e.g. 1:6,7,8,12", "", {}, bit(Model::Modal)},
        {"harmonics", 0, "A:B|LIST", "harmonics h to build: a range A:B or a list 0,2,5 (0..200)", "0:10", std::nullopt,
         bit(Model::Axi)},
        {"asymmetry", 0, "rotating|stationary",
         "a perturbed mesh: its imperfection turns with the wheel "
         "(the rotating frame) or stands still (the frozen-geometry Eulerian model)",
         "", std::nullopt, bit(Model::Fe3d)},
        {"stiffening", 0, "NAME", "Omega^2 stiffening: prestress, paper or none", "prestress", {}, not_modal},
        {"kinematics", 0, "NAME", "theta-derivative: exact or paper", "exact", {}, not_modal},
        {"E", 0, "PA", "Young's modulus [Pa]", "210e9", {}, not_modal},
        {"nu", 0, "X", "Poisson's ratio, -1 < nu < 0.5", "0.3", {}, not_modal},
        {"rho", 0, "KG_M3", "density [kg/m^3]", "7850", {}, not_modal},
    };
    spec.examples = {
        {"profile2mesh | assemble > wheel.axi.mat", "the built-in wheel, harmonics 0..10, prestress, exact"},
        {"profile2mesh | assemble --harmonics 0:4 -v | matinfo", "harmonics 0..4, with sizes and times"},
        {"profile2mesh --order 2 | assemble --harmonics 0,2,5 --stiffening paper --kinematics paper -o paper.axi.mat",
         "Q8 mesh, the paper's literal equations, three harmonics"},
        {"profile2mesh --size 40 | extrude3d --sectors 24 | assemble --model fe3d | tee w.fe3d.mat | modes --fmax 8000 > "
         "w.modes.mat && "
         "assemble --model modal --basis w.modes.mat --basis-fmax 6000 -i w.fe3d.mat -v | matinfo",
         "Model 2: a coarse 3-D wheel reduced on its modes below 6 kHz"},
        {"profile2mesh --size 40 | extrude3d --sectors 24 --perturb rim-radius:3:0.5e-3 | assemble --model fe3d "
         "--asymmetry rotating -o lobed.fe3d.mat",
         "a 3-lobed wheel whose lobes turn with it (for campbell --frame rotating)"},
    };
    spec.reads_input = true;
    return ew::cli::run(argc, argv, spec, [](ew::cli::Context& ctx) {
        using Clock = std::chrono::steady_clock;
        const auto& a = ctx.args();
        const std::string model = a.choice("model", {"axi", "fe3d", "modal"});
        ctx.check_container_output();
        if (model == "fe3d" && a.given("kinematics") && a.str("kinematics") == "paper")
            throw ew::UsageError("--kinematics paper does not apply to --model fe3d (Cartesian components are exact)");
        a.check_model(*ew::models::from_string(model));  // the model built (--model), not the input's
        if (model == "modal") {
            if (!a.given("basis"))
                throw ew::UsageError("--model modal needs --basis FILE (a modes container of the fe3d matrices)");
            if (a.given("basis-fmax") && a.given("basis-modes"))
                throw ew::UsageError("give --basis-fmax or --basis-modes, not both");
            const double bfmax = a.given("basis-fmax") ? a.real("basis-fmax") : 0.0;
            std::vector<int> listed;
            if (a.given("basis-modes")) listed = ew::cli::parse_int_list(a.str("basis-modes"), "basis-modes", 1, 100000000);
            const auto t0 = Clock::now();
            const ew::io::MatFile in = ctx.read_container();
            if (in.has("kind") && std::holds_alternative<std::string>(in.get("kind")) && in.text("kind") == "modes")
                throw ew::DataError("--model modal reads the fe3d-matrices on " + ctx.input_name() +
                                    " and the modes from --basis; got a modes container on " + ctx.input_name());
            ew::io::expect_kind(in, "fe3d-matrices", ctx.input_name());
            const std::string bname = a.str("basis");
            const ew::io::MatFile bf = ctx.read_container_file(bname);
            const ew::models::ModalBasis basis = ew::models::get_modal_basis(bf, bname);
            const ew::models::Fe3dMatrices fm = ew::models::get_fe3d_matrices(in);
            const std::vector<int> sel = a.given("basis-modes")  ? ew::models::select_listed(basis, listed)
                                         : a.given("basis-fmax") ? ew::models::select_below(basis, bfmax)
                                                                 : ew::models::select_below(basis, INFINITY);
            if (sel.empty())
                throw ew::UsageError("--basis-fmax " + a.str("basis-fmax") + ": no mode of " + bname + " below it");
            const auto t1 = Clock::now();
            const ew::models::ModalMatrices mm = ew::analysis::pair_quadrature_partners(
                ew::models::assemble_modal(fm, basis, sel, ctx.threads()), ctx.threads());
            const auto t2 = Clock::now();
            ew::io::MatFile out = ew::io::make_container(
                "modal-matrices", "SI: kg, s, Hz; modal coordinates z of mass-normalised modes (q = Phi z)",
                ctx.provenance(), &in);
            ew::models::put_modal_matrices(out, mm);
            auto ms = [](Clock::duration d) {
                return ew::io::text::fmt("%.1f", std::chrono::duration<double, std::milli>(d).count());
            };
            ctx.detail(std::to_string(mm.size()) + " basis modes of " + std::to_string(basis.modes.size()) + " in " + bname +
                       " (" + ew::io::text::fmt("%.1f", mm.modes.front().freq_hz) + " .. " +
                       ew::io::text::fmt("%.1f", mm.modes.back().freq_hz) + " Hz), " + std::to_string(fm.M.rows()) +
                       " DOF; stiffening " + ew::models::to_string(mm.stiffening));
            ctx.detail("read " + ms(t1 - t0) + " ms, projected " + ms(t2 - t1) + " ms on " + std::to_string(ctx.threads()) +
                       " thread(s)");
            ctx.write_container(out);
            return;
        }
        const std::vector<int> harmonics = ew::models::parse_harmonics(a.str("harmonics"));
        const auto stiffening = ew::models::parse_stiffening(a.choice("stiffening", {"prestress", "paper", "none"}));
        const auto kinematics = ew::models::parse_kinematics(a.choice("kinematics", {"exact", "paper"}));
        ew::models::Material mat;
        mat.E = material_value(a, "E", true);
        mat.nu = material_value(a, "nu", false);
        if (!(mat.nu > -1 && mat.nu < 0.5)) throw ew::UsageError("--nu: must be in (-1, 0.5); got " + a.str("nu"));
        mat.rho = material_value(a, "rho", true);

        const auto t0 = Clock::now();
        const ew::io::MatFile in = ctx.read_container();
        const std::string needs = model == "fe3d" ? "solid-mesh" : "section-mesh";
        const std::string other = model == "fe3d" ? "section-mesh" : "solid-mesh";
        if (in.has("kind") && std::holds_alternative<std::string>(in.get("kind")) && in.text("kind") == other)
            throw ew::DataError("--model " + model + " needs a " + needs +
                                (model == "fe3d" ? " (extrude3d)" : " (profile2mesh)") + "; got a " + other +
                                (ctx.input_name() == "stdin" ? " on stdin" : " in " + ctx.input_name()));
        ew::io::expect_kind(in, needs, ctx.input_name());
        if (model == "fe3d") {
            const ew::mesh::SolidMesh solid = ew::mesh::get_solid_mesh(in);
            const std::string asym = a.given("asymmetry") ? a.choice("asymmetry", {"rotating", "stationary"}) : "";
            if (!solid.perturbation.empty() && asym.empty())
                throw ew::UsageError(
                    "the mesh on " + ctx.input_name() + " is perturbed (" +
                    solid.perturbation.substr(0, solid.perturbation.find(' ')) +
                    "): lobes that turn with the wheel have constant matrices only in the rotating frame, and the Eulerian "
                    "model of this mesh would freeze them in space (a stationary asymmetry); say which: --asymmetry "
                    "rotating "
                    "(campbell --frame rotating) or --asymmetry stationary");
            if (solid.perturbation.empty() && !asym.empty())
                throw ew::UsageError("--asymmetry: the mesh on " + ctx.input_name() + " is not perturbed (a perfect wheel)");
            {
                // Per nonzero of K (9 per pair of nodes sharing an element): the seven 3-D
                // matrices as stored (K, Kg, Ks 9 values per node pair, M, G, B1, B2 3; 12 B a
                // value with its index) 52 B, and the assembly's value arrays with the prestress
                // Cholesky of K 28 B: the measured peak (bench/RESULTS-memory.md).
                const double knz = 9.0 * ew::mesh::node_pattern_entries(solid);
                ctx.memory_budget().require(
                    {{"3-D matrices", 52 * knz}, {"assembly work space and prestress factor", 28 * knz}},
                    "use a coarser mesh (profile2mesh --size, extrude3d --sectors)");
            }
            const auto s1 = Clock::now();
            ew::models::Fe3dMatrices m = ew::models::assemble_fe3d(solid, mat, stiffening, ctx.threads());
            m.asymmetry = asym;
            const long knz = m.K.nonZeros();
            const double umax = m.u1.cwiseAbs().maxCoeff();
            const auto s2 = Clock::now();
            ew::io::MatFile out = ew::io::make_container(
                "fe3d-matrices", "SI: m, kg, s, N, Pa; Cartesian nodal components, dof 3a+{0,1,2} = (u_x, u_y, u_z)",
                ctx.provenance(), &in);
            ew::models::put_fe3d_matrices(out, std::move(m));
            auto ms = [](Clock::duration d) {
                return ew::io::text::fmt("%.1f", std::chrono::duration<double, std::milli>(d).count());
            };
            ctx.detail(std::to_string(solid.num_nodes()) + " nodes, " + std::to_string(solid.num_elements()) + " " +
                       ew::mesh::to_string(solid.type) + " elements, " + std::to_string(3 * solid.num_nodes()) + " DOF, K " +
                       std::to_string(knz) + " nonzeros; stiffening " + ew::models::to_string(stiffening));
            ctx.detail("read " + ms(s1 - t0) + " ms, assembled " + ms(s2 - s1) + " ms on " + std::to_string(ctx.threads()) +
                       " thread(s); max prestress displacement " + ew::io::text::fmt("%.4g", umax) + " m per (rad/s)^2");
            ctx.write_container(out);
            return;
        }
        const ew::mesh::SectionMesh mesh = ew::mesh::get_section_mesh(in);
        if (const std::string w = ew::mesh::badly_shaped_warning(mesh); !w.empty()) ctx.warn(w);
        {
            // Per harmonic the five blocks K, Kg, B2, Gs, Ks, and the four shared ones (M, SC,
            // Mj, B1), on the pattern of 9 nonzeros per pair of nodes sharing an element, held
            // twice: the assembled matrices and the container written. 8 B per nonzero and
            // copy is the measured peak resident memory (docs/memory-limits.md: 12 B a value
            // with its row index, less the entries the blocks do not fill).
            const double knz = 9.0 * ew::mesh::node_pattern_entries(mesh);
            const double blocks = 5.0 * static_cast<double>(harmonics.size()) + 4.0;
            ctx.memory_budget().require(
                {{"axi matrices (" + std::to_string(harmonics.size()) + " harmonics)", 8 * knz * blocks},
                 {"their container", 8 * knz * blocks}},
                "use fewer --harmonics or a coarser mesh (profile2mesh --size)");
        }
        const auto t1 = Clock::now();
        const ew::models::AxiMatrices m =
            ew::models::assemble_axi(mesh, mat, harmonics, stiffening, kinematics, ctx.threads());
        const auto t2 = Clock::now();

        ew::io::MatFile out = ew::io::make_container(
            "axi-matrices", "SI: m, kg, s, N, Pa; blocks per harmonic in the real form W = T V", ctx.provenance(), &in);
        ew::models::put_axi_matrices(out, m);
        auto ms = [](Clock::duration d) {
            return ew::io::text::fmt("%.1f", std::chrono::duration<double, std::milli>(d).count());
        };
        ctx.detail(std::to_string(mesh.num_nodes()) + " nodes, " + std::to_string(mesh.num_elements()) + " " +
                   ew::mesh::to_string(mesh.type) + " elements, " + std::to_string(3 * mesh.num_nodes()) +
                   " DOF per harmonic; harmonics " + a.str("harmonics") + " (" + std::to_string(harmonics.size()) +
                   "); stiffening " + ew::models::to_string(stiffening) + ", kinematics " +
                   ew::models::to_string(kinematics));
        ctx.detail("read " + ms(t1 - t0) + " ms, assembled " + ms(t2 - t1) + " ms on " + std::to_string(ctx.threads()) +
                   " thread(s); max prestress displacement " + ew::io::text::fmt("%.4g", m.u1.cwiseAbs().maxCoeff()) +
                   " m per (rad/s)^2");
        ctx.write_container(out);
    });
}
