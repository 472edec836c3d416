// Names a mode the way wheel engineers do: nodal diameters h, nodal circles nc and the
// family (axial = out-of-plane, radial and circumferential = in-plane), from its shape; on
// a wheelset also axle bending / axle torsion and the wheels' mirror parity
// (analysis/wheelset_labels.hpp).
#pragma once
#include "analysis/wheelset_labels.hpp"
#include "io/matfile.hpp"
#include "mesh/section_mesh.hpp"

#include <Eigen/Dense>
#include <memory>
#include <string>
#include <vector>

namespace ew::analysis {

// Codes are stored in containers: new families are appended, never renumbered.
enum class Family { Rigid = 0, Axial = 1, Radial = 2, Circumferential = 3, AxleBending = 4, AxleTorsion = 5 };
const char* to_string(Family f);
Family parse_family(const std::string& s);  // DataError otherwise
inline constexpr int kFamilyCodeMax = 5;
inline bool is_family_code(long long code) { return code >= 0 && code <= kFamilyCodeMax; }
// The largest harmonic (nodal diameters) a container may carry: beyond any sector count of
// extrude3d (a 3-D mesh of S sectors resolves h <= S/2), so larger is a corrupt file.
inline constexpr int kMaxHarmonic = 10000;
// The family_names string of a container: a single wheel's keeps the original four names
// (its files stay byte-identical); a wheelset's lists every family.
const char* family_names(bool wheelset);

struct ModeLabel {
    Family family = Family::Axial;
    int nc = 0;
    double frac_r = 0, frac_t = 0, frac_z = 0;  // kinetic-energy fractions per component
    // Wheelsets only (None for a single wheel): the wheels' parity and its evidence.
    Wheels wheels = Wheels::None;
    double axle_share = 0, rigid_wheels = 0, wheel_correlation = 0;
};

// `x`: real-form vector (V_r, V_t, V_z per node) of an axisymmetric harmonic mode.
// Family: the component with most kinetic energy; rigid when |freq| < rigid_hz.
// Nodal circles: sign changes, from hub to rim, of the mass-weighted mean of the dominant
// component over radial bands (amplitudes below 10 % of the largest ignored, so that
// noise near a node line is not counted twice).
// `h`: the harmonic (-1 unknown: then no axle family is given, the parity still is).
// Wheelset (mesh.is_wheelset()): nodal circles are counted over wheel 1's nodes only (the
// axle below it has none; the wheels' parity makes wheel 2's count the same), and
//   axle-bending  h = 1 and (axle share of the kinetic energy >= kAxleShare, or the
//                 wheels' energy >= kRigidWheelShare in their rigid translation + tilt):
//                 the axle bends, the wheels follow as rigid bodies;
//   axle-torsion  h = 0, circumferential, and (axle share >= kAxleShare or the wheels'
//                 energy >= kRigidWheelShare in their rigid turning): the axle twists; with
//                 wheels antisymmetric, the wheels turn against each other;
// and `wheels` is symmetric / antisymmetric when the mirror correlation of wheel 2 with
// wheel 1 is >= kParityCorrelation / <= -kParityCorrelation, else mixed.
ModeLabel label_axi_mode(const mesh::SectionMesh& mesh, const io::SparseReal& M, const Eigen::VectorXd& x,
                         double freq_hz, double rigid_hz, int h = -1);

// The same rules with what depends on the mesh alone (lumped masses, radial bands, a
// wheelset's parts and mirror map) worked out once: for labelling many modes of one mesh
// (a Campbell diagram labels thousands). Keeps references to mesh and M; const calls are
// safe from several threads.
class AxiModeLabeller {
public:
    AxiModeLabeller(const mesh::SectionMesh& mesh, const io::SparseReal& M);
    ~AxiModeLabeller();
    ModeLabel operator()(const Eigen::VectorXd& x, double freq_hz, double rigid_hz, int h = -1) const;
    const WheelsetParts* wheelset() const { return parts_.get(); }  // null for a single wheel

private:
    static constexpr int kBands = 24;
    const mesh::SectionMesh& mesh_;
    const io::SparseReal& M_;
    Eigen::VectorXd lumped_;            // nodal masses
    std::vector<char> counted_;         // nodes whose bands count nodal circles
    std::vector<int> band_;             // radial band of each node
    std::unique_ptr<WheelsetParts> parts_;  // wheelsets only
};

// The columns every modes container has, one row per mode: h, freq_hz, nc, family (codes)
// with family_names, multiplicity; for a wheelset (any row's wheels != None) also wheels
// (codes) with wheels_names "none,symmetric,antisymmetric,mixed".
struct ModeTableRow {
    int h = 0;
    double freq_hz = 0;
    ModeLabel label;
    int multiplicity = 1;
};
void put_mode_table(io::MatFile& f, const std::vector<ModeTableRow>& rows);

}  // namespace ew::analysis
