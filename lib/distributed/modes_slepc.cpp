#include "distributed/modes_slepc.hpp"

#include "distributed/petsc_check.hpp"
#include "solve/canonical_basis.hpp"

#include <slepceps.h>

#include <algorithm>
#include <numeric>
#include <string>
#include <vector>

namespace ew::distributed {
namespace {

// Destroys the solver however the solve ends.
struct EpsHandle {
    EPS eps = nullptr;
    ~EpsHandle() {
        if (eps) EPSDestroy(&eps);
    }
};

// The inertia SLEPc counted at `shift` (an end of the interval), or -1 if it did not.
PetscInt inertia_at(PetscInt n, const PetscReal* shifts, const PetscInt* inertias, double shift) {
    for (PetscInt i = 0; i < n; ++i)
        if (shifts[i] == shift) return inertias[i];
    return -1;
}

// The sliced solve, checked by its certificate: the solver, the Sturm count, and the
// eigenpairs' indices by ascending eigenvalue.
struct Sliced {
    EpsHandle h;
    PetscInt sturm = 0;
    std::vector<PetscInt> order;
};

void solve_sliced(MPI_Comm comm, const DistributedFe3d& m, double lambda_max, Sliced& out) {
    const double lo = -1e-2 * lambda_max;  // as the serial shift: below the rigid modes
    EpsHandle& h = out.h;
    petsc_check(EPSCreate(comm, &h.eps), "creating the eigensolver");
    EPS eps = h.eps;
    petsc_check(EPSSetOperators(eps, m.K, m.M), "EPSSetOperators");
    petsc_check(EPSSetProblemType(eps, EPS_GHEP), "EPSSetProblemType");
    petsc_check(EPSSetType(eps, EPSKRYLOVSCHUR), "EPSSetType");
    petsc_check(EPSSetWhichEigenpairs(eps, EPS_ALL), "EPSSetWhichEigenpairs");
    petsc_check(EPSSetInterval(eps, lo, lambda_max), "EPSSetInterval");
    // Residuals to 1e-12 as the serial Lanczos: eigenvalues then agree to round-off.
    petsc_check(EPSSetTolerances(eps, 1e-12, PETSC_DEFAULT), "EPSSetTolerances");
    // The shift-and-invert solver. Spectrum slicing runs on a child solver (one per
    // partition of -eps_krylovschur_partitions) that takes its ST, KSP and PC from the
    // options database, not from this object's ST: so they are set there (a user's own
    // PETSC_OPTIONS value wins). ICNTL(13) = 1: the root front factorised like the others,
    // so that its pivots count in MUMPS' global inertia with more than one rank.
    const std::pair<const char*, const char*> solver[] = {
        {"-st_type", "sinvert"},
        {"-st_ksp_type", "preonly"},
        {"-st_pc_type", "cholesky"},
        {"-st_pc_factor_mat_solver_type", "mumps"},
        {"-st_mat_mumps_icntl_13", "1"},
        // M's pattern (k_ab I_3) is inside K's (full 3x3 blocks).
        {"-st_matstructure", "subset"},
    };
    for (const auto& [name, value] : solver) {
        PetscBool given = PETSC_FALSE;
        petsc_check(PetscOptionsHasName(nullptr, nullptr, name, &given), "reading the options");
        if (!given) petsc_check(PetscOptionsSetValue(nullptr, name, value), "setting the solver options");
    }
    petsc_check(EPSSetFromOptions(eps), "EPSSetFromOptions");  // PETSC_OPTIONS may tune it
    petsc_check(EPSSolve(eps), "the spectrum-slicing solve (EPSSolve)");
    EPSConvergedReason reason;
    petsc_check(EPSGetConvergedReason(eps, &reason), "EPSGetConvergedReason");
    if (reason < 0)
        throw NumericalError("SLEPc's spectrum slicing did not converge (reason " +
                             std::to_string(static_cast<int>(reason)) + "): try a lower --fmax");
    PetscInt nconv = 0, ns = 0;
    petsc_check(EPSGetConverged(eps, &nconv), "EPSGetConverged");
    PetscReal* shifts = nullptr;
    PetscInt* inertias = nullptr;
    petsc_check(EPSKrylovSchurGetInertias(eps, &ns, &shifts, &inertias), "EPSKrylovSchurGetInertias");
    const PetscInt below_lo = inertia_at(ns, shifts, inertias, lo), below_hi = inertia_at(ns, shifts, inertias, lambda_max);
    PetscFree(shifts);
    PetscFree(inertias);
    if (below_lo < 0 || below_hi < 0)
        throw NumericalError("SLEPc did not count the inertia at the interval's ends: no Sturm certificate");
    if (below_lo != 0)
        throw NumericalError("K - sigma M has " + std::to_string(below_lo) +
                             " negative pivots at sigma = " + std::to_string(lo) +
                             ": the stiffness has negative eigenvalues (unstable or inconsistent "
                             "model: assemble never writes one); rebuild the matrices with assemble");

    // Every eigenvalue of the interval is one of the count (SLEPc keeps none outside it).
    std::vector<double> lam(static_cast<size_t>(nconv));
    for (PetscInt i = 0; i < nconv; ++i) {
        PetscScalar kr, ki;
        petsc_check(EPSGetEigenvalue(eps, i, &kr, &ki), "EPSGetEigenvalue");
        lam[static_cast<size_t>(i)] = PetscRealPart(kr);
    }
    const PetscInt in_band =
        static_cast<PetscInt>(std::count_if(lam.begin(), lam.end(), [&](double l) { return l < lambda_max; }));
    if (nconv != below_hi || in_band != nconv)
        throw NumericalError("SLEPc found " + std::to_string(in_band) +
                             " eigenvalues below the bound but the Sturm count is " + std::to_string(below_hi));
    out.sturm = below_hi;
    out.order.resize(static_cast<size_t>(nconv));
    std::iota(out.order.begin(), out.order.end(), 0);
    std::stable_sort(out.order.begin(), out.order.end(), [&](PetscInt a, PetscInt b) { return lam[a] < lam[b]; });
}

}  // namespace

solve::SymModes lowest_modes_slepc(MPI_Comm comm, const DistributedFe3d& m, double lambda_max) {
    int rank = 0;
    MPI_Comm_rank(comm, &rank);
    Sliced sl;
    solve_sliced(comm, m, lambda_max, sl);
    EPS eps = sl.h.eps;
    const PetscInt nconv = static_cast<PetscInt>(sl.order.size());
    const std::vector<PetscInt>& order = sl.order;
    solve::SymModes out;
    out.sturm_count = static_cast<int>(sl.sturm);
    out.lambda_max = lambda_max;

    // The vectors to rank 0, one at a time (the container is written there).
    Vec x, x0;
    VecScatter to0;
    petsc_check(MatCreateVecs(m.K, &x, nullptr), "MatCreateVecs");
    petsc_check(VecScatterCreateToZero(x, &to0, &x0), "VecScatterCreateToZero");
    PetscInt n = 0;
    petsc_check(VecGetSize(x, &n), "VecGetSize");
    if (rank == 0) {
        out.lambda.resize(nconv);
        out.X.resize(n, nconv);
    }
    for (PetscInt k = 0; k < nconv; ++k) {
        PetscScalar kr, ki;
        petsc_check(EPSGetEigenpair(eps, order[static_cast<size_t>(k)], &kr, &ki, x, nullptr), "EPSGetEigenpair");
        petsc_check(VecScatterBegin(to0, x, x0, INSERT_VALUES, SCATTER_FORWARD), "gathering a mode");
        petsc_check(VecScatterEnd(to0, x, x0, INSERT_VALUES, SCATTER_FORWARD), "gathering a mode");
        if (rank == 0) {
            const PetscScalar* a = nullptr;
            petsc_check(VecGetArrayRead(x0, &a), "VecGetArrayRead");
            out.X.col(k) = Eigen::Map<const Eigen::VectorXd>(a, n);
            petsc_check(VecRestoreArrayRead(x0, &a), "VecRestoreArrayRead");
            out.lambda[k] = PetscRealPart(kr);
        }
    }
    VecScatterDestroy(&to0);
    VecDestroy(&x0);
    VecDestroy(&x);
    return out;
}

LocalModes lowest_modes_local(MPI_Comm comm, const DistributedFe3d& m, double lambda_max) {
    Sliced sl;
    solve_sliced(comm, m, lambda_max, sl);
    LocalModes out;
    out.sturm_count = static_cast<int>(sl.sturm);
    const auto k = static_cast<Eigen::Index>(sl.order.size());
    Vec x;
    petsc_check(MatCreateVecs(m.K, &x, nullptr), "MatCreateVecs");
    PetscInt nloc = 0;
    petsc_check(VecGetLocalSize(x, &nloc), "VecGetLocalSize");
    out.lambda.resize(k);
    out.X.resize(nloc, k);
    for (Eigen::Index c = 0; c < k; ++c) {
        PetscScalar kr, ki;
        petsc_check(EPSGetEigenpair(sl.h.eps, sl.order[static_cast<size_t>(c)], &kr, &ki, x, nullptr), "EPSGetEigenpair");
        const PetscScalar* a = nullptr;
        petsc_check(VecGetArrayRead(x, &a), "VecGetArrayRead");
        out.X.col(c) = Eigen::Map<const Eigen::VectorXd>(a, nloc);
        petsc_check(VecRestoreArrayRead(x, &a), "VecRestoreArrayRead");
        out.lambda[c] = PetscRealPart(kr);
    }
    VecDestroy(&x);
    return out;
}

void canonical_modes(solve::SymModes& sm, const io::SparseReal& M) {
    for (Eigen::Index k = 0; k < sm.X.cols(); ++k) sm.X.col(k) /= std::sqrt(sm.X.col(k).dot(M * sm.X.col(k)));
    solve::canonicalise_degenerate(sm.lambda, sm.X, M, 1e-8 * sm.lambda_max);
    for (Eigen::Index k = 0; k < sm.X.cols(); ++k) solve::normalise_sign(sm.X.col(k));
}

}  // namespace ew::distributed
