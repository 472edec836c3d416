// One lock for every call into the optimised BLAS (through CHOLMOD and MUMPS). Debian's
// serial OpenBLAS, chosen so that results do not depend on the thread count, keeps global
// buffers and is not safe to call from two threads at once (measured: concurrent
// factorisations fail at random). Parallel loops over speeds therefore serialise their
// factorisations and solves here and run everything else side by side.
#pragma once
#include <mutex>

namespace ew::solve {

inline std::mutex& blas_mutex() {
    static std::mutex m;
    return m;
}

}  // namespace ew::solve
