// Campbell diagram of Model 1 (the 3-D mesh): the rotating wheel's frequencies in the
// fixed frame at each speed, every root labelled by its shape (harmonic h, direction from
// the way its wave travels, nodal circles, family), in the same CampbellResult and TSV
// columns as Model 3, so that the two models can be compared row by row.
//
// Sign convention as for Model 3: root omega > 0 for a forward wave (travelling with the
// rotation, +theta), < 0 for a backward one; freq_hz = |omega|.
#pragma once
#include "analysis/campbell.hpp"
#include "models/fe3d_matrices.hpp"

namespace ew::analysis {

struct SolidCampbellOptions {
    bool sturm = true;  // certify every speed by the inertia count (an LDL^T of size 2n each)
};

CampbellResult campbell_solid(const models::Fe3dMatrices& m, const CampbellSpec& spec,
                              const SolidCampbellOptions& options = {});

// As put_campbell, model 'fe3d': X and Xi (real and imaginary parts of the shapes), M,
// mesh_* (the solid mesh). mactrack does not read it yet.
void put_solid_campbell(io::MatFile& f, const CampbellResult& r, const models::Fe3dMatrices& m);

}  // namespace ew::analysis
