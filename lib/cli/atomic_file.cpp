#include "cli/atomic_file.hpp"

#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstring>
#include <fcntl.h>
#include <sys/stat.h>
#include <stdexcept>
#include <unistd.h>

namespace ew::cli {
namespace {

// The temporary being written, so that SIGINT/SIGTERM can remove it before dying.
char g_temp_path[4096];
std::atomic<bool> g_temp_active{false};

extern "C" void remove_temp_and_die(int sig) {
    if (g_temp_active.load()) unlink(g_temp_path);
    std::signal(sig, SIG_DFL);
    std::raise(sig);
}

void install_handlers_once() {
    static bool done = false;
    if (done) return;
    done = true;
    std::signal(SIGINT, remove_temp_and_die);
    std::signal(SIGTERM, remove_temp_and_die);
    std::signal(SIGHUP, remove_temp_and_die);
}

std::string reason() { return std::strerror(errno); }

// Devices and pipes (-o /dev/null, -o /dev/stdout, a FIFO) cannot be replaced by a
// rename, and must not be: write to them in place.
bool is_special_file(const std::string& path) {
    struct stat st;
    return stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode);
}

void write_in_place(const std::string& path, const std::string& bytes) {
    int fd = ::open(path.c_str(), O_WRONLY);
    if (fd < 0) throw std::runtime_error("cannot write " + path + ": " + reason());
    const char* p = bytes.data();
    size_t left = bytes.size();
    while (left > 0) {
        ssize_t n = ::write(fd, p, left);
        if (n < 0 && errno == EINTR) continue;
        if (n < 0) {
            std::string why = reason();
            close(fd);
            throw std::runtime_error("cannot write " + path + ": " + why);
        }
        p += n;
        left -= static_cast<size_t>(n);
    }
    close(fd);
}

}  // namespace

void write_file_atomically(const std::string& path, const std::string& bytes) {
    if (is_special_file(path)) {
        write_in_place(path, bytes);
        return;
    }
    install_handlers_once();
    std::string tmpl = path + ".tmp.XXXXXX";
    if (tmpl.size() >= sizeof(g_temp_path)) throw std::runtime_error("output path too long: " + path);
    std::strcpy(g_temp_path, tmpl.c_str());
    int fd = mkstemp(g_temp_path);
    if (fd < 0) throw std::runtime_error("cannot write " + path + ": " + reason());
    g_temp_active = true;
    auto fail = [&](const std::string& what) {
        std::string why = reason();
        close(fd);
        unlink(g_temp_path);
        g_temp_active = false;
        throw std::runtime_error("cannot " + what + " " + path + ": " + why);
    };
    const char* p = bytes.data();
    size_t left = bytes.size();
    while (left > 0) {
        ssize_t n = ::write(fd, p, left);
        if (n < 0) {
            if (errno == EINTR) continue;
            fail("write");
        }
        p += n;
        left -= static_cast<size_t>(n);
    }
    // Same permissions a plain open() would give (mkstemp makes it 0600).
    mode_t mask = umask(0);
    umask(mask);
    fchmod(fd, 0666 & ~mask);
    if (close(fd) != 0) fail("close");
    if (rename(g_temp_path, path.c_str()) != 0) {
        std::string why = reason();
        unlink(g_temp_path);
        g_temp_active = false;
        throw std::runtime_error("cannot write " + path + ": " + why);
    }
    g_temp_active = false;
}

}  // namespace ew::cli
