// Memory estimates for the checks made before large allocations (core/memory_budget.hpp):
// exact sizes of what a tool holds, and of sparse factors from CHOLMOD's symbolic analysis
// (an ordering and an elimination tree: a small fraction of the factorisation's time).
// bench/RESULTS-memory.md compares them with the measured peak resident memory.
#pragma once
#include "io/matfile.hpp"

namespace ew::solve {

// Bytes of a compressed sparse matrix as Eigen stores it (values, row indices, column
// starts); value_bytes 16 for a complex one.
double sparse_bytes(const io::SparseReal& A, double value_bytes = 8);

// Bytes a container's variables take in memory (matrices, sparse matrices, text).
double container_bytes(const io::MatFile& f);

// Nonzeros of the Cholesky factor of the symmetric A (lower triangle read) under CHOLMOD's
// ordering, from its symbolic analysis alone (no numeric factorisation).
double cholesky_factor_nonzeros(const io::SparseReal& A);

}  // namespace ew::solve
