// orbits: the ellipse a point fixed in space runs over in one cycle of each root (paper Fig. 8).
#include "analysis/orbit.hpp"
#include "cli/ranges.hpp"
#include "cli/tool.hpp"
#include "solve/memory_estimates.hpp"
#include "core/errors.hpp"
#include "io/container.hpp"

#include <cmath>
#include <sstream>

using namespace ew;

int main(int argc, char** argv) {
    cli::Spec spec;
    spec.name = "orbits";
    spec.purpose = "modal orbits (ellipses) of a point fixed in space, per Campbell root";
    spec.synopsis =
        "orbits [-i CAMPBELL|TRACKS] (--track N | --roots LIST) [--point z,r,theta] [--tsv | --curves] [-o FILE]";
    spec.description =
        "  A root q(t) = Re(x exp(-i w t)) moves a point P fixed in space (the contact point does not turn\n"
        "  with the wheel) over an ellipse once per cycle. For each root selected: its semi-axes, the unit\n"
        "  major axis and the normal of its plane in cylindrical components at P (radial, tangential,\n"
        "  axial), the major axis's angle in the radial-axial plane (atan2(major_r, major_z), folded to\n"
        "  (-90, 90]; \"-\" for a tangential axis, where it is undefined) and the sense: +1 if P runs\n"
        "  counter-clockwise about the normal (right-hand rule), the normal pointing along + its\n"
        "  dominant axis; -1 clockwise; 0 for a line. Axis and normal\n"
        "  are signed so that their largest component is positive. Every root is scaled to x^H M x = 1\n"
        "  (1 kg: the semi-axes are in m per sqrt(kg)), so that orbits at different speeds compare.\n"
        "  Input: a campbell container of model fe3d, modal or axi (Model 3: section field times\n"
        "  exp(i h theta); in --frame rotating the point turns with the wheel), or a tracks container\n"
        "  of mactrack (--track N: the roots of track N).\n"
        "  A rotating-frame root of fe3d or modal is seen at P fixed in space as a sum of ellipses, one\n"
        "  per signed harmonic h of its field on P's ring of nodes, at |omega + h Omega|: one row per\n"
        "  root and harmonic whose share of P's mean square is at least 1e-6, largest first, with the\n"
        "  columns harmonic weight fixed_freq_hz fixed_direction after direction (and the same\n"
        "  variables in the container; --curves: each term at its fixed_freq_hz). P must be a node.\n"
        "  --roots takes 1-based campbell root numbers (the rows of campbell --tsv): 3,7,12 or 3:12.\n"
        "  Point: default the nominal contact point (the contact circle's first node, theta = 0);\n"
        "  --point z,r,theta (m, m, deg) is interpolated with the element's shape functions, or taken at\n"
        "  the nearest point of the mesh if just off it; farther than one element size from every node\n"
        "  is an error. -v says where the point fell.\n"
        "  --tsv: root track speed_kmh freq_hz h direction semi_major_m semi_minor_m major_r major_t\n"
        "  major_z angle_rz_deg normal_r normal_t normal_z sense.  --curves: the sampled orbits (one block\n"
        "  per root, --samples points; root speed_kmh freq_hz k phase_deg u_r u_t u_z) for\n"
        "  share/eulerwheel/gnuplot/orbits.gp. Otherwise an 'orbits' container with both.";
    spec.options = {
        {"roots", 0, "LIST", "campbell root numbers (1-based): 3,7,12 or 3:12", ""},
        {"track", 0, "N", "the roots of track N of a tracks container", "", cli::Range{1, 1000000000}},
        {"point", 0, "z,r,theta", "point fixed in space [m, m, deg]", "the nominal contact point"},
        {"tsv", 0, "", "print the table of orbits", ""},
        {"curves", 0, "", "print the sampled orbits for plotting", ""},
        {"samples", 0, "N", "points per orbit (closed: the last is the first)", "73", cli::Range{3, 100000}},
    };
    spec.examples = {
        {"profile2mesh | assemble --harmonics 2 | campbell --speed 0:300:100 --fmax 1000 | orbits --roots 1:8 --tsv",
         "orbits of the 2-diameter roots (Model 3) at the contact point"},
        {"profile2mesh --size 40 | extrude3d --sectors 24 | assemble --model fe3d | campbell --speed 300 --fmax 600 "
         "--no-sturm | "
         "orbits --roots 7:8 --point 0.07,0.4265,90 --tsv",
         "3-D model (coarse): the 2-diameter pair at 300 km/h, at the taping line 90 degrees round"},
    };
    return cli::run(argc, argv, spec, [&](cli::Context& ctx) {
        const auto& a = ctx.args();
        if (a.given("track") == a.given("roots")) throw UsageError("give --track N or --roots LIST (one of them)");
        if (a.flag("tsv") && a.flag("curves")) throw UsageError("give --tsv or --curves, not both");
        const int samples = static_cast<int>(a.integer("samples"));
        analysis::OrbitSelection sel;
        if (a.given("track")) sel.track = static_cast<int>(a.integer("track"));
        else sel.roots = cli::parse_int_list(a.str("roots"), "roots", 1, 1000000000);
        if (a.given("point")) sel.point = cli::parse_point_zrt(a.str("point"), "point");
        if (!a.flag("tsv") && !a.flag("curves")) ctx.check_container_output();
        io::MatFile in = ctx.read_container();
        const std::string kind = io::expect_kind_of(in, {"campbell", "tracks"}, ctx.input_name());
        if (sel.track > 0 && kind != "tracks" && !in.has("root_track"))
            throw DataError(ctx.input_name() + ": not a tracks file (a " + kind + "): run mactrack first");
        // A campbell container without its model is cut short: say so (the missing variable).
        if (kind == "campbell" && !in.has("model")) (void)in.text("model");
        // Every tracks container holds the roots it tracked (analysis/tracks.hpp); one of an
        // older mactrack held a Model 3 diagram's pairing only.
        if (kind == "tracks" && (!in.has("model") || !in.has("root_track")))
            throw DataError(ctx.input_name() +
                            ": these tracks hold no roots (made by an older mactrack): run mactrack "
                            "again on the campbell file");
        {
            // The orbits read the shapes in place; each orbit's curve is `samples` points of 3
            // complex components, text or container (about 200 B a point as a table).
            const double roots = sel.track > 0 ? static_cast<double>(in.ints("root_track").data.size())
                                               : static_cast<double>(sel.roots.size());
            ctx.memory_budget().require(
                {{"container read", solve::container_bytes(in)}, {"orbit curves", 250.0 * roots * samples}},
                "ask for fewer --roots or --samples");
        }
        analysis::OrbitSet s = analysis::campbell_orbits(in, sel);
        ctx.detail(mesh::describe(s.point));
        ctx.detail(std::to_string(s.roots.size()) + " orbits, model " + s.model + ", " + s.frame + " frame");
        if (a.flag("tsv")) {
            ctx.write_text(analysis::orbits_tsv(s));
        } else if (a.flag("curves")) {
            ctx.write_text(analysis::orbit_curves_tsv(s, samples));
        } else {
            io::MatFile out = io::make_container("orbits", "SI: m per sqrt(kg), Hz, km/h, deg", ctx.provenance(), &in);
            analysis::put_orbits(out, s, samples);
            ctx.write_container(out);
        }
    });
}
