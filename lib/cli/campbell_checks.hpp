// The checks of a Campbell result before it is written, shared by the serial `campbell`
// and its distributed backend (eulerwheel-slepc campbell): a run that fails says one line.
#pragma once
#include "analysis/campbell_axi.hpp"
#include "cli/tool.hpp"
#include "models/model.hpp"

namespace ew::cli {

// A root is a result when its error bound is small beside its frequency (the solvers aim
// at 1e-7 relative, 1e-6 for fe3d): one that is not is an error (NumericalError), or with
// `keep_uncertified` a warning.
void check_campbell_roots(const Context& ctx, const analysis::CampbellResult& r, bool keep_uncertified);

// Speeds the inertia count did not certify: an error for Model 1 (`fatal`: a root in the
// band is missing), a warning otherwise; nothing for the paper's stiffening (no count) or
// when the count was skipped.
void check_campbell_sturm(const Context& ctx, const analysis::CampbellResult& r, models::Stiffening stiffening,
                          bool no_sturm, bool fatal);

}  // namespace ew::cli
