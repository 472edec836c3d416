// interaction: the coupled wheel-rail response to roughness at a speed (docs/contact.md).
#include "cli/tool.hpp"
#include "contact/contact_filter.hpp"
#include "contact/hertz.hpp"
#include "contact/roughness.hpp"
#include "contact/tread_curvature.hpp"
#include "core/errors.hpp"
#include "core/paths.hpp"
#include "core/units.hpp"
#include "io/container.hpp"
#include "io/text.hpp"
#include "mesh/section_mesh.hpp"
#include "response/contact_receptances.hpp"
#include "response/interaction.hpp"
#include "response/roughness_excitation.hpp"

#include <chrono>
#include <cmath>
#include <limits>
#include <cstdio>
#include <sstream>

using namespace ew;

namespace {

constexpr double kForceRef = 1.0;       // dB re 1 N
constexpr double kVelocityRef = 1e-9;   // dB re 1 nm/s (ISO 1683)
constexpr double kRoughnessRef = 1e-6;  // dB re 1 um

double db(double mean_square, double ref) {
    return mean_square > 0 ? 10 * std::log10(mean_square / (ref * ref)) : -std::numeric_limits<double>::infinity();
}

// One wheel model's coupled response and its spectra.
struct Run {
    response::CoupledResponse c;
    Eigen::MatrixXcd T;     // N x 6: F_v F_l vW_v vW_l vR_v vR_l per unit roughness
    Eigen::MatrixXd psd;    // N x 6 with the roughness and the filter
    Eigen::MatrixXd bands;  // M x 6 mean squares per band
};

const char* const kColumns[6] = {"F_v", "F_l", "vW_v", "vW_l", "vR_v", "vR_l"};

Run couple_run(const response::WheelAtContact& w, const response::TrackAtContact& t, const response::ContactSprings& springs,
               const response::RoughnessExcitation& x, const std::string& what) {
    Run r;
    const response::ContactReceptances rail =
        response::interpolate_receptances(t.A, w.A.freq_hz, "the track's receptance (for " + what + ")");
    r.c = response::couple(w.A, rail, springs);
    const Eigen::Index n = r.c.freq_hz.size();
    r.T.resize(n, 6);
    r.T << r.c.F, r.c.wheel_velocity(), r.c.rail_velocity();
    r.psd = response::spectral_densities(r.c.freq_hz, r.T, x);
    return r;
}

// The tread's transverse radius: a number [m] (> 0 crowned, < 0 hollow) or 'flat'.
double tread_curvature_option(const std::string& s) {
    if (s == "flat") return 0.0;
    const auto v = cli::parse_real(s);
    if (!v || *v == 0)
        throw UsageError("--tread-radius '" + s + "': expected a radius [m] (> 0 crowned, < 0 hollow) or 'flat'");
    return 1.0 / *v;
}

using io::text::fmt;

}  // namespace

int main(int argc, char** argv) {
    cli::Spec spec;
    spec.name = "interaction";
    spec.purpose = "the coupled wheel-rail response to roughness at a speed: contact force and velocities";
    spec.synopsis =
        "interaction --wheel FRF --track TRACK (--mesh MESH | --tread-radius M) [--speed KMH] "
        "[--roughness FILE] [--wheel-static FRF0] [--load N] [--tsv | --bands] [-o FILE]";
    spec.description =
        "  The wheel (its point receptances at the contact from frf, any model, at the speed: cross\n"
        "  terms included) and the rail (a track container) coupled through the linearised Hertz\n"
        "  contact, excited by the combined wheel + rail roughness at the speed V:\n"
        "      (A_W + A_C + A_R) F = r e_v,   F = (A_W + A_C + A_R)^-1 r e_v\n"
        "  in the vertical (v, positive down into the rail) and lateral (l, positive towards the field\n"
        "  side) directions; F is the force on the rail, the wheel gets -F. The wheel's frf terms map\n"
        "  to v = r (radial outwards at theta = 0, the rail's side, is down) and l = +-z (the field\n"
        "  side; - for a wheelset's second wheel). The contact: Hertz's elliptic solution from the load,\n"
        "  the wheel's rolling radius and tread radius (from --mesh at its contact node, or\n"
        "  --tread-radius) and the rail head radius; laterally free (default: no tangential force) or\n"
        "  in stick (Mindlin's tangential stiffness). The roughness: one-third-octave wavelength bands\n"
        "  in dB re 1 um (share/eulerwheel/roughness/), at f = V / lambda, averaged over the patch by\n"
        "  the contact filter of the linearised distributed point-reacting spring model,\n"
        "  |H(ka)|^2 = (2 J1(ka) / (ka))^2. The frequencies are the wheel frf's (resolving its peaks);\n"
        "  the track's receptance is interpolated onto them (linear in log f).\n"
        "  --wheel-static FRF0 (an frf at speed 0) adds the same solution for the wheel not rotating,\n"
        "  on its own grid: at speed a wheel's peak of h nodal diameters splits by +- h Omega.\n"
        "  Output: an 'interaction' container (per frequency: transfers per unit roughness and spectral\n"
        "  densities; per one-third-octave band: levels, dB re 1 N and re 1 nm/s; the contact), or\n"
        "  --tsv: the per-frequency table, or --bands: the per-band table.";
    spec.options = {
        {"wheel", 0, "FRF", "the wheel's frf container at the contact point ('-': stdin)", "-"},
        {"track", 0, "TRACK", "the track container (rail receptances at the contact)", ""},
        {"position", 0, "P", "the track's position (its 'positions': any | sleeper | midspan)", "the track's first"},
        {"roughness", 0, "FILE", "combined roughness spectrum (one-third-octave wavelength bands, dB re 1 um)",
         "share/eulerwheel/roughness/iso3095-limit.rough"},
        {"speed", 0, "KMH", "train speed (> 0); the wheel's frf must be at it or at rest", "the wheel frf's",
         cli::Range{0.0, 2000.0}},
        {"wheel-static", 0, "FRF0", "the wheel's frf at speed 0: the same solution, not rotating, for comparison", ""},
        {"load", 0, "N", "static wheel load", "75000", cli::Range{1.0, 1e7}},
        {"mesh", 0, "MESH", "the wheel's section (section-mesh or matrices container): tread radius at its contact node",
         ""},
        {"tread-radius", 0, "M", "the tread's transverse radius at the contact [m]: > 0 crowned, < 0 hollow, or flat",
         "from --mesh"},
        {"wheel-radius", 0, "M", "the wheel's rolling radius [m]", "r of the frf's contact point", cli::Range{1e-3, 100.0}},
        {"rail-head-radius", 0, "M", "the rail head's transverse radius [m]", "the track's rail_head_radius",
         cli::Range{1e-3, 100.0}},
        {"wheel-youngs", 0, "PA", "the wheel's Young's modulus", "2.1e11", cli::Range{1e6, 1e13}},
        {"wheel-poisson", 0, "NU", "the wheel's Poisson ratio", "0.3", cli::Range{-0.99, 0.499}},
        {"contact-stiffness", 0, "N/M", "the normal contact stiffness instead of Hertz's (the patch stays Hertz's)", ""},
        {"lateral-contact", 0, "KIND", "free (no tangential force) | stick (Mindlin's tangential stiffness)", "free"},
        {"contact-filter", 0, "KIND", "dprs | none", "dprs"},
        {"tsv", 0, "", "print the per-frequency table instead of the container", ""},
        {"bands", 0, "", "print the per-band table (one-third-octave levels) instead of the container", ""},
    };
    spec.examples = {
        {"profile2mesh -o w.mat && assemble -i w.mat | frf --speed 200 --f 100:5000 -o frf200.mat && "
         "track -o track.mat && interaction --wheel frf200.mat --track track.mat --mesh w.mat --bands",
         "contact force and velocity levels of the built-in wheel at 200 km/h on the EN ISO 3095 limit roughness"},
    };
    spec.reads_input = false;
    return cli::run(argc, argv, spec, [&](cli::Context& ctx) {
        const auto& a = ctx.args();
        // Options first (exit 2 before anything is read).
        if (a.flag("tsv") && a.flag("bands")) throw UsageError("--tsv and --bands: one table at a time");
        if (!a.given("track")) throw UsageError("--track TRACK is required (the rail's receptances: a track container)");
        if (!a.given("mesh") && !a.given("tread-radius"))
            throw UsageError("the contact needs the wheel's tread radius: give --mesh MESH or --tread-radius M");
        if (a.given("mesh") && a.given("tread-radius"))
            throw UsageError("--mesh and --tread-radius both give the tread radius: give one");
        const double load = a.real("load");
        const double wheel_E = a.real("wheel-youngs"), wheel_nu = a.real("wheel-poisson");
        const std::string lateral = a.choice("lateral-contact", {"free", "stick"});
        const std::string filter = a.choice("contact-filter", {"dprs", "none"});
        std::optional<double> speed_kmh;
        if (a.given("speed")) {
            speed_kmh = a.real("speed");
            if (*speed_kmh == 0)
                throw UsageError(
                    "--speed 0: a roughness spectrum excites nothing at rest (f = V / lambda); give a speed > 0");
        }
        std::optional<double> kc;
        if (a.given("contact-stiffness")) {
            const auto v = cli::parse_real(a.str("contact-stiffness"));
            if (!v) throw UsageError("--contact-stiffness: expected a number, got '" + a.str("contact-stiffness") + "'");
            if (!(*v > 0))
                throw UsageError("--contact-stiffness: " + a.str("contact-stiffness") +
                                 " N/m: a contact stiffness must be > 0");
            kc = *v;
        }
        std::optional<double> kappa_tread;
        if (a.given("tread-radius")) kappa_tread = tread_curvature_option(a.str("tread-radius"));
        std::optional<double> R0_option, rail_radius_option;
        if (a.given("wheel-radius")) R0_option = a.real("wheel-radius");
        if (a.given("rail-head-radius")) rail_radius_option = a.real("rail-head-radius");
        if (!a.flag("tsv") && !a.flag("bands")) ctx.check_container_output();

        // Inputs.
        const std::string rough_path =
            a.given("roughness") ? a.str("roughness") : share_dir() + "/roughness/iso3095-limit.rough";
        const contact::RoughnessSpectrum rough = contact::parse_roughness(*cli::open_input_file(rough_path, ""), rough_path);
        const std::string wheel_path = a.str("wheel");
        const io::MatFile wf = ctx.read_container_file(wheel_path);
        const std::string wheel_name = wheel_path == "-" ? "stdin" : wheel_path;
        io::expect_kind(wf, "frf", wheel_name);
        const response::WheelAtContact wheel = response::wheel_at_contact(wf, wheel_name);
        const io::MatFile tf = ctx.read_container_file(a.str("track"));
        io::expect_kind(tf, "track", a.str("track"));
        const response::TrackAtContact track =
            response::track_at_contact(tf, a.given("position") ? a.str("position") : "", a.str("track"));
        std::optional<response::WheelAtContact> still;
        if (a.given("wheel-static")) {
            const io::MatFile sf = ctx.read_container_file(a.str("wheel-static"));
            io::expect_kind(sf, "frf", a.str("wheel-static"));
            still = response::wheel_at_contact(sf, a.str("wheel-static"));
            if (still->speed_kmh != 0)
                throw DataError(a.str("wheel-static") + ": the wheel is at " + fmt("%g", still->speed_kmh) +
                                " km/h; --wheel-static needs its frf at speed 0");
        }
        if (still && (std::abs(still->z - wheel.z) > 1e-9 || std::abs(still->r - wheel.r) > 1e-9))
            throw DataError(a.str("wheel-static") + ": its point (z " + fmt("%.6g", still->z) + ", r " +
                            fmt("%.6g", still->r) + " m) is not the wheel's contact point (z " + fmt("%.6g", wheel.z) +
                            ", r " + fmt("%.6g", wheel.r) + " m)");
        // The speed: the wheel's, or a wheel at rest used at the given speed.
        double V_kmh = wheel.speed_kmh;
        if (speed_kmh) {
            if (wheel.speed_kmh != 0 && std::abs(*speed_kmh - wheel.speed_kmh) > 1e-9 * wheel.speed_kmh)
                throw DataError(wheel_name + ": the wheel's receptance is at " + fmt("%g", wheel.speed_kmh) +
                                " km/h, --speed " + a.str("speed") + " km/h (give the frf at this speed, or one at rest)");
            V_kmh = *speed_kmh;
        }
        if (!(V_kmh > 0))
            throw UsageError(
                "the wheel's frf is at rest: give --speed KMH (a roughness spectrum excites nothing at speed 0)");
        const double V = V_kmh * units::kmh_to_ms;

        // The contact.
        contact::ContactCurvatures cc;
        const double R0 = R0_option ? *R0_option : wheel.r;
        cc.wheel_rolling = 1.0 / R0;
        if (kappa_tread) {
            cc.wheel_transverse = *kappa_tread;
        } else {
            const io::MatFile mf = ctx.read_container_file(a.str("mesh"));
            const std::string kind =
                io::expect_kind_of(mf, {"section-mesh", "axi-matrices", "fe3d-matrices", "modal-matrices"}, a.str("mesh"));
            const std::string prefix = kind == "section-mesh" ? "" : kind == "axi-matrices" ? "mesh_" : "mesh_section_";
            const mesh::SectionMesh sec = mesh::get_section_mesh(mf, prefix);
            // The contact node nearest the frf's point (a wheelset has two).
            int node = sec.contact_node;
            if (sec.contact_node_2 >= 0 &&
                std::abs(sec.nodes(sec.contact_node_2, 0) - wheel.z) < std::abs(sec.nodes(node, 0) - wheel.z))
                node = sec.contact_node_2;
            if (std::abs(sec.nodes(node, 0) - wheel.z) > 1e-6 || std::abs(sec.nodes(node, 1) - wheel.r) > 1e-6)
                throw DataError(a.str("mesh") + ": its contact node (z " + fmt("%.6g", sec.nodes(node, 0)) + ", r " +
                                fmt("%.6g", sec.nodes(node, 1)) + " m) is not the frf's point (z " + fmt("%.6g", wheel.z) +
                                ", r " + fmt("%.6g", wheel.r) + " m): give --tread-radius");
            cc.wheel_transverse = contact::tread_curvature(sec.profile, sec.nodes(node, 0), sec.nodes(node, 1));
        }
        const double rail_radius = rail_radius_option ? *rail_radius_option : track.head_radius;
        cc.rail_transverse = 1.0 / rail_radius;
        const double Estar = contact::contact_modulus(wheel_E, wheel_nu, track.E, track.nu);
        const contact::HertzContact hz = contact::hertz_contact(load, cc, Estar);
        response::ContactSprings springs;
        springs.normal = kc ? *kc : hz.stiffness;
        springs.lateral = contact::tangential_stiffness(hz, wheel_E, wheel_nu, track.E, track.nu);
        springs.lateral_contact = lateral == "free" ? response::LateralContact::Free : response::LateralContact::Stick;
        response::RoughnessExcitation x;
        x.spectrum = rough;
        x.speed = V;
        x.semi_axis = filter == "dprs" ? hz.a : 0.0;

        const auto t0 = std::chrono::steady_clock::now();
        Run rot = couple_run(wheel, track, springs, x, wheel.speed_kmh > 0 ? "the rotating wheel" : "the wheel");
        std::optional<Run> rest;
        if (still) rest = couple_run(*still, track, springs, x, "the wheel at rest");
        // Bands wholly inside the roughness's frequencies and every grid.
        double lo = std::max(x.f_lo(), rot.c.freq_hz(0)), hi = std::min(x.f_hi(), rot.c.freq_hz(rot.c.freq_hz.size() - 1));
        if (rest) lo = std::max(lo, rest->c.freq_hz(0)), hi = std::min(hi, rest->c.freq_hz(rest->c.freq_hz.size() - 1));
        const Eigen::VectorXd centres = response::third_octave_centres(lo, hi);
        if (centres.size() == 0)
            throw DataError(
                "no one-third-octave band lies wholly inside both the wheel's frequencies and the roughness's at " +
                fmt("%g", V_kmh) + " km/h (" + fmt("%.4g", x.f_lo()) + ".." + fmt("%.4g", x.f_hi()) + " Hz)");
        rot.bands = response::band_mean_squares(rot.c.freq_hz, rot.T, x, centres);
        if (rest) rest->bands = response::band_mean_squares(rest->c.freq_hz, rest->T, x, centres);
        const Eigen::MatrixXcd one = Eigen::MatrixXcd::Ones(rot.c.freq_hz.size(), 1);
        const Eigen::MatrixXd r_band = response::band_mean_squares(rot.c.freq_hz, one, x, centres, false);
        const Eigen::MatrixXd r_filtered = response::band_mean_squares(rot.c.freq_hz, one, x, centres, true);
        const double dt = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

        char msg[400];
        std::snprintf(
            msg, sizeof msg,
            "Hertz: N %.6g N, A %.5g B %.5g 1/m, a %.4g mm (rolling) b %.4g mm, delta %.4g um, k_H %.5g N/m; %s lateral",
            load, hz.A, hz.B, hz.a * 1e3, hz.b * 1e3, hz.approach * 1e6, hz.stiffness,
            response::to_string(springs.lateral_contact));
        ctx.detail(msg);
        std::snprintf(msg, sizeof msg, "%ld frequencies, %ld bands, %.3f s", static_cast<long>(rot.c.freq_hz.size()),
                      static_cast<long>(centres.size()), dt);
        ctx.detail(msg);

        if (a.flag("tsv")) {
            std::ostringstream o;
            o << "freq_hz\twavelength_m\troughness_psd_m2_hz\tfilter_db";
            for (const char* c : kColumns) o << '\t' << c << "_mag\t" << c << "_phase_deg\t" << c << "_psd";
            o << '\n';
            for (Eigen::Index k = 0; k < rot.c.freq_hz.size(); ++k) {
                const double f = rot.c.freq_hz(k);
                o << fmt("%.10g", f) << '\t' << fmt("%.6e", V / f) << '\t' << fmt("%.6e", x.psd(f)) << '\t'
                  << fmt("%.4f", 10 * std::log10(x.filter_power(f)));
                for (int j = 0; j < 6; ++j)
                    o << '\t' << fmt("%.6e", std::abs(rot.T(k, j))) << '\t'
                      << fmt("%.4f", std::arg(rot.T(k, j)) * 180 / M_PI) << '\t' << fmt("%.6e", rot.psd(k, j));
                o << '\n';
            }
            ctx.write_text(o.str());
            return;
        }
        // A level of nothing (the lateral force of a laterally free contact) is -inf dB: the
        // table says '-' rather than a number nobody can plot.
        auto level = [&](const Eigen::MatrixXd& ms, Eigen::Index m, int j) {
            return ms(m, j) > 0 ? fmt("%.3f", db(ms(m, j), j < 2 ? kForceRef : kVelocityRef)) : std::string("-");
        };
        if (a.flag("bands")) {
            std::ostringstream o;
            o << "band_hz\tlo_hz\thi_hz\troughness_db\tfiltered_roughness_db";
            for (const char* c : kColumns) o << "\tL_" << c;
            if (rest)
                for (const char* c : kColumns) o << "\tL_" << c << "_static";
            o << '\n';
            for (Eigen::Index m = 0; m < centres.size(); ++m) {
                o << fmt("%.6g", centres(m)) << '\t' << fmt("%.6g", response::band_lo(centres(m))) << '\t'
                  << fmt("%.6g", response::band_hi(centres(m))) << '\t' << fmt("%.3f", db(r_band(m, 0), kRoughnessRef))
                  << '\t' << fmt("%.3f", db(r_filtered(m, 0), kRoughnessRef));
                for (int j = 0; j < 6; ++j) o << '\t' << level(rot.bands, m, j);
                if (rest)
                    for (int j = 0; j < 6; ++j) o << '\t' << level(rest->bands, m, j);
                o << '\n';
            }
            ctx.write_text(o.str());
            return;
        }
        io::MatFile out =
            io::make_container("interaction", "SI: Hz, m, N, m/s; levels dB re 1 N, 1 nm/s, 1 um", ctx.provenance(), &wf);
        out.set("convention",
                std::string("v vertical positive downward (wheel into rail), l lateral positive towards the field side; "
                            "F = force on the rail (the wheel gets -F); roughness r > 0 compresses the contact; "
                            "(A_W + A_C + A_R) F = r e_v; force and motion e^{+i w t}"));
        out.set("directions", std::string("v l"));
        out.set("speed_kmh", io::scalar_value(V_kmh));
        out.set("wheel_speed_kmh", io::scalar_value(wheel.speed_kmh));
        out.set("load", io::scalar_value(load));
        out.set("contact_modulus", io::scalar_value(Estar));
        out.set("curvature_A", io::scalar_value(hz.A));
        out.set("curvature_B", io::scalar_value(hz.B));
        out.set("wheel_radius", io::scalar_value(R0));
        out.set("tread_curvature", io::scalar_value(cc.wheel_transverse));
        out.set("rail_head_radius", io::scalar_value(rail_radius));
        out.set("eccentricity", io::scalar_value(hz.e));
        out.set("semi_axis_a", io::scalar_value(hz.a));
        out.set("semi_axis_b", io::scalar_value(hz.b));
        out.set("approach", io::scalar_value(hz.approach));
        out.set("peak_pressure", io::scalar_value(hz.p0));
        out.set("hertz_stiffness", io::scalar_value(hz.stiffness));
        out.set("contact_stiffness", io::scalar_value(springs.normal));
        out.set("tangential_stiffness", io::scalar_value(springs.lateral));
        out.set("lateral_contact", std::string(response::to_string(springs.lateral_contact)));
        out.set("contact_filter",
                std::string(filter == "dprs" ? "linearised DPRS, roughness correlated across the width: (2 J1(ka)/(ka))^2"
                                             : "none"));
        out.set("track_position", track.position);
        out.set("roughness_source", rough.source);
        Eigen::MatrixXd rl(static_cast<Eigen::Index>(rough.bands.size()), 5);
        for (size_t k = 0; k < rough.bands.size(); ++k) {
            const contact::RoughnessBand& b = rough.bands[k];
            const double band_filter =
                filter == "dprs" ? contact::contact_filter_band(2 * M_PI / b.hi, 2 * M_PI / b.lo, hz.a) : 1.0;
            rl.row(static_cast<Eigen::Index>(k)) << b.wavelength, b.level_db, 10 * std::log10(band_filter), V / b.hi,
                V / b.lo;
        }
        out.set("roughness_bands", rl);
        out.set("roughness_bands_columns", std::string("wavelength_m level_db filter_db f_lo_hz f_hi_hz"));
        auto put_run = [&](const Run& r, const std::string& suffix) {
            out.set("freq_hz" + suffix, Eigen::MatrixXd(r.c.freq_hz));
            const char* names[3] = {"F", "vW", "vR"};
            for (int q = 0; q < 3; ++q) {
                out.set(std::string(names[q]) + "_re" + suffix, Eigen::MatrixXd(r.T.middleCols(2 * q, 2).real()));
                out.set(std::string(names[q]) + "_im" + suffix, Eigen::MatrixXd(r.T.middleCols(2 * q, 2).imag()));
                out.set(std::string("psd_") + names[q] + suffix, Eigen::MatrixXd(r.psd.middleCols(2 * q, 2)));
                Eigen::MatrixXd L(centres.size(), 2);
                for (Eigen::Index m = 0; m < centres.size(); ++m)
                    for (int j = 0; j < 2; ++j) L(m, j) = db(r.bands(m, 2 * q + j), q == 0 ? kForceRef : kVelocityRef);
                out.set(std::string("L_") + names[q] + suffix, L);
            }
        };
        put_run(rot, "");
        if (rest) put_run(*rest, "_static");
        out.set("band_hz", Eigen::MatrixXd(centres));
        Eigen::MatrixXd rb(centres.size(), 2);
        for (Eigen::Index m = 0; m < centres.size(); ++m)
            rb.row(m) << db(r_band(m, 0), kRoughnessRef), db(r_filtered(m, 0), kRoughnessRef);
        out.set("L_roughness", rb);
        ctx.write_container(out);
    });
}
