// matdiff: do two containers agree within a tolerance? For scripted regression diffs.
#include "cli/tool.hpp"
#include "solve/memory_estimates.hpp"
#include "core/errors.hpp"
#include "io/mat_compare.hpp"

#include <limits>

int main(int argc, char** argv) {
    ew::cli::Spec spec;
    spec.name = "matdiff";
    spec.purpose = "compare two eulerwheel containers (MAT-files) within a tolerance";
    spec.synopsis = "matdiff A B [--rtol X] [--atol Y] [--ignore NAME,NAME] [--strict]";
    spec.description =
        "  Exit 0 if A and B have the same variables (order does not matter), of the same types\n"
        "  and sizes, with real and complex values within |a-b| <= atol + rtol*max(|a|,|b|)\n"
        "  elementwise, and equal integers and texts. NaN matches NaN; sparse matrices compare\n"
        "  by value (a missing entry is 0). Exit 1 if they differ, printing the first\n"
        "  differences on stdout as 'NAME(row,col): a vs b (abs .., rel ..)', 1-based.\n"
        "  The provenance variables tool, version, command and history are not compared unless\n"
        "  --strict. One of A, B may be '-' for stdin. Exit 3 if a file cannot be read.";
    spec.options = {
        {"rtol", 0, "X", "relative tolerance", "0", ew::cli::Range{0.0, 1.0}},
        {"atol", 0, "Y", "absolute tolerance", "0", ew::cli::Range{0.0, std::numeric_limits<double>::infinity()}},
        {"ignore", 0, "NAMES", "comma-separated variables not to compare", ""},
        {"strict", 0, "", "also compare the provenance variables", ""},
    };
    spec.examples = {
        {"profile2mesh -o a.mat && profile2mesh | matdiff a.mat -",
         "the mesher is deterministic: a file and a pipe agree exactly"},
    };
    spec.min_positional = 2;
    spec.max_positional = 2;
    spec.checks_containers = false;  // shows a file as it is
    spec.reads_input = false;
    std::function<int(ew::cli::Context&)> body = [](ew::cli::Context& ctx) {
        const auto& a = ctx.args();
        ew::io::CompareOptions opt;
        opt.rtol = a.real("rtol");
        opt.atol = a.real("atol");
        opt.strict = a.flag("strict");
        std::string list = a.str("ignore");
        for (std::size_t p = 0; !list.empty() && p <= list.size();) {
            std::size_t q = std::min(list.find(',', p), list.size());
            std::string n = list.substr(p, q - p);
            if (n.empty()) throw ew::UsageError("--ignore: empty name in '" + list + "'");
            opt.ignore.push_back(n);
            p = q + 1;
        }
        const auto& files = a.positional();
        if (files[0] == "-" && files[1] == "-") throw ew::UsageError("only one of the two files can be '-' (stdin)");
        // The second file is read (and checked, variable by variable) beside the first.
        ew::io::MatFile fa = ctx.read_container_file(files[0]);
        const ew::MemoryBudget::Hold held = ctx.memory_budget().hold(ew::solve::container_bytes(fa), files[0] + " read");
        ew::io::MatFile fb = ctx.read_container_file(files[1]);
        ew::io::CompareReport r = ew::io::compare(fa, fb, opt);
        if (r.equal()) {
            ctx.detail("files agree");
            return 0;
        }
        std::string out;
        for (const std::string& l : r.lines) out += l + "\n";
        ctx.write_text(out);
        ctx.detail(std::to_string(r.differences) + " differences");
        return 1;
    };
    return ew::cli::run(argc, argv, spec, body);
}
