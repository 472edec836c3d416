// Tolerance comparison of two containers (matdiff): same variable names (order does not
// matter), same types and sizes, real and complex values within
//     |a - b| <= atol + rtol * max(|a|, |b|)   elementwise,
// integers and text exactly equal. NaN equals NaN (a regression diff should not fail on a
// NaN it already had). Sparse matrices compare by value: an entry missing from one
// pattern counts as 0, so explicit zeros do not make files differ.
#pragma once
#include "io/matfile.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace ew::io {

struct CompareOptions {
    double rtol = 0.0, atol = 0.0;
    std::vector<std::string> ignore;  // names not compared (besides provenance)
    bool strict = false;              // also compare tool, version, command, history
    std::size_t max_lines = 10;
};

struct CompareReport {
    std::size_t differences = 0;     // differing entries, plus one per name/type/size mismatch
    std::vector<std::string> lines;  // at most max_lines, the last one a count if cut
    bool equal() const { return differences == 0; }
};

// Provenance variables that legitimately differ between runs of different versions.
const std::vector<std::string>& provenance_names();

CompareReport compare(const MatFile& a, const MatFile& b, const CompareOptions& opt);

}  // namespace ew::io
