// The rotating 3-D problem of one speed (solve/gyro_fe3d.hpp: P(omega) x = (K + Omega^2 Ks -
// omega^2 M - 2 i Omega omega G) x = 0) by SLEPc's polynomial eigensolver, to measure it
// against the project's reduced-basis method (`campbell --backend slepc`, the same
// distributed matrices): bench/pep_vs_reduced.sh, bench/RESULTS-slepc.md.
//
// With lambda = i omega the problem is the real QEP lambda^2 M - 2 Omega lambda G + (K +
// Omega^2 Ks), solved by TOAR with shift-and-invert about a real target sigma = 0.1
// omega_max (the free wheel's rigid modes make K singular; P(sigma) = K + Omega^2 Ks +
// sigma^2 M - 2 sigma Omega G is then non-singular, its factor the parallel MUMPS LU: G
// makes it unsymmetric), the eigenvalues nearest it in magnitude (|i omega - sigma| grows
// with |omega|). The number wanted is the project's certificate: twice the inertia of
// P(omega_max)'s real embedding (distributed::hermitian_negatives, the reduced method's own
// count) roots in (-omega_max, omega_max), both signs, rigid ones included.
//
//   mpirun -np N bench_pep -i W.fe3d.mat --speed KMH|A:B:STEP [--fmax HZ] [--target-factor F]
//
// Rank 0 reads the container and sends each rank the rows of its nodes (scatter_rows, as
// campbell --backend slepc); then each speed on its own (nothing carries from one to the
// next: the certificate, the LU of P(sigma), the Krylov run). Prints, on rank 0, '#' lines
// (each phase's wall time, the solver's counts) and a table of the roots with Re omega >= 0
// below fmax: speed [km/h], frequency [Hz], growth rate Im omega [1/s] and SLEPc's relative
// backward error. PETSC_OPTIONS reaches the
// solver (PEPSetFromOptions after the defaults here: -pep_ncv, -pep_tol, -pep_scale, ...).
#include "cli/ranges.hpp"
#include "core/units.hpp"
#include "distributed/gyro_petsc.hpp"
#include "distributed/petsc_check.hpp"
#include "distributed/rows_petsc.hpp"
#include "io/matfile.hpp"
#include "models/model.hpp"
#include "solve/gyro_qep.hpp"

#include <slepcpep.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace ew;

namespace {

struct Args {
    std::string input, speeds;
    double fmax = 2000, target_factor = 0.1;
};

Args parse(int argc, char** argv) {
    Args a;
    for (int i = 1; i < argc; ++i) {
        const std::string o = argv[i];
        if (i + 1 >= argc) throw std::invalid_argument(o + ": needs a value");
        const char* v = argv[++i];
        if (o == "-i") a.input = v;
        else if (o == "--speed") a.speeds = v;
        else if (o == "--fmax") a.fmax = std::atof(v);
        else if (o == "--target-factor") a.target_factor = std::atof(v);
        else throw std::invalid_argument("unknown option " + o);
    }
    if (a.input.empty() || a.speeds.empty() || !(a.fmax > 0) || !(a.target_factor > 0))
        throw std::invalid_argument("give -i FILE --speed KMH|A:B:STEP [--fmax HZ > 0] [--target-factor F > 0]");
    return a;
}

double now() { return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(); }

struct Root {
    double f_hz, growth, backward;
};

// One speed: the certificate, then PEP for that many eigenvalues. Rank 0 prints its lines.
// Returns whether PEP found the certificate's count in the band.
bool solve_speed(MPI_Comm comm, int rank, Mat K, Mat Ks, Mat G, Mat M, double kmh, double Omega, double w_max,
                 double target_factor) {
    const double t0 = now();
    // The certificate: the number of roots in (-w_max, w_max), both signs, zeros included.
    const int certified = 2 * distributed::hermitian_negatives(comm, K, Ks, M, G, Omega, w_max);
    const double t_cert = now();

    // The QEP's coefficients: A0 = K + Omega^2 Ks, A1 = -2 Omega G, A2 = M.
    Mat A0 = nullptr, A1 = nullptr;
    distributed::petsc_check(MatDuplicate(K, MAT_COPY_VALUES, &A0), "A0");
    distributed::petsc_check(MatAXPY(A0, Omega * Omega, Ks, DIFFERENT_NONZERO_PATTERN), "A0");
    distributed::petsc_check(MatDuplicate(G, MAT_COPY_VALUES, &A1), "A1");
    distributed::petsc_check(MatScale(A1, -2 * Omega), "A1");
    Mat coeff[3] = {A0, A1, M};
    PEP pep = nullptr;
    distributed::petsc_check(PEPCreate(comm, &pep), "PEPCreate");
    distributed::petsc_check(PEPSetOperators(pep, 3, coeff), "PEPSetOperators");
    distributed::petsc_check(PEPSetProblemType(pep, PEP_GENERAL), "PEPSetProblemType");
    distributed::petsc_check(PEPSetType(pep, PEPTOAR), "PEPSetType");
    const double sigma = target_factor * w_max;
    distributed::petsc_check(PEPSetTarget(pep, sigma), "PEPSetTarget");
    distributed::petsc_check(PEPSetWhichEigenpairs(pep, PEP_TARGET_MAGNITUDE), "PEPSetWhichEigenpairs");
    distributed::petsc_check(PEPSetDimensions(pep, certified, PETSC_DEFAULT, PETSC_DEFAULT), "PEPSetDimensions");
    distributed::petsc_check(
        PEPSetScale(pep, PEP_SCALE_SCALAR, PETSC_DEFAULT, nullptr, nullptr, PETSC_DEFAULT, PETSC_DEFAULT), "PEPSetScale");
    ST st = nullptr;
    KSP ksp = nullptr;
    PC pc = nullptr;
    distributed::petsc_check(PEPGetST(pep, &st), "PEPGetST");
    distributed::petsc_check(STSetType(st, STSINVERT), "STSetType");
    distributed::petsc_check(STSetMatStructure(st, DIFFERENT_NONZERO_PATTERN), "STSetMatStructure");
    distributed::petsc_check(STGetKSP(st, &ksp), "STGetKSP");
    distributed::petsc_check(KSPSetType(ksp, KSPPREONLY), "KSPSetType");
    distributed::petsc_check(KSPGetPC(ksp, &pc), "KSPGetPC");
    distributed::petsc_check(PCSetType(pc, PCLU), "PCSetType");
    distributed::petsc_check(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS), "PCFactorSetMatSolverType");
    distributed::petsc_check(PEPSetFromOptions(pep), "PEPSetFromOptions");
    distributed::petsc_check(PEPSetUp(pep), "PEPSetUp");  // P(sigma) and its LU
    const double t_setup = now();
    distributed::petsc_check(PEPSolve(pep), "PEPSolve");
    const double t_solve = now();

    PetscInt nconv = 0, its = 0, solves = 0, nev = 0, ncv = 0, mpd = 0;
    PEPConvergedReason reason;
    PetscReal tol = 0;
    PetscInt maxit = 0;
    distributed::petsc_check(PEPGetConverged(pep, &nconv), "PEPGetConverged");
    distributed::petsc_check(PEPGetIterationNumber(pep, &its), "PEPGetIterationNumber");
    distributed::petsc_check(PEPGetConvergedReason(pep, &reason), "PEPGetConvergedReason");
    distributed::petsc_check(PEPGetDimensions(pep, &nev, &ncv, &mpd), "PEPGetDimensions");
    distributed::petsc_check(PEPGetTolerances(pep, &tol, &maxit), "PEPGetTolerances");
    distributed::petsc_check(KSPGetTotalIterations(ksp, &solves), "KSPGetTotalIterations");  // preonly: 1 per solve
    std::vector<Root> roots;
    int in_band = 0;
    double worst_backward = 0;
    for (PetscInt i = 0; i < nconv; ++i) {
        PetscScalar kr = 0, ki = 0;
        PetscReal err = 0;
        distributed::petsc_check(PEPGetEigenpair(pep, i, &kr, &ki, nullptr, nullptr), "PEPGetEigenpair");
        distributed::petsc_check(PEPComputeError(pep, i, PEP_ERROR_BACKWARD, &err), "PEPComputeError");
        // lambda = kr + i ki = i omega: omega = ki - i kr.
        if (std::abs(ki) >= w_max) continue;
        ++in_band;
        worst_backward = std::max(worst_backward, static_cast<double>(err));
        if (ki >= 0) roots.push_back({units::rad_to_hz(ki), -kr, err});
    }
    const double t_check = now();
    PEPDestroy(&pep);
    MatDestroy(&A0);
    MatDestroy(&A1);
    std::sort(roots.begin(), roots.end(), [](const Root& x, const Root& y) { return x.f_hz < y.f_hz; });
    if (rank == 0) {
        std::printf(
            "# speed %g km/h (Omega %.9g rad/s): certificate %d roots in (-omega_max, omega_max), both signs, "
            "zeros included\n",
            kmh, Omega, certified);
        std::printf(
            "# PEP: TOAR, shift-and-invert about sigma = %g rad/s (MUMPS LU), nev %lld, ncv %lld, mpd %lld, "
            "tol %g, converged %lld, reason %s, restarts %lld, solves %lld\n",
            sigma, static_cast<long long>(nev), static_cast<long long>(ncv), static_cast<long long>(mpd), tol,
            static_cast<long long>(nconv), PEPConvergedReasons[reason], static_cast<long long>(its),
            static_cast<long long>(solves));
        std::printf("# found %d roots in the band (certificate %d): %s; worst backward error %.2e\n", in_band, certified,
                    in_band == certified ? "all" : "MISMATCH", worst_backward);
        std::printf("# wall s: certificate %.2f, PEP setup (P(sigma) LU) %.2f, PEP solve %.2f, errors %.2f, speed %.2f\n",
                    t_cert - t0, t_setup - t_cert, t_solve - t_setup, t_check - t_solve, t_check - t0);
        for (const Root& r : roots) std::printf("%g\t%.9f\t%.6g\t%.2e\n", kmh, r.f_hz, r.growth, r.backward);
    }
    return in_band == certified;
}

int run(const Args& a, int rank, int ranks) {
    const MPI_Comm comm = PETSC_COMM_WORLD;
    const double t_start = now();
    // Rank 0: the container and the eigenproblem's matrices as campbell takes them (fixed frame).
    const std::vector<double> kmh = cli::parse_real_range(a.speeds, "speed");
    std::vector<double> Omega(kmh.size());
    models::Fe3dMatrices m;
    double head[2] = {0, 0};  // n, Ks symmetric
    if (rank == 0) {
        std::ifstream in(a.input, std::ios::binary);
        if (!in) throw std::runtime_error("cannot open " + a.input);
        io::MatFile file = io::read_mat(in, a.input);
        models::Matrices mm = models::read_matrices(file, models::model_of(file, {models::Model::Fe3d}, a.input));
        const double R = models::rolling_radius(mm);
        m = std::move(std::get<models::Fe3dMatrices>(mm));
        models::require_frame(m.asymmetry, "fixed", "bench_pep");
        head[0] = static_cast<double>(m.M.rows());
        head[1] = solve::is_symmetric(m.Ks) ? 1 : 0;
        for (size_t s = 0; s < kmh.size(); ++s) Omega[s] = kmh[s] * units::kmh_to_ms / R;
    }
    MPI_Bcast(head, 2, MPI_DOUBLE, 0, comm);
    MPI_Bcast(Omega.data(), static_cast<int>(Omega.size()), MPI_DOUBLE, 0, comm);
    const auto n = static_cast<Eigen::Index>(head[0]);
    // The certificate sizes the search: it needs the Hermitian P(omega_max).
    if (head[1] == 0) throw std::runtime_error("Ks is not symmetric: no inertia certificate to size the search");
    const double t_read = now();
    distributed::LocalRows rK = distributed::scatter_rows(comm, rank == 0 ? &m.K : nullptr, n);
    distributed::LocalRows rKs = distributed::scatter_rows(comm, rank == 0 ? &m.Ks : nullptr, n);
    distributed::LocalRows rG = distributed::scatter_rows(comm, rank == 0 ? &m.G : nullptr, n);
    distributed::LocalRows rM = distributed::scatter_rows(comm, rank == 0 ? &m.M : nullptr, n);
    m = models::Fe3dMatrices();
    Mat K = distributed::petsc_matrix(comm, rK), Ks = distributed::petsc_matrix(comm, rKs),
        G = distributed::petsc_matrix(comm, rG), M = distributed::petsc_matrix(comm, rM);
    rK = rKs = rG = rM = distributed::LocalRows();
    const double t_scatter = now();
    if (rank == 0) {
        std::printf("# bench_pep: %lld DOF, %d rank(s), %zu speed(s), fmax %g Hz; wall s: read %.2f, scatter %.2f\n",
                    static_cast<long long>(n), ranks, kmh.size(), a.fmax, t_read - t_start, t_scatter - t_read);
        std::printf("speed_kmh\tfreq_hz\tgrowth_1_s\tbackward_error\n");
    }
    bool all = true;
    const double w_max = units::hz_to_rad(a.fmax);
    for (size_t s = 0; s < kmh.size(); ++s)
        all = solve_speed(comm, rank, K, Ks, G, M, kmh[s], Omega[s], w_max, a.target_factor) && all;
    if (rank == 0) std::printf("# total wall s %.2f\n", now() - t_start);
    for (Mat* A : {&K, &Ks, &G, &M}) MatDestroy(A);
    return all ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
    Args a;
    try {
        a = parse(argc, argv);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_pep: %s\n", e.what());
        return 2;
    }
    // PETSc's options from PETSC_OPTIONS only: the command line is the driver's.
    if (SlepcInitialize(nullptr, nullptr, nullptr, nullptr) != 0) return 1;
    PetscPushErrorHandler(PetscReturnErrorHandler, nullptr);
    int rank = 0, ranks = 1, code = 0;
    MPI_Comm_rank(PETSC_COMM_WORLD, &rank);
    MPI_Comm_size(PETSC_COMM_WORLD, &ranks);
    try {
        code = run(a, rank, ranks);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "bench_pep: rank %d: %s\n", rank, e.what());
        MPI_Abort(PETSC_COMM_WORLD, 1);  // the other ranks may wait in a collective call
    }
    SlepcFinalize();
    return code;
}
