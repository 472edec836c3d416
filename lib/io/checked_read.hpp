// Typed reads of container variables that also check what every model needs: sizes
// that fit the mesh, finite values, connectivity in range. One line of DataError naming
// the variable otherwise.
#pragma once
#include "io/matfile.hpp"

#include <string>

namespace ew::io {

// An n x n sparse matrix (n = 3 DOFs x mesh nodes) with finite entries.
const SparseReal& square_matrix(const MatFile& f, const std::string& name, Eigen::Index n);
// An n x 1 real vector with finite entries.
Eigen::VectorXd column_vector(const MatFile& f, const std::string& name, Eigen::Index n);
// A dense variable of any size whose entries are all finite (a NaN frequency or speed is
// refused where it is read, not where it would surface as a strange label or a crash).
const Eigen::MatrixXd& finite_dense(const MatFile& f, const std::string& name);
// E x npe 1-based node numbers in 1..num_nodes, returned 0-based; `what` names the
// element type in messages.
Eigen::Matrix<int, Eigen::Dynamic, Eigen::Dynamic> connectivity(const MatFile& f, const std::string& name, int npe,
                                                                int num_nodes, const std::string& what);

}  // namespace ew::io
