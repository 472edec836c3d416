// The wheel on the track in the eigen-analysis: the wheel-rail contact as a point spring at
// the contact point, which is fixed in space (theta = 0, the section's contact node), on a
// rigid rail. Because the point does not turn in the Eulerian frame, the spring adds
// constant, symmetric, positive semi-definite terms to the stiffness: the system stays
// linear, gyroscopic and conservative (docs/track.md, "The wheel on the track").
//
// Directions at the contact (docs/contact.md): v vertical, positive down into the rail (the
// wheel's radial r at theta = 0), l lateral, positive to the field side (l = s z, s the sign
// of the contact's z). The contact normal is tilted from v towards l by the contact angle
// gamma, n = cos(gamma) v + sin(gamma) l; the lateral direction in the contact plane is
// t = -sin(gamma) v + cos(gamma) l. The spring is k_n along n (Hertz) and k_t along t (0:
// laterally free; Mindlin's stick stiffness otherwise).
#pragma once
#include "models/model.hpp"

#include <Eigen/Dense>
#include <string>
#include <vector>

namespace ew::analysis {

struct ContactSpring {
    double normal = 0;   // k_n [N/m], > 0
    double lateral = 0;  // k_t [N/m], >= 0 (0: no tangential force)
    double angle = 0;    // contact angle gamma [rad]
};

// One direction of one contact: the spring k along the unit vector (dr, dz) in the
// cylindrical components at the contact node `node` of the section (Model 3) or at the 3-D
// node `node` (Models 1, 2; theta its angle).
struct ContactDirection {
    int node = -1;
    double theta = 0;
    double dr = 0, dz = 0;
    double k = 0;
};

// The section's contact nodes (a wheelset's two), each with the spring's directions
// (normal, then lateral if k_t > 0); the lateral sign from the node's z.
std::vector<ContactDirection> section_contact_directions(const mesh::SectionMesh& m, const ContactSpring& s);
// The 3-D mesh's contact node at theta = 0 (a single wheel's; DataError for a mesh with none).
std::vector<ContactDirection> fe3d_contact_directions(const mesh::SolidMesh& m, const ContactSpring& s);

// The Hertz spring of the built-in contact: rolling radius R0 and the tread's transverse
// curvature at the section's contact node, a rail head of `rail_head_radius`, rail steel
// (210 GPa, 0.3), the static `load` [N]; lateral: Mindlin's stick stiffness when `stick`.
struct HertzSpring {
    ContactSpring spring;
    double tread_curvature = 0, semi_axis_a = 0, semi_axis_b = 0;
};
HertzSpring hertz_spring(const mesh::SectionMesh& m, const models::Material& wheel, double load, double rail_head_radius,
                         bool stick, double angle);

// Models 1 and 2: the spring added to the stiffness, K += sum_d k_d c_d c_d^T (Model 2 in its
// modal coordinates, c_d = Phi^T (the DOF vector of the direction)): exact in Eulerian
// coordinates, nothing else changes.
void add_contact(models::Fe3dMatrices& m, const std::vector<ContactDirection>& d);
void add_contact(models::ModalMatrices& m, const std::vector<ContactDirection>& d);

// One line for -v and the container's `contact` text.
std::string describe(const ContactSpring& s);

}  // namespace ew::analysis
