#include "core/paths.hpp"

#include <cstdlib>
#include <filesystem>

namespace fs = std::filesystem;

namespace ew {

std::string share_dir() {
    if (const char* env = std::getenv("EULERWHEEL_SHARE"); env && *env) return env;
    std::error_code ec;
    fs::path exe = fs::read_symlink("/proc/self/exe", ec);
    if (!ec) {
        fs::path installed = exe.parent_path().parent_path() / EW_INSTALL_SHARE_REL;
        if (fs::exists(installed / "wheels", ec)) return installed.string();
    }
    return EW_SOURCE_SHARE_DIR;
}

}  // namespace ew
