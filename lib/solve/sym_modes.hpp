// Non-rotating modes: K x = lambda M x for all lambda below a bound, by shift-invert
// Lanczos (Spectra) with a negative shift (free-free bodies have lambda = 0), and a
// Sturm count that proves none was missed.
#pragma once
#include "io/matfile.hpp"

#include <Eigen/Dense>
#include <string>

namespace ew::solve {

// Where the time of one solve went [s], for -v (the large models' path fills it).
struct SymModesTimes {
    double count = 0;             // the Sturm count (MUMPS' LDL^T of K - lambda_max M)
    double factorise = 0;         // K - sigma M: formed, analysed, factorised (CHOLMOD)
    double wait = 0;              // waiting for a count made beside the factorisation
    double lanczos = 0;           // Lanczos and the eigenvectors
    long solves = 0;              // vectors the shift-invert operator was applied to
    bool block_fallback = false;  // block Lanczos did not converge: Spectra's ran after it
    bool beside = false;          // the count was made in a child process beside the factorisation
};

struct SymModes {
    Eigen::VectorXd lambda;  // ascending, omega^2 [rad^2/s^2]
    Eigen::MatrixXd X;       // M-orthonormal columns, sign-normalised
    int sturm_count = 0;     // eigenvalues below lambda_max by inertia
    double lambda_max = 0;   // the bound the count was made at
    SymModesTimes times;
};

// All eigenpairs with lambda < lambda_max (K symmetric PSD, M SPD). `shift` < 0 sets
// the Lanczos shift (default: -1e-2 * lambda_max, safely below the rigid modes).
// NumericalError if Lanczos does not converge or finds fewer than the Sturm count.
// Which sparse factorisations: Eigen's simplicial ones (small models: no BLAS overhead),
// or CHOLMOD supernodal + MUMPS (large: BLAS-3). Auto picks by size (20,000 DOFs).
enum class Factorization { Auto, Simplicial, Supernodal };

// Where the large models' Sturm count runs: in the caller before the factorisation of the
// shift (Inline), or in a child process on another core while the caller factorises the
// shift (Beside, solve/inertia_process.hpp: only from a single-threaded stage of a serial
// tool). The count and the modes are the same either way.
enum class CountRun { Inline, Beside };

SymModes lowest_modes(const io::SparseReal& K, const io::SparseReal& M, double lambda_max,
                      Factorization f = Factorization::Auto, CountRun run = CountRun::Inline);

// The `count` lowest eigenpairs (a degenerate cluster at the cut is kept whole). The bound
// is found by inertia counts (x4 steps from (2 pi 500 Hz)^2, then bisection so that it
// holds at most about twice the modes asked for); the result is lowest_modes at it, cut.
SymModes first_modes(const io::SparseReal& K, const io::SparseReal& M, int count, Factorization f = Factorization::Auto);

// The error for a mass matrix that is not positive definite, which no eigen-solver here can
// use; `stops` says what it stopped. A container from assemble never has one (it writes
// positive densities only): the matrices are damaged or foreign.
[[noreturn]] void mass_not_positive_definite(const std::string& stops);

// Makes eigenvectors canonical so that results are reproducible bit for bit: the
// entry of largest magnitude (first such index) is made positive.
void normalise_sign(Eigen::Ref<Eigen::VectorXd> x);

}  // namespace ew::solve
