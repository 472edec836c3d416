#include "solve/sparse_inertia.hpp"

#include "core/errors.hpp"
#include "core/memory_budget.hpp"
#include "solve/blas_guard.hpp"

#include <algorithm>
#include <dmumps_c.h>
#ifdef EW_MUMPS_MPI
#include <mpi.h>
#endif
#include <string>
#include <vector>

namespace ew::solve {
namespace {

// MUMPS' control arrays are documented 1-based (ICNTL(7) etc.).
int& icntl(DMUMPS_STRUC_C& id, int k) { return id.icntl[k - 1]; }
int infog(const DMUMPS_STRUC_C& id, int k) { return id.infog[k - 1]; }

#ifdef EW_MUMPS_MPI
// The distributed backend's build (docs/distributed.md): the parallel MUMPS that PETSc
// links, on each rank's own matrix.
int own_communicator() { return static_cast<int>(MPI_Comm_c2f(MPI_COMM_SELF)); }
#else
constexpr int kUseCommWorld = -987654;  // MUMPS' code for MPI_COMM_WORLD (the sequential stub)
int own_communicator() { return kUseCommWorld; }
#endif

}  // namespace

struct SparseInertia::Impl {
    DMUMPS_STRUC_C id{};
    std::vector<int> irn, jcn;  // 1-based coordinates of the lower triangle
    std::vector<double> val;
    bool analysed = false;
    // MUMPS keeps its factor until the next analysis or the end: later checks count it.
    MemoryBudget::Hold factor_held;

    Impl() {
        std::lock_guard<std::mutex> lock(blas_mutex());
        id.comm_fortran = own_communicator();
        id.par = 1;
        id.sym = 2;  // symmetric, possibly indefinite: LDL^T with 1x1 and 2x2 pivots
        id.job = -1;
        dmumps_c(&id);
        if (infog(id, 1) < 0)
            throw NumericalError("MUMPS initialisation failed (INFOG(1) = " + std::to_string(infog(id, 1)) + ")");
        icntl(id, 1) = -1;  // no messages
        icntl(id, 2) = -1;
        icntl(id, 3) = -1;
        icntl(id, 4) = 0;
        icntl(id, 7) = 7;   // ordering chosen by MUMPS (METIS/SCOTCH/AMD by size)
        icntl(id, 13) = 1;  // root node factorised like the others: its pivots count too
        icntl(id, 24) = 1;  // detect null pivots, so that a singular A is reported, not miscounted
    }
    ~Impl() {
        std::lock_guard<std::mutex> lock(blas_mutex());
        id.job = -2;
        dmumps_c(&id);
    }

    // Fills the coordinate arrays; true if the pattern differs from the analysed one.
    bool load(const io::SparseReal& A) {
        std::vector<int> i2, j2;
        std::vector<double> v2;
        i2.reserve(irn.size());
        j2.reserve(irn.size());
        v2.reserve(irn.size());
        for (int k = 0; k < A.outerSize(); ++k)
            for (io::SparseReal::InnerIterator it(A, k); it; ++it)
                if (it.row() >= it.col()) {
                    i2.push_back(static_cast<int>(it.row()) + 1);
                    j2.push_back(static_cast<int>(it.col()) + 1);
                    v2.push_back(it.value());
                }
        bool changed = !analysed || id.n != A.rows() || i2 != irn || j2 != jcn;
        irn.swap(i2);
        jcn.swap(j2);
        val.swap(v2);
        id.n = static_cast<int>(A.rows());
        id.nnz = static_cast<MUMPS_INT8>(val.size());
        id.irn = irn.data();
        id.jcn = jcn.data();
        id.a = val.data();
        return changed;
    }

    void run(int job) {
        id.job = job;
        dmumps_c(&id);
        // Workspace estimates can fall short with delayed pivots: enlarge and retry.
        for (int retry = 0;
             retry < 4 && (infog(id, 1) == -8 || infog(id, 1) == -9 || infog(id, 1) == -17 || infog(id, 1) == -20);
             ++retry) {
            icntl(id, 14) = std::max(40, 2 * icntl(id, 14));
            id.job = job == 2 ? 2 : 4;
            dmumps_c(&id);
        }
        if (infog(id, 1) < 0)
            throw NumericalError("MUMPS LDL^T failed (INFOG(1) = " + std::to_string(infog(id, 1)) +
                                 ", INFOG(2) = " + std::to_string(infog(id, 2)) + ")");
    }
};

SparseInertia::SparseInertia() : impl_(std::make_unique<Impl>()) {}
SparseInertia::~SparseInertia() = default;

int SparseInertia::negatives(const io::SparseReal& A) {
    if (A.rows() == 0) return 0;
    analyze(A);
    return negatives_of_analysed();
}

double SparseInertia::analyze(const io::SparseReal& A) {
    if (A.rows() != A.cols()) throw NumericalError("inertia of a non-square matrix");
    if (A.rows() == 0) return 0;
    bool changed = impl_->load(A);
    std::lock_guard<std::mutex> lock(blas_mutex());
    if (changed) {
        // Analysis first: its memory estimate decides whether the factorisation can run.
        impl_->factor_held.release();
        impl_->analysed = false;
        impl_->run(1);
        const std::string what = "MUMPS LDL^T of a " + std::to_string(A.rows()) + "-DOF matrix";
        process_memory_budget().require(1e6 * infog(impl_->id, 17), what,
                                        "use a coarser mesh (--size, --sectors) or a machine with more memory");
        impl_->factor_held = process_memory_budget().hold(1e6 * infog(impl_->id, 17), what);
        impl_->analysed = true;
    }
    return 1e6 * infog(impl_->id, 17);
}

int SparseInertia::negatives_of_analysed() {
    if (!impl_->analysed) throw NumericalError("the Sturm count's matrix was not analysed");
    std::lock_guard<std::mutex> lock(blas_mutex());
    impl_->run(2);
    if (infog(impl_->id, 28) > 0)
        throw NumericalError("zero pivot in the Sturm count: the shift is an eigenvalue to working precision");
    return infog(impl_->id, 12);
}

double SparseInertia::input_bytes(const io::SparseReal& A) {
    double lower = 0;
    for (int k = 0; k < A.outerSize(); ++k)
        for (io::SparseReal::InnerIterator it(A, k); it; ++it)
            if (it.row() >= it.col()) ++lower;
    return 16.0 * lower;
}

double SparseInertia::factor_bytes() const { return 1e6 * infog(impl_->id, 17); }

}  // namespace ew::solve
