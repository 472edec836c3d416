#include "distributed/modes_slepc.hpp"

#include "distributed/dense_petsc.hpp"
#include "distributed/petsc_check.hpp"
#include "solve/block_lanczos.hpp"
#include "solve/canonical_basis.hpp"

#include <petscmat.h>
#include <slepceps.h>

#include <algorithm>
#include <map>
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

// A PETSc log stage for the scope: -log_view then splits the time by step.
struct LogStage {
    explicit LogStage(const char* name) {
        static std::map<std::string, PetscLogStage> stages;  // registered once per process
        auto it = stages.find(name);
        if (it == stages.end()) {
            PetscLogStage stage;
            petsc_check(PetscLogStageRegister(name, &stage), "PetscLogStageRegister");
            it = stages.emplace(name, stage).first;
        }
        petsc_check(PetscLogStagePush(it->second), "PetscLogStagePush");
    }
    ~LogStage() { PetscLogStagePop(); }
};

// The negative pivots of the ST's current factor K - sigma M (MUMPS' global count).
PetscInt negative_pivots(ST st) {
    KSP ksp;
    PC pc;
    Mat F;
    petsc_check(STGetKSP(st, &ksp), "STGetKSP");
    petsc_check(KSPGetPC(ksp, &pc), "KSPGetPC");
    petsc_check(PCFactorGetMatrix(pc, &F), "PCFactorGetMatrix");
    PetscInt neg = 0;
    petsc_check(MatGetInertia(F, &neg, nullptr, nullptr), "MatGetInertia");
    return neg;
}

// A factorisation by the ST's MUMPS, its failure said with MUMPS' own code: INFOG(1) -8, -9,
// -14, -15, -17, -20 are workspaces estimated by the analysis and exceeded by the numerical
// phase (with more than one rank its dynamic scheduling can), which ICNTL(14) enlarges.
void factorise(ST st, PetscErrorCode code, const std::string& what) {
    if (code == 0) return;
    KSP ksp;
    PC pc;
    Mat F = nullptr;
    PetscInt infog1 = 0, info2 = 0;
    if (STGetKSP(st, &ksp) == 0 && KSPGetPC(ksp, &pc) == 0 && PCFactorGetMatrix(pc, &F) == 0 && F &&
        MatMumpsGetInfog(F, 1, &infog1) == 0 && MatMumpsGetInfog(F, 2, &info2) == 0 && infog1 < 0) {
        const bool workspace =
            infog1 == -8 || infog1 == -9 || infog1 == -14 || infog1 == -15 || infog1 == -17 || infog1 == -20;
        throw NumericalError(
            "MUMPS failed " + what + ": INFOG(1) = " + std::to_string(infog1) + ", INFOG(2) = " + std::to_string(info2) +
            (workspace ? " (a workspace too small: PETSC_OPTIONS=\"-st_mat_mumps_icntl_14 60\" enlarges it)" : ""));
    }
    petsc_check(code, what.c_str());
}

// The count, then the factor at the shift: K - lambda_max M is factorised by the ST's MUMPS
// for its inertia (the Sturm count N), then the ST moved to the serial shift sigma = -0.01
// lambda_max (a numerical refactorisation on the same analysis; its inertia must be 0),
// whose factor the solves use. The ST is shift-and-invert Krylov-Schur's, set up for the
// fallback (solve_krylov_schur).
struct Counted {
    EpsHandle h;
    ST st = nullptr;
    PetscInt sturm = 0;
    double sigma = 0;
};

void count_and_factorise(MPI_Comm comm, const DistributedFe3d& m, double lambda_max, Counted& out) {
    const double lo = -1e-2 * lambda_max;  // as the serial shift: below the rigid modes
    out.sigma = lo;
    EpsHandle& h = out.h;
    petsc_check(EPSCreate(comm, &h.eps), "creating the eigensolver");
    EPS eps = h.eps;
    petsc_check(EPSSetOperators(eps, m.K, m.M), "EPSSetOperators");
    petsc_check(EPSSetProblemType(eps, EPS_GHEP), "EPSSetProblemType");
    petsc_check(EPSSetType(eps, EPSKRYLOVSCHUR), "EPSSetType");
    petsc_check(EPSSetWhichEigenpairs(eps, EPS_TARGET_MAGNITUDE), "EPSSetWhichEigenpairs");
    petsc_check(EPSSetTarget(eps, lo), "EPSSetTarget");
    // Residuals to 1e-12 as the serial Lanczos: eigenvalues then agree to round-off.
    petsc_check(EPSSetTolerances(eps, 1e-12, PETSC_DEFAULT), "EPSSetTolerances");
    // M is positive definite: no infinite eigenvalues to purge, and purification would
    // cost one more solve per mode.
    petsc_check(EPSSetPurify(eps, PETSC_FALSE), "EPSSetPurify");
    // The shift-and-invert solver, set in the options database (a user's own PETSC_OPTIONS
    // value wins). ICNTL(13) = 1: the root front factorised like the others, so that its
    // pivots count in MUMPS' global inertia with more than one rank.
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
    ST st;
    petsc_check(EPSGetST(eps, &st), "EPSGetST");
    out.st = st;
    LogStage stage("Sturm count");
    // The operator built at lambda_max and factorised there (symbolic and numerical); the
    // ST's later STSetShift refactorises numerically, as spectrum slicing moves it.
    petsc_check(STSetTransform(st, PETSC_TRUE), "STSetTransform");  // as EPSSetUp would
    petsc_check(STSetShift(st, lambda_max), "STSetShift");
    petsc_check(STSetUp(st), "STSetUp");
    Mat op;
    petsc_check(STGetOperator(st, &op), "STGetOperator");
    petsc_check(STRestoreOperator(st, &op), "STRestoreOperator");
    KSP ksp;
    petsc_check(STGetKSP(st, &ksp), "STGetKSP");
    factorise(st, KSPSetUp(ksp), "factorising K - lambda_max M");
    const PetscInt below_hi = negative_pivots(st);
    factorise(st, STSetShift(st, lo), "factorising K - sigma M");
    const PetscInt below_lo = negative_pivots(st);
    if (below_lo != 0)
        throw NumericalError("K - sigma M has " + std::to_string(below_lo) +
                             " negative pivots at sigma = " + std::to_string(lo) +
                             ": the stiffness has negative eigenvalues (unstable or inconsistent "
                             "model: assemble never writes one); rebuild the matrices with assemble");
    out.sturm = below_hi;
}

// The certificate on the eigenvalues found (any order): exactly the count of them below the
// bound (converged eigenpairs are distinct, an M-orthonormal basis: every eigenvalue there);
// their indices by ascending eigenvalue.
std::vector<Eigen::Index> below_bound(const std::vector<double>& lam, double lambda_max, PetscInt sturm,
                                      const char* solver) {
    std::vector<Eigen::Index> order;
    for (size_t i = 0; i < lam.size(); ++i)
        if (lam[i] < lambda_max) order.push_back(static_cast<Eigen::Index>(i));
    if (static_cast<PetscInt>(order.size()) != sturm)
        throw NumericalError(std::string(solver) + " found " + std::to_string(order.size()) +
                             " eigenvalues below the bound but the Sturm count is " + std::to_string(sturm));
    std::stable_sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) { return lam[a] < lam[b]; });
    return order;
}

// The project's block Lanczos (solve/block_lanczos) on C = (K - sigma M)^{-1} M in the
// M-inner product, C being M-self-adjoint: the pencil needs no Cholesky factor of its own
// (MUMPS' LDL^T gives no half-solves), the Ritz vectors are the M-orthonormal eigenvectors,
// and each block of 8 is one MatMatSolve on the factor (a fraction of 8 single solves,
// bench/RESULTS-slepc.md), plus one M X. Rows as K's; the small Gram sums reduced on rank 0
// then broadcast, so that every rank's Rayleigh-Ritz takes the same branches. False if the
// space reached its largest size first.
bool solve_block_lanczos(MPI_Comm comm, const DistributedFe3d& m, const Counted& c, double lambda_max, LocalModes& out) {
    LogStage stage("block Lanczos");
    KSP ksp;
    PC pc;
    Mat F;
    petsc_check(STGetKSP(c.st, &ksp), "STGetKSP");
    petsc_check(KSPGetPC(ksp, &pc), "KSPGetPC");
    petsc_check(PCFactorGetMatrix(pc, &F), "PCFactorGetMatrix");  // K - sigma M's
    PetscInt r0 = 0, r1 = 0, n = 0;
    petsc_check(MatGetOwnershipRange(m.K, &r0, &r1), "MatGetOwnershipRange");
    petsc_check(MatGetSize(m.K, &n, nullptr), "MatGetSize");
    const int want = static_cast<int>(c.sturm);
    solve::BlockInnerProduct ip;
    ip.rows = r1 - r0;
    ip.first_row = r0;
    ip.apply = [&](const Eigen::Ref<const Eigen::MatrixXd>& X, Eigen::Ref<Eigen::MatrixXd> BX) {
        Mat Xd = dense_like(m.K, static_cast<PetscInt>(X.cols())), MX = nullptr;
        to_dense(X, Xd);
        const PetscErrorCode e = MatMatMult(m.M, Xd, MAT_INITIAL_MATRIX, PETSC_DEFAULT, &MX);
        if (e == 0) from_dense(MX, BX);
        MatDestroy(&MX);
        MatDestroy(&Xd);
        petsc_check(e, "M X (MatMatMult)");
    };
    ip.sum = [comm](double* v, Eigen::Index count) {
        int rank = 0;
        MPI_Comm_rank(comm, &rank);
        const int k = static_cast<int>(count);
        if (rank == 0) MPI_Reduce(MPI_IN_PLACE, v, k, MPI_DOUBLE, MPI_SUM, 0, comm);
        else MPI_Reduce(v, nullptr, k, MPI_DOUBLE, MPI_SUM, 0, comm);
        MPI_Bcast(v, k, MPI_DOUBLE, 0, comm);
    };
    Mat B = dense_like(m.K, solve::kLanczosBlock), X = dense_like(m.K, solve::kLanczosBlock);
    const solve::BlockOperator solve_shifted = [&](Eigen::Ref<Eigen::MatrixXd> MQ) {  // M Q_k -> C Q_k
        to_dense(MQ, B);
        petsc_check(MatMatSolve(F, B, X), "the shift-and-invert solve (MatMatSolve)");
        from_dense(X, MQ);
    };
    solve::BlockLanczosResult r;
    try {
        r = solve::block_lanczos(solve_shifted, n, want, 1.0 / (lambda_max - c.sigma), solve::kLanczosBlock,
                                 solve::block_krylov_dimension(want, n), 1e-12, ip);
    } catch (...) {
        MatDestroy(&B);
        MatDestroy(&X);
        throw;
    }
    MatDestroy(&B);
    MatDestroy(&X);
    if (!r.converged) return false;
    // lambda = sigma + 1 / theta.
    std::vector<double> lam(static_cast<size_t>(r.theta.size()));
    for (Eigen::Index i = 0; i < r.theta.size(); ++i) lam[static_cast<size_t>(i)] = c.sigma + 1.0 / r.theta[i];
    const std::vector<Eigen::Index> order = below_bound(lam, lambda_max, c.sturm, "block Lanczos");
    const auto k = static_cast<Eigen::Index>(order.size());
    out.lambda.resize(k);
    out.X.resize(r.Y.rows(), k);
    for (Eigen::Index j = 0; j < k; ++j) {
        out.lambda[j] = lam[static_cast<size_t>(order[static_cast<size_t>(j)])];
        out.X.col(j) = r.Y.col(order[static_cast<size_t>(j)]);
    }
    return true;
}

// SLEPc's shift-and-invert Krylov-Schur on the same ST (the counted factor at sigma) for
// the N eigenvalues nearest sigma, which, sigma being below the spectrum, are the N lowest:
// block Lanczos' fallback, as Spectra is the serial one's.
void solve_krylov_schur(const DistributedFe3d& m, const Counted& c, double lambda_max, LocalModes& out) {
    LogStage stage("Krylov-Schur");
    EPS eps = c.h.eps;
    PetscInt nev = 0, ncv = 0, mpd = 0;  // ncv, mpd as the options gave them (or the defaults)
    petsc_check(EPSGetDimensions(eps, &nev, &ncv, &mpd), "EPSGetDimensions");
    petsc_check(EPSSetDimensions(eps, c.sturm, ncv, mpd), "EPSSetDimensions");
    petsc_check(EPSSolve(eps), "the shift-and-invert solve (EPSSolve)");
    EPSConvergedReason reason;
    petsc_check(EPSGetConvergedReason(eps, &reason), "EPSGetConvergedReason");
    if (reason < 0)
        throw NumericalError("SLEPc's Krylov-Schur did not converge (reason " + std::to_string(static_cast<int>(reason)) +
                             "): try a lower --fmax");
    PetscInt nconv = 0;
    petsc_check(EPSGetConverged(eps, &nconv), "EPSGetConverged");
    std::vector<double> lam(static_cast<size_t>(nconv));
    for (PetscInt i = 0; i < nconv; ++i) {
        PetscScalar kr, ki;
        petsc_check(EPSGetEigenvalue(eps, i, &kr, &ki), "EPSGetEigenvalue");
        lam[static_cast<size_t>(i)] = PetscRealPart(kr);
    }
    const std::vector<Eigen::Index> order = below_bound(lam, lambda_max, c.sturm, "SLEPc");
    const auto k = static_cast<Eigen::Index>(order.size());
    Vec x;
    petsc_check(MatCreateVecs(m.K, &x, nullptr), "MatCreateVecs");
    PetscInt nloc = 0;
    petsc_check(VecGetLocalSize(x, &nloc), "VecGetLocalSize");
    out.lambda.resize(k);
    out.X.resize(nloc, k);
    for (Eigen::Index j = 0; j < k; ++j) {
        PetscScalar kr, ki;
        petsc_check(EPSGetEigenpair(eps, static_cast<PetscInt>(order[static_cast<size_t>(j)]), &kr, &ki, x, nullptr),
                    "EPSGetEigenpair");
        const PetscScalar* a = nullptr;
        petsc_check(VecGetArrayRead(x, &a), "VecGetArrayRead");
        out.X.col(j) = Eigen::Map<const Eigen::VectorXd>(a, nloc);
        petsc_check(VecRestoreArrayRead(x, &a), "VecRestoreArrayRead");
        out.lambda[j] = PetscRealPart(kr);
    }
    VecDestroy(&x);
}

}  // namespace

LocalModes lowest_modes_local(MPI_Comm comm, const DistributedFe3d& m, double lambda_max) {
    Counted c;
    count_and_factorise(comm, m, lambda_max, c);
    LocalModes out;
    out.sturm_count = static_cast<int>(c.sturm);
    PetscInt nloc = 0, n = 0;
    petsc_check(MatGetLocalSize(m.K, &nloc, nullptr), "MatGetLocalSize");
    petsc_check(MatGetSize(m.K, &n, nullptr), "MatGetSize");
    out.X.resize(nloc, 0);
    if (c.sturm == 0) return out;
    if (solve_block_lanczos(comm, m, c, lambda_max, out)) return out;
    // Not converged within its space (not seen on the wheels measured): said, then SLEPc.
    PetscFPrintf(comm, PETSC_STDERR,
                 "modes: block Lanczos did not converge within %d vectors; SLEPc's Krylov-Schur instead\n",
                 static_cast<int>(solve::block_krylov_dimension(c.sturm, n)));
    solve_krylov_schur(m, c, lambda_max, out);
    return out;
}

solve::SymModes lowest_modes_slepc(MPI_Comm comm, const DistributedFe3d& m, double lambda_max) {
    int rank = 0;
    MPI_Comm_rank(comm, &rank);
    LocalModes lm = lowest_modes_local(comm, m, lambda_max);
    const auto count = static_cast<PetscInt>(lm.lambda.size());
    solve::SymModes out;
    out.sturm_count = lm.sturm_count;
    out.lambda_max = lambda_max;

    // The vectors to rank 0, one at a time (the container is written there).
    LogStage stage("gather modes");
    Vec x, x0;
    VecScatter to0;
    petsc_check(MatCreateVecs(m.K, &x, nullptr), "MatCreateVecs");
    petsc_check(VecScatterCreateToZero(x, &to0, &x0), "VecScatterCreateToZero");
    PetscInt n = 0, nloc = 0;
    petsc_check(VecGetSize(x, &n), "VecGetSize");
    petsc_check(VecGetLocalSize(x, &nloc), "VecGetLocalSize");
    if (rank == 0) {
        out.lambda = lm.lambda;
        out.X.resize(n, count);
    }
    for (PetscInt k = 0; k < count; ++k) {
        PetscScalar* a = nullptr;
        petsc_check(VecGetArrayWrite(x, &a), "VecGetArrayWrite");
        Eigen::Map<Eigen::VectorXd>(a, nloc) = lm.X.col(k);
        petsc_check(VecRestoreArrayWrite(x, &a), "VecRestoreArrayWrite");
        petsc_check(VecScatterBegin(to0, x, x0, INSERT_VALUES, SCATTER_FORWARD), "gathering a mode");
        petsc_check(VecScatterEnd(to0, x, x0, INSERT_VALUES, SCATTER_FORWARD), "gathering a mode");
        if (rank == 0) {
            const PetscScalar* r = nullptr;
            petsc_check(VecGetArrayRead(x0, &r), "VecGetArrayRead");
            out.X.col(k) = Eigen::Map<const Eigen::VectorXd>(r, n);
            petsc_check(VecRestoreArrayRead(x0, &r), "VecRestoreArrayRead");
        }
    }
    VecScatterDestroy(&to0);
    VecDestroy(&x0);
    VecDestroy(&x);
    return out;
}

void canonical_modes(solve::SymModes& sm, const io::SparseReal& M) {
    for (Eigen::Index k = 0; k < sm.X.cols(); ++k) sm.X.col(k) /= std::sqrt(sm.X.col(k).dot(M * sm.X.col(k)));
    solve::canonicalise_degenerate(sm.lambda, sm.X, M, 1e-8 * sm.lambda_max);
    for (Eigen::Index k = 0; k < sm.X.cols(); ++k) solve::normalise_sign(sm.X.col(k));
}

}  // namespace ew::distributed
