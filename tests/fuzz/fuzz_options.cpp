// libFuzzer target: the tool driver's argument parsing (cli::run with a representative
// Spec) and the option-value readers the tools call on what it returns (numbers, choices,
// ranges, lists, points). The input is argv, one argument per line.
//
// The body stands in for a tool's: it reads the values as tools do and never touches
// stdin/stdout, so nothing but parsing runs. Exit codes are checked against the driver's
// contract: 0 (ok, --help, --version) or 2 (usage error); never a crash or anything else.
#include "cli/ranges.hpp"
#include "cli/tool.hpp"
#include "core/errors.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace {

// Swallows what is written, without keeping it (a long run would grow a stringstream).
struct NullBuffer : std::streambuf {
    int overflow(int c) override { return traits_type::not_eof(c); }
    std::streamsize xsputn(const char*, std::streamsize n) override { return n; }
};

ew::cli::Spec make_spec() {
    ew::cli::Spec s;
    s.name = "fuzztool";
    s.purpose = "stands for every tool's option parsing";
    s.synopsis = "fuzztool [-i FILE] [--speed A:B:STEP] [FILE...]";
    s.options = {
        {"speed", 0, "A:B:STEP", "vehicle speeds [km/h]", "0:300:5"},
        {"fmax", 0, "HZ", "highest frequency", "5000"},
        {"size", 'n', "MM", "element size", "10"},
        {"sectors", 's', "N", "sectors", "48"},
        {"frame", 0, "fixed|rotating", "frame", "fixed"},
        {"harmonics", 0, "LIST", "harmonics", "0:10"},
        {"point", 0, "Z,R,THETA", "a point fixed in space", "0,0.4,0"},
        {"tsv", 't', "", "print a table", ""},
        {"full", 0, "", "a flag", ""},
    };
    s.min_positional = 0;
    s.max_positional = 2;
    return s;
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    setenv("EW_HUGE_PAGES", "0", 1);  // run() must not re-exec the fuzzer
    // --help/--version and the usage messages go to std::cout/std::cerr: silence the
    // streams, not the descriptors (the sanitizers report on fd 2).
    static NullBuffer sink;
    std::cout.rdbuf(&sink);
    std::cerr.rdbuf(&sink);
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const ew::cli::Spec spec = make_spec();
    std::vector<std::string> words{"fuzztool"};
    std::string w;
    for (std::size_t k = 0; k < size; ++k) {
        if (data[k] == '\n') {
            words.push_back(w);
            w.clear();
        } else {
            w += static_cast<char>(data[k]);
        }
    }
    if (!w.empty()) words.push_back(w);
    if (words.size() > 64) return -1;  // not interesting, and keeps runs short
    std::vector<char*> argv;
    for (auto& x : words) argv.push_back(x.data());
    argv.push_back(nullptr);

    const int rc = ew::cli::run(static_cast<int>(words.size()), argv.data(), spec, [](ew::cli::Context& ctx) {
        const auto& a = ctx.args();
        (void)a.real("fmax", 1.0, 1e6);
        (void)a.integer("sectors", 3, 100000);
        (void)a.real("size", 0.1, 1000);
        (void)a.choice("frame", {"fixed", "rotating"});
        (void)ew::cli::parse_real_range(a.str("speed"), "speed");
        (void)ew::cli::parse_int_list(a.str("harmonics"), "harmonics", 0, 10000);
        (void)ew::cli::parse_point_zrt(a.str("point"), "point");
        (void)ctx.input_name();
        (void)ctx.provenance();
    });
    if (rc != 0 && rc != 2) {
        std::fprintf(stderr, "option parsing ended with exit code %d (expected 0 or 2)\n", rc);
        std::abort();
    }
    return 0;
}
