// libFuzzer target: the text dump reader (io::parse_dump, `matdiff`/`matinfo` text form).
//
// What it accepts must dump back to text that parses to the same dump (dump is the
// normal form of a container).
#include "core/errors.hpp"
#include "io/mat_text.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
    ew::io::MatFile f;
    try {
        f = ew::io::parse_dump(in, "fuzz");
    } catch (const ew::DataError&) {
        return 0;
    }
    const std::string once = ew::io::dump_text(f);
    std::istringstream again(once);
    const std::string twice = ew::io::dump_text(ew::io::parse_dump(again, "fuzz(dumped)"));
    if (twice != once) {
        std::fprintf(stderr, "dump is not a fixed point:\n--- first\n%s\n--- second\n%s\n", once.c_str(), twice.c_str());
        std::abort();
    }
    return 0;
}
