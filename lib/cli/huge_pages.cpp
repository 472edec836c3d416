#include "cli/huge_pages.hpp"

#include <cstdlib>
#include <fstream>
#include <string>
#include <unistd.h>

namespace ew::cli {
namespace {

constexpr const char* kTunable = "glibc.malloc.hugetlb";
constexpr const char* kDone = "EW_HUGE_PAGES_SET";

bool thp_usable() {
    std::ifstream f("/sys/kernel/mm/transparent_hugepage/enabled");
    std::string s;
    return std::getline(f, s) && s.find("[never]") == std::string::npos;
}

}  // namespace

void restart_with_huge_pages(char** argv) {
    const char* off = std::getenv("EW_HUGE_PAGES");
    if (off && std::string(off) == "0") return;
    if (std::getenv(kDone)) return;  // this is the restarted run
    const char* old = std::getenv("GLIBC_TUNABLES");
    const std::string tunables = old ? old : "";
    if (tunables.find(kTunable) != std::string::npos || !thp_usable()) return;
    const std::string set = (tunables.empty() ? "" : tunables + ":") + kTunable + "=1";
    if (setenv("GLIBC_TUNABLES", set.c_str(), 1) != 0 || setenv(kDone, "1", 1) != 0) return;
    execv("/proc/self/exe", argv);
    // Not restarted (no /proc, say): go on as we are, and leave the environment as it was.
    if (old) setenv("GLIBC_TUNABLES", old, 1);
    else unsetenv("GLIBC_TUNABLES");
    unsetenv(kDone);
}

}  // namespace ew::cli
