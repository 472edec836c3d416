// Campbell diagram of Model 1 (the 3-D mesh): the rotating wheel's frequencies in the
// fixed frame at each speed, every root labelled by its shape (harmonic h, direction from
// the way its wave travels, nodal circles, family), in the same CampbellResult and TSV
// columns as Model 3, so that the two models can be compared row by row.
//
// Sign convention as for Model 3: root omega > 0 for a forward wave (travelling with the
// rotation, +theta), < 0 for a backward one; freq_hz = |omega|.
#pragma once
#include "analysis/campbell_axi.hpp"
#include "analysis/labels_fe3d.hpp"
#include "models/matrices_fe3d.hpp"
#include "solve/gyro_fe3d.hpp"

#include <functional>

namespace ew::analysis {

struct Fe3dCampbellOptions {
    bool sturm = true;  // certify every speed by the inertia count (an LDL^T of size 2n each)
};

CampbellResult campbell_fe3d(const models::Fe3dMatrices& m, const CampbellSpec& spec,
                             const Fe3dCampbellOptions& options = {});

// The sweep behind campbell_fe3d for a solver of one speed given by the caller (the
// distributed backend's, distributed/gyro_petsc): each speed's roots labelled (a
// wheelset's coincident roots split by parity), sorted and counted as campbell_fe3d's.
// `workers` speeds at once (1 for a collective solver); `basis_size` sizes the memory held.
using SolidPointSolver = std::function<solve::Fe3dGyroSolution(double Omega)>;
CampbellResult campbell_fe3d_sweep(const models::Fe3dMatrices& m, const CampbellSpec& spec, Eigen::Index basis_size,
                                   int workers, const SolidPointSolver& solve);

// As put_campbell, model 'fe3d': X and Xi (real and imaginary parts of the shapes), M,
// mesh_* (the solid mesh). mactrack does not read it yet.
// A root of a 3-D shape x = xr + i xi (fixed frame, q = x e^{-i omega t}, Re omega >= 0),
// named from its shape: h, family, nc; direction from the way its wave travels; omega
// signed by direction. Shared by Models 1 and 2.
CampbellRoot label_fe3d_root(int speed, std::complex<double> omega, const Eigen::VectorXd& xr, const Eigen::VectorXd& xi,
                             const Fe3dModeLabeller& labeller);

// The order of every model's roots at one speed: by h, then signed frequency.
void sort_campbell_point(std::vector<CampbellRoot>& roots);

void put_fe3d_campbell(io::MatFile& f, const CampbellResult& r, const models::Fe3dMatrices& m);

}  // namespace ew::analysis
