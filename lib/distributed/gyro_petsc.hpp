// The rotating 3-D model's roots (solve/gyro_fe3d.hpp: P(omega) x = (K + Omega^2 Ks -
// omega^2 M - 2 i Omega omega G) x = 0) on distributed matrices: the same reduced-basis
// method, the same code (solve/gyro_reduced: this file gives it a solve::GyroFullModel of
// PETSc's), with every vector distributed by rows as the matrices (each rank holds its
// rows of the basis V):
//
// - the non-rotating basis: the modes up to basis_factor x omega_max, counted and solved
//   as modes_slepc does (vectors left distributed);
// - the modal-truncation and residual-correction vectors: solves with one parallel MUMPS
//   Cholesky factor of K - sigma M (the serial sigma, -1e-2 omega_max^2), the residual
//   norms with one of M;
// - the projections V^T A W and the full model's residuals: distributed products
//   (MatMult) and local inner products summed over the ranks (reduced on rank 0 and
//   broadcast: every rank then holds the same bits);
// - the small reduced problem: solved by the serial dense code on rank 0 and broadcast (as
//   every small decision: the basis' kept directions, the rigid roots' null space), so that
//   no rank can branch differently from another;
// - the certificate: the inertia of the Hermitian P(omega_max) counted on its real 2n x 2n
//   embedding [[A, -B], [B, A]] (each eigenvalue of P twice), a distributed AIJ matrix
//   (rows 2i, 2i + 1 for DOF i: each rank owns the embedding of its rows) factorised by
//   the parallel MUMPS LDL^T with ICNTL(13) = 1, whose global negative pivot count is
//   then the inertia, as for modes.
#pragma once
#include "distributed/rows_petsc.hpp"
#include "solve/gyro_fe3d.hpp"

#include <memory>

namespace ew::distributed {

// This rank's rows of the eigenproblem's matrices (scatter_rows).
struct DistributedGyroMatrices {
    LocalRows K, Ks, G, M;
};

// Collective: the certificate alone (the solver's own count; bench/bench_pep takes it for
// its number of wanted roots). The negative eigenvalues of the Hermitian P(w) at speed
// Omega (symmetric Ks), of the distributed matrices made by petsc_matrix; the roots in
// (-w, w) are twice as many.
int hermitian_negatives(MPI_Comm comm, Mat K, Mat Ks, Mat M, Mat G, double Omega, double w);

// The same count at speed after speed: the embedding's factor kept, so that MUMPS analyses
// its pattern once (the first count) and each later one is a numerical factorisation only.
// The matrices are the caller's and must outlive it.
class HermitianInertia {
public:
    HermitianInertia(MPI_Comm comm, Mat K, Mat Ks, Mat M, Mat G);
    ~HermitianInertia();
    int negatives(double Omega, double w);  // collective

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

class DistributedGyroSolver {
public:
    // Collective. `M0` is rank 0's whole M (the roots' shapes are normalised with it there,
    // as the serial solver does), nullptr elsewhere, or on rank 0 too when the caller
    // normalises them (speeds over rank groups); `ks_symmetric` as rank 0 found it.
    DistributedGyroSolver(MPI_Comm comm, const DistributedGyroMatrices& m, const solve::Fe3dGyroOptions& opt,
                          bool ks_symmetric, const io::SparseReal* M0);
    ~DistributedGyroSolver();
    // Collective. Rank 0: as Fe3dGyroscopicSolver::solve, the shapes gathered (whole
    // length); the other ranks: the counts and flags only, no roots.
    solve::Fe3dGyroSolution solve(double Omega) const;
    Eigen::Index basis_size() const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

}  // namespace ew::distributed
