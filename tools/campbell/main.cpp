// campbell: frequencies of the rotating wheel over a range of speeds.
#include "analysis/campbell.hpp"
#include "cli/ranges.hpp"
#include "cli/tool.hpp"
#include "core/errors.hpp"
#include "core/units.hpp"
#include "io/container.hpp"
#include "models/axi_matrices.hpp"

#include <chrono>
#include <cstdio>

using namespace ew;

int main(int argc, char** argv) {
    cli::Spec spec;
    spec.name = "campbell";
    spec.purpose = "rotating-wheel frequencies over speed (Campbell diagram), forward/backward labelled";
    spec.synopsis = "campbell [-i MATRICES] [--speed A:B:STEP | --omega A:B:STEP] [--fmax HZ] [--tsv | --table] [-o FILE]";
    spec.description =
        "  Solves, per harmonic and speed, (K + Omega^2 Ks + 2 Omega omega Gs - omega^2 M) x = 0 for all\n"
        "  roots |omega| < 2 pi fmax. Omega = v / R0 with R0 the mesh's nominal rolling radius (--radius\n"
        "  to override). A wave exp(i(h theta - omega t)) travelling with the rotation is 'forward', against\n"
        "  it 'backward', h = 0 is 'standing'. Each point is solved by Rayleigh-Ritz on non-rotating modes up\n"
        "  to --basis-factor x fmax plus augmentation vectors, then verified in the full model: every root's\n"
        "  residual gives error_hz (refined by Newton iteration if above 1e-7 relative) and a Sturm count of\n"
        "  P(+-omega_max) proves no root was missed (otherwise the unreduced Arnoldi solver takes over).\n"
        "  --frame rotating gives the frequencies seen on the wheel (Lagrangian model, same matrices).\n"
        "  --table prints the layout of the paper's Table 1 at the single speed given with --speed.";
    spec.options = {
        {"speed", 0, "A:B:STEP", "vehicle speeds [km/h]", "0:300:5"},
        {"omega", 0, "A:B:STEP", "wheel angular speeds [rad/s] instead of --speed", ""},
        {"radius", 0, "M", "rolling radius for km/h -> rad/s [m]", "R0 of the mesh"},
        {"fmax", 0, "HZ", "highest frequency of interest", "5000"},
        {"frame", 0, "fixed|rotating", "frame of the frequencies", "fixed"},
        {"tsv", 0, "", "print the table of roots instead of the container", ""},
        {"table", 0, "", "print the paper's Table 1 layout at --speed V", ""},
        {"basis-factor", 0, "X", "reduced basis: modes up to X * fmax", "3"},
        {"full", 0, "", "unreduced Arnoldi at every point (reference; slow)", ""},
        {"no-vectors", 0, "", "leave the mode shapes out of the container", ""},
    };
    spec.examples = {
        {"profile2mesh | assemble | campbell --speed 0:300:50 --tsv", "Campbell diagram of the built-in wheel"},
        {"profile2mesh | assemble | campbell --table --speed 300", "the paper's Table 1 at 300 km/h"},
        {"profile2mesh | assemble --harmonics 2 | campbell --omega 0:200:100 --frame rotating --tsv",
         "rotating-frame frequencies of the 2-diameter modes"},
    };
    return cli::run(argc, argv, spec, [&](cli::Context& ctx) {
        const auto& a = ctx.args();
        if (a.given("speed") && a.given("omega")) throw UsageError("give --speed or --omega, not both");
        if (a.given("omega") && a.given("radius")) throw UsageError("--radius only applies to --speed");
        if (a.flag("tsv") && a.flag("table")) throw UsageError("give --tsv or --table, not both");
        double fmax = a.real("fmax", 1.0, 1e6);
        std::string frame = a.choice("frame", {"fixed", "rotating"});
        double basis = a.real("basis-factor", 1.2, 10.0);
        std::vector<double> speeds = a.given("omega") ? cli::parse_real_range(a.str("omega"), "omega")
                                                      : cli::parse_real_range(a.str("speed"), "speed");
        if (a.flag("table")) {
            if (a.given("omega") || speeds.size() != 1)
                throw UsageError("--table needs a single --speed V (the table compares V with rest)");
            speeds.insert(speeds.begin(), 0.0);
        }
        for (double v : speeds)
            if (v < 0) throw UsageError("speeds must be >= 0 (the sense of rotation is fixed: +z)");

        io::MatFile in = ctx.read_container();
        io::expect_kind(in, "axi-matrices", ctx.input_name());
        models::AxiMatrices m = models::get_axi_matrices(in);

        analysis::CampbellSpec cs;
        cs.fmax_hz = fmax;
        cs.frame = frame == "fixed" ? analysis::Frame::Fixed : analysis::Frame::Rotating;
        cs.threads = ctx.threads();
        cs.basis_factor = basis;
        cs.full_solver = a.flag("full");
        cs.keep_vectors = !a.flag("no-vectors") || a.flag("table");
        double R = m.mesh.R0;
        if (a.given("radius")) R = a.real("radius", 1e-3, 100.0);
        if (!a.given("omega") && !(R > 0)) throw DataError("the mesh has no rolling radius R0; give --radius or --omega");
        for (double v : speeds) {
            double Omega = a.given("omega") ? v : v * units::kmh_to_ms / R;
            cs.Omega.push_back(Omega);
            cs.speed_kmh.push_back(Omega * R / units::kmh_to_ms);
        }
        auto t0 = std::chrono::steady_clock::now();
        analysis::CampbellResult r = analysis::campbell_axi(m, cs);
        double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        char msg[200];
        std::snprintf(msg, sizeof msg,
                      "%d points (speed x harmonic), %zu roots, %.3f s; %d certified by Sturm count, %d by the full "
                      "solver; %d roots refined by Newton iteration",
                      r.points, r.roots.size(), dt, r.certified_points, r.full_solver_points, r.refined_roots);
        ctx.detail(msg);
        if (r.certified_points < r.points && m.stiffening != models::Stiffening::Paper)
            ctx.warn(std::to_string(r.points - r.certified_points) + " points could not be certified by the Sturm count");
        if (a.flag("table")) {
            ctx.write_text(analysis::table1_tsv(r, m.M));
        } else if (a.flag("tsv")) {
            ctx.write_text(analysis::campbell_tsv(r));
        } else {
            io::MatFile out = io::make_container("campbell", "SI: rad/s, Hz, km/h; X real form", ctx.provenance(), &in);
            analysis::put_campbell(out, r, m);
            ctx.write_container(out);
        }
    });
}
