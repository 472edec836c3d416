// libFuzzer target: the MAT v5 container reader (io::read_mat) on arbitrary bytes.
//
// Beyond "no crash": whatever it accepts must survive write_mat -> read_mat with the same
// lossless dump, since every tool re-writes what it read.
#include "core/errors.hpp"
#include "io/mat_text.hpp"
#include "io/matfile.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
    ew::io::MatFile f;
    try {
        f = ew::io::read_mat(in, "fuzz");
    } catch (const ew::DataError&) {
        return 0;  // refused with a message: the expected outcome for most inputs
    }
    const std::string before = ew::io::dump_text(f);
    (void)ew::io::summary_text(f);
    std::ostringstream out;
    try {
        ew::io::write_mat(out, f);
    } catch (const ew::UsageError&) {
        return 0;  // a name MATLAB could not write (read_mat accepts any printable name)
    }
    std::istringstream again(out.str());
    const std::string after = ew::io::dump_text(ew::io::read_mat(again, "fuzz(rewritten)"));
    if (after != before) {
        std::fprintf(stderr, "round trip changed the content:\n--- read\n%s\n--- re-read\n%s\n", before.c_str(),
                     after.c_str());
        std::abort();
    }
    return 0;
}
