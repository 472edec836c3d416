// The receptance of a rotating wheel at a point fixed in space, from Model 1 in the rotating
// frame by Hill's method (docs/rotating-frame.md §8): valid for an imperfect wheel whose
// asymmetry turns with it, where the fixed-frame coefficients are periodic in time.
//
// In the rotating frame the matrices are constant (models/rotating_frame_fe3d.hpp),
//     D(nu) = K (1 + i g(nu)) + Omega^2 Ks - nu^2 M + 2 i nu Omega C     (e^{i nu t}),
// with the material damping g of damping.hpp evaluated at the material frequency nu, which
// here is simply the frequency of the rotating frame. A force F e^{i w t} fixed in space at
// angle theta_c acts on the material point theta_c - Omega t; it is carried between the
// nodes of its ring (the nodes of one section node, all angles beta_a = 2 pi a / Nr) by the
// trigonometric interpolation of the ring in cylindrical components,
//     w_a(theta) = (1 / Nr) sum_s mu_s e^{i s (beta_a - theta)},  |s| <= Nr / 2
// (mu_s = 1/2 on the Nyquist pair of an even ring), exact at the nodes. Its harmonic s is a
// load g_s = (mu_s / Nr) sum_a e^{i s beta_a} E_a at the rotating frequency w + s Omega, and
// the response read back at the fixed point holds w + (s - s') Omega: the sideband p = s - s'
//     H_p(w) = sum_s e^{-i s theta_f + i (s - p) theta_r} r_{s-p}^H D(w + s Omega)^{-1} g_s,
// a finite sum. H_0 is the direct receptance; on an axisymmetric mesh only p = 0 (and the
// ring's Nyquist pair p = +-Nr, and +-N on an H20 ring of 2N nodes) is not zero.
//
// `Reduced` (default) solves D on a Ritz basis: the non-rotating modes up to twice the
// highest rotating-frame frequency, their modal-truncation vectors through C and Ks, and
// the static responses to unit loads at every node of the rings (so that every g_s's
// static response is in the basis); `Direct` the sparse 3-D system for every s (checks).
#pragma once
#include "models/matrices_fe3d.hpp"
#include "response/frf.hpp"

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace ew::response {

struct HillFrf {
    FrfResult direct;                       // p = 0, model 'fe3d', H the direct receptance
    std::vector<int> sidebands;             // -P..P without 0, ascending
    std::vector<Eigen::MatrixXcd> H;        // per sideband: N x 9 receptance [m/N], response at w + p Omega
    int load_harmonics = 0;                 // harmonics s of the force ring summed
    int force_ring = 0, response_ring = 0;  // nodes on each ring
};

// UsageError for modal damping (Model 1 has no labelled modes), --harmonics, a point that is
// not a node of a ring (the axis, a mid-side section node of H20), an asymmetry that stands
// still; P >= 0 sidebands each side.
HillFrf frf_rotating(const models::Fe3dMatrices& m, const FrfSpec& spec, int sidebands);

// The sideband's values in the result's quantity (mobility i (w + p Omega) H_p, ...).
Eigen::MatrixXcd sideband_values(const HillFrf& h, size_t j);

// The frf container of the direct term (put_frf) plus frame 'rotating', sidebands (P2 x 1,
// the p of each), sideband_freq_offset_hz (p Omega / 2 pi), sideband_H_re, sideband_H_im
// (N x 9 P2: columns 9 j + t are term t of sidebands(j)), load_harmonics, ring_nodes.
void put_frf_rotating(io::MatFile& f, const HillFrf& h);

// One row per frequency and sideband (p = 0 first, then ascending): freq_hz sideband
// response_hz (w + p Omega, signed: < 0 is the component at |w + p Omega| conjugated) then
// the columns of frf_tsv.
std::string frf_rotating_tsv(const HillFrf& h);

}  // namespace ew::response
