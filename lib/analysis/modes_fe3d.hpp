// Non-rotating natural frequencies and mode shapes of Model 1 (the 3-D mesh), labelled
// like the Model 3 ones (h, nodal circles, family), degenerate pairs identified. On a
// wheelset, coincident modes (the two wheels' +-h quadruples) are turned into mirror-
// parity vectors first, symmetric first, as Model 3's are (split_mirror_clusters).
// Container kind "modes", model 'fe3d' (see put_fe3d_modes).
#pragma once
#include "analysis/labels_fe3d.hpp"
#include "models/matrices_fe3d.hpp"
#include "solve/sym_modes.hpp"

#include <string>
#include <vector>

namespace ew::analysis {

struct Fe3dMode {
    double freq_hz = 0;
    Fe3dModeLabel label;
    int pair = -1;            // index of the other mode of a degenerate pair (h >= 1), else -1
    Eigen::Index column = 0;  // column of Fe3dModes::X
};

struct Fe3dModes {
    double fmax_hz = 0;
    int sturm_count = 0;
    std::vector<Fe3dMode> modes;  // ascending frequency
    Eigen::MatrixXd X;            // M-orthonormal mode shapes, Cartesian DOFs
    solve::SymModesTimes times;   // where the solve's time went (fe3d_modes), for -v
    double labelling_s = 0;       // the labels and pairs after it [s]
};

// Two modes form a degenerate pair when their frequencies agree to this relative
// tolerance (an exactly cyclic mesh makes the +-h pair equal to round-off, ~1e-12).
inline constexpr double kPairRelTol = 1e-7;

// count > 0: the first `count` modes instead of those below fmax_hz (fmax_hz is then the
// highest frequency kept; a degenerate pair at the cut is kept whole).
Fe3dModes fe3d_modes(const models::Fe3dMatrices& m, double fmax_hz, int threads, int count = 0);

// The labelled modes of eigenpairs already solved and certified (sm: ascending, M-orthonormal,
// degenerate clusters canonical, signs normalised, as solve::lowest_modes gives them): the
// serial solve above and the distributed backend (lib/distributed) share it. Uses m.mesh,
// m.material and m.M only.
Fe3dModes label_fe3d_modes(const models::Fe3dMatrices& m, solve::SymModes sm, double fmax_hz, int count, int threads);

// Variables: model 'fe3d', fmax_hz, sturm_count, freq_hz, h, nc, family (codes) with
// family_names, multiplicity (2 for a member of a degenerate pair, else 1), pair (1-based
// index of the partner, 0 if none), h_fraction (purity of the harmonic), X, M, mesh_*.
void put_fe3d_modes(io::MatFile& f, const Fe3dModes& modes, const models::Fe3dMatrices& m);

// mode freq_hz h nc family multiplicity pair h_fraction: one row per 3-D mode (each member
// of a pair has its row, as in other FE codes), the first six columns as for the axi model.
std::string fe3d_modes_tsv(const Fe3dModes& modes);

}  // namespace ew::analysis
