// modes: non-rotating natural frequencies and mode shapes, labelled.
#include "analysis/axi_modes.hpp"
#include "cli/tool.hpp"
#include "io/container.hpp"
#include "models/axi_matrices.hpp"

using namespace ew;

int main(int argc, char** argv) {
    cli::Spec spec;
    spec.name = "modes";
    spec.purpose = "natural frequencies and mode shapes of the wheel at rest, labelled h / nc / family";
    spec.synopsis = "modes [-i MATRICES] [--fmax HZ] [--tsv] [-o FILE]";
    spec.description =
        "  Reads the matrices of `assemble` and solves K x = omega^2 M x for every harmonic h by\n"
        "  shift-invert Lanczos (Spectra) below --fmax; a Sturm count of K - omega_max^2 M proves\n"
        "  that no mode is missed. Each mode is labelled with its nodal diameters h, nodal circles\n"
        "  nc and family (axial, radial, circumferential, rigid). Modes with h >= 1 are double (the\n"
        "  two travelling waves +-h, or cos/sin standing waves): multiplicity 2.\n"
        "  Output: a 'modes' container, or with --tsv the columns mode freq_hz h nc family multiplicity.";
    spec.options = {
        {"fmax", 0, "HZ", "highest frequency of interest", "5000"},
        {"tsv", 0, "", "print a table instead of the container", ""},
    };
    spec.examples = {
        {"profile2mesh | assemble --harmonics 0:10 | modes --tsv", "the built-in wheel's modes below 5 kHz"},
        {"profile2mesh | assemble --harmonics 2:3 | modes --fmax 3000 -o wheel.modes.mat", "a few harmonics, to a file"},
    };
    return cli::run(argc, argv, spec, [&](cli::Context& ctx) {
        double fmax = ctx.args().real("fmax", 1.0, 1e6);
        io::MatFile in = ctx.read_container();
        io::expect_kind(in, "axi-matrices", ctx.input_name());
        models::AxiMatrices m = models::get_axi_matrices(in);
        analysis::AxiModes modes = analysis::axi_modes(m, fmax, ctx.threads());
        ctx.detail(std::to_string(modes.modes.size()) + " modes below " + ctx.args().str("fmax") + " Hz");
        if (ctx.args().flag("tsv")) {
            ctx.write_text(analysis::axi_modes_tsv(modes));
            return;
        }
        io::MatFile out = io::make_container("modes", "SI: Hz, m; X real form (see axi-matrices)", ctx.provenance(), &in);
        analysis::put_axi_modes(out, modes, m);
        ctx.write_container(out);
    });
}
