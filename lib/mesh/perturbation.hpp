// Imperfect wheels: a small k-lobed, non-axisymmetric change of a revolved wheel's
// geometry (issue 4). A perturbation with cos(k theta) couples harmonic h with h +- k
// (C_k symmetry), which is what makes modes of different h veer; a perfect wheel keeps
// every harmonic apart.
//
// Only coordinates move: elements, node_section, node_theta, sectors and the node sets
// stay those of the perfect mesh, so the modes are still named by harmonic
// (analysis::Fe3dModeLabeller reads the structure, not the coordinates). Each node is
// moved from its section position (z, r) and its angle node_theta, so the mesh keeps the
// exact C_k symmetry of cos(k theta) when N_sectors is a multiple of k. With another N the
// wheel is still a k-lobed wheel, but its sampling of cos(k theta) is not invariant under
// a turn of 2 pi / k: only approximately C_k symmetric.
//
// The radial zones come from the section's own profile polygon, through its axial width
// w(r) (the length of the section's intersection with the circle of radius r):
//   rim   r >= r_rim: going down from the lowest tread point, r_rim is where w first
//         falls below half the rim's width (just under the tread); on paper853 the rim's
//         inner face, 355.5 mm;
//   hub   r <= r_hub: going up from the bore, where w first falls below half its width at
//         the bore (paper853: the hub's outer face, 150 mm); the bore itself if the web
//         reaches it without a hub;
//   web   between them, of radial length L = r_rim - r_hub, with the blend coordinate
//         t = (r - r_hub) / L.
// A section whose width never halves below the tread has no web: refused (DataError).
//
// Kinds (a = A cos(k theta)):
//   rim-radius     A [m]: the whole rim ring (tread included) moves radially by a, so the
//                  rolling radius has k lobes; the web follows with a s(t), s the cubic
//                  smoothstep 3t^2 - 2t^3 (C1: no kink at either junction); the hub stays.
//                  |A| <= 10 % of the rim's radial depth (lowest tread point - r_rim) and
//                  of L.
//   web-thickness  A [-]: the web's axial thickness scales by (1 + a b(t)) about the web's
//                  mid-plane (the middle of the section's z-interval at the node's r);
//                  b = 1 on the middle half of the web, falling to 0 at both junctions by
//                  smoothsteps over a quarter of L each, so rim and hub do not move.
//                  |A| <= 0.1 (10 % of the local thickness).
// k >= 2: k = 1 would be an eccentric (unbalanced) wheel, whose centrifugal load has a
// resultant, so the free-free prestress would have no static solution.
#pragma once
#include "io/matfile.hpp"
#include "mesh/section_mesh.hpp"
#include "mesh/solid_mesh.hpp"

#include <string>

namespace ew::mesh {

enum class PerturbationKind { RimRadius, WebThickness };
const char* to_string(PerturbationKind k);

struct Perturbation {
    PerturbationKind kind = PerturbationKind::RimRadius;
    int lobes = 0;         // k
    double amplitude = 0;  // A: [m] for rim-radius, relative for web-thickness
};

// "KIND:LOBES:AMPLITUDE", e.g. "rim-radius:3:0.5e-3". UsageError "OPTION: what" for an
// unknown kind, k < 2 or not an integer, a non-numeric or zero amplitude, or |A| above
// the kind's absolute bound (web-thickness: 0.1). Geometric bounds are checked by perturb().
Perturbation parse_perturbation(const std::string& text, const std::string& option = "--perturb");

// The canonical text, "rim-radius:3:0.0005" (amplitude with 17 significant digits at
// most, shortest exact form).
std::string to_string(const Perturbation& p);
// One line for the container's `perturbation` variable and -v, with units.
std::string describe(const Perturbation& p);

// The zones of a wheel section (see above) [m].
struct WheelZones {
    double r_bore = 0, r_hub = 0, r_rim = 0, r_tread_min = 0;
    double rim_width = 0, web_min_width = 0;
};
// DataError if the section has no profile or no web.
WheelZones wheel_zones(const SectionMesh& section);

// The section's axial width at radius r: the total length of its profile polygon's
// intersection with the line r = const [m].
double section_width(const SectionMesh& section, double r);

// Moves the nodes of `m` (a perfect revolved mesh: m.perturbation empty) and sets
// m.perturbation = describe(p). UsageError "WHAT: ..." if the amplitude exceeds the
// kind's geometric bound, k > N_sectors / 2 or an element would be inverted (min det J
// over corners and Gauss points <= 0, or below 1/2 of its unperturbed value); DataError
// if the section has no web or `m` is already perturbed. WHAT names the perturbation in
// messages (the option as the user typed it); empty: "--perturb " + to_string(p).
void perturb(SolidMesh& m, const Perturbation& p, const std::string& what = "");

// perturb_kind (char), perturb_lobes (int64), perturb_amplitude (double; m or 1 by kind).
void put_perturbation(io::MatFile& file, const Perturbation& p);

}  // namespace ew::mesh
