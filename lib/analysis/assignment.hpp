// One-to-one assignment (Hungarian / Kuhn-Munkres with potentials, O(n^3)): the pairing
// of two sets of modes that maximises the total similarity, instead of a greedy choice
// that swaps branches where two modes look alike.
#pragma once
#include <Eigen/Dense>
#include <vector>

namespace ew::analysis {

// score: rows x cols, higher is better. Returns for each row the assigned column, or -1
// when rows > cols and the row is left out. Ties are broken by index (deterministic).
std::vector<int> max_assignment(const Eigen::MatrixXd& score);

}  // namespace ew::analysis
