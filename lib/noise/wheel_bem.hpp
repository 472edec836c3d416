// The wheel's sound power from the axisymmetric BEM (radiation/bem_axi.hpp) instead of the
// efficiency laws: rollnoise --wheel-radiation bem (docs/rolling-noise.md, "The wheel by BEM").
//
// The BEM is linear in the surface velocity, so per harmonic h and frequency f the power of
// any field Psi_h x of frf's Ritz basis is a Hermitian form in x: for the wave's velocity
// v = w n . Psi_h x (travelling, e^{i s h theta}) the spectral density rollnoise sums is
//     W = 2 w^2 x^H conj(Q_h(f)) x,   Q_h(f)_kj = 1/2 int_S (n . psi_k) p_j dS  (Hermitian part),
// p_j the BEM pressure of the unit Ritz velocity n . psi_j (the 2 for rollnoise's densities,
// which carry no 1/2, as its efficiency path; the conj for frf's e^{+i w t}). Q_h(f) is
// smooth in f (the exterior problem has no resonances; CHIEF removes the fictitious ones): it
// is computed on a logarithmic grid of `per_band` points per one-third octave over the
// interaction's frequencies and interpolated between, while x (resonant) is solved at every
// frequency. Interpolation: Q = g(f) Qn(f), g = sum_j |Q_jj| log-log (a power law exactly),
// Qn linear in log f. Q is kept per part (a wheelset's wheels, z >= 0 | z < 0) and per face
// (axial |n_z| >= |n_r| | radial), the power through those elements.
#pragma once
#include "mesh/section_mesh.hpp"
#include "noise/radiation_efficiency.hpp"
#include "noise/wheel_radiation.hpp"
#include "radiation/bem_axi.hpp"

#include <Eigen/Dense>
#include <array>
#include <vector>

namespace ew::noise {

struct WheelBemSpec {
    double element_max = 0.02;  // [m]; and at most a wavelength / 8
    int per_band = 2;           // BEM frequencies per one-third octave
    // CHIEF (the default) or Burton-Miller: both free of fictitious frequencies, so that the
    // two can check each other (bench/bem_scan.sh); plain only for that comparison.
    radiation::Formulation formulation = radiation::Formulation::chief;
    int chief_count = 16;
    int threads = 1;
    double max_memory = 4e9;  // [bytes]: AxiBem's own check (the caller checks wheel_bem_memory first)
};

// The grid of BEM frequencies over [f0, f1]: logarithmic, at most 1/(3 per_band) octave apart, both ends in.
Eigen::VectorXd wheel_bem_grid(double f0, double f1, int per_band);

// The memory WheelBem needs for a radiator over [f0, f1] [bytes]: the largest AxiBem (at f1,
// the most elements) and the matrices Q kept.
double wheel_bem_memory(const mesh::SectionMesh& m, const WheelRadiator& w, double f0, double f1, const WheelBemSpec& spec);

class WheelBem {
public:
    // Solves the BEM on wheel_bem_grid(f0, f1) for every harmonic of `w` (progress on stderr).
    WheelBem(const mesh::SectionMesh& m, const WheelRadiator& w, double f0, double f1, const WheelBemSpec& spec,
             const Air& air = {});

    // Q of harmonic index u (w.harmonics()[u]) at f, per block part * 2 + (0 axial | 1 radial).
    // DataError outside the grid.
    std::array<Eigen::MatrixXcd, 4> matrices(std::size_t u, double f) const;

    // The BEM's radiation efficiency of Ritz vector j of harmonic index u at f (travelling
    // wave, the elements' own integral of |n . psi_j|^2).
    double mode_sigma(std::size_t u, int j, double f) const;

    const Eigen::VectorXd& grid() const { return grid_; }
    int max_elements() const { return max_elements_; }

private:
    Eigen::VectorXd grid_;
    Air air_;
    std::vector<std::vector<std::array<Eigen::MatrixXcd, 4>>> Q_;  // [grid][u]
    std::vector<std::vector<Eigen::VectorXd>> V_;                  // [grid][u]: int |n . psi_j|^2 dS
    int max_elements_ = 0;
};

}  // namespace ew::noise
