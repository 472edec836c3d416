// The Sturm count of a large model made in a child process, on the other core, while the
// caller factorises the Lanczos shift (solve/sym_modes.cpp, CountRun::Beside). A process,
// not a thread: Debian's serial OpenBLAS, which MUMPS and CHOLMOD both call, is not safe to
// call from two threads at once (solve/blas_guard.hpp), and a forked child has its own copy
// of its buffers. The child reads the matrices copy-on-write and sends back one integer, or
// its error. Start one only from a single-threaded stage of a serial tool: fork copies the
// calling thread alone (a lock another thread held would stay locked in the child), and an
// MPI process must not fork.
#pragma once
#include "io/matfile.hpp"

namespace ew::solve {

class InertiaProcess {
public:
    // Starts counting the negative eigenvalues of K - shift M (SparseInertia, MUMPS' LDL^T).
    InertiaProcess(const io::SparseReal& K, const io::SparseReal& M, double shift);
    ~InertiaProcess();  // a child still running (an exception unwinding) is killed and reaped
    InertiaProcess(const InertiaProcess&) = delete;
    InertiaProcess& operator=(const InertiaProcess&) = delete;

    // The count, once the child has made it; the child's error is thrown here, of the same
    // kind (usage: a memory limit; numerical) and in the same words.
    int wait();
    double seconds() const { return seconds_; }  // the child's time for the count [s]

private:
    int pid_ = -1, fd_ = -1;
    double seconds_ = 0;
};

}  // namespace ew::solve
