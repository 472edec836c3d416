#include "core/memory.hpp"

#include <cstdio>
#include <fstream>
#include <sstream>

namespace ew {

std::uint64_t available_memory_bytes() {
    std::ifstream in("/proc/meminfo");
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind("MemAvailable:", 0) != 0) continue;
        std::istringstream s(line.substr(13));
        std::uint64_t kb = 0;
        if (s >> kb) return kb * 1024;
    }
    return 0;
}

std::string format_bytes(double bytes) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.1f GB", bytes / 1e9);
    return buf;
}

}  // namespace ew
