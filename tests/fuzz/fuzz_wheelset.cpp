// libFuzzer target: the key = value wheelset file (geometry::parse_wheelset over KeyValues).
#include "core/errors.hpp"
#include "geometry/wheelset.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
    try {
        const ew::geometry::WheelsetDimensions d = ew::geometry::parse_wheelset(in, "fuzz");
        const int n = d.discs.count;
        if (d.wheel.empty() || !(n == 0 || n == 2 || n == 3)) {
            std::fprintf(stderr, "parse_wheelset accepted an empty wheel name or %d discs\n", n);
            std::abort();
        }
    } catch (const ew::DataError&) {
    }
    return 0;
}
