// Range and list option values: "300", "0:300:5" (start:stop:step, stop included when
// the steps land on it), "0,2,5", "0:10" for integers.
#pragma once
#include <Eigen/Dense>
#include <string>
#include <vector>

namespace ew::cli {

// UsageError naming `option` on anything malformed, a step <= 0, stop < start, or more
// than `max_count` values.
std::vector<double> parse_real_range(const std::string& text, const std::string& option, size_t max_count = 100000);
std::vector<int> parse_int_list(const std::string& text, const std::string& option, int lo, int hi);

// "z,r,theta" in m, m, degrees (a point fixed in space) -> (z, r, theta) in m, m, rad.
Eigen::Vector3d parse_point_zrt(const std::string& text, const std::string& option);

}  // namespace ew::cli
