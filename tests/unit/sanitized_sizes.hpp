// Smaller meshes for a few long unit tests under the sanitizers. scripts/test-sanitized sets
// EW_SANITIZED_SIZES=1: the sanitizers look for bad accesses, leaks and undefined behaviour,
// which a smaller mesh exercises on the same code paths at a fraction of the 5-12x cost of
// instrumented code. Every assertion still runs and holds there (the reduced sizes are
// chosen so that they do); the full sizes run in the normal suite (ctest on build/), so no
// check is lost overall. The list and the measured times: docs/verification.md §32.
#pragma once
#include <cstdlib>
#include <cstring>

namespace ew::test {

inline bool sanitized_sizes() {
    const char* v = std::getenv("EW_SANITIZED_SIZES");
    return v && std::strcmp(v, "1") == 0;
}

}  // namespace ew::test
