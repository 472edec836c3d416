// Receptances of the rotating wheel at points fixed in space, from each of the three
// models. The equation of motion with a harmonic force at a point P_f,
//     M q'' + 2 Omega G q' + (K + Omega^2 Ks) q + (material or modal damping) = b F e^{i w t},
// is solved for the response at P_r; see receptance.hpp for conventions and damping.hpp for
// the damping models (all in the material frame).
//
//  Model 3 (frf_axi), the fast path: the response is the sum over signed harmonics
//    s = -H..H of  c_s^T D_s(w)^{-1} b_s e^{i s (theta_r - theta_f)}, each harmonic solved on
//    its own (real form, see models/matrices_axi.hpp):
//        D_s(w) = K_h + Omega^2 Ks_h - w^2 M - 2 sgn(s) w Omega Gs_h + i g(w + s Omega) K_h,  h = |s|
//    (the -h harmonic is the mirror image, theta -> -theta, of +h at -Omega). `reduced`
//    projects each harmonic on its non-rotating modes below basis_fmax plus the static
//    responses to the unit loads at both points (so the modes left out still give their
//    stiffness), M-orthonormalised and diagonalised (Rayleigh-Ritz): a system of about 20
//    per harmonic, solved densely at every frequency. `direct` solves the sparse system.
//  Model 2 (frf_modal): the modal matrices in the basis' travelling waves, block by block
//    (blocks uncoupled by G and Ks), densely at every frequency. The modes above the basis
//    still give their static flexibility, which dominates a point receptance between
//    resonances: given the 3-D matrices of the basis, it is added at the points,
//        R = E_r^T [(K - s M)^{-1} - Phi diag(1 / (omega_j^2 - s)) Phi^T] E_f,   s < 0 small,
//    (the residual flexibility of the mode-acceleration method, at rest).
//  Model 1 (frf_fe3d): the sparse 3-D system solved at every frequency (a reference for
//    small meshes; at the paper's size use Model 2 of the same mesh).
#pragma once
#include "models/matrices_axi.hpp"
#include "models/matrices_fe3d.hpp"
#include "models/matrices_modal.hpp"
#include "response/damping.hpp"
#include "response/frequency_grid.hpp"
#include "response/receptance.hpp"

#include <Eigen/Dense>
#include <optional>
#include <vector>

namespace ew::response {

enum class FrfMethod { Reduced, Direct };

struct FrfSpec {
    double Omega = 0, speed_kmh = 0;
    GridSpec grid;
    std::vector<double> frequencies_hz;  // given: used as is instead of the grid (sorted, > 0)
    Damping damping;
    Quantity quantity = Quantity::Receptance;
    // (z, r, theta) [m, m, rad]; none: the nominal contact point. The force point defaults
    // to the response point (point receptances).
    std::optional<Eigen::Vector3d> point, force_point;
    FrfMethod method = FrfMethod::Reduced;
    double basis_fmax_hz = 0;    // Model 3 reduced: 0 = twice the band's upper end (at least 2 kHz above it)
    std::vector<int> harmonics;  // Model 3: the h >= 0 to sum (empty: all the file has)
    int threads = 1;
};

FrfResult frf_axi(const models::AxiMatrices& m, const FrfSpec& spec);
// `full`: the fe3d matrices the basis was computed from (their K and M), for the residual
// flexibility; nullptr: the basis alone.
FrfResult frf_modal(const models::ModalMatrices& m, const FrfSpec& spec, const models::Fe3dMatrices* full = nullptr);
FrfResult frf_fe3d(const models::Fe3dMatrices& m, const FrfSpec& spec);

}  // namespace ew::response
