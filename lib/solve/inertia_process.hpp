// The Sturm count of a large model made in a child process, on the other core, while the
// caller factorises the Lanczos shift (solve/sym_modes.cpp, CountRun::Beside). A process,
// not a thread: Debian's serial OpenBLAS, which MUMPS and CHOLMOD both call, is not safe to
// call from two threads at once (solve/blas_guard.hpp), and a forked child has its own copy
// of its buffers. The child reads the matrices copy-on-write and sends back one integer, or
// its error. Its memory is checked by the caller before either factorisation allocates:
// the child analyses its matrix, sends MUMPS' estimate and waits; the caller adds it to what
// it holds, checks the whole (core/memory_budget.hpp), and only then lets it go on
// (docs/memory-limits.md, "The process tree"). Start one only from a single-threaded stage of a serial tool: fork copies the
// calling thread alone (a lock another thread held would stay locked in the child), and an
// MPI process must not fork.
#pragma once
#include "io/matfile.hpp"

namespace ew::solve {

class InertiaProcess {
public:
    // Starts counting the negative eigenvalues of K - shift M (SparseInertia, MUMPS' LDL^T):
    // the child builds the matrix and analyses it, then waits for proceed().
    InertiaProcess(const io::SparseReal& K, const io::SparseReal& M, double shift);
    ~InertiaProcess();  // a child still running (an exception unwinding) is killed and reaped
    InertiaProcess(const InertiaProcess&) = delete;
    InertiaProcess& operator=(const InertiaProcess&) = delete;

    // What the child will hold while it factorises [bytes]: MUMPS' estimate after its
    // analysis and its copy of the matrix (SparseInertia::input_bytes); waits for the
    // analysis. The child's error there (a singular pattern, its own memory check) is thrown
    // here as by wait().
    double factorisation_bytes();
    // Lets the child factorise (after factorisation_bytes()). Without it the child ends
    // unfactorised when this object is destroyed (a refused run).
    void proceed();

    // The count, once the child has made it; the child's error is thrown here, of the same
    // kind (usage: a memory limit; numerical) and in the same words.
    int wait();
    double seconds() const { return seconds_; }  // the child's time for the count [s]

private:
    int finish(double seconds);  // closes the channel, reaps the child: its wait status
    int pid_ = -1, fd_ = -1, go_ = -1;
    bool estimated_ = false;
    double seconds_ = 0;
};

}  // namespace ew::solve
