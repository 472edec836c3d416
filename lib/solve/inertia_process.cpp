#include "solve/inertia_process.hpp"

#include "core/errors.hpp"
#include "solve/sparse_inertia.hpp"

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <new>
#include <string>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

namespace ew::solve {
namespace {

// What the child sends: a fixed header, then `length` bytes of the error message.
// Two messages: Analysed (with the bytes) after the analysis, then Counted; either may be
// replaced by an error, which ends the exchange.
enum class Outcome : int { Analysed, Counted, Numerical, Usage, Data, OutOfMemory, Other };
struct Header {
    Outcome outcome = Outcome::Other;
    int count = 0;
    double seconds = 0;
    double bytes = 0;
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

[[noreturn]] void child(int fd, int go, const io::SparseReal& K, const io::SparseReal& M, double shift) {
    Header h;
    std::string message;
    const auto t0 = std::chrono::steady_clock::now();
    bool ok = true;
    try {
        SparseInertia inertia;
        {
            // Freed once MUMPS has its copy: only that copy lives through the factorisation.
            const io::SparseReal A = K - shift * M;
            h.bytes = inertia.analyze(A) + SparseInertia::input_bytes(A);
        }
        h.outcome = Outcome::Analysed;
        ok = write_all(fd, &h, sizeof h);
        char c = 0;
        // The parent's answer: a byte to go on; end of file (it refused, or ended) to stop.
        if (!ok || read_all(go, &c, 1) != 1) ::_exit(0);
        h.count = inertia.negatives_of_analysed();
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
    ok = ok && write_all(fd, &h, sizeof h) && write_all(fd, message.data(), message.size());
    // _exit: no atexit handlers, no flush of the stdio buffers copied from the parent.
    ::_exit(ok ? 0 : 1);
}

}  // namespace

InertiaProcess::InertiaProcess(const io::SparseReal& K, const io::SparseReal& M, double shift) {
    // The answer goes through a socket, so that sending it to a child that died (killed for
    // memory) is an error (MSG_NOSIGNAL) and not a SIGPIPE that ends this process unsaid.
    int fds[2], gos[2];
    if (::pipe(fds) != 0) throw NumericalError(std::string("cannot start the Sturm count: pipe: ") + std::strerror(errno));
    if (::socketpair(AF_UNIX, SOCK_STREAM, 0, gos) != 0) {
        const int e = errno;
        ::close(fds[0]);
        ::close(fds[1]);
        throw NumericalError(std::string("cannot start the Sturm count: socketpair: ") + std::strerror(e));
    }
    const pid_t pid = ::fork();
    if (pid < 0) {
        const int e = errno;
        for (int f : {fds[0], fds[1], gos[0], gos[1]}) ::close(f);
        throw NumericalError(std::string("cannot start the Sturm count: fork: ") + std::strerror(e));
    }
    if (pid == 0) {
        ::close(fds[0]);
        ::close(gos[1]);
        child(fds[1], gos[0], K, M, shift);
    }
    ::close(fds[1]);
    ::close(gos[0]);
    pid_ = pid;
    fd_ = fds[0];
    go_ = gos[1];
}

InertiaProcess::~InertiaProcess() {
    if (go_ >= 0) ::close(go_);
    if (fd_ >= 0) ::close(fd_);
    if (pid_ > 0) {
        ::kill(pid_, SIGKILL);
        int status = 0;
        while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
        }
    }
}

namespace {
// The child's error (or its end without one) as the exception of its kind; the child is reaped.
[[noreturn]] void child_failed(const Header& h, bool complete, const std::string& message, int status) {
    if (!complete) {
        if (WIFSIGNALED(status))
            throw NumericalError("the Sturm count's process was killed by signal " + std::to_string(WTERMSIG(status)) +
                                 (WTERMSIG(status) == SIGKILL ? " (out of memory?)" : ""));
        throw NumericalError("the Sturm count's process ended without a result (exit status " +
                             std::to_string(WIFEXITED(status) ? WEXITSTATUS(status) : -1) + ")");
    }
    switch (h.outcome) {
        case Outcome::Numerical: throw NumericalError(message);
        case Outcome::Usage: throw UsageError(message);
        case Outcome::Data: throw DataError(message);
        case Outcome::OutOfMemory: throw std::bad_alloc();
        default: break;
    }
    throw NumericalError("the Sturm count failed: " + message);
}

// One message of the child: its header and error text; false if it ended before sending all.
bool receive(int fd, Header& h, std::string& message) {
    const size_t got = read_all(fd, &h, sizeof h);
    if (got != sizeof h) return false;
    message.assign(h.length > 0 ? static_cast<size_t>(h.length) : 0, '\0');
    return read_all(fd, message.data(), message.size()) == message.size();
}
}  // namespace

double InertiaProcess::factorisation_bytes() {
    if (pid_ <= 0 || estimated_) throw NumericalError("the Sturm count's estimate was already collected");
    Header h;
    std::string message;
    const bool complete = receive(fd_, h, message);
    if (complete && h.outcome == Outcome::Analysed) {
        estimated_ = true;
        return h.bytes;
    }
    child_failed(h, complete, message, finish(h.seconds));
}

void InertiaProcess::proceed() {
    if (!estimated_ || go_ < 0) throw NumericalError("the Sturm count was let go before its estimate");
    const char c = 1;
    const bool sent = ::send(go_, &c, 1, MSG_NOSIGNAL) == 1;
    ::close(go_);
    go_ = -1;
    if (!sent) throw NumericalError(std::string("the Sturm count's process cannot be reached: ") + std::strerror(errno));
}

int InertiaProcess::wait() {
    if (pid_ <= 0) throw NumericalError("the Sturm count was already collected");
    if (!estimated_) factorisation_bytes();
    if (go_ >= 0) proceed();
    Header h;
    std::string message;
    const bool complete = receive(fd_, h, message);
    const int status = finish(h.seconds);
    if (complete && h.outcome == Outcome::Counted) return h.count;
    child_failed(h, complete, message, status);
}

int InertiaProcess::finish(double seconds) {
    ::close(fd_);
    fd_ = -1;
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {
    }
    pid_ = -1;
    seconds_ = seconds;
    return status;
}

}  // namespace ew::solve
