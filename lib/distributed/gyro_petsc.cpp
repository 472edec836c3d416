#include "distributed/gyro_petsc.hpp"

#include "core/errors.hpp"
#include "distributed/assembly_petsc.hpp"
#include "distributed/dense_petsc.hpp"
#include "distributed/modes_slepc.hpp"
#include "distributed/petsc_check.hpp"
#include "solve/gyro_qep_common.hpp"
#include "solve/gyro_reduced.hpp"

#include <petscksp.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace ew::distributed {
namespace {

// Right-hand sides per MUMPS solve: 8, 16 and 32 took the same CPU at 49,680 DOF
// (bench/RESULTS-slepc.md); each block and its solution are n x 16, held one at a time.
constexpr Eigen::Index kSolveBlock = 16;

// Rank 0's value of a small dense matrix on every rank (sizes included).
template <class Matrix>
void from_rank0(MPI_Comm comm, Matrix& A) {
    long long size[2] = {static_cast<long long>(A.rows()), static_cast<long long>(A.cols())};
    MPI_Bcast(size, 2, MPI_LONG_LONG, 0, comm);
    A.resize(static_cast<Eigen::Index>(size[0]), static_cast<Eigen::Index>(size[1]));
    const int scalars = static_cast<int>(sizeof(typename Matrix::Scalar) / sizeof(double));
    MPI_Bcast(A.data(), static_cast<int>(A.size()) * scalars, MPI_DOUBLE, 0, comm);
}

// The sum over the ranks of a small dense matrix, the same bits on every rank (reduced on
// rank 0, then broadcast).
void sum_over_ranks(MPI_Comm comm, Eigen::MatrixXd& A) {
    int rank = 0;
    MPI_Comm_rank(comm, &rank);
    const int count = static_cast<int>(A.size());
    if (rank == 0) MPI_Reduce(MPI_IN_PLACE, A.data(), count, MPI_DOUBLE, MPI_SUM, 0, comm);
    else MPI_Reduce(A.data(), nullptr, count, MPI_DOUBLE, MPI_SUM, 0, comm);
    MPI_Bcast(A.data(), count, MPI_DOUBLE, 0, comm);
}

// A parallel MUMPS Cholesky (LDL^T for an indefinite matrix) of one distributed matrix,
// for its solves or its inertia.
struct Factor {
    KSP ksp = nullptr;
    Factor() = default;
    Factor(const Factor&) = delete;
    Factor& operator=(const Factor&) = delete;
    ~Factor() {
        if (ksp) KSPDestroy(&ksp);
    }
    void factorize(MPI_Comm comm, Mat A, bool global_inertia, const char* what) {
        petsc_check(KSPCreate(comm, &ksp), what);
        petsc_check(KSPSetOperators(ksp, A, A), what);
        petsc_check(KSPSetType(ksp, KSPPREONLY), what);
        PC pc;
        petsc_check(KSPGetPC(ksp, &pc), what);
        petsc_check(PCSetType(pc, PCCHOLESKY), what);
        petsc_check(PCFactorSetMatSolverType(pc, MATSOLVERMUMPS), what);
        petsc_check(PCFactorSetUpMatSolverType(pc), what);
        Mat F;
        petsc_check(PCFactorGetMatrix(pc, &F), what);
        // The root front factorised like the others: its pivots count in the global inertia.
        if (global_inertia) petsc_check(MatMumpsSetIcntl(F, 13, 1), what);
        petsc_check(KSPSetUp(ksp), what);
        KSPConvergedReason reason;
        petsc_check(KSPGetConvergedReason(ksp, &reason), what);
        if (reason < 0) throw NumericalError(std::string(what) + ": the MUMPS factorisation failed");
    }
    // The same pattern with new values: a numerical factorisation on the first's analysis.
    void refactorize(Mat A, const char* what) {
        petsc_check(KSPSetOperators(ksp, A, A), what);
        petsc_check(KSPSetUp(ksp), what);
        KSPConvergedReason reason;
        petsc_check(KSPGetConvergedReason(ksp, &reason), what);
        if (reason < 0) throw NumericalError(std::string(what) + ": the MUMPS factorisation failed");
    }
    PetscInt negatives() const {
        PC pc;
        Mat F;
        PetscInt neg = 0;
        petsc_check(KSPGetPC(ksp, &pc), "the inertia");
        petsc_check(PCFactorGetMatrix(pc, &F), "the inertia");
        // The negative count only: the zero and positive ones would need MUMPS' null-pivot
        // detection (ICNTL(24)).
        petsc_check(MatGetInertia(F, &neg, nullptr, nullptr), "the inertia (MatGetInertia)");
        return neg;
    }
};

}  // namespace

// The inertia certificate at a speed: the negative eigenvalues of the Hermitian
// A + i B, A = K + Omega^2 Ks - w^2 M, B = -2 Omega w G, counted on the real embedding
// (interleaved: rows 2i, 2i + 1 for DOF i, so that each rank owns its rows' embedding).
// Every column of K, Ks, M and G's rows is kept, zeros too, so that the pattern is the same
// at every speed and MUMPS' analysis of the first count serves the later ones.
struct HermitianInertia::Impl {
    Impl(MPI_Comm c, Mat k, Mat ks, Mat m, Mat g) : comm(c), K(k), Ks(ks), M(m), G(g) {}
    MPI_Comm comm;
    Mat K, Ks, M, G;
    Mat E = nullptr;
    Factor f;
    ~Impl() {
        if (E) MatDestroy(&E);
    }
};

HermitianInertia::HermitianInertia(MPI_Comm comm, Mat K, Mat Ks, Mat M, Mat G)
    : impl_(std::make_unique<Impl>(comm, K, Ks, M, G)) {}
HermitianInertia::~HermitianInertia() = default;

int HermitianInertia::negatives(double Omega, double w) {
    Impl& s = *impl_;
    PetscInt first = 0, end = 0, n = 0;
    petsc_check(MatGetOwnershipRange(s.K, &first, &end), "MatGetOwnershipRange");
    petsc_check(MatGetSize(s.K, &n, nullptr), "MatGetSize");
    const PetscInt nloc = end - first;
    std::vector<PetscInt> rows(static_cast<size_t>(2 * nloc) + 1, 0), cols;
    std::vector<PetscScalar> vals;
    std::vector<std::pair<PetscInt, std::pair<double, double>>> row;  // column, (A, B)
    for (PetscInt k = 0; k < nloc; ++k) {
        row.clear();
        const PetscInt gi = first + k;
        const std::pair<Mat, std::pair<double, double>> parts[] = {
            {s.K, {1.0, 0.0}}, {s.Ks, {Omega * Omega, 0.0}}, {s.M, {-w * w, 0.0}}, {s.G, {0.0, -2.0 * Omega * w}}};
        for (const auto& [A, scale] : parts) {
            PetscInt nc = 0;
            const PetscInt* c = nullptr;
            const PetscScalar* v = nullptr;
            petsc_check(MatGetRow(A, gi, &nc, &c, &v), "MatGetRow");
            for (PetscInt q = 0; q < nc; ++q) row.push_back({c[q], {scale.first * v[q], scale.second * v[q]}});
            petsc_check(MatRestoreRow(A, gi, &nc, &c, &v), "MatRestoreRow");
        }
        std::stable_sort(row.begin(), row.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
        // Summed per column in the order K, Ks, M, G (as the serial expression adds them).
        size_t merged = 0;
        for (size_t q = 0; q < row.size(); ++q) {
            if (merged > 0 && row[merged - 1].first == row[q].first) {
                row[merged - 1].second.first += row[q].second.first;
                row[merged - 1].second.second += row[q].second.second;
            } else {
                row[merged++] = row[q];
            }
        }
        row.resize(merged);
        // Row 2i: [A_ij, -B_ij] at columns 2j, 2j + 1; row 2i + 1: [B_ij, A_ij].
        for (int half = 0; half < 2; ++half) {
            for (const auto& [c, ab] : row) {
                cols.push_back(2 * c);
                vals.push_back(half == 0 ? ab.first : ab.second);
                cols.push_back(2 * c + 1);
                vals.push_back(half == 0 ? -ab.second : ab.first);
            }
            rows[static_cast<size_t>(2 * k + half) + 1] = static_cast<PetscInt>(cols.size());
        }
    }
    if (!s.E) {
        petsc_check(
            MatCreateMPIAIJWithArrays(s.comm, 2 * nloc, 2 * nloc, 2 * n, 2 * n, rows.data(), cols.data(), vals.data(), &s.E),
            "the Hermitian embedding of P");
        petsc_check(MatSetOption(s.E, MAT_SYMMETRIC, PETSC_TRUE), "MatSetOption");
        cols = {};
        vals = {};
        s.f.factorize(s.comm, s.E, true, "the LDL^T of P(omega_max)'s embedding");
    } else {
        petsc_check(MatUpdateMPIAIJWithArrays(s.E, 2 * nloc, 2 * nloc, 2 * n, 2 * n, rows.data(), cols.data(), vals.data()),
                    "the Hermitian embedding of P");
        cols = {};
        vals = {};
        s.f.refactorize(s.E, "the LDL^T of P(omega_max)'s embedding");
    }
    const PetscInt neg = s.f.negatives();
    if (neg % 2 != 0)
        throw NumericalError("inertia of a Hermitian matrix's real embedding is odd (" + std::to_string(neg) +
                             "): the matrix is not Hermitian");
    return static_cast<int>(neg / 2);
}

int hermitian_negatives(MPI_Comm comm, Mat K, Mat Ks, Mat M, Mat G, double Omega, double w) {
    HermitianInertia h(comm, K, Ks, M, G);
    return h.negatives(Omega, w);
}

// The distributed full model: this rank's rows of K, Ks, G, M (PETSc) and of every vector,
// the parallel MUMPS' factors, rank 0 deciding.
struct DistributedGyroSolver::Impl final : solve::GyroFullModel {
    MPI_Comm comm = MPI_COMM_NULL;
    int rank = 0;
    PetscInt nloc = 0, n = 0, first = 0;
    DistributedFe3d km;  // K and M (owned: destroyed with it)
    Mat Ks = nullptr, G = nullptr;
    Vec vin = nullptr, vout = nullptr;  // arrays placed per product
    const io::SparseReal* M0 = nullptr;
    Factor kshift, mass;
    mutable std::unique_ptr<HermitianInertia> inertia;  // kept from speed to speed
    std::unique_ptr<solve::ReducedGyroMethod> method;

    ~Impl() override {
        method.reset();
        inertia.reset();
        for (Mat* A : {&Ks, &G})
            if (*A) MatDestroy(A);
        for (Vec* v : {&vin, &vout})
            if (*v) VecDestroy(v);
    }

    Mat of(solve::GyroMatrix A) const {
        switch (A) {
            case solve::GyroMatrix::K: return km.K;
            case solve::GyroMatrix::Ks: return Ks;
            case solve::GyroMatrix::G: return G;
            case solve::GyroMatrix::M: break;
        }
        return km.M;
    }

    // y = A x (or A^T x) for local arrays of nloc entries.
    void mult(Mat A, const double* x, double* y, bool transpose = false) const {
        petsc_check(VecPlaceArray(vin, x), "VecPlaceArray");
        petsc_check(VecPlaceArray(vout, y), "VecPlaceArray");
        petsc_check(transpose ? MatMultTranspose(A, vin, vout) : MatMult(A, vin, vout), "a distributed product");
        petsc_check(VecResetArray(vin), "VecResetArray");
        petsc_check(VecResetArray(vout), "VecResetArray");
    }
    // B <- F^-1 B, in blocks of right-hand sides.
    static void solve_in_place(const Factor& f, Eigen::MatrixXd& B) {
        PC pc;
        Mat F;
        petsc_check(KSPGetPC(f.ksp, &pc), "KSPGetPC");
        petsc_check(PCFactorGetMatrix(pc, &F), "PCFactorGetMatrix");
        solve_blocks(F, B, kSolveBlock);
    }

    Eigen::Index local_rows() const override { return nloc; }
    Eigen::MatrixXd times(solve::GyroMatrix A, const Eigen::MatrixXd& X, bool transposed, int) const override {
        Eigen::MatrixXd Y(X.rows(), X.cols());
        for (Eigen::Index c = 0; c < X.cols(); ++c) mult(of(A), X.col(c).data(), Y.col(c).data(), transposed);
        return Y;
    }
    Eigen::VectorXd times(solve::GyroMatrix A, const Eigen::VectorXd& x) const override {
        Eigen::VectorXd y(x.size());
        mult(of(A), x.data(), y.data());
        return y;
    }
    Eigen::MatrixXd inner(const Eigen::MatrixXd& U, const Eigen::MatrixXd& Y, int) const override {
        Eigen::MatrixXd R = U.transpose() * Y;
        sum_over_ranks(comm, R);
        return R;
    }
    void sum(Eigen::MatrixXd& d) const override { sum_over_ranks(comm, d); }
    solve::SymModes modes(double lambda_max) const override {
        LocalModes lm = lowest_modes_local(comm, km, lambda_max);
        solve::SymModes sm;
        sm.lambda = std::move(lm.lambda);
        sm.X = std::move(lm.X);
        sm.sturm_count = lm.sturm_count;
        sm.lambda_max = lambda_max;
        return sm;
    }
    void factorize(double sigma) override {
        Mat A = nullptr;
        petsc_check(MatDuplicate(km.K, MAT_COPY_VALUES, &A), "K - sigma M");
        petsc_check(MatAXPY(A, -sigma, km.M, SUBSET_NONZERO_PATTERN), "K - sigma M");
        petsc_check(MatSetOption(A, MAT_SPD, PETSC_TRUE), "MatSetOption");
        try {
            kshift.factorize(comm, A, false, "the Cholesky factor of K - sigma M");
        } catch (...) {
            MatDestroy(&A);
            throw;
        }
        MatDestroy(&A);  // the KSP keeps its reference
        petsc_check(MatSetOption(km.M, MAT_SPD, PETSC_TRUE), "MatSetOption");
        mass.factorize(comm, km.M, false, "the Cholesky factor of M");
    }
    void solve_shifted(Eigen::MatrixXd& B) const override { solve_in_place(kshift, B); }
    Eigen::VectorXd solve_mass(const Eigen::VectorXd& b) const override {
        Eigen::MatrixXd B = b;
        solve_in_place(mass, B);
        return B.col(0);
    }
    // Rank 0 decides; its failure is every rank's.
    void decide(const std::function<void()>& f) const override {
        std::string failed;
        if (rank == 0) try {
                f();
            } catch (const std::exception& e) {
                failed = e.what();
                if (failed.empty()) failed = "rank 0's decision failed";
            }
        int ok = failed.empty() ? 1 : 0;
        MPI_Bcast(&ok, 1, MPI_INT, 0, comm);
        if (!ok) throw NumericalError(rank == 0 ? failed : "rank 0's dense reduced solve failed");
    }
    void share(Eigen::MatrixXd& A) const override { from_rank0(comm, A); }
    void share(Eigen::MatrixXcd& A) const override { from_rank0(comm, A); }
    void share(Eigen::VectorXcd& a) const override { from_rank0(comm, a); }
    // x scaled to M-norm 1 (the serial solver's normalisation, less its phase: the
    // estimates do not depend on it; `shape` applies the serial one on rank 0).
    void normalise(Eigen::VectorXcd& x) const override {
        const Eigen::VectorXd xr = x.real(), xi = x.imag();
        Eigen::MatrixXd d(1, 1);
        d(0, 0) = xr.dot(times(solve::GyroMatrix::M, xr)) + xi.dot(times(solve::GyroMatrix::M, xi));
        sum_over_ranks(comm, d);
        if (d(0, 0) > 0) x /= std::sqrt(d(0, 0));
    }
    // The whole shape on rank 0 (rows in rank order), normalised there as the serial one
    // (when rank 0 holds M: else by the caller, solve::detail::normalise_mode).
    Eigen::VectorXcd shape(Eigen::VectorXcd x) const override {
        int ranks = 1;
        MPI_Comm_size(comm, &ranks);
        const int local = static_cast<int>(2 * x.size());
        std::vector<int> counts(static_cast<size_t>(ranks)), at(static_cast<size_t>(ranks) + 1, 0);
        MPI_Gather(&local, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
        for (int q = 0; q < ranks; ++q)
            at[static_cast<size_t>(q) + 1] = at[static_cast<size_t>(q)] + counts[static_cast<size_t>(q)];
        Eigen::VectorXcd all;
        if (rank == 0) all.resize(n);
        MPI_Gatherv(x.data(), local, MPI_DOUBLE, rank == 0 ? all.data() : nullptr, counts.data(), at.data(), MPI_DOUBLE, 0,
                    comm);
        if (rank == 0 && M0) solve::detail::normalise_mode(all, *M0);
        return all;
    }

    int hermitian_negatives(double Omega, double w) const override {
        if (!inertia) inertia = std::make_unique<HermitianInertia>(comm, km.K, Ks, km.M, G);
        return inertia->negatives(Omega, w);
    }
};

DistributedGyroSolver::DistributedGyroSolver(MPI_Comm comm, const DistributedGyroMatrices& m,
                                             const solve::Fe3dGyroOptions& opt, bool ks_symmetric, const io::SparseReal* M0)
    : impl_(std::make_unique<Impl>()) {
    Impl& s = *impl_;
    s.comm = comm;
    MPI_Comm_rank(comm, &s.rank);
    s.M0 = M0;
    if (!(opt.omega_max > 0) || !(opt.basis_factor >= 1))
        throw UsageError("3-D gyroscopic solver: omega_max must be > 0 and the basis factor >= 1");
    s.km.K = petsc_matrix(comm, m.K);
    s.km.M = petsc_matrix(comm, m.M);
    s.Ks = petsc_matrix(comm, m.Ks);
    s.G = petsc_matrix(comm, m.G);
    for (Mat A : {s.km.K, s.km.M}) {
        petsc_check(MatSetOption(A, MAT_SYMMETRIC, PETSC_TRUE), "MatSetOption");
        petsc_check(MatSetOption(A, MAT_SYMMETRY_ETERNAL, PETSC_TRUE), "MatSetOption");
    }
    s.nloc = static_cast<PetscInt>(m.K.A.rows());
    s.n = static_cast<PetscInt>(m.K.A.cols());
    s.first = static_cast<PetscInt>(m.K.first);
    petsc_check(VecCreateMPIWithArray(comm, 1, s.nloc, s.n, nullptr, &s.vin), "VecCreateMPIWithArray");
    petsc_check(VecCreateMPIWithArray(comm, 1, s.nloc, s.n, nullptr, &s.vout), "VecCreateMPIWithArray");
    s.method = std::make_unique<solve::ReducedGyroMethod>(s, opt, ks_symmetric);
}

DistributedGyroSolver::~DistributedGyroSolver() = default;

Eigen::Index DistributedGyroSolver::basis_size() const { return impl_->method->basis_size(); }

solve::Fe3dGyroSolution DistributedGyroSolver::solve(double Omega) const {
    solve::Fe3dGyroSolution out = impl_->method->solve(Omega);
    if (impl_->rank != 0) out.roots.clear();
    return out;
}

}  // namespace ew::distributed
