// Campbell diagram of Model 2 (Eulerian modal coordinates): at each speed the whole
// reduced problem (K + Omega^2 Ks - omega^2 I - 2 i Omega omega G) z = 0 is solved densely;
// each root's 3-D shape x = Phi z is labelled as the Model 1 roots are (analysis::
// campbell_solid: signed h -> direction, rigid roots below 1 Hz as exact zeros), in the
// same CampbellResult and TSV columns, so that Models 1, 2 and 3 compare row by row.
//
// error_hz is the residual estimate of the reduced problem (the dense solve's accuracy),
// not the truncation error of the basis. A point is "certified" when the number of roots
// in (-omega_max, omega_max) equals the inertia count of the Hermitian P(omega_max) (for a
// symmetric Ks: prestress, none); growth rates are kept (the paper's Ks can flutter).
#pragma once
#include "analysis/campbell.hpp"
#include "models/modal_matrices.hpp"

namespace ew::analysis {

CampbellResult campbell_modal(const models::ModalMatrices& m, const CampbellSpec& spec);

// As put_solid_campbell, model 'modal': X and Xi are the modal coordinates z (real and
// imaginary parts, one column per root; x = Phi z), Phi, the basis' freq_hz and mesh_*.
void put_modal_campbell(io::MatFile& f, const CampbellResult& r, const models::ModalMatrices& m);

}  // namespace ew::analysis
