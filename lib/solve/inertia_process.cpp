#include "solve/inertia_process.hpp"

#include "core/errors.hpp"
#include "solve/sparse_inertia.hpp"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <new>
#include <string>
#include <sys/wait.h>
#include <unistd.h>

namespace ew::solve {
namespace {

// What the child sends: a fixed header, then `length` bytes of the error message.
enum class Outcome : int { Counted, Numerical, Usage, Data, OutOfMemory, Other };
struct Header {
    Outcome outcome = Outcome::Other;
    int count = 0;
    double seconds = 0;
    int length = 0;
};

bool write_all(int fd, const void* data, size_t n) {
    const char* p = static_cast<const char*>(data);
    while (n > 0) {
        const ssize_t w = ::write(fd, p, n);
        if (w < 0 && errno == EINTR) continue;
        if (w <= 0) return false;
        p += w;
        n -= static_cast<size_t>(w);
    }
    return true;
}

// Bytes read before end of file or an error.
size_t read_all(int fd, void* data, size_t n) {
    char* p = static_cast<char*>(data);
    size_t got = 0;
    while (got < n) {
        const ssize_t r = ::read(fd, p + got, n - got);
        if (r < 0 && errno == EINTR) continue;
        if (r <= 0) break;
        got += static_cast<size_t>(r);
    }
    return got;
}

[[noreturn]] void child(int fd, const io::SparseReal& K, const io::SparseReal& M, double shift) {
    Header h;
    std::string message;
    const auto t0 = std::chrono::steady_clock::now();
    try {
        const io::SparseReal A = K - shift * M;
        SparseInertia inertia;
        h.count = inertia.negatives(A);
        h.outcome = Outcome::Counted;
    } catch (const NumericalError& e) {
        h.outcome = Outcome::Numerical;
        message = e.what();
    } catch (const UsageError& e) {
        h.outcome = Outcome::Usage;
        message = e.what();
    } catch (const DataError& e) {
        h.outcome = Outcome::Data;
        message = e.what();
    } catch (const std::bad_alloc&) {
        h.outcome = Outcome::OutOfMemory;
    } catch (const std::exception& e) {
        h.outcome = Outcome::Other;
        message = e.what();
    }
    h.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    h.length = static_cast<int>(message.size());
    const bool ok = write_all(fd, &h, sizeof h) && write_all(fd, message.data(), message.size());
    // _exit: no atexit handlers, no flush of the stdio buffers copied from the parent.
    ::_exit(ok ? 0 : 1);
}

}  // namespace

InertiaProcess::InertiaProcess(const io::SparseReal& K, const io::SparseReal& M, double shift) {
    int fds[2];
    if (::pipe(fds) != 0) throw NumericalError(std::string("cannot start the Sturm count: pipe: ") + std::strerror(errno));
    const pid_t pid = ::fork();
    if (pid < 0) {
        const int e = errno;
        ::close(fds[0]);
        ::close(fds[1]);
        throw NumericalError(std::string("cannot start the Sturm count: fork: ") + std::strerror(e));
    }
    if (pid == 0) {
        ::close(fds[0]);
        child(fds[1], K, M, shift);
    }
    ::close(fds[1]);
    pid_ = pid;
    fd_ = fds[0];
}

InertiaProcess::~InertiaProcess() {
    if (fd_ >= 0) ::close(fd_);
    if (pid_ > 0) {
        ::kill(pid_, SIGKILL);
        int status = 0;
        while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
        }
    }
}

int InertiaProcess::wait() {
    if (pid_ <= 0) throw NumericalError("the Sturm count was already collected");
    Header h;
    const size_t got = read_all(fd_, &h, sizeof h);
    std::string message(got == sizeof h && h.length > 0 ? static_cast<size_t>(h.length) : 0, '\0');
    const bool complete = got == sizeof h && read_all(fd_, message.data(), message.size()) == message.size();
    ::close(fd_);
    fd_ = -1;
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    if (!complete) {
        if (WIFSIGNALED(status))
            throw NumericalError("the Sturm count's process was killed by signal " + std::to_string(WTERMSIG(status)) +
                                 (WTERMSIG(status) == SIGKILL ? " (out of memory?)" : ""));
        throw NumericalError("the Sturm count's process ended without a result (exit status " +
                             std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
    }
    seconds_ = h.seconds;
    switch (h.outcome) {
        case Outcome::Counted: return h.count;
        case Outcome::Numerical: throw NumericalError(message);
        case Outcome::Usage: throw UsageError(message);
        case Outcome::Data: throw DataError(message);
        case Outcome::OutOfMemory: throw std::bad_alloc();
        case Outcome::Other: break;
    }
    throw NumericalError("the Sturm count failed: " + message);
}

}  // namespace ew::solve
