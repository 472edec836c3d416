// Names a mode the way wheel engineers do: nodal diameters h, nodal circles nc and the
// family (axial = out-of-plane, radial and circumferential = in-plane), from its shape.
#pragma once
#include "io/matfile.hpp"
#include "mesh/section_mesh.hpp"

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace ew::analysis {

enum class Family { Rigid = 0, Axial = 1, Radial = 2, Circumferential = 3 };
const char* to_string(Family f);
Family parse_family(const std::string& s);  // DataError otherwise

struct ModeLabel {
    Family family = Family::Axial;
    int nc = 0;
    double frac_r = 0, frac_t = 0, frac_z = 0;  // kinetic-energy fractions per component
};

// `x`: real-form vector (V_r, V_t, V_z per node) of an axisymmetric harmonic mode.
// Family: the component with most kinetic energy; rigid when |freq| < rigid_hz.
// Nodal circles: sign changes, from hub to rim, of the mass-weighted mean of the dominant
// component over radial bands (amplitudes below 10 % of the largest ignored, so that
// noise near a node line is not counted twice).
ModeLabel label_axi_mode(const mesh::SectionMesh& mesh, const io::SparseReal& M, const Eigen::VectorXd& x,
                         double freq_hz, double rigid_hz);

// The columns every modes container has, one row per mode: h, freq_hz, nc, family (codes)
// with family_names, multiplicity.
struct ModeTableRow {
    int h = 0;
    double freq_hz = 0;
    ModeLabel label;
    int multiplicity = 1;
};
void put_mode_table(io::MatFile& f, const std::vector<ModeTableRow>& rows);

}  // namespace ew::analysis
