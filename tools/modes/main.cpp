// modes: non-rotating natural frequencies and mode shapes, labelled.
#include "analysis/verbs.hpp"
#include "core/errors.hpp"
#include "cli/backend.hpp"
#include "cli/malloc_settings.hpp"
#include "cli/tool.hpp"
#include "io/container.hpp"
#include "models/model.hpp"
#include "solve/memory_estimates.hpp"

using namespace ew;

int main(int argc, char** argv) {
    cli::Spec spec;
    spec.name = "modes";
    spec.purpose = "natural frequencies and mode shapes of the wheel at rest, labelled h / nc / family";
    spec.synopsis = "modes [-i MATRICES] [--fmax HZ] [--tsv] [-o FILE]";
    spec.description =
        "  Reads the matrices of `assemble` (axi or fe3d) and solves K x = omega^2 M x below --fmax\n"
        "  by shift-invert Lanczos (Spectra); a Sturm count of K - omega_max^2 M (the negative\n"
        "  pivots of its LDL^T) proves that no mode is missed. Each mode is labelled with its nodal\n"
        "  diameters h, nodal circles nc and family (axial, radial, circumferential, rigid; on a\n"
        "  wheelset also axle-bending, axle-torsion, axle-extension, brake-disc, and a 'wheels'\n"
        "  column: symmetric / antisymmetric about the mid-plane).\n"
        "  axi: every harmonic h; modes with h >= 1 are double (the two travelling waves +-h, or\n"
        "  cos/sin standing waves): one row, multiplicity 2.\n"
        "  fe3d: one row per 3-D mode; h is the dominant circumferential harmonic of the shape,\n"
        "  the two modes of a degenerate pair have multiplicity 2 and name each other in 'pair';\n"
        "  h_fraction is the share of the kinetic energy in harmonic h (1 for a perfect wheel).\n"
        "  Output: a 'modes' container, or with --tsv the columns mode freq_hz h nc family multiplicity\n"
        "  (fe3d: then pair h_fraction).\n"
        "  --backend slepc (fe3d, --fmax): the same modes, container and certificate from the distributed\n"
        "  PETSc/SLEPc solver, run as `mpirun -np N modes --backend slepc ...` (docs/distributed.md).";
    spec.options = {
        {"fmax", 0, "HZ", "highest frequency of interest", "5000", cli::Range{1.0, 1e6}},
        {"count", 'n', "N", "the first N modes instead (axi: of every harmonic), still Sturm-checked", "",
         cli::Range{1, 100000}},
        {"tsv", 0, "", "print a table instead of the container", ""},
        cli::backend_option(),
    };
    spec.examples = {
        {"profile2mesh | assemble --harmonics 0:10 | modes --tsv", "the built-in wheel's modes below 5 kHz"},
        {"profile2mesh | assemble --harmonics 2:3 | modes --fmax 3000 -o wheel.modes.mat", "a few harmonics, to a file"},
        {"profile2mesh | assemble --harmonics 0:3 | modes -n 4 --tsv", "the first 4 modes of each harmonic"},
        {"profile2mesh --size 40 | extrude3d --sectors 24 | assemble --model fe3d | modes --fmax 3000 --tsv",
         "the 3-D model (coarse, for a quick look)"},
    };
    cli::return_freed_blocks_at_once();  // its --max-memory bounds the process tree
    return cli::run(argc, argv, spec, [&](cli::Context& ctx) {
        cli::exec_backend_if_asked(ctx.args(), "modes", argc, argv);
        double fmax = ctx.args().real("fmax");
        if (ctx.args().given("count") && ctx.args().given("fmax")) throw UsageError("give --fmax or --count, not both");
        const int count = ctx.args().given("count") ? static_cast<int>(ctx.args().integer("count")) : 0;
        if (!ctx.args().flag("tsv")) ctx.check_container_output();
        io::MatFile in = ctx.read_container();
        // The matrices are held twice while they are taken out of the container, then once
        // for the whole solve; the factorisations and the Lanczos basis are checked by the
        // solvers from their symbolic analyses (solve/sparse_cholesky, sparse_inertia, sym_modes).
        const double matrices = solve::container_bytes(in);
        const std::string advice = "use a coarser mesh (--size, --sectors) or fewer harmonics";
        ctx.memory_budget().require({{"matrices read", matrices}, {"their copy", matrices}}, advice);
        const MemoryBudget::Hold held = ctx.memory_budget().hold(matrices, "matrices");
        const models::Model model = models::model_of(in, {models::Model::Axi, models::Model::Fe3d}, ctx.input_name());
        const models::Matrices m = models::read_matrices(in, model);
        io::MatFile out = io::make_container("modes", analysis::modes_units(model), ctx.provenance(), &in);
        in = io::MatFile();  // the matrices are in m now: keep one copy at 3-D size
        const analysis::ModesResult modes = analysis::modes(m, fmax, ctx.threads(), count);
        ctx.detail(analysis::modes_summary(modes));
        if (const auto* s = std::get_if<analysis::Fe3dModes>(&modes); s && s->times.block_fallback)
            ctx.warn(
                "block Lanczos did not converge: the modes are from Spectra's restarted Lanczos after it (the "
                "same Sturm count certifies them)");
        if (ctx.args().flag("tsv")) {
            ctx.write_text(analysis::modes_tsv(modes));
            return;
        }
        analysis::put_modes(out, modes, m);
        ctx.write_container(out);
    });
}
