// libFuzzer target: the key = value wheel file (geometry::parse_wheel over KeyValues).
#include "core/errors.hpp"
#include "geometry/builtin_wheel.hpp"

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    std::istringstream in(std::string(reinterpret_cast<const char*>(data), size));
    try {
        const ew::geometry::WheelDimensions d = ew::geometry::parse_wheel(in, "fuzz");
        // Accepted dimensions are finite and ordered (what wheel_profile builds on).
        if (!std::isfinite(d.nominal_radius) || !(d.hub_bore_radius < d.hub_outer_radius) ||
            !(d.hub_outer_radius < d.rim_inner_radius)) {
            std::fprintf(stderr, "parse_wheel accepted inconsistent dimensions\n");
            std::abort();
        }
    } catch (const ew::DataError&) {
    }
    return 0;
}
