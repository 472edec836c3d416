#include "cli/malloc_settings.hpp"

#include <malloc.h>

namespace ew::cli {

void return_freed_blocks_at_once() {
    // Setting it fixes it (no dynamic raise); the trim threshold is fixed with it at glibc's
    // default, so that the heap's free top is returned too.
    mallopt(M_MMAP_THRESHOLD, 1 << 20);
}

}  // namespace ew::cli
