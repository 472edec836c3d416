// frf: receptances of the rotating wheel at points fixed in space (the wheel-rail contact).
#include "cli/burst_check.hpp"
#include "cli/ranges.hpp"
#include "cli/tool.hpp"
#include "core/errors.hpp"
#include "core/memory.hpp"
#include "core/units.hpp"
#include "io/container.hpp"
#include "mesh/section_mesh.hpp"
#include "models/model.hpp"
#include "response/frf.hpp"
#include "response/frf_rotating.hpp"
#include "solve/memory_estimates.hpp"

#include <chrono>
#include <cstdio>
#include <sstream>

using namespace ew;
using models::bit;
using models::Model;

namespace {
// Peak memory of Eigen's UmfPackLU per nonzero of the Cholesky factor of K, measured
// (bench/RESULTS-memory.md): complex values and indices of L and U, and UMFPACK's frontal
// work space.
constexpr double kLuBytesPerCholeskyNonzero = 88.0;

// --point / --force-point: z,r,theta, or by name the nominal contact point of the wheel
// (`contact`) or of a wheelset's second wheel (`contact2`), at theta = 0 (the rail's side).
std::optional<Eigen::Vector3d> point_option(const cli::Args& a, const std::string& option, const io::MatFile& in,
                                            const std::string& kind) {
    if (!a.given(option)) return std::nullopt;
    const std::string text = a.str(option);
    if (text != "contact" && text != "contact2") return cli::parse_point_zrt(text, option);
    const mesh::SectionMesh sec = mesh::get_section_mesh(in, kind == "axi-matrices" ? "mesh_" : "mesh_section_");
    const int node = text == "contact" ? sec.contact_node : sec.contact_node_2;
    if (node < 0) throw UsageError("--" + option + " contact2: the mesh is a single wheel (no second contact point)");
    return Eigen::Vector3d(sec.nodes(node, 0), sec.nodes(node, 1), 0.0);
}
}  // namespace

int main(int argc, char** argv) {
    cli::Spec spec;
    spec.name = "frf";
    spec.purpose = "receptances of the rotating wheel at points fixed in space (default: the contact point)";
    spec.synopsis =
        "frf [-i MATRICES] [--speed KMH] [--f A:B] [--point z,r,theta] [--force-point z,r,theta] "
        "[--damping modal|hysteretic|viscous|none] [--quantity Q] [--tsv] [-o FILE]";
    spec.description =
        "  H_ij = u_i / F_j: the displacement along i at the response point per unit harmonic force\n"
        "  F e^{+i w t} along j at the force point, both fixed in space while the wheel turns at\n"
        "  Omega = v / R0. Directions are cylindrical at each point: r radial (outwards), t tangential\n"
        "  (+theta, the sense of rotation), z axial. The 9 terms: rr rt rz tr tt tz zr zt zz (response\n"
        "  direction, then force direction). At rest H_ij = H_ji; at speed the gyroscopic terms break\n"
        "  that, and H_ij(Omega) = H_ji(-Omega).\n"
        "  Models: axi-matrices (Model 3, the fast path: each signed harmonic -H..H on its non-rotating\n"
        "  modes below --basis-fmax plus the static responses at the points; --method direct solves the\n"
        "  sparse harmonic systems instead), modal-matrices (Model 2: the modal equations block by\n"
        "  block; between resonances a point receptance is mostly the static flexibility of the modes\n"
        "  above the basis: --residual FE3D adds it from the 3-D matrices of the basis) and\n"
        "  fe3d-matrices (Model 1: the sparse 3-D system at every frequency, --method direct, for\n"
        "  small meshes and checks).\n"
        "  --frame rotating (fe3d): a wheel whose asymmetry turns with it (assemble --asymmetry rotating)\n"
        "  or a perfect one, by Hill's method on Model 1 in the rotating frame: the force fixed in space\n"
        "  moves round the wheel, each harmonic of it is solved at w + s Omega, and the response at the\n"
        "  point holds w + p Omega: the direct term (p = 0) and --sidebands P (p = -P..P); damping\n"
        "  hysteretic, viscous or none (material, exact in that frame); docs/rotating-frame.md §8.\n"
        "  Damping, in the material frame (the strain rate d/dt + Omega d_theta: a wave of harmonic s\n"
        "  at w strains the material at w + s Omega): 'modal' (default) loss factors eta_j of the\n"
        "  non-rotating modes by harmonic and family, defaults 2e-2 (h 0), 2e-3 (h 1), 2e-4 (h >= 2),\n"
        "  typical of a wheel on its axle (Thompson 2009), changed with --loss 'h0=1e-2,axial:h2+=3e-4';\n"
        "  'hysteretic' --eta: K (1 + i eta sgn(w + s Omega)); 'viscous' --beta: K (1 + i beta (w + s\n"
        "  Omega)); 'none'. The output says which.\n"
        "  Frequencies: a logarithmic grid over --f A:B with --ppd points per decade, refined with\n"
        "  --per-bandwidth points per half-power bandwidth around every resonance of the eigen-solution\n"
        "  at this speed (so no peak of a lightly damped wheel is missed); or exactly --freq LIST.\n"
        "  Output: an 'frf' container (freq_hz, H_re, H_im N x 9, the resonances, points, damping), or\n"
        "  --tsv: freq_hz then per term <term>_mag <term>_phase_deg <term>_re <term>_im.";
    spec.options = {
        {"speed", 0, "KMH", "vehicle speed (>= 0)", "0", cli::Range{0.0, 2000.0}},
        {"radius", 0, "M", "rolling radius for km/h -> rad/s [m]", "R0 of the mesh", cli::Range{1e-3, 100.0}},
        {"f", 0, "A:B", "frequency band [Hz]", "10:5000"},
        {"ppd", 0, "N", "points per decade of the logarithmic grid", "200", cli::Range{1, 100000}},
        {"per-bandwidth", 0, "N", "points per half-power bandwidth near a resonance (0: no refinement)", "4",
         cli::Range{0, 1000}},
        {"freq", 0, "LIST", "exactly these frequencies [Hz]: 100,250 or 100:5000:10 (instead of the grid)", ""},
        {"point", 0, "z,r,theta",
         "response point fixed in space [m, m, deg], or contact | contact2 (a wheelset's second wheel)",
         "the nominal contact point"},
        {"force-point", 0, "z,r,theta", "force point [m, m, deg] or contact | contact2 (cross receptances)",
         "the response point"},
        {"damping", 0, "KIND", "modal | hysteretic | viscous | none", "modal"},
        {"eta", 0, "X", "hysteretic loss factor", ""},
        {"beta", 0, "S", "viscous coefficient [s]", ""},
        {"loss", 0, "TABLE", "modal loss factors: [family:]hN[+|-M]=ETA,... over the defaults", ""},
        {"quantity", 0, "Q", "receptance | mobility | accelerance", "receptance"},
        {"method", 0, "M", "reduced | direct (Model 3; Model 1 is always direct)", "reduced"},
        {"basis-fmax", 0, "HZ", "reduced: non-rotating modes below HZ (axi: per harmonic; fe3d: --frame rotating)",
         "2 x the band's top (>= +2 kHz)", cli::Range{1.0, 1e7}, bit(Model::Axi) | bit(Model::Fe3d)},
        {"harmonics", 0, "LIST", "the harmonics summed (each as +-h)", "all in the file", {}, bit(Model::Axi)},
        {"residual", 0, "FE3D", "the fe3d matrices of its basis, to add the static flexibility of the modes above it", "",
         std::nullopt, bit(Model::Modal)},
        {"tsv", 0, "", "print the table instead of the container", ""},
        {"frame", 0, "F",
         "fixed | rotating (fe3d: Hill's method on the rotating-frame model, for a wheel whose asymmetry turns "
         "with it; docs/rotating-frame.md §8)",
         "fixed"},
        {"sidebands", 0, "P", "--frame rotating: also the responses at w +- Omega .. w +- P Omega", "0",
         cli::Range{0, 1000}},
    };
    for (cli::Option& o : cli::burst_options()) spec.options.push_back(std::move(o));
    spec.examples = {
        {"profile2mesh | assemble | frf --speed 300 --tsv > frf300.tsv",
         "point receptances at the contact point of the built-in wheel at 300 km/h (Model 3, 10 Hz - 5 kHz)"},
        {"profile2mesh | assemble | frf --damping hysteretic --eta 1e-3 --f 1000:3000 --ppd 100 --tsv",
         "with a constant material loss factor"},
        {"profile2mesh | assemble --harmonics 0:4 | frf --speed 200 --point 0.07,0.4265,0 --force-point 0.07,0.4265,90 "
         "--quantity mobility --f 100:2000 --tsv",
         "cross mobility between two points of the taping line a quarter-turn apart"},
    };
    return cli::run(argc, argv, spec, [&](cli::Context& ctx) {
        const auto& a = ctx.args();
        if (a.given("freq") && (a.given("f") || a.given("ppd") || a.given("per-bandwidth")))
            throw UsageError("--freq gives the frequencies: it excludes --f, --ppd and --per-bandwidth");
        response::FrfSpec fs;
        const double v = a.real("speed");
        fs.damping = response::make_damping(a.str("damping"), a.given("eta") ? a.str("eta") : "",
                                            a.given("beta") ? a.str("beta") : "", a.given("loss") ? a.str("loss") : "");
        fs.quantity = response::parse_quantity(a.str("quantity"));
        const std::string method = a.choice("method", {"reduced", "direct"});
        fs.method = method == "direct" ? response::FrfMethod::Direct : response::FrfMethod::Reduced;
        if (a.given("freq")) {
            std::stringstream list(a.str("freq"));
            for (std::string item; std::getline(list, item, ',');)
                for (double f : cli::parse_real_range(item, "freq", 1000000)) fs.frequencies_hz.push_back(f);
            if (fs.frequencies_hz.empty()) throw UsageError("--freq: no frequencies");
            for (size_t k = 0; k < fs.frequencies_hz.size(); ++k) {
                if (!(fs.frequencies_hz[k] > 0)) throw UsageError("--freq: frequencies must be > 0");
                if (k > 0 && !(fs.frequencies_hz[k] > fs.frequencies_hz[k - 1]))
                    throw UsageError("--freq: frequencies must increase");
            }
        } else {
            const std::string band = a.str("f");
            const auto colon = band.find(':');
            const auto lo = colon == std::string::npos ? std::nullopt : cli::parse_real(band.substr(0, colon));
            const auto hi = colon == std::string::npos ? std::nullopt : cli::parse_real(band.substr(colon + 1));
            if (!lo || !hi || !(*lo > 0) || !(*hi > *lo))
                throw UsageError("--f '" + band + "': expected A:B with 0 < A < B [Hz]");
            fs.grid.f_lo = *lo, fs.grid.f_hi = *hi;
            fs.grid.per_decade = static_cast<int>(a.integer("ppd"));
            fs.grid.per_bandwidth = static_cast<int>(a.integer("per-bandwidth"));
        }
        for (const char* o : {"point", "force-point"})  // checked before the input is read
            if (a.given(o) && a.str(o) != "contact" && a.str(o) != "contact2") cli::parse_point_zrt(a.str(o), o);
        fs.threads = ctx.threads();
        const bool rotating = a.choice("frame", {"fixed", "rotating"}) == "rotating";
        if (a.given("sidebands") && !rotating)
            throw UsageError(
                "--sidebands applies to --frame rotating (the fixed-frame receptance of a wheel of revolution has none)");

        if (!a.flag("tsv")) ctx.check_container_output();
        io::MatFile in = ctx.read_container();
        const models::Model model =
            models::model_of(in, {models::Model::Axi, models::Model::Fe3d, models::Model::Modal}, ctx.input_name());
        const std::string kind = models::matrices_kind(model);
        fs.point = point_option(a, "point", in, kind);
        fs.force_point = point_option(a, "force-point", in, kind);
        const double matrices = solve::container_bytes(in);
        const std::string advice = "use a coarser mesh (--size, --sectors) or Model 2 (assemble --model modal)";
        ctx.memory_budget().require({{"matrices read", matrices}, {"their copy", matrices}}, advice);
        const MemoryBudget::Hold held = ctx.memory_budget().hold(2 * matrices, "matrices and their copy");
        const bool axi = kind == "axi-matrices";
        a.check_model(model);
        if (rotating && kind != "fe3d-matrices")
            throw UsageError("--frame rotating applies to fe3d matrices (Model 1) only, not to " + kind);
        if (kind == "fe3d-matrices" && a.given("basis-fmax") && !rotating)
            throw UsageError(
                "--basis-fmax applies to fe3d matrices with --frame rotating only (the fixed frame solves "
                "the 3-D system directly)");
        if (kind == "modal-matrices" && fs.method == response::FrfMethod::Direct)
            throw UsageError("--method direct: Model 2 is its modal equations, solved as they are (omit --method)");
        if (axi) {
            fs.basis_fmax_hz = a.given("basis-fmax") ? a.real("basis-fmax") : 0.0;
            if (a.given("harmonics")) fs.harmonics = cli::parse_int_list(a.str("harmonics"), "harmonics", 0, 10000);
        }
        double R = 0;  // the rolling radius of the km/h -> rad/s conversion
        auto speed = [&](double R0, const mesh::SectionMesh& section, double rho) {
            R = a.given("radius") ? a.real("radius") : R0;
            if (!(R > 0)) throw DataError("the mesh has no rolling radius R0; give --radius");
            fs.Omega = v * units::kmh_to_ms / R;
            fs.speed_kmh = v;
            cli::refuse_past_burst(a, section, rho, fs.Omega, R);
        };
        const auto t0 = std::chrono::steady_clock::now();
        response::FrfResult r;
        std::optional<response::HillFrf> hill;
        if (axi) {
            const models::AxiMatrices m = models::get_axi_matrices(in);
            speed(m.mesh.R0, m.mesh, m.material.rho);
            cli::refuse_past_divergence(a, m, fs.Omega, R);
            r = response::frf_axi(m, fs);
        } else if (kind == "modal-matrices") {
            const models::ModalMatrices m = models::get_modal_matrices(in);
            speed(m.mesh.R0, m.mesh.section, m.material.rho);
            if (a.given("residual")) {
                const io::MatFile res = ctx.read_container_file(a.str("residual"));
                io::expect_kind(res, "fe3d-matrices", a.str("residual"));
                const models::Fe3dMatrices full = models::get_fe3d_matrices(res);
                r = response::frf_modal(m, fs, &full);
            } else {
                r = response::frf_modal(m, fs);
            }
        } else if (rotating) {
            if (a.given("basis-fmax")) fs.basis_fmax_hz = a.real("basis-fmax");
            const models::Fe3dMatrices m = models::get_fe3d_matrices(in);
            speed(m.mesh.R0, m.mesh.section, m.material.rho);
            if (fs.method == response::FrfMethod::Direct) {  // one UMFPACK LU at a time, as the fixed frame
                const double lnz = solve::cholesky_factor_nonzeros(m.K);
                ctx.memory_budget().require({{"UMFPACK complex LU", kLuBytesPerCholeskyNonzero * lnz},
                                             {"complex dynamic stiffness", 2 * solve::sparse_bytes(m.K, 16)}},
                                            advice);
            }
            hill = response::frf_rotating(m, fs, static_cast<int>(a.integer("sidebands")));
            r = hill->direct;
        } else {
            if (!a.given("method")) fs.method = response::FrfMethod::Direct;
            const models::Fe3dMatrices m = models::get_fe3d_matrices(in);
            speed(m.mesh.R0, m.mesh.section, m.material.rho);
            // UMFPACK's complex LU of the dynamic stiffness (pattern of K, symmetric): its
            // L and U from the fill of CHOLMOD's symbolic Cholesky of K, by the measured ratio
            // of bench/RESULTS-memory.md (UMFPACK keeps more than the two triangles).
            const double lnz = solve::cholesky_factor_nonzeros(m.K);
            ctx.memory_budget().require({{"UMFPACK complex LU", kLuBytesPerCholeskyNonzero * lnz},
                                         {"complex dynamic stiffness", 2 * solve::sparse_bytes(m.K, 16)}},
                                        advice);
            ctx.detail("Cholesky fill of K " + std::to_string(static_cast<long long>(lnz)) + " nonzeros: LU estimate " +
                       format_bytes(kLuBytesPerCholeskyNonzero * lnz));
            r = response::frf_fe3d(m, fs);
        }
        const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        char msg[300];
        std::snprintf(msg, sizeof msg, "%ld frequencies, %zu resonances in the band, %.3f s",
                      static_cast<long>(r.freq_hz.size()), r.resonances.size(), dt);
        ctx.detail(msg);
        ctx.detail(r.method);
        ctx.detail("damping: " + r.damping);
        ctx.detail("response point: " + mesh::describe(r.response_point));
        if (fs.force_point) ctx.detail("force point: " + mesh::describe(r.force_point));
        if (a.flag("tsv")) {
            ctx.write_text(hill ? response::frf_rotating_tsv(*hill) : response::frf_tsv(r));
            return;
        }
        io::MatFile out = io::make_container(
            "frf", std::string("SI: Hz, rad/s, km/h; H in ") + response::unit_of(r.quantity), ctx.provenance(), &in);
        if (hill) response::put_frf_rotating(out, *hill);
        else response::put_frf(out, r);
        ctx.write_container(out);
    });
}
