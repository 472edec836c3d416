// libFuzzer target: the user's 2-D wheel profile (geometry::parse_profile), in both units.
//
// An accepted profile must satisfy what validate() promises the mesher: at least three
// vertices, counter-clockwise (positive area), r >= 0, the named indices in range.
#include "core/errors.hpp"
#include "geometry/profile.hpp"

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <string>

namespace {

void check(bool ok, const char* what) {
    if (!ok) {
        std::fprintf(stderr, "accepted profile breaks its contract: %s\n", what);
        std::abort();
    }
}

void parse(const std::string& text, ew::geometry::LengthUnit units) {
    std::istringstream in(text);
    ew::geometry::ParseOptions opt;
    opt.units = units;
    std::vector<std::string> notes;
    ew::geometry::Profile p;
    try {
        p = ew::geometry::parse_profile(in, "fuzz", opt, &notes);
    } catch (const ew::DataError&) {
        return;
    }
    const int n = p.size();
    check(n >= 3, "fewer than 3 vertices");
    check(p.fixed.size() == p.vertices.size() && p.line.size() == p.vertices.size(), "per-vertex arrays differ in size");
    check(p.area() > 0, "area not positive");
    for (const auto& v : p.vertices) check(v.r >= 0, "negative r");
    check(p.contact >= 0 && p.contact < n, "contact index out of range");
    check(p.tread_first >= 0 && p.tread_first < n && p.tread_last >= 0 && p.tread_last < n, "tread out of range");
    check(p.R0() > 0, "contact radius not positive");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    parse(text, ew::geometry::LengthUnit::mm);
    parse(text, ew::geometry::LengthUnit::m);
    return 0;
}
