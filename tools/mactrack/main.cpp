// mactrack: follows the branches of a Campbell diagram by MAC, reports close approaches.
#include "analysis/tracking.hpp"
#include "cli/tool.hpp"
#include "core/errors.hpp"
#include "io/container.hpp"

using namespace ew;

int main(int argc, char** argv) {
    cli::Spec spec;
    spec.name = "mactrack";
    spec.purpose = "follow Campbell branches by MAC; tell crossings from veering";
    spec.synopsis = "mactrack [-i CAMPBELL] [--tsv | --events] [--mac-min X] [--gap X] [-o FILE]";
    spec.description =
        "  Continues each branch from one speed to the next by a one-to-one (Hungarian) assignment on the\n"
        "  mass-weighted MAC, within a harmonic and a direction. A match below --mac-min ends a track.\n"
        "  Where two tracks of the same h and direction come within --gap (relative) of each other, the\n"
        "  event is reported: 'crossing' (frequencies swap, shapes persist), 'veering' (shapes exchange),\n"
        "  'approach' (neither); 'resolved' says whether the speed samples resolve it.\n"
        "  --tsv: track speed_kmh freq_hz h direction mac nc family;  --events: the events table.";
    spec.options = {
        {"tsv", 0, "", "print the tracks as a table", ""},
        {"events", 0, "", "print the close approaches as a table", ""},
        {"mac-min", 0, "X", "lowest MAC that continues a track", "0.5"},
        {"gap", 0, "X", "relative frequency gap that counts as a close approach", "0.02"},
    };
    spec.examples = {
        {"profile2mesh | assemble --harmonics 0:5 | campbell --speed 0:300:25 | mactrack --tsv", "tracked branches"},
        {"profile2mesh | assemble | campbell --speed 0:300:10 | mactrack --events", "close approaches"},
    };
    return cli::run(argc, argv, spec, [&](cli::Context& ctx) {
        const auto& a = ctx.args();
        if (a.flag("tsv") && a.flag("events")) throw UsageError("give --tsv or --events, not both");
        double mac_min = a.real("mac-min", 0.0, 1.0);
        double gap = a.real("gap", 0.0, 1.0);
        io::MatFile in = ctx.read_container();
        io::expect_kind(in, "campbell", ctx.input_name());
        analysis::CampbellResult r = analysis::get_campbell(in);
        if (!in.has("X")) throw DataError(ctx.input_name() + ": the campbell file has no mode shapes (made with --no-vectors)");
        const io::SparseReal& M = in.sparse("M");
        analysis::Tracking t = analysis::track_campbell(r, M, mac_min, gap);
        ctx.detail(std::to_string(t.tracks.size()) + " tracks, " + std::to_string(t.events.size()) + " close approaches");
        if (a.flag("tsv")) {
            ctx.write_text(analysis::tracks_tsv(t, r));
        } else if (a.flag("events")) {
            ctx.write_text(analysis::events_tsv(t, r));
        } else {
            io::MatFile out = io::make_container("tracks", "SI: Hz, km/h", ctx.provenance(), &in);
            analysis::put_tracking(out, t, r);
            ctx.write_container(out);
        }
    });
}
